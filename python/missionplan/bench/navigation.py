"""The navigation benchmark: ``missionplan bench navigation``.

The bundled scenarios (office missions 7, 8, 9, the depot, the warehouse and
the TurtleBot3 sandbox) x people counts (0, 10, 20, 40) x seeds, with the
default people model (the social force model) and with walkers who ignore
the robot. Each run plans once per scenario (cached per process), then
simulates; the time ratio divides by the same plan's run with nobody about
(computed once per scenario: an empty world does not depend on the seed).
Metrics as in CrowdNav and the social-navigation benchmarks: success,
collisions split by who was at fault, time and its ratio to the empty
world, path length against the plan, minimum gap to people, personal-space
intrusions, stalls and recoveries, keep-out entries.

A job is a plain dict ``{"scenario": path, "people": n, "seed": s,
"model": "social-force"}``; :func:`run_job` returns one row. Rows do not
depend on where they ran (but for the wall-clock columns).
"""

from __future__ import annotations

import math
import os
import statistics
import time
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

from .common import Options, machine, say, table, write_csv

__all__ = ["SCENARIOS", "jobs", "run", "run_job", "summarise"]

ROOT = Path(__file__).resolve().parents[3]
SCENARIOS = {
    "office7": "examples/office_mission7.mission",
    "office8": "examples/office_mission8.mission",
    "office9": "examples/office_mission9.mission",
    "depot": "examples/depot.mission",
    "warehouse": "examples/warehouse.mission",
    "tb3_sandbox": "examples/tb3_sandbox.mission",
}
PEOPLE = (0, 10, 20, 40)
MODELS = ("social-force", "walkers")
WALL_KEYS = ("wall_s", "speedup")
# People per m^2 of free floor up to which a crowd counts as sparse in the
# summary (the office, depot and warehouse maps at 40 people: 0.03-0.09).
SPARSE = 0.1

_PLANS: dict[str, Any] = {}
_EMPTY: dict[tuple[str, str], float | None] = {}


def _planned(path: str):
    from ..planning import ScenarioPlanner
    from ..scenario import load_scenario

    if path not in _PLANS:
        sc = load_scenario(path)
        _PLANS[path] = ScenarioPlanner(sc).plan(seed=1)
    return _PLANS[path]


def _empty_time(path: str, config: dict[str, Any] | None = None) -> float | None:
    """The plan's run with nobody about, with the same settings as the
    job's (``config``: the ``--set`` fields), so that a time ratio compares
    like with like (a faster robot is faster in the empty world too)."""
    from ..sim import SimConfig, simulate

    key = (path, repr(sorted((config or {}).items())))
    if key not in _EMPTY:
        planned = _planned(path)
        cfg = SimConfig(**(config or {}))
        m = simulate(planned.scenario, cfg, planned=planned, baseline=False).metrics
        _EMPTY[key] = m.time if m.success else None
    return _EMPTY[key]


_AREA: dict[str, float] = {}


def free_area(path: str, cell: float = 0.1) -> float:
    """The scenario's free floor in m^2: the points of a ``cell`` grid over
    the map that are outside every wall (the density of a crowd is its
    people over this)."""
    if path not in _AREA:
        import numpy as np

        from ..sim import StaticMap

        planned = _planned(path)
        static = StaticMap.from_workspace(
            planned.workspace, [p.points for p in planned.scenario.polygons]
        )
        x0, y0, x1, y1 = static.bounds
        xs, ys = np.meshgrid(np.arange(x0 + cell / 2, x1, cell), np.arange(y0 + cell / 2, y1, cell))
        clear = static.clearance_many(np.column_stack([xs.ravel(), ys.ravel()]))
        _AREA[path] = float((clear > 0).sum()) * cell * cell
    return _AREA[path]


def run_job(job: dict[str, Any]) -> dict[str, Any]:
    """Simulates one job and returns its row."""
    from ..sim import SimConfig, simulate

    os.environ.setdefault("SKBUILD_EDITABLE_VERBOSE", "0")
    path = scenario_path(job["scenario"])
    planned = _planned(path)
    empty = _empty_time(path, job.get("config"))
    cfg = SimConfig(
        people=job["people"], seed=job["seed"], people_model=job["model"], **job.get("config", {})
    )
    t0 = time.perf_counter()
    m = simulate(planned.scenario, cfg, planned=planned, baseline=False).metrics
    wall = time.perf_counter() - t0
    if m.stop_reason.startswith("interrupted"):
        raise KeyboardInterrupt  # Ctrl-C: not a failed run (the sweep stops)
    own = m.collisions_by_robot
    towards = m.collisions_robot_moving_towards
    stuck = (not m.success) and "stuck" in m.stop_reason
    return {
        "scenario": job.get("name", Path(path).stem),
        "model": job["model"],
        "people": job["people"],
        "free_area": round(free_area(path), 1),
        "density": round(job["people"] / free_area(path), 5),
        "seed": job["seed"],
        "success": m.success,
        "stop_reason": m.stop_reason,
        "stuck": stuck,
        "time": round(m.time, 3),
        "time_empty": empty,
        "time_ratio": (m.time / empty) if (m.success and empty) else math.nan,
        "distance": round(m.distance, 3),
        "plan_cost": round(m.plan_cost, 3),
        "distance_ratio": round(m.distance_ratio, 4),
        "collisions": len(m.collisions),
        "robot_at_fault": len(own),
        "other_at_fault": len(m.collisions) - len(own),
        "moving_towards": len(towards),
        "min_gap_people": m.min_clearance_agents if math.isfinite(m.min_clearance_agents) else None,
        "intrusions": m.intrusions,
        "intrusion_time": round(m.intrusion_time, 2),
        "stalls": m.stalls,
        "recoveries": len(m.recoveries),
        "recoveries_used": ",".join(r["behaviour"] for r in m.recoveries),
        "keepout_entries": len(m.keepout_entries),
        "replans": len(m.replans),
        "wall_s": round(wall, 3),
        "speedup": round(m.time / wall, 1) if wall > 0 else None,
    }


def scenario_path(path: str) -> str:
    """A bundled scenario's file: relative to the current folder (a
    checkout), else to the source tree this module is in (an editable
    install)."""
    if os.path.isabs(path):
        return path
    for base in (Path.cwd(), ROOT):
        if (base / path).is_file():
            return str(base / path)
    from ..errors import InputError

    raise InputError.of(
        "--scenarios",
        f"{path} not found: run the benchmark from the repository's folder, where examples/ is",
    )


def jobs(
    scenarios: Sequence[str],
    people: Sequence[int],
    seeds: Sequence[int],
    models: Sequence[str],
    config: dict[str, Any] | None = None,
) -> list[dict[str, Any]]:
    out = []
    for name in scenarios:
        for model in models:
            for n in people:
                # With nobody about the run does not depend on the seed.
                for s in seeds if n else seeds[:1]:
                    out.append(
                        {
                            "name": name,
                            "scenario": SCENARIOS[name],
                            "people": n,
                            "seed": s,
                            "model": model,
                            "config": dict(config or {}),
                        }
                    )
    return out


def _run_all(job_list: list[dict[str, Any]], opts: Options) -> list[dict[str, Any]]:
    rows: list[dict[str, Any]] = []

    def progress(i: int, row: dict[str, Any]) -> None:
        if opts.verbose and ((i + 1) % 10 == 0 or i + 1 == len(job_list)):
            ok = sum(r["success"] for r in rows)
            say(opts, f"  {i + 1}/{len(job_list)} runs, {ok} succeeded")

    if opts.dask_scheduler:
        try:
            from distributed import Client
        except ImportError:
            from ..errors import InputError

            raise InputError.of(
                "--dask-scheduler",
                "needs dask.distributed (pip install 'missionplan[bench]')",
            ) from None
        with Client(opts.dask_scheduler) as client:
            rows = list(client.gather(client.map(run_job, job_list, pure=False)))
        return rows
    try:
        if opts.workers <= 1:
            for i, job in enumerate(job_list):
                rows.append(run_job(job))
                progress(i, rows[-1])
            return rows
        with ProcessPoolExecutor(max_workers=opts.workers) as pool:
            try:
                for i, row in enumerate(pool.map(run_job, job_list)):
                    rows.append(row)
                    progress(i, row)
            except KeyboardInterrupt:
                pool.shutdown(wait=True, cancel_futures=True)
                raise
    except KeyboardInterrupt:
        # Ctrl-C: the runs finished so far are kept (written by run()).
        raise Interrupted(rows) from None
    return rows


class Interrupted(KeyboardInterrupt):
    """Ctrl-C during the sweep, with the ``rows`` of the runs that finished."""

    def __init__(self, rows: list[dict[str, Any]]) -> None:
        super().__init__()
        self.rows = rows
        self.report = ""  # the summary of those rows, set by run()


def _median(xs: list[float]) -> float:
    xs = [x for x in xs if x is not None and not math.isnan(x)]
    return statistics.median(xs) if xs else math.nan


def summarise(rows: list[dict[str, Any]]) -> str:
    """The tables (by model, scenario and density; and overall) and the
    targets of issue 10, as Markdown."""
    headers = [
        "model",
        "scenario",
        "people",
        "per m^2",
        "runs",
        "success %",
        "robot at fault",
        "other at fault",
        "stuck",
        "time ratio (median)",
        "path / plan",
        "min gap (m)",
        "intrusions (mean)",
        "stalls",
        "recoveries",
        "keep-out entries",
        "x real time (median)",
    ]
    groups: dict[tuple, list[dict[str, Any]]] = {}
    for r in rows:
        groups.setdefault((r["model"], r["scenario"], r["people"]), []).append(r)
    lines = []
    for key in sorted(
        groups, key=lambda k: (MODELS.index(k[0]) if k[0] in MODELS else 9, k[1], k[2])
    ):
        g = groups[key]
        gaps = [r["min_gap_people"] for r in g if r["min_gap_people"] is not None]
        lines.append(
            [
                key[0],
                key[1],
                key[2],
                g[0].get("density", math.nan),
                len(g),
                100.0 * sum(r["success"] for r in g) / len(g),
                sum(r["robot_at_fault"] for r in g),
                sum(r["other_at_fault"] for r in g),
                sum(r["stuck"] for r in g),
                _median([r["time_ratio"] for r in g]),
                _median([r["distance_ratio"] for r in g]),
                min(gaps) if gaps else None,
                sum(r["intrusions"] for r in g) / len(g),
                sum(r["stalls"] for r in g),
                sum(r["recoveries"] for r in g),
                sum(r["keepout_entries"] for r in g),
                _median([r["speedup"] for r in g]),
            ]
        )
    out = [table(headers, lines), "", "Targets (issue 10):", ""]

    def pick(model: str, lo: int, hi: int) -> list[dict[str, Any]]:
        return [r for r in rows if r["model"] == model and lo <= r["people"] <= hi]

    def rate(g: list[dict[str, Any]]) -> str:
        if not g:
            return "no runs"
        ok = sum(r["success"] for r in g)
        return f"{100.0 * ok / len(g):.1f} % of {len(g)} runs"

    def sparse(g: list[dict[str, Any]]) -> str:
        """The same runs where the crowd is at most SPARSE people per m^2."""
        return rate([r for r in g if float(r.get("density", 0.0)) <= SPARSE])

    sf20, sf40 = pick("social-force", 0, 20), pick("social-force", 40, 40)
    wk20 = pick("walkers", 0, 20)
    at20 = [r for r in rows if r["model"] == "social-force" and r["people"] == 20]

    def median20(key: str, fmt: str) -> str:
        """The median of ``key`` over the runs with 20 people who see the
        robot, or why there is none (no such runs, or none of them carried
        its mission out: a failed run has no time ratio)."""
        if not at20:
            return "no runs"
        x = _median([r[key] for r in at20])
        return "no run carried its mission out" if math.isnan(x) else fmt.format(x)

    out += [
        f"- social force, up to 20 people: success {rate(sf20)} (target >= 99.5 %); "
        f"robot-at-fault collisions {sum(r['robot_at_fault'] for r in sf20)} (target 0); "
        f"stuck runs {sum(r['stuck'] for r in sf20)} (target 0)",
        f"- social force, 40 people: success {rate(sf40)} (target >= 97 %)",
        f"- walkers, up to 20 people: success {rate(wk20)} (target >= 98 %); collisions while "
        f"the robot moved towards the other {sum(r['moving_towards'] for r in wk20)} (target 0)",
        "- median time ratio at 20 people (social force): "
        f"{median20('time_ratio', '{:.3f}')} (target <= 1.5)",
        "- median speed at 20 people (social force): "
        f"{median20('speedup', '{:.0f}x real time')} "
        "(target >= 50x; one process per core, see the machine line)",
        "",
        f"The same success rates where the crowd is at most {SPARSE:g} people per m^2 of free "
        "floor (every bundled map but the TurtleBot3 sandbox, whose 20 m^2 hold 0.5 people "
        f"per m^2 at 10 people and 2 at 40): social force up to 20 people {sparse(sf20)}, "
        f"at 40 {sparse(sf40)}; walkers up to 20 people {sparse(wk20)}.",
    ]
    return "\n".join(out) + "\n"


def plot(rows: list[dict[str, Any]], path: Path) -> Path | None:
    try:
        from .common import pyplot

        plt = pyplot()
    except ImportError:
        return None
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    names = sorted({r["scenario"] for r in rows})
    for model, style in zip(MODELS, ("-o", "--s"), strict=True):
        for k, name in enumerate(names):
            g = [r for r in rows if r["model"] == model and r["scenario"] == name]
            if not g:
                continue
            ns = sorted({r["people"] for r in g})
            succ = [
                100.0
                * sum(r["success"] for r in g if r["people"] == n)
                / max(1, sum(1 for r in g if r["people"] == n))
                for n in ns
            ]
            ratio = [_median([r["time_ratio"] for r in g if r["people"] == n]) for n in ns]
            intr = [
                sum(r["intrusions"] for r in g if r["people"] == n)
                / max(1, sum(1 for r in g if r["people"] == n))
                for n in ns
            ]
            # One colour per scenario; solid for the social force, dashed for walkers.
            kw = dict(label=f"{name} ({model})", markersize=4, color=f"C{k}")
            axes[0].plot(ns, succ, style, **kw)
            axes[1].plot(ns, ratio, style, **kw)
            axes[2].plot(ns, intr, style, **kw)
    axes[0].set_ylabel("success (%)")
    axes[1].set_ylabel("time / time with nobody (median)")
    axes[2].set_ylabel("personal-space intrusions per run")
    for ax in axes:
        ax.set_xlabel("people")
        ax.grid(alpha=0.3)
    fig.legend(
        *axes[0].get_legend_handles_labels(), loc="lower center", ncol=6, fontsize=7, frameon=False
    )
    fig.suptitle("missionplan bench navigation (solid: social force; dashed: walkers)", fontsize=10)
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def run(
    opts: Options,
    *,
    scenarios: Sequence[str] = (),
    people: Sequence[int] = (),
    models: Sequence[str] = (),
    config: dict[str, Any] | None = None,
) -> str:
    """Runs the benchmark, writes navigation.csv, navigation.md and
    bench_navigation.png, and returns the summary."""
    scenarios = tuple(scenarios) or tuple(SCENARIOS)
    people = tuple(people) or PEOPLE
    models = tuple(models) or MODELS
    n_seeds = opts.seeds or (2 if opts.quick else 17)
    seeds = tuple(range(1, n_seeds + 1))
    for name in scenarios:
        scenario_path(SCENARIOS[name])  # all there before the first run
    job_list = jobs(scenarios, people, seeds, models, config)
    say(
        opts,
        f"navigation: {len(job_list)} runs ({len(scenarios)} scenarios x people "
        f"{', '.join(map(str, people))} x {n_seeds} seeds x {len(models)} models)",
    )
    t0 = time.perf_counter()
    interrupted = None
    try:
        rows = _run_all(job_list, opts)
    except Interrupted as e:
        rows, interrupted = e.rows, e
    text = summarise(rows)
    settings = "".join(f", {k} = {v!r}" for k, v in (config or {}).items())
    stopped = (
        f" (interrupted by Ctrl-C: {len(rows)} of {len(job_list)} runs)" if interrupted else ""
    )
    header = (
        f"missionplan bench navigation ({'quick' if opts.quick else 'full'}{settings}), "
        f"{len(rows)} runs in {time.perf_counter() - t0:.0f} s{stopped}; {machine()}\n\n"
    )
    write_csv(opts.out / "navigation.csv", rows)
    (opts.out / "navigation.md").write_text(header + text)
    png = plot(rows, opts.images / "bench_navigation.png") if rows else None
    report = (
        header
        + text
        + f"\nWrote {opts.out / 'navigation.csv'}, {opts.out / 'navigation.md'}"
        + (f", {png}" if png else "")
        + "\n"
    )
    if interrupted is not None:
        interrupted.report = report
        raise interrupted
    return report
