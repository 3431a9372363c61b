"""``missionplan plan SCENARIO [options]``: build the roadmap, compute the
costs, solve, and print the plan as a numbered list with each leg's cost and
the total (or, with ``--json``, the result JSON); ``--plot`` draws it."""

from __future__ import annotations

import argparse
import sys
import threading
import time
from typing import TextIO

from ..errors import InputError
from ..planning import PlannedMission, RoadmapCache, ScenarioPlanner
from ..scenario import load_scenario
from .common import (
    EXIT_INTERRUPTED,
    add_config_flags,
    add_solver_flags,
    integer,
    read_config,
    warn,
)
from .interrupt import InterruptGuard
from .outputs import Output, check_outputs, replace_atomically, write_stdout
from .run import exit_status, run_search, solver_kwargs, warn_if_interrupted


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "plan",
        help="plan a scenario file (map, robot, sites, mission)",
        description="Plan a scenario: build (or reuse) the roadmap on the map, compute the travel "
        "costs along collision-free paths, solve the mission and print the plan with each leg's "
        "cost and the total. Roadmaps are cached (see --cache-dir).",
    )
    p.add_argument("scenario", metavar="SCENARIO", help="scenario file (see docs/scenarios.md)")
    add_roadmap_flags(p)
    add_solver_flags(p)
    p.add_argument("--plot", metavar="FILE", help="draw the plan into FILE (.png, .svg, .pdf)")
    p.add_argument("--json", action="store_true", help="print the result JSON alone on stdout")
    add_config_flags(p)
    p.set_defaults(run=run)


def add_roadmap_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--roadmap-seed",
        type=integer,
        metavar="N",
        help="the roadmap's seed (default: the scenario's [planner] seed, else 1)",
    )
    p.add_argument(
        "--cache-dir",
        metavar="DIR",
        help="roadmap cache (default: $MISSIONPLAN_CACHE_DIR, $XDG_CACHE_HOME/missionplan "
        "or ~/.cache/missionplan)",
    )
    p.add_argument(
        "--no-cache", action="store_true", help="build the roadmap afresh, do not store it"
    )


def scenario_inputs(args: argparse.Namespace, scenario) -> list[str]:
    """The files a scenario command reads (none may be an output)."""
    settings = getattr(args, "settings", None)
    files = [args.scenario, getattr(args, "config", None), settings.path if settings else None]
    for m in (scenario.map, scenario.keepout):
        if m is not None:
            files += [m.yaml_path, m.image_path]
    return [f for f in files if f]


def check_roadmap_flags(args: argparse.Namespace) -> None:
    """The flags of :func:`add_roadmap_flags`, checked before any work."""
    if args.roadmap_seed is not None and not 0 <= args.roadmap_seed <= 2**32 - 1:
        raise InputError.of(
            "--roadmap-seed", f"must be between 0 and 4294967295 (got {args.roadmap_seed})"
        )
    if args.cache_dir is not None and not args.cache_dir.strip():
        raise InputError.of("--cache-dir", "is empty (give a directory, or --no-cache)")


def make_planner(args: argparse.Namespace, outputs: list[Output] | None = None) -> ScenarioPlanner:
    """Loads the scenario, prints its warnings, checks the output paths
    against it, and builds the roadmap and costs with a progress line on a
    terminal."""
    check_roadmap_flags(args)
    config = read_config(args, args.scenario)
    scenario = load_scenario(args.scenario)
    for w in scenario.warnings:
        warn(w)
    scenario = config.apply_to_scenario(scenario)
    check_outputs(outputs or [], scenario_inputs(args, scenario))
    cache = RoadmapCache(args.cache_dir, enabled=not args.no_cache)
    planner = ScenarioPlanner(scenario, cache=cache, roadmap_seed=args.roadmap_seed)
    params = planner.params
    with Stage(f"roadmap: {params.milestones} milestones, seed {params.seed}"):
        _ = planner.roadmap
    for notice in cache.notices:
        warn(notice)
    with Stage(f"travel costs: {len(scenario.sites)} sites"):
        _ = planner.costs
    return planner


def run(args: argparse.Namespace) -> int:
    # Formats are plot.py's to say (check_picture_path); the rest here,
    # before the scenario is read, and again once it names its map.
    outputs = [Output("--plot", args.plot)]
    check_outputs(outputs, [args.scenario])
    if args.plot:
        from ..plot import PlotUnavailable, check_picture_path, require_matplotlib

        try:
            require_matplotlib()
        except PlotUnavailable as e:
            raise InputError.of("--plot", str(e)) from None
        check_picture_path(args.plot, "--plot")
    with InterruptGuard() as guard:
        try:
            planner = make_planner(args, outputs)
        except KeyboardInterrupt:
            warn("interrupted while building the roadmap and costs: nothing planned yet")
            return EXIT_INTERRUPTED
        planned = solve_planner(planner, args)
        if args.plot:
            with replace_atomically(args.plot, "--plot") as tmp:
                planned.plot(tmp)
        if args.json:
            write_stdout(planned.to_json() + "\n")
        else:
            sc = planned.scenario
            text = f"Scenario: {sc.name or sc.path}\n" + planned.summary() + "\n"
            if args.plot:
                text += f"Picture: {args.plot}\n"
            write_stdout(text)
        return exit_status(planned.result, guard)


def solve_planner(planner: ScenarioPlanner, args: argparse.Namespace) -> PlannedMission:
    """Solves with the solver flags (see :func:`add_solver_flags`), showing
    progress on a terminal; warns when interrupted."""
    kwargs = solver_kwargs(args, args.settings)
    planned = run_search(args, planner.plan, kwargs)
    warn_if_interrupted(planned.result)
    return planned


class Stage:
    """``with Stage("roadmap ..."):`` shows "roadmap ... 1.2 s" on a
    terminal's stderr, redrawn every 0.2 s by a helper thread while the core
    works (it releases the GIL), and clears it at the end."""

    def __init__(self, text: str, stream: TextIO | None = None) -> None:
        self.text = text
        self.stream = stream if stream is not None else sys.stderr
        try:
            self.enabled = self.stream.isatty()
        except (AttributeError, ValueError):
            self.enabled = False
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None

    def __enter__(self) -> Stage:
        if self.enabled:
            self._t0 = time.monotonic()
            self._thread = threading.Thread(target=self._draw, daemon=True)
            self._thread.start()
        return self

    def _draw(self) -> None:
        while not self._stop.wait(0.2):
            self.stream.write(f"\r{self.text} ... {time.monotonic() - self._t0:.1f} s\033[K")
            self.stream.flush()

    def __exit__(self, *exc: object) -> None:
        if self._thread is not None:
            self._stop.set()
            self._thread.join()
            self.stream.write("\r\033[K")
            self.stream.flush()
