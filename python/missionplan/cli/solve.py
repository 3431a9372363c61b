"""``missionplan solve PROBLEM.json [options]``: solve a problem file and print
a readable report (or, with ``--json``, the result JSON alone on stdout)."""

from __future__ import annotations

import argparse
from functools import partial

from ..solve import solve
from .common import add_config_flags, add_solver_flags, load_problem, read_config
from .interrupt import InterruptGuard
from .outputs import write_stdout
from .run import exit_status, run_search, solver_kwargs, warn_if_interrupted


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "solve",
        help="solve a problem file",
        description="Solve a missionplan.problem/1 file. Prints the plan, each leg's cost, the "
        "total and the time; with --json the result JSON alone on stdout. Ctrl-C stops the "
        "search and prints the best plan so far.",
    )
    p.add_argument("problem", metavar="PROBLEM.json", help="problem file (missionplan.problem/1)")
    add_solver_flags(p)
    p.add_argument("--json", action="store_true", help="print the result JSON alone on stdout")
    add_config_flags(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    with InterruptGuard() as guard:
        config = read_config(args, args.problem)
        kwargs = solver_kwargs(args, config)
        problem = load_problem(args.problem)
        result = run_search(args, partial(solve, problem), kwargs, mission_file=args.problem)
        warn_if_interrupted(result)
        write_stdout((result.to_json() if args.json else result.summary()) + "\n")
        return exit_status(result, guard)
