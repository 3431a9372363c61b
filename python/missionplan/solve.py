"""``solve(problem, ...)``: the Python face of the core's one entry point.

The keyword arguments map onto the core's ``SolveOptions`` exactly as the
command lines map their flags (``seed=3`` is ``--seed 3``, ``None`` is "flag
not given"), so the same arguments give the same plan from Python,
``missionplan solve`` and ``missionplan-cli solve``.
"""

from __future__ import annotations

import math
import numbers
import operator
from collections.abc import Callable
from typing import Any

from . import _core
from .errors import InputError
from .problem import Problem
from .result import Result

__all__ = ["solve"]

# The core's table of solver options (cpp/solve/SolverOptions.h): keyword,
# kind, default and range. The choices are checked first (the core names the
# valid ones), then the rest in the table's order.
SOLVER_OPTIONS: tuple[_core.SolverOption, ...] = tuple(
    sorted(_core.solver_options(), key=lambda o: o.kind != "choice")
)


def _int(name: str, value: Any, minimum: int, maximum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        try:
            value = operator.index(value)  # numpy integers
        except TypeError:
            raise InputError.of(name, f"must be an integer, got {type(value).__name__}") from None
    if value < minimum:
        raise InputError.of(name, f"must be >= {minimum} (got {value})")
    if value > maximum:
        raise InputError.of(name, f"must be <= {maximum} (got {value})")
    return int(value)


def _str(name: str, value: Any) -> str:
    if not isinstance(value, str):
        raise InputError.of(name, f"must be a string, got {type(value).__name__}")
    return value


def _number(option: _core.SolverOption, value: Any) -> float:
    name, unit = option.keyword, option.unit
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise InputError.of(name, f"must be a number of {unit}, got {type(value).__name__}")
    v, lo = float(value), float(option.minimum or 0)
    if not (v > lo if option.exclusive_minimum else v >= lo) or math.isinf(v):
        if lo == 0 and option.exclusive_minimum:
            raise InputError.of(name, f"must be a positive, finite number of {unit}")
        sign = ">" if option.exclusive_minimum else ">="
        raise InputError.of(name, f"must be a finite number of {unit} {sign} {option.minimum:g}")
    return v


def solve_options(**values: Any) -> _core.SolveOptions:
    """The core's SolveOptions from solve()'s keyword arguments (missing or
    None: the option's default; an option without one is then not set)."""
    o = _core.SolveOptions()
    for option in SOLVER_OPTIONS:
        name = option.keyword
        value = values.get(name)
        if value is None:
            if option.default is None:
                continue
            value = values.get(name, option.default)
        if option.kind == "choice":
            setattr(o, name, _str(name, value))
        elif option.kind == "integer":
            assert option.minimum is not None and option.maximum is not None
            setattr(o, name, _int(name, value, int(option.minimum), option.maximum))
        else:
            setattr(o, name, _number(option, value))
    return o


def solve(
    problem: Problem,
    solver: str = "auto",
    seed: int = 1,
    time_limit: float | None = None,
    generations: int | None = None,
    population: int | None = None,
    preset: str = "default",
    genome_length: int | None = None,
    no_improvement: int | None = None,
    max_states: int | None = None,
    threads: int | None = None,
    stop: _core.StoppingCriterion | None = None,
    progress: Callable[[_core.Progress], Any] | None = None,
) -> Result:
    """Solves a mission problem.

    Parameters
    ----------
    problem
        The :class:`Problem`.
    solver
        ``"auto"`` (the default: ``"exact"`` when its state space, counted
        before searching, fits the time limit or a default budget, else
        ``"ga"``, and the GA too when a GA setting is given (generations,
        population, genome_length, no_improvement, ``preset="paper"``, a
        ``stop`` object); ``result.solver`` says which ran and ``result.selected_by``
        is ``"auto"``; if the exact solver gives up at a limit, the GA runs for
        the remaining time and ``stop_reason`` says so), ``"ga"`` (the memetic
        genetic algorithm), ``"exact"`` (Dijkstra over product states keyed by
        residual formulas, optimal) or ``"ucs"`` (the paper's uniform-cost
        search, a baseline). Without a time limit the choice depends on counts
        only, so the same seed gives the same plan everywhere.
    seed
        The GA's random seed (an integer >= 0).
    time_limit
        Seconds; for the GA alone it replaces the preset's generation count,
        so the plan then depends on the machine's speed. For the exact
        solvers, a limit after which they give up.
    generations, population, preset, genome_length, no_improvement
        GA settings; ``None`` means the preset's (``"default"`` or
        ``"paper"``: population 150, 100 generations, plain infinity for
        invalid genomes). A population of 1 is local search alone: no
        selection or crossover; each generation improves the one genome
        (``paper``: its memetic step of swap and replace mutations kept when
        better) or plan (``default``: ruin and recreate, then local search).
    max_states
        The exact solvers give up after storing this many states.
    threads
        The default GA preset runs this many islands in parallel threads,
        exchanging their best plans; the same seed and thread count give the
        same plan (default 1).
    stop
        A stopping criterion object (``MaxGenerations(50) | MaxRuntime(2)``)
        used instead of generations / time_limit / no_improvement (GA only:
        with ``solver="auto"`` it selects the GA).
    progress
        Called with a :class:`~missionplan._core.Progress` once per
        generation (GA) or report (exact solvers). Returning ``False`` or
        raising ``KeyboardInterrupt`` stops the run and returns the best plan
        so far with ``interrupted=True``; any other exception stops the run
        and is re-raised.

    The solve runs with the GIL released; Ctrl-C stops it and returns the best
    plan so far. Bad arguments and unsatisfiable tasks raise InputError naming
    the argument (``"seed"``) or the task.
    """
    if not isinstance(problem, Problem):
        if isinstance(problem, _core.Problem):
            problem = Problem._from_core(problem)
        else:
            raise InputError.of("problem", f"expected a Problem, got {type(problem).__name__}")
    options = solve_options(
        solver=solver,
        seed=seed,
        time_limit=time_limit,
        generations=generations,
        population=population,
        preset=preset,
        genome_length=genome_length,
        no_improvement=no_improvement,
        max_states=max_states,
        threads=threads,
    )
    if stop is not None:
        if not isinstance(stop, _core.StoppingCriterion):
            raise InputError.of("stop", "must be a stopping criterion (e.g. MaxGenerations(100))")
        given = [
            name
            for name, value in (
                ("generations", generations),
                ("time_limit", time_limit),
                ("no_improvement", no_improvement),
            )
            if value is not None
        ]
        if given:
            raise InputError.of("stop", f"give either stop or {', '.join(given)}, not both")
    selected_by = "auto" if options.solver == "auto" else None
    if stop is not None and options.solver == "auto":
        options.solver = "ga"  # a stopping criterion is the GA's
    if progress is not None and not callable(progress):
        raise InputError.of("progress", "must be a callable taking a Progress, or None")
    # The core names a bad option by its keyword (cpp/solve/SolverOptions.h).
    raw = _core.solve(problem.core, options, progress, stop)
    return Result._from_core(raw, problem, selected_by=selected_by)
