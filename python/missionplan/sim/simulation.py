"""The simulation loop (:class:`Simulation`) and the one-call entry point
:func:`simulate` (scenario -> plan -> run -> metrics, pictures, log)."""

from __future__ import annotations

import csv
import dataclasses
import math
import os
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import InputError
from ..planning import ScenarioPlanner
from ..scenario import Scenario, load_scenario
from ..verify import verify
from .config import LIMITS, SimConfig
from .metrics import Collision, KeepoutEntry, Metrics
from .navigator import Leg, Navigator
from .replan import Replanner
from .robot import Robot
from .world import Agents, StaticMap

__all__ = ["SimResult", "Simulation", "simulate"]

LOG_FIELDS = [
    "t",
    "x",
    "y",
    "theta",
    "v",
    "w",
    "target",
    "goal_x",
    "goal_y",
    "heading",
    "clearance_walls",
    "clearance_agents",
    "in_personal_space",
    "keepout_depth",
    "sites_done",
    "state",
    "event",
]


MAX_RECORD_BYTES = 4 * 2**30  # the most a run's per-step record may take


class _Record:
    """The per-step arrays of a run, grown by doubling up to ``limit`` rows."""

    def __init__(self, rows: int, limit: int, agents: int, rays: int) -> None:
        self.limit = limit
        self.traj = np.zeros((rows, 6))
        self.headings = np.zeros(rows)
        self.goals = np.zeros((rows, 2))
        self.scans = np.full((rows, rays, 2), np.nan, dtype=np.float32)  # angle, range
        self.agent_pos = np.zeros((rows, agents, 2))
        self.done_counts = np.zeros(rows, dtype=int)

    NAMES = ("traj", "headings", "goals", "scans", "agent_pos", "done_counts")

    def arrays(self) -> tuple[np.ndarray, ...]:
        """The arrays, in the order of NAMES (they are new after grow())."""
        return tuple(getattr(self, name) for name in self.NAMES)

    def grow(self) -> None:
        rows = min(self.limit, 2 * len(self.traj))
        for name in self.NAMES:
            old = getattr(self, name)
            fill = np.nan if name == "scans" else 0
            new = np.full((rows, *old.shape[1:]), fill, dtype=old.dtype)
            new[: len(old)] = old
            setattr(self, name, new)


@dataclass
class _Run:
    """What a run accumulates step by step (the per-step arrays are in
    :class:`_Record`)."""

    guides: list[tuple[float, list[Leg]]]
    t: float = 0.0
    k: int = 0
    success: bool = False
    interrupted: bool = False
    verified: bool | None = None
    stop_reason: str = "time limit reached"
    distance: float = 0.0
    guide_done: float = 0.0  # the guide's length in the legs done before each replan
    min_walls: float = math.inf
    min_agents: float = math.inf
    intrusions: int = 0
    intrusion_time: float = 0.0
    states: list[str] = field(default_factory=lambda: ["driving"])
    log: list[dict[str, Any]] = field(default_factory=list)
    collisions: list[Collision] = field(default_factory=list)
    in_contact: set[str] = field(default_factory=set)
    intruding: set[int] = field(default_factory=set)
    excluded: list[str] = field(default_factory=list)
    replans: list[str] = field(default_factory=list)
    recent: list[tuple[float, float]] = field(default_factory=list)  # positions, every 10 steps
    entries: list[KeepoutEntry] = field(default_factory=list)
    inside_now: dict[int, KeepoutEntry] = field(default_factory=dict)


def _length(path: np.ndarray) -> float:
    p = np.asarray(path, dtype=float)
    return float(np.hypot(*np.diff(p, axis=0).T).sum()) if len(p) > 1 else 0.0


@dataclass
class SimResult:
    """``metrics``; ``trajectory`` (T, 6): t, x, y, theta, v, w per step;
    ``agents`` (T, N, 2) positions; ``log`` rows (dicts, :data:`LOG_FIELDS`);
    ``guides`` the legs given to the robot (the first plan, then each
    replan's) with the time they were given."""

    metrics: Metrics
    trajectory: np.ndarray
    agents: np.ndarray
    agent_labels: list[str]
    agent_radii: np.ndarray
    log: list[dict[str, Any]]
    guides: list[tuple[float, list[Leg]]]
    static: StaticMap = field(repr=False)
    config: SimConfig = field(repr=False)
    start: tuple[float, float] = (0.0, 0.0)
    scenario: Any = field(default=None, repr=False)
    headings: np.ndarray | None = field(default=None, repr=False)
    goals: np.ndarray | None = field(default=None, repr=False)
    robot_radius: float = 0.3
    scans: np.ndarray | None = field(default=None, repr=False)
    states: list[str] | None = field(default=None, repr=False)
    done_counts: np.ndarray | None = field(default=None, repr=False)
    keepout_discs: np.ndarray | None = field(default=None, repr=False)
    keepout_rects: np.ndarray | None = field(default=None, repr=False)
    agent_kinds: list[str] | None = field(default=None, repr=False)

    def write_log(self, path: str | os.PathLike[str]) -> None:
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=LOG_FIELDS)
            w.writeheader()
            for row in self.log:
                w.writerow(row)

    def plot(self, path: str | os.PathLike[str] | None = None, **kwargs: Any):
        from .animate import plot_run

        return plot_run(self, path, **kwargs)

    def animate(self, path: str | os.PathLike[str], **kwargs: Any) -> None:
        from .animate import animate_run

        animate_run(self, path, **kwargs)


class Simulation:
    """One run: the robot at ``start`` (x, y, heading) follows ``legs``
    among the configured people and robots. ``problem`` (the original
    mission) makes the end check with the verifier; ``replanner`` (a
    :class:`~missionplan.sim.replan.Replanner`) handles blocked sites;
    ``roadmap`` is what random walkers walk on."""

    def __init__(
        self,
        static: StaticMap,
        legs: list[Leg],
        config: SimConfig | None = None,
        *,
        start: tuple[float, float, float],
        robot_radius: float,
        problem: Any = None,
        replanner: Any = None,
        roadmap: Any = None,
        scenario: Any = None,
        avoid_discs: dict[str, tuple[float, float, float]] | None = None,
    ) -> None:
        self.config = config = config or SimConfig()
        self.static = static
        self.problem = problem
        self.replanner = replanner
        self.scenario = scenario
        r = config.robot_radius if config.robot_radius is not None else robot_radius
        self.radius = float(r)
        x, y, th = (float(v) for v in start)
        clearance = static.clearance(x, y)
        if clearance < self.radius - 1e-9:
            raise InputError.of(
                "robot_radius",
                f"the robot (radius {self.radius:g} m) does not fit at its start ({x:g}, {y:g}): "
                f"the nearest wall is {clearance:.3f} m away",
            )
        for k, leg in enumerate(legs):
            bad = static.polyline_clear(leg.path, self.radius - 1e-6)
            if bad is not None:
                p = leg.path[bad]
                raise InputError.of(
                    "robot_radius",
                    f"the robot (diameter {2 * self.radius:g} m) does not fit along leg {k + 1} "
                    f"(to {leg.name}) near ({p[0]:.2f}, {p[1]:.2f}): the way is narrower",
                )
        self.legs = list(legs)
        self.rng = np.random.default_rng(config.seed)
        self.robot = Robot(
            x,
            y,
            th,
            self.radius,
            config.max_speed,
            config.max_angular_speed,
            config.max_accel,
            config.max_angular_accel,
            max_reverse=config.backup_speed,
            max_decel=config.max_decel,
        )
        self.agents = Agents(static, config, self.rng, roadmap, (x, y))
        reguide = replanner.planner.path_to if replanner is not None else None
        # The keep-outs bind the robot's centre: the workspace's regions and
        # the discs of avoided sites.
        ws = static.workspace
        self.keepout_rects = np.asarray(
            getattr(ws, "keepout_rects", np.zeros((0, 4))), dtype=float
        ).reshape(-1, 4)
        own = np.asarray(getattr(ws, "keepout_discs", np.zeros((0, 3))), dtype=float).reshape(-1, 3)
        avoid_discs = avoid_discs or {}
        self.keepout_discs = np.vstack(
            [own, np.asarray(list(avoid_discs.values()), dtype=float).reshape(-1, 3)]
        )
        self.keepout_names = [f"keep-out disc at ({d[0]:.2f}, {d[1]:.2f})" for d in own] + [
            f"the keep-out disc of avoided site {name}" for name in avoid_discs
        ]
        self.navigator = Navigator(
            static, config, self.robot, self.legs, reguide, self.keepout_discs, self.keepout_rects
        )
        if scenario is not None:
            self.navigator.site_dwell = {
                s.name: float(getattr(s, "dwell", 0.0) or 0.0) for s in scenario.sites
            }
        self.start = (x, y)

    def run(self, max_time: float | None = None, progress: Any = None) -> SimResult:
        """Runs to the end of the mission or the time limit. ``progress``,
        when given, is called every 100 steps as ``progress(t, max_time,
        sites_done, sites_planned)`` (a long run shows how far it is)."""
        cfg = self.config
        robot, nav, agents = self.robot, self.navigator, self.agents
        max_time, n_steps = self._time_limit(max_time)
        rec = _Record(min(n_steps + 1, 4096), n_steps + 1, len(agents), cfg.num_rays)
        run = _Run(guides=[(0.0, list(self.legs))])
        rec.traj[0] = (0.0, robot.x, robot.y, robot.theta, robot.v, robot.w)
        rec.agent_pos[0] = agents.pos
        rec.goals[0] = self.start
        rec.headings[0] = robot.theta
        wall0 = time.perf_counter()
        try:
            while True:
                cmd = nav.command(run.t, agents.pos, agents.radius, agents.vel)
                event = "; ".join(cmd.events)
                if cmd.state == "done":
                    run.stop_reason = "every site reached"
                    run.success = True
                    self._log_row(run.log, run.t, cmd, event, math.nan, math.nan, run.k)
                    break
                action, event = self._on_blocked(run, event)
                if action == "stop":
                    break
                if action == "new guide":
                    continue
                if run.k >= n_steps:
                    break
                self._step(run, cmd, event, rec)
                if progress is not None and run.k % 100 == 0:
                    progress(
                        run.t, max_time, len(nav.visits), len(nav.visits) + len(nav.legs) - nav.leg
                    )
        except KeyboardInterrupt:
            run.interrupted = True
            run.stop_reason = "interrupted (Ctrl-C)"
        wall = time.perf_counter() - wall0
        self._judge(run, max_time)
        return self._result(run, rec, wall)

    def _time_limit(self, max_time: float | None) -> tuple[float, int]:
        """The run's time limit (the configured one, else 3 x the plan's
        driving time + 120 s + the dwell times) and its number of steps,
        both checked against the limits before the start."""
        cfg = self.config
        if max_time is None:
            max_time = cfg.max_time
        if max_time is None:
            plan_cost = sum(_length(leg.path) for leg in self.legs)
            site_dwell = self.navigator.site_dwell
            dwell = sum(max(cfg.dwell_time, site_dwell.get(leg.name, 0.0)) for leg in self.legs)
            max_time = 3 * plan_cost / cfg.max_speed + 120 + dwell
        n_steps = math.ceil(max_time / cfg.dt - 1e-9)
        if n_steps > LIMITS["steps"]:
            raise InputError.of(
                "max_time" if cfg.max_time is not None else "dt",
                f"{max_time:g} s at a time step of {cfg.dt:g} s is {n_steps:,} steps "
                f"(at most {LIMITS['steps']:,})",
            )
        # What is kept per step grows with the run (doubling), so a long
        # time limit costs memory only if the run lasts; the worst case is
        # bounded before the start.
        per_step = 8 * (6 + 1 + 2 + 1) + 16 * len(self.agents) + 8 * cfg.num_rays
        if (n_steps + 1) * per_step > MAX_RECORD_BYTES:
            raise InputError.of(
                "max_time",
                f"{n_steps:,} steps with {len(self.agents)} people and robots and "
                f"{cfg.num_rays} rays would keep up to {(n_steps + 1) * per_step / 2**30:.1f} GiB "
                f"of trajectory (at most {MAX_RECORD_BYTES / 2**30:.0f} GiB): shorten max_time "
                "or raise dt",
            )
        return max_time, n_steps

    def _on_blocked(self, run: _Run, event: str) -> tuple[str | None, str]:
        """A site blocked for ``block_timeout``, or every recovery tried
        without progress: plan the rest without the site. Returns
        ("new guide", event) when the robot has new legs, ("stop", event)
        when the run ends here, (None, event) to drive on."""
        cfg, nav, robot = self.config, self.navigator, self.robot
        site = nav.blocked_site
        stall = site is None and nav.stall_exhausted
        if stall:
            site = nav.target.name if nav.target is not None else None
        if site is None:
            return None, event
        nav.stall_exhausted = False
        if self.replanner is None or not cfg.replan:
            if not stall:
                run.stop_reason = (
                    f"{site} stayed blocked for {cfg.block_timeout:g} s and replanning is off"
                )
                return "stop", event
            nav.recovery.restart()
            return None, event
        positions = [(robot.x, robot.y)] + run.recent[::-1]
        done = [n for n, _ in nav.visits]
        outcome = self.replanner.replan(run.t, positions, done, run.excluded + [site], site)
        why = "stuck on the way" if stall else "blocked"
        run.replans.append(outcome.describe().replace(" blocked;", f" {why};", 1))
        event = (event + "; " if event else "") + f"replan ({site} {why})"
        if outcome.legs is not None:
            run.excluded.append(site)
            run.guide_done += sum(_length(leg.path) for leg in nav.legs[: nav.leg])
            nav.set_legs(outcome.legs)
            run.guides.append((run.t, list(outcome.legs)))
            return "new guide", event
        if not stall and nav.site_unavailable:
            run.stop_reason = f"replanning impossible: {outcome.reason}"
            return "stop", event
        # People in the way (on the site or the passage), and the site
        # cannot be given up: wait for them and keep trying the recoveries
        # (the time limit decides).
        if stall:
            nav.recovery.restart()
        else:
            nav.blocked_site = None
            nav.blocked_since = run.t
        return None, event

    def _step(self, run: _Run, cmd: Any, event: str, rec: _Record) -> None:
        """One time step: the robot and everyone move, then the contacts,
        clearances, intrusions and keep-outs are measured and recorded."""
        cfg, robot, agents = self.config, self.robot, self.agents
        run.distance += robot.step(cmd.v, cmd.w, cfg.dt)
        rv = np.array([robot.v * math.cos(robot.theta), robot.v * math.sin(robot.theta)])
        agents.step(run.t, cfg.dt, (robot.x, robot.y), robot.radius, tuple(rv))
        run.k += 1
        run.t = run.k * cfg.dt
        cw, ca, event = self._contacts(run, rv, event)
        event = self._keepouts(run.t, cfg.dt, run.entries, run.inside_now, event)
        self._record(run, cmd, rec)
        if run.k % cfg.record_every == 0 or event:
            depth = max((e.depth for e in run.inside_now.values()), default=0.0)
            self._log_row(run.log, run.t, cmd, event, cw, ca, run.k, len(run.intruding), depth)

    def _contacts(self, run: _Run, rv: np.ndarray, event: str) -> tuple[float, float, str]:
        """After a move: the robot's clearance to the walls (cw) and to
        people and robots (ca), the new collisions (bodies are solid:
        touching within 1 mm is a contact) and personal-space intrusions."""
        cfg, robot, agents = self.config, self.robot, self.agents
        cw = self.static.clearance(robot.x, robot.y) - robot.radius
        run.min_walls = min(run.min_walls, cw)
        touching: dict[str, tuple[float, float]] = {}
        if cw < -1e-6:
            touching["wall"] = (abs(robot.v), 0.0)
        ca = math.inf
        if len(agents):
            rel = agents.pos - (robot.x, robot.y)
            dist = np.hypot(rel[:, 0], rel[:, 1])
            gaps = dist - agents.radius - robot.radius
            ca = float(gaps.min())
            for i in np.flatnonzero(gaps < 1e-3):
                u = rel[i] / max(dist[i], 1e-9)  # robot -> agent
                closing = (float(rv @ u), float(-(agents.intent_vel[i] @ u)))
                touching[agents.label[int(i)]] = closing
            close = set(
                np.flatnonzero((gaps < cfg.personal_space) & (agents.kind == "person")).tolist()
            )
            run.intrusions += len(close - run.intruding)
            if close:
                run.intrusion_time += cfg.dt
            run.intruding = close
        run.min_agents = min(run.min_agents, ca)
        for other in sorted(set(touching) - run.in_contact):
            run.collisions.append(
                Collision(run.t, other, robot.x, robot.y, robot.v, *touching[other])
            )
            event = (event + "; " if event else "") + f"collision with {other}"
        run.in_contact = set(touching)
        return cw, ca, event

    def _record(self, run: _Run, cmd: Any, rec: _Record) -> None:
        """The step's row of the per-step arrays (grown when full)."""
        robot, k = self.robot, run.k
        if k >= len(rec.traj):
            rec.grow()
        rec.traj[k] = (run.t, robot.x, robot.y, robot.theta, robot.v, robot.w)
        rec.headings[k] = cmd.heading
        rec.goals[k] = cmd.goal
        run.states.append(cmd.state)
        rec.done_counts[k] = len(self.navigator.visits)
        if cmd.scan is not None and len(cmd.scan.angles) == self.config.num_rays:
            rec.scans[k, :, 0] = cmd.scan.angles
            rec.scans[k, :, 1] = cmd.scan.ranges
        rec.agent_pos[k] = self.agents.pos
        if k % 10 == 0 and self.static.workspace.is_valid(robot.x, robot.y):
            run.recent.append((robot.x, robot.y))
            del run.recent[:-20]

    def _judge(self, run: _Run, max_time: float) -> None:
        """The run's outcome: the visits checked against the original
        mission, the reason a run that timed out stopped, and a keep-out
        entered fails the run."""
        nav = self.navigator
        if self.problem is not None:
            run.verified = bool(verify(self.problem, [n for n, _ in nav.visits]).valid)
            if run.success and not run.verified:
                run.stop_reason = "every site reached, but the visits do not satisfy the mission"
            run.success = run.success and run.verified
        if not run.success and not run.interrupted and run.stop_reason == "time limit reached":
            target = nav.target.name if nav.target is not None else "-"
            stuck = nav.recovery.events and not nav.recovery.events[-1].succeeded
            run.stop_reason = f"time limit {max_time:.0f} s reached on the way to {target}" + (
                " (stuck: the recoveries did not get the robot going)" if stuck else ""
            )
        if run.entries:
            e = max(run.entries, key=lambda e: e.depth)
            if run.success:
                run.stop_reason = (
                    f"keep-out entered: {e.region} at t={e.time:.1f} s, ({e.x:.2f}, {e.y:.2f}), "
                    f"{e.depth:.3f} m deep"
                )
            run.success = False

    def _result(self, run: _Run, rec: _Record, wall: float) -> SimResult:
        cfg, nav, agents, k = self.config, self.navigator, self.agents, run.k
        metrics = Metrics(
            success=run.success,
            stop_reason=run.stop_reason,
            time=run.t,
            wall_time=wall,
            steps=k,
            distance=run.distance,
            plan=[leg.name for leg in self.legs],
            plan_cost=sum(_length(leg.path) for leg in self.legs),
            guide_length=run.guide_done + sum(_length(leg.path) for leg in nav.legs),
            visits=list(nav.visits),
            verified=run.verified,
            collisions=run.collisions,
            min_clearance_walls=run.min_walls,
            min_clearance_agents=run.min_agents,
            replans=run.replans,
            people=cfg.people,
            robots=cfg.robots,
            seed=cfg.seed,
            people_model=cfg.people_model,
            intrusions=run.intrusions,
            intrusion_time=run.intrusion_time,
            personal_space=cfg.personal_space,
            stalls=nav.recovery.stalls,
            recoveries=[dataclasses.asdict(e) for e in nav.recovery.events],
            keepout_entries=run.entries,
        )
        return SimResult(
            metrics,
            rec.traj[: k + 1],
            rec.agent_pos[: k + 1],
            list(agents.label),
            agents.radius.copy(),
            run.log,
            run.guides,
            self.static,
            cfg,
            self.start,
            self.scenario,
            rec.headings[: k + 1],
            rec.goals[: k + 1],
            self.radius,
            rec.scans[: k + 1],
            run.states[: k + 1],
            rec.done_counts[: k + 1],
            self.keepout_discs,
            self.keepout_rects,
            list(agents.kind),
        )

    def _keepouts(
        self,
        t: float,
        dt: float,
        entries: list[KeepoutEntry],
        inside_now: dict[int, KeepoutEntry],
        event: str,
    ) -> str:
        """Records the robot's centre inside a keep-out (disc k, or rect
        len(discs) + k): one entry per episode with its depth."""
        r = self.robot
        discs, rects = self.keepout_discs, self.keepout_rects
        now: dict[int, float] = {}
        if len(discs):
            depth = discs[:, 2] - np.hypot(discs[:, 0] - r.x, discs[:, 1] - r.y)
            for i in np.flatnonzero(depth > 1e-6):
                now[int(i)] = float(depth[i])
        if len(rects):
            depth = np.minimum.reduce(
                [r.x - rects[:, 0], rects[:, 2] - r.x, r.y - rects[:, 1], rects[:, 3] - r.y]
            )
            for i in np.flatnonzero(depth > 1e-6):
                now[len(discs) + int(i)] = float(depth[i])
        for key, deep in now.items():
            entry = inside_now.get(key)
            if entry is None:
                name = self.keepout_names[key] if key < len(discs) else "a keep-out region"
                entry = KeepoutEntry(t, name, r.x, r.y, deep, 0.0)
                inside_now[key] = entry
                entries.append(entry)
                event = (event + "; " if event else "") + f"entered {name}"
            entry.depth = max(entry.depth, deep)
            entry.duration += dt
        for key in set(inside_now) - set(now):
            del inside_now[key]
        return event

    def _log_row(
        self,
        log: list,
        t: float,
        cmd: Any,
        event: str,
        cw: float,
        ca: float,
        k: int,
        close: int = 0,
        depth: float = 0.0,
    ) -> None:
        r = self.robot
        target = self.navigator.target
        log.append(
            {
                "t": round(t, 6),
                "x": r.x,
                "y": r.y,
                "theta": r.theta,
                "v": r.v,
                "w": r.w,
                "target": target.name if target is not None else "",
                "goal_x": cmd.goal[0],
                "goal_y": cmd.goal[1],
                "heading": cmd.heading,
                "clearance_walls": cw,
                "clearance_agents": ca,
                "in_personal_space": close,
                "keepout_depth": depth,
                "sites_done": len(self.navigator.visits),
                "state": cmd.state,
                "event": event,
            }
        )


def _check_matplotlib(flag: str) -> None:
    from ..plot import PlotUnavailable, require_matplotlib

    try:
        require_matplotlib()
    except PlotUnavailable as e:
        raise InputError.of(flag, str(e)) from None


def simulate(
    scenario: Any,
    config: SimConfig | None = None,
    *,
    people: int | None = None,
    robots: int | None = None,
    seed: int | None = None,
    solver: str = "auto",
    plan_seed: int = 1,
    cache: Any = None,
    roadmap_seed: int | None = None,
    animate: str | os.PathLike[str] | None = None,
    plot: str | os.PathLike[str] | None = None,
    log: str | os.PathLike[str] | None = None,
    planned: Any = None,
    baseline: bool = True,
    progress: Any = None,
    **solve_kwargs: Any,
) -> SimResult:
    """Plans a scenario (a file name or a :class:`~missionplan.scenario.Scenario`)
    and simulates the robot carrying the plan out.

    ``config`` the :class:`SimConfig` (``people``, ``robots``, ``seed``
    override its fields); ``solver``, ``plan_seed`` and ``solve_kwargs`` go
    to the solver (for the first plan and for replans); ``cache`` and
    ``roadmap_seed`` as for :class:`~missionplan.planning.ScenarioPlanner`;
    ``animate`` (.gif), ``plot`` (.png) and ``log`` (.csv) are written when
    given. ``planned`` reuses a :class:`~missionplan.planning.PlannedMission`.
    ``baseline``: with people or robots about, also run the same plan with
    nobody about, for ``metrics.time_ratio``. ``progress`` as for
    :meth:`Simulation.run` (the main run only).
    """
    config = config or SimConfig()
    overrides: dict[str, Any] = {
        k: v for k, v in (("people", people), ("robots", robots), ("seed", seed)) if v is not None
    }
    if overrides:
        config = dataclasses.replace(config, **overrides)
    if animate:
        _check_matplotlib("--animate")
    if plot:
        _check_matplotlib("--plot")
    if planned is not None:
        planner = ScenarioPlanner.from_planned(planned, cache=cache, roadmap_seed=roadmap_seed)
        sc = planned.scenario
    else:
        sc = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
        radius = config.robot_radius
        radius_override = radius is not None and radius != sc.robot_radius
        if radius is not None and radius_override:
            sc = dataclasses.replace(sc, robot_radius=float(radius))
        planner = ScenarioPlanner(sc, cache=cache, roadmap_seed=roadmap_seed)
        try:
            planned = planner.plan(solver=solver, seed=plan_seed, **solve_kwargs)
        except InputError as e:
            if radius_override:
                raise InputError.of(
                    "robot_radius",
                    f"a robot of radius {config.robot_radius:g} m cannot do this scenario: {e}",
                ) from None
            raise
    if not planned.valid:
        raise InputError.of("mission", "the planner found no valid plan to simulate")
    static = StaticMap.from_workspace(planner.workspace, [p.points for p in sc.polygons])
    legs = [
        Leg(name, np.asarray(path, dtype=float))
        for name, path in zip(planned.plan, planned.legs, strict=True)
    ]
    heading = sc.start_heading
    if heading is None:
        first = next((leg.path for leg in legs if len(leg.path) > 1), None)
        heading = 0.0 if first is None else math.atan2(*(first[1] - first[0])[::-1])
    config.check_sites(sc.site_names)
    avoid_discs = {name: (*sc.site(name).point, sc.keepout_radius) for name in sc.avoid}

    def run(cfg: SimConfig, progress: Any = None) -> SimResult:
        replanner = Replanner(
            planner, planned.problem, solver=solver, seed=cfg.seed, **solve_kwargs
        )
        sim = Simulation(
            static,
            legs,
            cfg,
            start=(sc.start[0], sc.start[1], heading),
            robot_radius=sc.robot_radius,
            problem=planned.problem,
            replanner=replanner,
            roadmap=planner.roadmap,
            scenario=sc,
            avoid_discs=avoid_discs,
        )
        return sim.run(progress=progress)

    result = run(config, progress)
    interrupted = result.metrics.stop_reason.startswith("interrupted")
    if baseline and not interrupted and (config.people or config.robots or config.routes):
        # The same run with nobody about, for the time ratio.
        empty = run(dataclasses.replace(config, people=0, robots=0, routes=[]))
        if empty.metrics.success:
            result.metrics.time_empty = empty.metrics.time
    if log:
        result.write_log(log)
    if plot:
        result.plot(plot)
    if animate:
        result.animate(animate)
    return result
