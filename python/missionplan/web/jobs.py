"""Planning and simulating in the background, one thread per job, while the
page polls ``/api/jobs/ID`` for progress and, at the end, the result (the
same ``missionplan.result/1`` JSON as ``missionplan plan --json``, and for a
run the per-step record)."""

from __future__ import annotations

import itertools
import math
import threading
import time
import traceback
from collections import OrderedDict
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..config import SOLVERS, Config
from ..errors import InputError
from ..planning import PlannedMission, RoadmapCache, ScenarioPlanner
from ..scenario import Scenario

__all__ = ["SOLVERS", "Job", "Jobs", "plan_options", "sim_options"]

MAX_TIME_LIMIT = 600.0
MAX_PEOPLE = 200
MAX_FRAMES = 1500  # frames of a run sent to the page (every k-th step)
_KEPT = 20


@dataclass
class Job:
    id: str
    kind: str
    state: str = "running"  # running, done, error
    stage: str = "starting"
    progress: dict[str, Any] = field(default_factory=dict)
    result: dict[str, Any] | None = None
    error: dict[str, Any] | None = None
    planned: PlannedMission | None = None
    started: float = field(default_factory=time.monotonic)
    stop: threading.Event = field(default_factory=threading.Event)

    def to_dict(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "kind": self.kind,
            "state": self.state,
            "stage": self.stage,
            "progress": self.progress,
            "result": self.result,
            "error": self.error,
            "elapsed": time.monotonic() - self.started,
            "stop_requested": self.stop.is_set(),
        }


def _int(body: dict, key: str, default: int, lo: int, hi: int) -> int:
    v = body.get(key, default)
    if v is None or v == "":
        return default
    if isinstance(v, bool) or not isinstance(v, (int, float, str)):
        raise InputError.of(key, f"expected a whole number, got {v!r}")
    try:
        f = float(v)
    except ValueError:
        raise InputError.of(key, f"expected a whole number, got {v!r}") from None
    if not f.is_integer() or not lo <= f <= hi:
        raise InputError.of(key, f"must be a whole number from {lo} to {hi}, got {v!r}")
    return int(f)


def _given(body: dict, key: str) -> bool:
    return body.get(key) not in (None, "")


def plan_options(body: dict, settings: Config | None = None) -> dict[str, Any]:
    """solve()'s keyword arguments: the request's solver, seed, time_limit
    and generations (each checked, an InputError naming the field), then
    the settings file's ``[solver]``, then the defaults: what ``missionplan
    plan`` would use with those flags."""
    options: dict[str, Any] = {}
    if _given(body, "solver"):
        if body["solver"] not in SOLVERS:
            raise InputError.of(
                "solver", f"unknown solver {body['solver']!r} (known: {', '.join(SOLVERS)})"
            )
        options["solver"] = body["solver"]
    if _given(body, "seed"):
        options["seed"] = _int(body, "seed", 1, 0, 2**32 - 1)
    if _given(body, "time_limit"):
        tl = body["time_limit"]
        try:
            time_limit = float(tl)
        except (TypeError, ValueError):
            raise InputError.of("time_limit", f"expected seconds, got {tl!r}") from None
        if not (math.isfinite(time_limit) and 0 < time_limit <= MAX_TIME_LIMIT):
            raise InputError.of(
                "time_limit", f"must be more than 0 and at most {MAX_TIME_LIMIT:g} s, got {tl!r}"
            )
        options["time_limit"] = time_limit
    if _given(body, "generations"):
        options["generations"] = _int(body, "generations", 150, 1, 10**7)
    return (settings or Config()).solve_kwargs(options)


def sim_options(body: dict, settings: Config | None = None):
    """The :class:`~missionplan.sim.SimConfig`: the request's people and
    sim_seed, then the settings file's ``[simulation]`` and ``[robot]``."""
    flags = {}
    if _given(body, "people"):
        flags["people"] = _int(body, "people", 5, 0, MAX_PEOPLE)
    if _given(body, "sim_seed"):
        flags["seed"] = _int(body, "sim_seed", 1, 0, 2**32 - 1)
    return (settings or Config()).sim_config(flags)


class Jobs:
    """The running and recent jobs (the last few are kept)."""

    def __init__(self, cache_dir: str | None = None, use_cache: bool = True) -> None:
        self.cache_dir = cache_dir
        self.use_cache = use_cache
        self._jobs: OrderedDict[str, Job] = OrderedDict()
        self._ids = itertools.count(1)
        self._lock = threading.Lock()

    def get(self, job_id: str) -> Job:
        with self._lock:
            job = self._jobs.get(job_id)
        if job is None:
            raise InputError.of("job", f"no job {job_id!r} (it finished long ago, or never was)")
        return job

    def _new(self, kind: str) -> Job:
        with self._lock:
            job = Job(f"{kind}-{next(self._ids)}", kind)
            self._jobs[job.id] = job
            while len(self._jobs) > _KEPT:
                self._jobs.popitem(last=False)
        return job

    def planner(self, sc: Scenario) -> ScenarioPlanner:
        """The planner with the same roadmap cache as ``missionplan plan``
        (so the same scenario gives the same roadmap, costs and plan)."""
        return ScenarioPlanner(sc, cache=RoadmapCache(self.cache_dir, enabled=self.use_cache))

    def start(self, kind: str, work) -> Job:
        job = self._new(kind)

        def run() -> None:
            try:
                job.result = work(job)
                job.state = "done"
            except InputError as e:
                job.error = {
                    "message": str(e),
                    "field": getattr(e, "field", ""),
                    "line": getattr(e, "line", None),
                }
                job.state = "error"
            except Exception as e:
                job.error = {
                    "message": f"internal error: {type(e).__name__}: {e}",
                    "traceback": traceback.format_exc(),
                }
                job.state = "error"

        threading.Thread(target=run, name=job.id, daemon=True).start()
        return job

    # -- planning ------------------------------------------------------------------

    def plan(self, sc: Scenario, options: dict[str, Any]) -> Job:
        def work(job: Job) -> dict[str, Any]:
            planned = self._plan(job, sc, options)
            job.planned = planned
            return plan_result(planned, options)

        return self.start("plan", work)

    def _plan(self, job: Job, sc: Scenario, options: dict[str, Any]) -> PlannedMission:
        planner = self.planner(sc)
        job.stage = "roadmap"
        _ = planner.roadmap
        job.stage = "costs"
        _ = planner.costs
        job.stage = "solving"

        def progress(p) -> bool:
            job.progress = {
                "generation": p.generation,
                "evaluations": p.evaluations,
                "best_cost": p.best_cost if math.isfinite(p.best_cost) else None,
                "best_tasks_completed": p.best_tasks_completed,
                "elapsed": p.elapsed,
            }
            return not job.stop.is_set()  # False: stop, keeping the best plan so far

        return planner.plan(progress=progress, **options)

    # -- simulating ----------------------------------------------------------------

    def simulate(
        self,
        sc: Scenario,
        options: dict[str, Any],
        sim: Any,
        planned: PlannedMission | None,
    ) -> Job:
        from ..sim import simulate

        def work(job: Job) -> dict[str, Any]:
            p = planned
            if p is None:
                p = self._plan(job, sc, options)
            job.planned = p
            job.stage = "simulating"

            def progress(t: float, max_time: float, done: int, total: int) -> None:
                job.progress = {"t": t, "max_time": max_time, "done": done, "planned": total}
                if job.stop.is_set():
                    raise KeyboardInterrupt  # the run ends here, its record so far kept

            solve_kwargs = {k: v for k, v in options.items() if k not in ("solver", "seed")}
            run = simulate(
                sc,
                sim,
                planned=p,
                solver=options["solver"],
                plan_seed=options["seed"],
                baseline=False,
                progress=progress,
                cache=self.planner(sc).cache,
                **solve_kwargs,
            )
            return {"plan": plan_result(p, options), "run": run_record(run)}

        return self.start("simulate", work)


def plan_result(planned: PlannedMission, options: dict[str, Any]) -> dict[str, Any]:
    d = planned.to_dict()
    d["summary"] = planned.summary()
    d["options"] = options
    return d


def _f(a: np.ndarray, digits: int = 3) -> list:
    return np.round(np.asarray(a, dtype=float), digits).tolist()


def _scan(run, k: int) -> list | None:
    if run.scans is None:
        return None
    scan = np.asarray(run.scans[k], dtype=float)
    if not np.isfinite(scan).all():
        return None
    rng = np.minimum(scan[:, 1], run.config.sensor_range)
    return _f(np.c_[scan[:, 0], rng])


def run_record(run) -> dict[str, Any]:
    """The run's per-step record for playback (at most MAX_FRAMES frames:
    every k-th recorded step, and the last), when each site was reached, and
    the metrics."""
    traj = np.asarray(run.trajectory)
    n = len(traj)
    step = max(1, math.ceil(n / MAX_FRAMES))
    idx = list(range(0, n, step))
    if idx and idx[-1] != n - 1:
        idx.append(n - 1)
    agents = np.asarray(run.agents)
    frames = {
        "t": _f(traj[idx, 0], 2),
        "x": _f(traj[idx, 1]),
        "y": _f(traj[idx, 2]),
        "theta": _f(traj[idx, 3]),
        "agents": _f(agents[idx], 2) if agents.size else [[] for _ in idx],
        # what the range finder saw (angle, range capped at its range), as
        # the animation draws it; null where the step has no scan
        "scan": [_scan(run, k) for k in idx],
        "state": [run.states[k] for k in idx] if run.states is not None else [],
    }
    cfg = run.config
    return {
        "frames": frames,
        "agent_labels": list(run.agent_labels),
        "agent_kinds": list(run.agent_kinds or []),
        "agent_radii": _f(run.agent_radii),
        "robot_radius": run.robot_radius,
        "sensor": {"range": cfg.sensor_range, "cone_deg": math.degrees(cfg.cone_angle)},
        "plan": list(run.metrics.plan),
        # (site, time reached), in the order reached; times rounded as the
        # frames' are (a visit at 17.900000000000002 s is the frame at 17.9)
        "visits": [{"site": name, "t": round(float(t), 2)} for name, t in run.metrics.visits],
        "metrics": run.metrics.to_dict(),
        "summary": run.metrics.summary(),
        "steps_per_frame": step,
    }
