"""``missionplan solve PROBLEM.json [options]``: solve a problem file and print
a readable report (or, with ``--json``, the result JSON alone on stdout)."""

from __future__ import annotations

import argparse

from ..errors import InputError
from ..solve import solve
from .common import (
    EXIT_INTERRUPTED,
    EXIT_OK,
    SOLVER_FLAGS,
    add_config_flags,
    add_solver_flags,
    load_problem,
    read_config,
    resolve_solver,
    solver_input_error,
    warn,
)
from .interrupt import InterruptGuard
from .outputs import write_stdout
from .progress import ProgressLine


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
        return _run(args, guard)


def _run(args: argparse.Namespace, guard: InterruptGuard) -> int:
    config = read_config(args, args.problem)
    kwargs = resolve_solver(args, config, {k: k for k in SOLVER_FLAGS})
    problem = load_problem(args.problem)
    display = ProgressLine(args.solver)
    try:
        result = solve(problem, **kwargs, progress=display if display.enabled else None)
    except InputError as e:
        if e.field in SOLVER_FLAGS:
            raise solver_input_error(e, args, SOLVER_FLAGS) from None
        if e.field == "mission" and not e.path:  # an unsatisfiable task: the file's fault
            raise e.with_path(args.problem) from None
        raise
    finally:
        display.clear()
    if result.interrupted:
        warn("interrupted: this is the best plan found so far")
    write_stdout((result.to_json() if args.json else result.summary()) + "\n")
    return EXIT_INTERRUPTED if result.interrupted and guard.fired else EXIT_OK
