"""Running a command's search, the same way for ``solve``, ``plan`` and
``export`` (through :func:`~missionplan.cli.plan.solve_planner`): the solver
options from the flags and the settings file, a progress line on a
terminal's stderr, errors named after the flag (or settings key) they came
from, a warning when Ctrl-C stopped the search, and the exit status.

The command runs inside an :class:`~missionplan.cli.interrupt.InterruptGuard`
(``simulate``'s run has its own progress line and error mapping).
"""

from __future__ import annotations

import argparse
from collections.abc import Callable
from typing import TypeVar

from ..errors import InputError
from ..result import Result
from .common import (
    EXIT_INTERRUPTED,
    EXIT_OK,
    SOLVER_FLAGS,
    resolve_solver,
    solver_input_error,
    warn,
)
from .interrupt import InterruptGuard
from .progress import ProgressLine

T = TypeVar("T")


def solver_kwargs(args: argparse.Namespace, settings) -> dict:
    """solve()'s keyword arguments: the solver flags, then the settings
    file's ``[solver]``, then the defaults (see :func:`resolve_solver`)."""
    return resolve_solver(args, settings, {k: k for k in SOLVER_FLAGS})


def run_search(
    args: argparse.Namespace,
    search: Callable[..., T],
    kwargs: dict,
    *,
    mission_file: str | None = None,
) -> T:
    """``search(**kwargs, progress=...)`` with a progress line on a terminal
    (cleared at the end). An InputError about a solver option names its flag
    or settings key; one about the mission without a file (a task that can
    never be done) is put at ``mission_file``, when given."""
    display = ProgressLine(args.solver)
    try:
        return search(**kwargs, progress=display if display.enabled else None)
    except InputError as e:
        if e.field in SOLVER_FLAGS:
            raise solver_input_error(e, args, SOLVER_FLAGS) from None
        if mission_file is not None and e.field == "mission" and not e.path:
            raise e.with_path(mission_file) from None
        raise
    finally:
        display.clear()


def warn_if_interrupted(result: Result) -> None:
    if result.interrupted:
        warn("interrupted: this is the best plan found so far")


def exit_status(result: Result, guard: InterruptGuard) -> int:
    """130 when Ctrl-C stopped the search, else 0."""
    return EXIT_INTERRUPTED if result.interrupted and guard.fired else EXIT_OK
