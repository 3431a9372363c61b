"""``missionplan simulate SCENARIO [options]``: plan the scenario, then
simulate the robot carrying the plan out among walking people and other
robots, and print what happened (see docs/simulation.md).

Exit status: 0 when the mission was carried out, 1 when it was not (time
limit, stuck, a keep-out entered, replanning impossible), 2 on bad input,
130 when interrupted by Ctrl-C (after printing the metrics so far)."""

from __future__ import annotations

import argparse
import dataclasses
import math
import sys
import time
from typing import TextIO

from ..errors import InputError
from ..planning import RoadmapCache
from .common import (
    EXIT_INTERRUPTED,
    EXIT_OK,
    SOLVER_FLAGS,
    add_config_flags,
    add_solver_flags,
    read_config,
    resolve_solver,
    solver_input_error,
    warn,
)
from .interrupt import InterruptGuard
from .outputs import Output, check_outputs, write_stdout
from .plan import add_roadmap_flags, check_roadmap_flags, scenario_inputs

EXIT_FAILED = 1  # the run did not carry the mission out
PLAN_SEED_FLAG = "--plan-seed"  # the solver's seed (--seed is the world's)

# SimConfig fields set by flags, to name the flag in an error.
_FLAGS = {
    "people": "--people",
    "robots": "--robots",
    "seed": "--seed",
    "dt": "--dt",
    "max_time": "--max-time",
    "dwell_time": "--dwell",
    "max_speed": "--max-speed",
    "robot_radius": "--robot-radius",
    "people_react": "--react",
    "people_model": "--people-model",
    "inattentive": "--inattentive",
}


class SimProgressLine:
    """How far a run is, on one updating line of a terminal's stderr (at
    most every 0.2 s, and only once the run has taken a second)."""

    def __init__(self, stream: TextIO | None = None, force: bool = False) -> None:
        self.stream = stream if stream is not None else sys.stderr
        try:
            tty = self.stream.isatty()
        except (AttributeError, ValueError):
            tty = False
        self.enabled = force or tty
        self.start = time.monotonic()
        self.last = -math.inf
        self.drawn = False

    def __call__(self, t: float, max_time: float, done: int, planned: int) -> None:
        now = time.monotonic()
        if not self.enabled or now - self.start < 1.0 or now - self.last < 0.2:
            return
        self.last = now
        self.drawn = True
        self.stream.write(
            f"\rsimulating: {t:.0f} of at most {max_time:.0f} s, {done}/{planned} sites done\033[K"
        )
        self.stream.flush()

    def clear(self) -> None:
        if self.drawn:
            self.stream.write("\r\033[K")
            self.stream.flush()
            self.drawn = False


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "simulate",
        help="simulate the robot driving its plan among moving people and robots",
        description="Plan a scenario, then simulate the robot carrying the plan out with the "
        "hybrid deliberative and reactive navigator among walking people and other robots; "
        "print the metrics (success, collisions, clearance, time, distance, personal-space "
        "intrusions, stalls and recoveries, keep-out entries, replans).",
        epilog="Exit status: 0 when the mission was carried out; 1 when it was not (time limit, "
        "stuck, a keep-out entered, replanning impossible); 2 on bad input; 130 when "
        "interrupted by Ctrl-C (the metrics so far are printed first). The same verdict is in "
        "--json as success and stop_reason.",
    )
    p.add_argument("scenario", metavar="SCENARIO", help="scenario file (see docs/scenarios.md)")
    p.add_argument("--people", type=int, metavar="N", help="random walking people (default 0)")
    p.add_argument("--robots", type=int, metavar="N", help="other robots (default 0)")
    p.add_argument(
        "--seed",
        type=int,
        metavar="N",
        help="the world's seed: people, robots, replanning (default 1)",
    )
    add_config_flags(p)
    p.add_argument("--dt", type=float, metavar="S", help="time step (default 0.1 s)")
    p.add_argument("--max-time", type=float, metavar="S", help="give up after S simulated seconds")
    p.add_argument("--dwell", type=float, metavar="S", help="time spent at each site (default 0)")
    p.add_argument("--max-speed", type=float, metavar="V", help="robot top speed (default 0.8)")
    p.add_argument(
        "--robot-radius",
        type=float,
        metavar="R",
        help="robot radius in metres (default: the scenario's)",
    )
    p.add_argument(
        "--people-model",
        choices=["social-force", "walkers"],
        help="how people walk: the social force model, avoiding walls, each other "
        "and the robot (default), or walkers who ignore everyone",
    )
    p.add_argument(
        "--inattentive",
        type=float,
        metavar="SHARE",
        help="share of people (0-1) who do not see the robot (default 0)",
    )
    p.add_argument(
        "--react",
        action="store_true",
        help="walkers stop for the robot (with --people-model walkers)",
    )
    p.add_argument(
        "--unavailable",
        action="append",
        default=[],
        metavar="SITE@T",
        help="mark SITE unavailable from time T (s); repeatable",
    )
    p.add_argument("--no-replan", action="store_true", help="stop when a site stays blocked")
    # The plan's and the replans' solver options; --seed is the world's.
    p.set_defaults(
        solver_attrs=add_solver_flags(
            p, rename={"seed": (PLAN_SEED_FLAG, "the solver's seed (default: 1)")}
        )
    )
    add_roadmap_flags(p)
    p.add_argument("--animate", metavar="FILE", help="write an animation (GIF)")
    p.add_argument("--plot", metavar="FILE", help="draw the trajectory over the plan (.png)")
    p.add_argument("--log", metavar="FILE", help="write the robot's state per step (CSV)")
    p.add_argument(
        "--bag",
        metavar="FILE",
        help="write the run as a ROS 2 bag: FILE.mcap (one MCAP file), or a rosbag2 "
        "folder; needs pip install 'missionplan[ros]' (see docs/export.md)",
    )
    p.add_argument("--json", action="store_true", help="print the metrics as JSON")
    p.set_defaults(run=run)


def _config(args: argparse.Namespace):
    """The SimConfig: the flags, then the settings file's [simulation] and
    [robot], then the defaults."""
    settings = read_config(args, args.scenario)
    values = {
        "people": args.people,
        "robots": args.robots,
        "seed": args.seed,
        "dt": args.dt,
        "max_time": args.max_time,
        "dwell_time": args.dwell,
        "max_speed": args.max_speed,
        "robot_radius": args.robot_radius,
        "people_react": True if args.react else None,
        "people_model": args.people_model,
        "inattentive": args.inattentive,
    }
    values = {k: v for k, v in values.items() if v is not None}
    if args.no_replan:
        values["replan"] = False
    if args.unavailable:
        marks = {}
        for item in args.unavailable:
            site, at, when = item.partition("@")
            try:
                marks[site] = float(when) if at else 0.0
            except ValueError:
                raise InputError.of(
                    "--unavailable", f"expected SITE@SECONDS (got {item!r})"
                ) from None
        values["unavailable"] = marks
    try:
        return settings.sim_config(values)
    except InputError as e:
        if e.field in _FLAGS and not e.path:
            raise e.with_field(_FLAGS[e.field]) from None
        raise


def _check_pictures(args: argparse.Namespace) -> None:
    """Bad picture file names are reported before the run, not after it."""
    from ..plot import PlotUnavailable, check_picture_path

    for flag, path, animation in (("--plot", args.plot, False), ("--animate", args.animate, True)):
        if path:
            try:
                check_picture_path(path, flag, animation=animation)
            except PlotUnavailable as e:
                raise InputError.of(flag, str(e)) from None


def run(args: argparse.Namespace) -> int:
    # Ctrl-C as for plan and solve: the first stops the run (the metrics so
    # far are printed), also where SIGINT was ignored at start (a job started
    # in the background by a script); another within a second is ignored.
    with InterruptGuard():
        return _run(args)


def _run(args: argparse.Namespace) -> int:
    from ..scenario import load_scenario
    from ..sim import simulate

    check_roadmap_flags(args)
    # Picture formats are plot.py's to say (_check_pictures); the rest here.
    outputs = [
        Output("--animate", args.animate),
        Output("--plot", args.plot),
        Output("--log", args.log),
        Output("--bag", getattr(args, "bag", None)),
    ]
    check_outputs(outputs, [args.scenario, args.config])
    config = _config(args)
    settings = args.settings
    _check_pictures(args)
    scenario = load_scenario(args.scenario)
    for w in scenario.warnings:
        warn(w)
    if settings.planner:
        scenario = dataclasses.replace(
            scenario, planner=settings.planner_settings(scenario.planner)
        )
    check_outputs(outputs, scenario_inputs(args, scenario))
    for item in args.unavailable:
        site = item.partition("@")[0]
        if site not in scenario.site_names:
            raise InputError.of("--unavailable", f"unknown site {site!r}")
    try:
        config.check_sites(scenario.site_names)
    except InputError as e:
        raise (settings.sim_error(e.field, e.reason) if settings.path else e) from None
    kwargs = resolve_solver(args, settings, args.solver_attrs)
    solver, plan_seed = kwargs.pop("solver"), kwargs.pop("seed")
    if not 0 <= plan_seed <= 2**64 - 1:
        raise InputError.of(PLAN_SEED_FLAG, f"must be between 0 and 2^64 - 1 (got {plan_seed})")
    if args.bag:
        # Fail before the run, not after it.
        from ..export.files import check_writable
        from ..export.rosbag import ExportUnavailable, require_rosbags

        try:
            require_rosbags()
        except ExportUnavailable as e:
            raise InputError.of("--bag", e.reason) from None
        check_writable(args.bag, "--bag")
    cache = RoadmapCache(args.cache_dir, enabled=not args.no_cache)
    try:
        line = SimProgressLine()
        try:
            result = simulate(
                scenario,
                config,
                solver=solver,
                plan_seed=plan_seed,
                cache=cache,
                roadmap_seed=args.roadmap_seed,
                animate=args.animate,
                plot=args.plot,
                log=args.log,
                progress=line,
                **kwargs,
            )
        finally:
            line.clear()
    except InputError as e:
        if e.field == "robot_radius" and args.robot_radius is None and "radius" in settings.robot:
            raise settings.robot_error("radius", e.reason) from None
        if e.field in args.solver_from_file:
            raise solver_input_error(e, args, {}) from None
        # A solver option's flag ("seed" is the world's: the plan's seed is
        # checked above).
        if e.field in SOLVER_FLAGS and e.field != "seed" and not e.path:
            raise e.with_field(SOLVER_FLAGS[e.field]) from None
        if e.field in _FLAGS and not e.path:
            raise e.with_field(_FLAGS[e.field]) from None
        raise
    if args.bag:
        from ..export.rosbag import write_run_bag

        write_run_bag(result, args.bag, "--bag")
    m = result.metrics
    if args.json:
        write_stdout(m.to_json() + "\n")
    else:
        sc = result.scenario
        out = [
            f"Scenario: {sc.name or sc.path}",
            f"Plan: {' '.join(m.plan)} (cost {m.plan_cost:.2f})",
            m.summary(),
        ]
        for flag, path in (
            ("Animation", args.animate),
            ("Picture", args.plot),
            ("Log", args.log),
            ("Bag", args.bag),
        ):
            if path:
                out.append(f"{flag}: {path}")
        write_stdout("\n".join(out) + "\n")
    if m.stop_reason.startswith("interrupted"):
        return EXIT_INTERRUPTED
    return EXIT_OK if m.success else EXIT_FAILED
