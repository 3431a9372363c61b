"""What the commands share: exit codes, messages, reading the problem."""

from __future__ import annotations

import argparse
import math
import re
import sys
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from .._core import solver_options
from ..problem import Problem

PROG = "missionplan"
EXIT_OK = 0
EXIT_INTERNAL = 1
EXIT_BAD_INPUT = 2
EXIT_INTERRUPTED = 130


# The spellings of numbers on the command line, the same as missionplan-cli's
# (cpp/cli/SolveCommand.cpp): decimal integers, decimal numbers with an
# optional exponent; no hex, no digit separators, no spaces, no inf or nan.
_INTEGER = re.compile(r"-?[0-9]+")
_NUMBER = re.compile(r"[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?")


def integer(text: str) -> int:
    """argparse type: a decimal integer."""
    if not _INTEGER.fullmatch(text):
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}")
    return int(text)


def number(text: str) -> float:
    """argparse type: a finite decimal number."""
    if not _NUMBER.fullmatch(text) or not math.isfinite(float(text)):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return float(text)


def error(message: str) -> None:
    print(f"{PROG}: error: {message}", file=sys.stderr, flush=True)


def warn(message: str) -> None:
    print(f"{PROG}: warning: {message}", file=sys.stderr, flush=True)


def load_problem(path: str) -> Problem:
    """Reads the problem file and prints the compiler's warnings on stderr."""
    problem = Problem.from_json(path)
    for w in problem.warnings:
        warn(w)
    return problem


# -- the parser: "did you mean" for flags, commands and choices ---------------------


def closest(name: str, candidates: list[str]) -> str | None:
    """The core's "did you mean" rule (cpp/common/Suggest.h: case-insensitive
    edit distance with transpositions), so every front end suggests alike."""
    from .._core import closest_name

    return closest_name(name, candidates) if candidates else None


class Parser(argparse.ArgumentParser):
    """argparse, but errors read ``missionplan: error: ...`` (exit status 2),
    flags are never abbreviated, and an unknown flag, command or choice gets
    a "did you mean" (``unknown option '--time-limt'; did you mean
    '--time-limit'?``). Every command's parser is one of these."""

    def __init__(self, *args, **kwargs) -> None:
        kwargs.setdefault("allow_abbrev", False)
        super().__init__(*args, **kwargs)

    def error(self, message: str):
        self.print_usage(sys.stderr)
        error(message)
        sys.exit(EXIT_BAD_INPUT)

    def parse_args(self, args=None, namespace=None):
        ns, extras = self.parse_known_args(args, namespace)
        if extras:
            self._command_parser(ns).unknown_arguments(extras)
        return ns

    def _command_parser(self, ns: argparse.Namespace) -> Parser:
        """The parser of the command that was given (its flags are the candidates)."""
        for action in self._actions:
            if isinstance(action, argparse._SubParsersAction):
                chosen = action.choices.get(getattr(ns, action.dest, None) or "")
                if isinstance(chosen, Parser):
                    return chosen._command_parser(ns)
        return self

    def unknown_arguments(self, extras: list[str]) -> None:
        flags = [a for a in extras if a.startswith("-") and len(a) > 1 and not _NUMBER.fullmatch(a)]
        if not flags:
            self.error(f"unrecognized arguments: {' '.join(extras)}")
        name = flags[0].split("=", 1)[0]
        self.error(f"unknown option '{name}'{self.suggest_option(name)}")

    def suggest_option(self, name: str) -> str:
        long = name.startswith("--")
        options = [o for o in self._option_string_actions if o.startswith("--") or not long]
        bare = {o.lstrip("-"): o for o in options}
        guess = closest(name.lstrip("-"), list(bare))
        if guess is None:  # a prefix (flags are not abbreviated: say which ones)
            prefixed = sorted(o for o in options if o.startswith(name) and long)
            if len(prefixed) == 1:
                guess = prefixed[0].lstrip("-")
            elif 1 < len(prefixed) <= 4:
                return "; did you mean " + " or ".join(f"'{o}'" for o in prefixed) + "?"
        if guess is None:
            return f" (see {self.prog} --help)"
        return f"; did you mean '{bare[guess]}'?"

    def _check_value(self, action: argparse.Action, value) -> None:
        if action.choices is None or value in action.choices:
            return
        choices = [str(c) for c in action.choices]
        guess = closest(value, choices) if isinstance(value, str) else None
        hint = f"; did you mean '{guess}'?" if guess else ""
        if isinstance(action, argparse._SubParsersAction):
            raise argparse.ArgumentError(
                None, f"unknown command '{value}'{hint} (commands: {', '.join(choices)})"
            )
        listed = ", ".join(map(repr, action.choices))
        raise argparse.ArgumentError(
            action, f"invalid choice: {value!r} (choose from {listed}){hint}"
        )


# -- the configuration file (missionplan.toml) -----------------------------------------


def add_config_flags(p: argparse.ArgumentParser, discover: bool = True) -> None:
    """``--config FILE`` (and ``--no-config`` where a file is looked for
    beside the input): see docs/configuration.md."""
    where = (
        "default: missionplan.toml beside the input file, if there is one"
        if discover
        else "only [robot] and [simulation] apply"
    )
    p.add_argument(
        "--config",
        metavar="FILE",
        help=f"settings file ([robot], [planner], [solver], [simulation]; {where}; "
        "see docs/configuration.md)",
    )
    if discover:
        p.add_argument(
            "--no-config",
            action="store_true",
            help="read no missionplan.toml beside the input file",
        )


def read_config(args: argparse.Namespace, input_path: str | None):
    """The command's settings file (``--config``, else the one beside the
    input unless ``--no-config``), kept as ``args.settings``."""
    from ..config import load_config

    config = load_config(args.config, input_path, discover=not getattr(args, "no_config", True))
    args.settings = config
    return config


@dataclass(frozen=True)
class SolverOption:
    """One solver option of the command line: ``keyword`` (solve()'s keyword
    argument and the settings file's ``[solver]`` key), its ``flag``, how
    the value is read (``kind``: :func:`integer`, :func:`number`, or None
    with ``choices``), its help and its ``default`` (None: not set)."""

    keyword: str
    flag: str
    kind: Callable[[str], Any] | None
    help: str
    metavar: str | None = None
    choices: tuple[str, ...] | None = None
    default: Any = None


# Every solver option, from the core's one table (cpp/solve/SolverOptions.h,
# the one missionplan-cli builds its flags from, so the same flags give the
# same plan): every subcommand that solves takes all of them.
_READERS: dict[str, Callable[[str], Any]] = {"integer": integer, "number": number}
SOLVER_OPTIONS = tuple(
    SolverOption(
        o.keyword,
        o.flag,
        _READERS.get(o.kind),
        o.help,
        o.metavar,
        o.choices or None,
        o.default,
    )
    for o in solver_options()
)
# solve()'s keyword argument -> its flag (for messages in the caller's words).
SOLVER_FLAGS = {o.keyword: o.flag for o in SOLVER_OPTIONS}


def add_solver_flags(
    p: argparse.ArgumentParser, rename: dict[str, tuple[str, str]] | None = None
) -> dict[str, str]:
    """Every solver option as a flag (see :data:`SOLVER_OPTIONS`). ``rename``
    gives a command's own flag and help for an option whose flag it uses for
    something else (simulate: ``seed`` is ``--plan-seed``, as ``--seed`` is
    the world's). Returns solve()'s keyword -> the attribute of args."""
    rename = rename or {}
    attrs = {}
    for o in SOLVER_OPTIONS:
        flag, help = rename.get(o.keyword, (o.flag, o.help))
        extra: dict[str, Any] = {"help": help}
        if o.kind is not None:
            extra["type"] = o.kind
        if o.metavar is not None:
            extra["metavar"] = o.metavar
        if o.choices is not None:
            extra["choices"] = list(o.choices)
        attrs[o.keyword] = flag.removeprefix("--").replace("-", "_")
        p.add_argument(flag, dest=attrs[o.keyword], **extra)
    return attrs


def resolve_solver(args: argparse.Namespace, config, flags: dict[str, str]) -> dict:
    """solve()'s keyword arguments: the solver flags given (``flags``: keyword
    argument -> attribute of args), then ``[solver]``, then the defaults.
    The resolved values are written back into ``args``."""
    given = {k: getattr(args, attr, None) for k, attr in flags.items()}
    kwargs = config.solve_kwargs(given)
    args.solver_from_file = {k for k in config.solver if given.get(k) is None}
    for k, attr in flags.items():
        setattr(args, attr, kwargs[k])
    return kwargs


def solver_input_error(e, args: argparse.Namespace, flag_names: dict[str, str]):
    """An InputError about a solver option, named after where the value came
    from: its flag, or the settings file's [solver] key."""
    from ..errors import InputError

    if not isinstance(e, InputError) or e.path:
        return e
    settings = getattr(args, "settings", None)
    if settings is not None and e.field in getattr(args, "solver_from_file", ()):
        return settings.error("solver", e.field, e.reason)
    if e.field in flag_names:
        return e.with_field(flag_names[e.field])
    return e
