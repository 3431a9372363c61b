"""Sweeps: many independent solves, on local processes or on a Dask cluster.

A *job* is a plain dict (picklable, JSON-able)::

    {"problem": {"kind": "random", "sites": 50, "seed": 3, "shape": "staged"},
     "solve": {"solver": "ga", "seed": 1, "generations": 100, "preset": "paper"},
     "tags": {"experiment": "runtime"},        # copied into the row
     "history": True}                          # keep the improving history

``problem`` is ``random`` (the generator), ``tsp`` (``file``) or ``gtsp``
(``file``, ``start``: 0-based node), or ``json`` (``path``). :func:`run_job`
solves it and returns one row (a dict); :func:`run_sweep` runs a list of jobs
and returns their rows in job order, with a ``ProcessPoolExecutor`` by
default or on Dask with ``dask_scheduler="tcp://host:port"``. A job stopped
by generations gives the same row (but for its times) everywhere; one
stopped by a clock depends on the machine and on how busy it is.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from typing import Any

__all__ = ["TIME_KEYS", "make_problem", "run_job", "run_sweep"]

# Row keys that measure time (they differ between runs of the same job).
TIME_KEYS = ("time_s", "wall_s", "history")


def make_problem(spec: dict[str, Any]):
    from ..problem import Problem
    from . import tsplib
    from .generator import random_problem

    kind = spec["kind"]
    if kind == "random":
        return random_problem(spec["sites"], spec["seed"], spec.get("shape", "staged"))
    if kind == "json":
        return Problem.from_json(spec["path"])
    if kind not in ("tsp", "gtsp"):
        raise ValueError(f"problem.kind: unknown kind {kind!r}")
    inst = tsplib.read_cached(spec["file"])
    if kind == "tsp":
        return tsplib.tsp_problem(inst)
    return dict(tsplib.gtsp_problems(inst))[spec["start"]]


def _improving(history) -> list[list[float]]:
    """[generation, best_cost, elapsed, evaluations] where the best improved,
    plus the last entry (the full history can have 10^5 entries)."""
    out: list[list[float]] = []
    best = math.inf
    for k, h in enumerate(history):
        if h.best_cost < best or k == len(history) - 1:
            best = min(best, h.best_cost)
            out.append([h.generation, h.best_cost, h.elapsed, h.evaluations])
    return out


def run_job(job: dict[str, Any]) -> dict[str, Any]:
    """Solves one job and returns its row."""
    import time

    from ..solve import solve

    os.environ.setdefault("SKBUILD_EDITABLE_VERBOSE", "0")
    problem = make_problem(job["problem"])
    kwargs = dict(job.get("solve", {}))
    peer = kwargs.pop("peer", None)
    t0 = time.perf_counter()
    row: dict[str, Any] = dict(job.get("tags", {}))
    row.update({f"problem_{k}": v for k, v in job["problem"].items()})
    row.update(dict(kwargs.items()))
    if peer is not None:
        from .peers import run_peer

        row.update(run_peer(peer, problem, job["problem"], **kwargs))
        row["wall_s"] = time.perf_counter() - t0
        return row
    r = solve(problem, **kwargs)
    row.update(
        num_sites=problem.num_sites,
        num_tasks=problem.mission.num_tasks,
        valid=r.valid,
        cost=r.cost,
        optimal=r.optimal,
        tasks_completed=r.tasks_completed,
        time_s=r.time_s,
        evaluations=r.evaluations,
        states=r.states,
        generations=r.generations,
        stop_reason=r.stop_reason,
        solver_used=r.solver,
        plan=r.plan,
    )
    if job.get("history"):
        row["history"] = _improving(r.history)
    row["wall_s"] = time.perf_counter() - t0
    return row


def run_sweep(
    jobs: Sequence[dict[str, Any]],
    workers: int = 1,
    dask_scheduler: str | None = None,
    on_row: Callable[[int, dict[str, Any]], None] | None = None,
) -> list[dict[str, Any]]:
    """Runs the jobs; rows in job order. ``workers`` local processes (1 runs
    in this process, which keeps timings free of other workers), or the Dask
    cluster at ``dask_scheduler``."""
    jobs = list(jobs)
    if dask_scheduler:
        return _run_dask(jobs, dask_scheduler, on_row)
    rows: list[dict[str, Any]] = []
    if workers <= 1:
        for i, job in enumerate(jobs):
            rows.append(run_job(job))
            if on_row:
                on_row(i, rows[-1])
        return rows
    with ProcessPoolExecutor(max_workers=workers) as pool:
        for i, row in enumerate(pool.map(run_job, jobs)):
            rows.append(row)
            if on_row:
                on_row(i, row)
    return rows


def _run_dask(jobs, address, on_row):
    try:
        from distributed import Client
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise RuntimeError(
            "--dask-scheduler needs dask.distributed (pip install 'missionplan[bench]')"
        ) from e
    with Client(address) as client:
        futures = client.map(run_job, jobs, pure=False)
        rows = client.gather(futures)
    if on_row:
        for i, row in enumerate(rows):
            on_row(i, row)
    return list(rows)


def same_results(a: Sequence[dict[str, Any]], b: Sequence[dict[str, Any]]) -> bool:
    """Whether two sweeps agree on everything but their times."""
    strip = [{k: v for k, v in r.items() if k not in TIME_KEYS} for r in a]
    return strip == [{k: v for k, v in r.items() if k not in TIME_KEYS} for r in b]
