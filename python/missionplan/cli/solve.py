"""``missionplan solve PROBLEM.json [options]``: solve a problem file and print
a readable report (or, with ``--json``, the result JSON alone on stdout)."""

from __future__ import annotations

import argparse

from ..errors import InputError
from ..solve import solve
from .common import (
    EXIT_INTERRUPTED,
    EXIT_OK,
    add_config_flags,
    integer,
    load_problem,
    number,
    read_config,
    resolve_solver,
    solver_input_error,
    warn,
)
from .interrupt import InterruptGuard
from .outputs import write_stdout
from .progress import ProgressLine

# Python keyword arguments by flag; the same mapping missionplan-cli uses
# onto the core's SolveOptions, so the same flags give the same plan.
_ARG_TO_FLAG = {
    "solver": "--solver",
    "seed": "--seed",
    "time_limit": "--time-limit",
    "generations": "--generations",
    "population": "--population",
    "preset": "--preset",
    "genome_length": "--genome-length",
    "no_improvement": "--no-improvement",
    "max_states": "--max-states",
    "threads": "--threads",
}


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "solve",
        help="solve a problem file",
        description="Solve a missionplan.problem/1 file. Prints the plan, each leg's cost, the "
        "total and the time; with --json the result JSON alone on stdout. Ctrl-C stops the "
        "search and prints the best plan so far.",
    )
    p.add_argument("problem", metavar="PROBLEM.json", help="problem file (missionplan.problem/1)")
    p.add_argument(
        "--solver",
        choices=["auto", "ga", "exact", "ucs"],
        help="solver (default: auto, the exact solver when its state space fits the time limit "
        "or a default budget, else ga)",
    )
    p.add_argument("--seed", type=integer, help="random seed, an integer >= 0 (default: 1)")
    p.add_argument(
        "--time-limit", type=number, metavar="S", help="time limit in seconds (default: none)"
    )
    p.add_argument(
        "--generations", type=integer, metavar="N", help="generations (ga; default: the preset's)"
    )
    p.add_argument(
        "--population",
        type=integer,
        metavar="N",
        help="population size (ga; default: the preset's; 1 = local search alone)",
    )
    p.add_argument("--preset", choices=["default", "paper"], help="GA preset (default: default)")
    p.add_argument(
        "--genome-length",
        type=integer,
        metavar="N",
        help="genome length (ga; 0 or default: the number of distinct sites the mission names)",
    )
    p.add_argument(
        "--no-improvement",
        type=integer,
        metavar="N",
        help="stop after N generations without improvement (ga)",
    )
    p.add_argument(
        "--max-states",
        type=integer,
        metavar="N",
        help="give up after storing N states (exact, ucs)",
    )
    p.add_argument(
        "--threads",
        type=integer,
        metavar="N",
        help="parallel islands of the default GA (same seed and thread count: same plan)",
    )
    p.add_argument("--json", action="store_true", help="print the result JSON alone on stdout")
    add_config_flags(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    with InterruptGuard() as guard:
        return _run(args, guard)


def _run(args: argparse.Namespace, guard: InterruptGuard) -> int:
    config = read_config(args, args.problem)
    kwargs = resolve_solver(args, config, {k: k for k in _ARG_TO_FLAG})
    problem = load_problem(args.problem)
    display = ProgressLine(args.solver)
    try:
        result = solve(problem, **kwargs, progress=display if display.enabled else None)
    except InputError as e:
        if e.field in _ARG_TO_FLAG:
            raise solver_input_error(e, args, _ARG_TO_FLAG) from None
        if e.field == "mission" and not e.path:  # an unsatisfiable task: the file's fault
            raise e.with_path(args.problem) from None
        raise
    finally:
        display.clear()
    if result.interrupted:
        warn("interrupted: this is the best plan found so far")
    write_stdout((result.to_json() if args.json else result.summary()) + "\n")
    return EXIT_INTERRUPTED if result.interrupted and guard.fired else EXIT_OK
