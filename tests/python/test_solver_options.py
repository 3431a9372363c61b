"""One declaration per option (issue 13): the core's table of solver options
(cpp/solve/SolverOptions.h, missionplan._core.solver_options()) against every
front end that takes them: missionplan-cli solve, every Python subcommand that
solves, solve()'s keywords, the settings file's [solver] table. A test here
fails when a front end and the table disagree."""

from __future__ import annotations

import argparse
import inspect
import re
from pathlib import Path

import pytest
from prop_support import run_cli

import missionplan
from missionplan import _core
from missionplan.cli.common import SOLVER_FLAGS, SOLVER_OPTIONS
from missionplan.cli.main import build_parser
from missionplan.config import PRESETS, SOLVER_DEFAULTS, SOLVERS
from missionplan.errors import InputError

TABLE = _core.solver_options()
KEYWORDS = [o.keyword for o in TABLE]
# Every subcommand that solves, and the flag it gives an option another name
# (simulate: --seed is the world's seed, the plan's is --plan-seed).
SOLVING_COMMANDS = {"solve": {}, "plan": {}, "export": {}, "simulate": {"seed": "--plan-seed"}}


def _subparser(name: str) -> argparse.ArgumentParser:
    parser = build_parser()
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return action.choices[name]
    raise AssertionError("no subcommands")


def _actions(name: str) -> dict[str, argparse.Action]:
    return {flag: a for a in _subparser(name)._actions for flag in a.option_strings}


def test_the_table_is_well_formed() -> None:
    assert len(set(KEYWORDS)) == len(KEYWORDS)
    assert KEYWORDS[:2] == ["solver", "seed"]
    for o in TABLE:
        assert o.flag == "--" + o.keyword.replace("_", "-")
        assert o.help and o.kind in ("choice", "integer", "number")
        assert bool(o.choices) == (o.kind == "choice")
        if o.kind == "choice":
            assert o.default in o.choices
        if o.kind == "integer":
            assert isinstance(o.minimum, int) and isinstance(o.maximum, int)
            assert o.minimum <= o.maximum


@pytest.mark.parametrize("command", sorted(SOLVING_COMMANDS))
def test_every_solving_subcommand_takes_every_option(command: str) -> None:
    actions = _actions(command)
    rename = SOLVING_COMMANDS[command]
    for o in TABLE:
        flag = rename.get(o.keyword, o.flag)
        assert flag in actions, f"missionplan {command} has no {flag}"
        a = actions[flag]
        assert a.default is None  # not given: [solver], then the table's default
        assert (tuple(a.choices) if a.choices else ()) == o.choices
        if flag == o.flag:
            assert a.help == o.help
            assert a.metavar == o.metavar


def test_cli_solve_help_lists_every_option_with_its_help() -> None:
    out = run_cli("missionplan-cli", "solve", "--help")
    assert out.returncode == 0, out.stderr
    text = " ".join(out.stdout.split())
    for o in TABLE:
        assert re.search(rf"(^|\s){re.escape(o.flag)}\s", text), o.flag
        assert (o.help[0].upper() + o.help[1:]) in text, o.flag
        for c in o.choices:
            assert c in text
    flags = set(re.findall(r"--[a-z][a-z-]*", out.stdout))
    # Its own flags beside the table's: --help and --json.
    assert flags - set(SOLVER_FLAGS.values()) == {"--help", "--json"}


def test_python_front_ends_share_the_table() -> None:
    assert [o.keyword for o in SOLVER_OPTIONS] == KEYWORDS
    assert {o.keyword: o.flag for o in TABLE} == SOLVER_FLAGS
    assert {o.keyword: o.default for o in TABLE} == SOLVER_DEFAULTS
    assert next(o.choices for o in TABLE if o.keyword == "solver") == SOLVERS
    assert next(o.choices for o in TABLE if o.keyword == "preset") == PRESETS
    params = inspect.signature(missionplan.solve).parameters
    for o in TABLE:
        assert o.keyword in params
        assert params[o.keyword].default == o.default, o.keyword


def _bad_value(o: _core.SolverOption) -> str:
    if o.kind == "choice":
        return "nonsense"
    if o.kind == "number":
        return "0"
    assert o.minimum is not None and o.maximum is not None
    return str(o.minimum - 1) if o.minimum > 0 else str(o.maximum + 1)


@pytest.mark.parametrize("keyword", KEYWORDS)
def test_a_bad_value_is_named_in_each_callers_words(keyword: str, spec_file: str) -> None:
    o = next(o for o in TABLE if o.keyword == keyword)
    value = _bad_value(o)
    for name in ("missionplan", "missionplan-cli"):
        out = run_cli(name, "solve", spec_file, o.flag, value)
        assert out.returncode == 2, (name, out.stderr)
        # "--seed: must be ...", argparse's "argument --solver: invalid choice",
        # CLI11's "Could not convert: --generations = 2147483648".
        assert o.flag in out.stderr, (name, out.stderr)
        assert not re.search(rf"(^|[\s:]){o.keyword}:", out.stderr), (name, out.stderr)
    python_value: object = value if o.kind == "choice" else float(value)
    if o.kind == "integer":
        python_value = int(value)
    with pytest.raises(InputError) as err:
        missionplan.solve(missionplan.Problem.from_json(spec_file), **{keyword: python_value})
    assert err.value.field == keyword


EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "depot.mission"


@pytest.mark.parametrize(
    ("flags", "message"),
    [
        (["--threads", "0"], "--threads: must be >= 1 (got 0)"),
        (["--time-limit", "0"], "--time-limit: must be a positive, finite number of seconds"),
        (["--plan-seed", "-1"], "--plan-seed: must be between 0 and 2^64 - 1 (got -1)"),
        (["--roadmap-seed", "-1"], "--roadmap-seed: must be between 0 and 4294967295 (got -1)"),
    ],
)
def test_simulate_names_solver_options_by_flag(cli, flags: list[str], message: str) -> None:
    status, _, err = cli("simulate", EXAMPLE, "--no-config", *flags)
    assert status == 2, err
    assert message in err


def test_the_bound_solve_options_start_at_the_tables_defaults() -> None:
    options = _core.SolveOptions()
    for o in TABLE:
        if o.default is not None:
            assert getattr(options, o.keyword) == o.default, o.keyword
    assert set(KEYWORDS) <= set(dir(options))
