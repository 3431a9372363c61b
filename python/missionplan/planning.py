"""From a scenario to a plan: Scenario -> Workspace -> Roadmap -> cost matrix
-> Problem -> solve -> :class:`PlannedMission` (the plan with its leg paths).

>>> from missionplan.scenario import load_scenario
>>> from missionplan.planning import ScenarioPlanner
>>> planner = ScenarioPlanner(load_scenario("examples/office_mission7.mission"))  # doctest: +SKIP
>>> planner.roadmap, planner.costs.costs, planner.problem                         # doctest: +SKIP
>>> planned = planner.plan(seed=1)                                                 # doctest: +SKIP
>>> print(planned.summary()); planned.plot("plan.png")                             # doctest: +SKIP

Roadmaps are cached on disk (:class:`RoadmapCache`), keyed by everything
that shapes them: the map's content (not its file name), the inline
obstacles, the robot radius, the roadmap parameters and seed, and the
required points (the start and the sites, which the roadmap includes).

Every error is a :class:`~missionplan.scenario.ScenarioError` at the line of
the scenario entry at fault: a site inside an obstacle, off the map, inside
a keepout region, or unreachable from the start.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from . import _core
from .errors import InputError
from .maps import UNKNOWN
from .poses import Pose, Visit, plan_poses
from .problem import Problem
from .result import Result
from .scenario import Scenario, ScenarioError, load_scenario
from .solve import solve

__all__ = [
    "PlannedMission",
    "RoadmapCache",
    "ScenarioPlanner",
    "default_cache_dir",
    "plan_scenario",
]

# Bump when the meaning of a cached roadmap changes (the key also holds the
# core's version).
_CACHE_FORMAT = 2
# First line of a cache file: this word, the key the roadmap was built for,
# the SHA-256 of the rest of the file (the core's roadmap text).
_CACHE_MAGIC = b"missionplan.roadmap-cache/2"
# Edges of a cached roadmap whose motion is checked against the workspace on
# load, 0 = all (every vertex and every edge length is always checked). All
# 17,187 edges of the office example take about 15 ms, a tenth of a build.
CACHE_EDGE_SAMPLES = 0


def default_cache_dir() -> Path:
    """``$MISSIONPLAN_CACHE_DIR``, else ``$XDG_CACHE_HOME/missionplan``, else
    ``~/.cache/missionplan``."""
    explicit = os.environ.get("MISSIONPLAN_CACHE_DIR")
    if explicit:
        return Path(explicit)
    xdg = os.environ.get("XDG_CACHE_HOME")
    base = Path(xdg) if xdg else Path.home() / ".cache"
    return base / "missionplan"


class RoadmapCache:
    """Roadmaps on disk, one ``<key>.roadmap`` file each: a header line with
    the key the roadmap was built for and the SHA-256 of the rest, then the
    core's exact text format. ``builds`` and ``hits`` count what :meth:`get`
    did, so a test can tell a rebuild from a reuse without timing.

    A file that fails any check (unreadable, another key, a checksum that
    does not match, a roadmap the core cannot parse, or one that does not
    fit the workspace: see :meth:`get`) is rebuilt and replaced, and the
    reason is added to ``notices`` (the command lines print them as
    warnings). A cache directory that cannot be written only costs the
    reuse. Concurrent writers are safe: each writes a temporary file and
    renames it into place."""

    def __init__(
        self, directory: str | os.PathLike[str] | None = None, enabled: bool = True
    ) -> None:
        if directory is not None and not os.fspath(directory):
            raise InputError.of("cache_dir", "is empty (give a directory, or no cache)")
        self.directory = Path(directory) if directory is not None else default_cache_dir()
        self.enabled = enabled
        self.builds = 0
        self.hits = 0
        self.notices: list[str] = []

    def path(self, key: str) -> Path:
        return self.directory / f"{key}.roadmap"

    def get(
        self,
        key: str,
        build: Callable[[], Any],
        check: Callable[[Any], str] | None = None,
    ) -> tuple[Any, bool]:
        """(roadmap, from_cache). ``check(roadmap)`` returns "" when a roadmap
        read from the cache fits what it will be used for, else the reason."""
        if self.enabled:
            p = self.path(key)
            if p.is_file():
                roadmap, reason = self._load(p, key)
                if roadmap is not None and check is not None:
                    reason = check(roadmap)
                    if reason:
                        reason = f"does not fit the map: {reason}"
                        roadmap = None
                if roadmap is not None:
                    self.hits += 1
                    return roadmap, True
                self.notices.append(f"roadmap cache {p}: {reason}; rebuilding it")
        roadmap = build()
        self.builds += 1
        if self.enabled:
            self._store(key, roadmap)
        return roadmap, False

    @staticmethod
    def _load(path: Path, key: str) -> tuple[Any, str]:
        """(roadmap, "") or (None, why the file cannot be used)."""
        try:
            data = path.read_bytes()
        except OSError as e:
            return None, f"cannot be read ({e.strerror or e})"
        header, newline, body = data.partition(b"\n")
        fields = header.split(b" ")
        if not newline or len(fields) != 3 or fields[0] != _CACHE_MAGIC:
            return None, "is not a roadmap cache file of this version"
        if fields[1] != key.encode():
            return None, "was built for another scenario (its key differs)"
        if fields[2] != hashlib.sha256(body).hexdigest().encode():
            return None, "is corrupt (its checksum does not match)"
        try:
            return _core.Roadmap.from_bytes(body), ""
        except (InputError, ValueError) as e:
            return None, f"cannot be parsed ({e})"

    def _store(self, key: str, roadmap: Any) -> None:
        try:
            self.directory.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=self.directory, suffix=".tmp")
            try:
                body = roadmap.to_bytes()
                header = b" ".join(
                    [_CACHE_MAGIC, key.encode(), hashlib.sha256(body).hexdigest().encode()]
                )
                with os.fdopen(fd, "wb") as f:
                    f.write(header + b"\n" + body)
                    f.flush()
                    os.fsync(f.fileno())
                os.replace(tmp, self.path(key))
            finally:
                if os.path.exists(tmp):
                    os.unlink(tmp)
        except (OSError, InputError):
            pass  # a read-only cache: plan anyway


def roadmap_params(scenario: Scenario, seed: int | None = None) -> _core.RoadmapParams:
    p = scenario.planner
    try:
        return _core.RoadmapParams(
            milestones=p.milestones,
            k_neighbors=p.neighbors,
            uniform_weight=p.uniform,
            bridge_weight=p.bridge,
            gaussian_weight=p.gaussian,
            obstacle_weight=p.obstacle,
            expansion_milestones=p.expansion,
            seed=p.seed if seed is None else seed,
        )
    except InputError as e:
        raise ScenarioError.at(
            scenario.locations.get("[planner]") or scenario.path, e.reason, e.field
        ) from None


def roadmap_key(scenario: Scenario, params: _core.RoadmapParams) -> str:
    """The cache key: a SHA-256 over what shapes the roadmap."""
    doc = {
        "format": _CACHE_FORMAT,
        "core": getattr(_core, "__version__", ""),
        "map": scenario.map.content_hash if scenario.map else None,
        "keepout": scenario.keepout.content_hash if scenario.keepout else None,
        "bounds": [repr(float(b)) for b in scenario.bounds],
        "boxes": [[repr(b.xmin), repr(b.ymin), repr(b.xmax), repr(b.ymax)] for b in scenario.boxes],
        "polygons": [[[repr(x), repr(y)] for x, y in p.points] for p in scenario.polygons],
        "robot_radius": repr(float(scenario.robot_radius)),
        "params": repr(params),
        "points": [[repr(x), repr(y)] for x, y in _required_points(scenario)],
    }
    return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()[:32]


def grid_cell(scenario: Scenario) -> float:
    """The grid of the exact reachability search: the map's own resolution,
    or a quarter of the robot's radius without a map."""
    if scenario.map is not None:
        return float(scenario.map.resolution)
    return float(scenario.robot_radius) / 4.0


def _required_points(scenario: Scenario) -> list[tuple[float, float]]:
    x, y = scenario.start
    return [(float(x), float(y))] + [s.point for s in scenario.sites]


@dataclass
class PlannedMission:
    """A plan for a scenario, with the geometry behind it.

    ``legs[i]`` is the (P, 2) path of the i-th leg (start -> plan[0], then
    plan[i-1] -> plan[i]); its length is ``result.leg_costs[i]``.
    """

    scenario: Scenario
    problem: Problem
    result: Result
    legs: list[np.ndarray]
    roadmap: Any = field(repr=False)
    costs: Any = field(repr=False)
    roadmap_from_cache: bool = False
    timings: dict[str, float] = field(default_factory=dict)
    workspace: Any = field(default=None, repr=False)
    _pose_cache: Any = field(default=None, init=False, repr=False, compare=False)

    @property
    def plan(self) -> list[str]:
        return list(self.result.plan)

    # -- poses (see missionplan.poses) ---------------------------------------------

    @property
    def frame_id(self) -> str:
        """The frame the poses are in (the scenario's ``frame:``, default ``map``)."""
        return self.scenario.frame_id

    @property
    def map_name(self) -> str | None:
        """The map's name (``map name:``, else the map file's stem), or None."""
        return self.scenario.map_id

    def _poses(self) -> tuple[Pose, list[Visit], list[np.ndarray]]:
        if self._pose_cache is None:
            sc = self.scenario
            self._pose_cache = plan_poses(
                sc.start, sc.start_heading, sc.sites, self.plan, self.legs, self.result.leg_costs
            )
        return self._pose_cache

    @property
    def start_pose(self) -> Pose:
        """Where the robot starts and which way it faces."""
        return self._poses()[0]

    @property
    def visits(self) -> list[Visit]:
        """One :class:`~missionplan.poses.Visit` per plan entry: the site's
        pose (its heading, else the direction of arrival), dwell and action."""
        return list(self._poses()[1])

    @property
    def leg_poses(self) -> list[np.ndarray]:
        """``leg_poses[i]`` (P, 3): x, y, yaw along ``legs[i]``; each point
        faces along the path, the last one is the visit's pose."""
        return [p.copy() for p in self._poses()[2]]

    @property
    def cost(self) -> float | None:
        return self.result.cost

    @property
    def valid(self) -> bool:
        return self.result.valid

    def summary(self) -> str:
        """The result's report, then a line about the roadmap."""
        rm = self.roadmap
        origin = (
            "from the cache"
            if self.roadmap_from_cache
            else f"built in {self.timings.get('roadmap', 0):.2f} s"
        )
        return (
            self.result.summary()
            + f"\nRoadmap: {rm.num_vertices} vertices, {rm.num_edges} edges ({origin}); "
            + f"costs in {self.timings.get('costs', 0):.2f} s"
        )

    def to_dict(self) -> dict[str, Any]:
        """The result JSON (``missionplan.result/1``) with extensions:
        ``frame_id`` and ``map_name``; ``start`` and ``visits`` as poses (x,
        y, yaw, orientation quaternion; per visit also site, facing, cost,
        dwell, action); ``legs`` (from, to, cost, path [[x, y], ...] and
        poses [[x, y, yaw], ...]); and ``roadmap`` (size, cache)."""
        d = self.result.to_dict()
        start, visits, leg_poses = self._poses()
        d["frame_id"] = self.frame_id
        d["map_name"] = self.map_name
        d["start"] = start.to_dict()
        d["visits"] = [v.to_dict() for v in visits]
        names = ["start"] + self.plan
        d["legs"] = [
            {
                "from": names[i],
                "to": names[i + 1],
                "cost": float(self.result.leg_costs[i]),
                "path": [[float(x), float(y)] for x, y in leg],
                "poses": [[float(x), float(y), float(yaw)] for x, y, yaw in leg_poses[i]],
            }
            for i, leg in enumerate(self.legs)
        ]
        d["roadmap"] = {
            "vertices": int(self.roadmap.num_vertices),
            "edges": int(self.roadmap.num_edges),
            "from_cache": self.roadmap_from_cache,
            "build_s": self.timings.get("roadmap", 0.0),
            "costs_s": self.timings.get("costs", 0.0),
        }
        return d

    def to_json(self, indent: int | None = 2) -> str:
        return json.dumps(self.to_dict(), indent=indent, ensure_ascii=False)

    # -- exports (see missionplan.export and docs/export.md) ---------------------------

    def to_nav2(self) -> dict[str, Any]:
        """The Nav2 FollowWaypoints goal: ``{"poses": [PoseStamped, ...]}``,
        one pose per visit in the scenario's frame."""
        from .export.nav2 import follow_waypoints_goal

        return follow_waypoints_goal(self)

    def to_rviz_waypoints(self) -> dict[str, Any]:
        """The waypoint file of Nav2's RViz panel (quaternions w first)."""
        from .export.nav2 import rviz_waypoints

        return rviz_waypoints(self)

    def to_vda5050(self, version: str = "2.1.0", **options: Any) -> dict[str, Any]:
        """A VDA 5050 order message (``version`` 2.1.0 or 3.0.0; options
        ``manufacturer``, ``serial_number``, ``order_id``, ``header_id``,
        ``order_update_id``, ``timestamp``)."""
        from .export.vda5050 import order

        return order(self, version, **options)

    def to_geojson(self) -> dict[str, Any]:
        """The roadmap as a Nav2 Route Server graph, with the route."""
        from .export.geojson import route_graph

        if self.workspace is None:
            self.workspace = build_workspace(self.scenario)
        return route_graph(self, self.workspace)

    def write_bag(self, path: str | os.PathLike[str]) -> None:
        """A ROS 2 bag (MCAP) of the map, route, sites and markers: one .mcap
        file, or a rosbag2 folder for a path without that suffix; needs
        ``pip install 'missionplan[ros]'``."""
        from .export.rosbag import write_plan_bag

        write_plan_bag(self, path)

    def export(
        self, format: str, path: str | os.PathLike[str] | None = None, **options: Any
    ) -> str | None:
        """Writes the export ``format`` (problem, nav2, vda5050, geojson,
        rosbag2) to ``path`` atomically, or returns its text when ``path``
        is None (not for rosbag2)."""
        from .export import export, export_text

        if path is None:
            return export_text(self, format, **options)
        export(self, format, path, **options)
        return None

    def plot(self, path: str | os.PathLike[str] | None = None, **kwargs: Any):
        """Draws the map, roadmap, legs and sites (see :func:`missionplan.plot.plot_plan`)."""
        from .plot import plot_plan

        return plot_plan(self, path, **kwargs)


class ScenarioPlanner:
    """The stages of planning a scenario, each computed once on first use:
    :attr:`workspace`, :attr:`roadmap`, :attr:`costs`, :attr:`problem`; then
    :meth:`plan` solves.

    ``cache``: a :class:`RoadmapCache`, or None for the default directory, or
    False for no disk cache. ``roadmap_seed`` overrides the scenario's
    ``[planner] seed``.
    """

    def __init__(
        self,
        scenario: Scenario | str | os.PathLike[str],
        *,
        cache: RoadmapCache | bool | None = None,
        roadmap_seed: int | None = None,
    ) -> None:
        if not isinstance(scenario, Scenario):
            scenario = load_scenario(scenario)
        self.scenario = scenario
        if cache is None or cache is True:
            cache = RoadmapCache()
        elif cache is False:
            cache = RoadmapCache(enabled=False)
        self.cache = cache
        self.roadmap_seed = roadmap_seed
        self._workspace: _core.Workspace | None = None
        self._roadmap: _core.Roadmap | None = None
        self._costs: _core.CostMatrixResult | None = None
        self._problem: Problem | None = None
        self.roadmap_from_cache = False
        self.timings: dict[str, float] = {}
        self._unreachable: dict[str, str] = {}

    # -- stages -----------------------------------------------------------------

    @property
    def workspace(self) -> _core.Workspace:
        if self._workspace is None:
            self._workspace = build_workspace(self.scenario)
            check_points(self.scenario, self._workspace)
        return self._workspace

    @property
    def params(self) -> _core.RoadmapParams:
        return roadmap_params(self.scenario, self.roadmap_seed)

    @property
    def roadmap(self) -> _core.Roadmap:
        if self._roadmap is None:
            sc = self.scenario
            ws = self.workspace
            params = self.params
            names = ["start"] + sc.site_names

            def build():
                try:
                    rm = _core.build_roadmap(ws, params, _required_points(sc), names)
                except InputError as e:
                    raise _relocate(sc, e, ["start"] + sc.site_names) from None
                if rm.stats.get("unconnected"):
                    # A sampled roadmap can miss a narrow way: search the grid
                    # before calling a site unreachable (issue 15).
                    rm, reasons = _core.connect_by_grid(
                        rm, ws, _required_points(sc), names, grid_cell(sc)
                    )
                    self._unreachable = dict(zip(rm.stats["unconnected"], reasons, strict=True))
                return rm

            def check(roadmap: _core.Roadmap) -> str:
                return _core.check_roadmap(
                    roadmap, ws, CACHE_EDGE_SAMPLES, _required_points(sc), names
                )

            t0 = time.perf_counter()
            self._roadmap, self.roadmap_from_cache = self.cache.get(
                roadmap_key(sc, params), build, check
            )
            self.timings["roadmap"] = time.perf_counter() - t0
        return self._roadmap

    def _why_unreachable(self, name: str) -> str:
        sc = self.scenario
        if name not in self._unreachable:  # a roadmap from the cache: search again for the reason
            _, reasons = _core.connect_by_grid(
                self.roadmap,
                self.workspace,
                _required_points(sc),
                ["start"] + sc.site_names,
                grid_cell(sc),
            )
            self._unreachable = dict(zip(self.roadmap.stats["unconnected"], reasons, strict=True))
        proof = self._unreachable.get(name, "")
        if proof:
            return f"{proof} (is it closed in, or is the way narrower than the robot's {2 * sc.robot_radius:g} m?)"
        return (
            f"not connected after {sc.planner.expansion} expansion milestones, and the grid search "
            f"gave up (is it closed in, or is the way narrower than the robot's "
            f"{2 * sc.robot_radius:g} m?)"
        )

    @property
    def costs(self) -> _core.CostMatrixResult:
        """The core's CostMatrixResult: start_costs, costs, start_paths, paths."""
        if self._costs is None:
            sc = self.scenario
            roadmap = self.roadmap
            unconnected = set(roadmap.stats.get("unconnected", []))
            for s in sc.sites:
                if s.name in unconnected and s.name not in sc.avoid:
                    raise ScenarioError.at(
                        s.location,
                        f"{s.name} is unreachable from the start: {self._why_unreachable(s.name)}",
                        f"site {s.name}",
                    )
            t0 = time.perf_counter()
            try:
                self._costs = _core.compute_costs(
                    self.workspace,
                    roadmap,
                    sc.start,
                    [(s.name, s.point) for s in sc.sites],
                    k_attach=sc.planner.attach,
                    shortcut=sc.planner.shortcut,
                    avoid=list(sc.avoid),
                    avoid_radius=sc.keepout_radius if sc.avoid else 0.0,
                )
            except InputError as e:
                raise _relocate(sc, e, ["start"] + sc.site_names) from None
            self.timings["costs"] = time.perf_counter() - t0
        return self._costs

    @property
    def problem(self) -> Problem:
        """The matrix problem, with infinite entries (legs touching an
        avoided site that stay blocked) replaced by a large finite cost: no
        valid plan uses them."""
        if self._problem is None:
            sc = self.scenario
            c = self.costs
            start_costs = np.array(c.start_costs, dtype=float)
            costs = np.array(c.costs, dtype=float)
            finite = np.concatenate(
                [start_costs[np.isfinite(start_costs)], costs[np.isfinite(costs)]]
            )
            big = (
                10.0 * (float(finite.max()) + 1.0) * (len(start_costs) + 1) if finite.size else 1e6
            )
            start_costs[~np.isfinite(start_costs)] = big
            costs[~np.isfinite(costs)] = big
            metadata = {
                "comment": f"exported from {os.path.basename(sc.path or 'scenario')} by missionplan"
            }
            if sc.name:
                metadata["name"] = sc.name
            try:
                self._problem = Problem(
                    sites=sc.site_names,
                    start_costs=start_costs,
                    costs=costs,
                    mission=sc.mission,
                    avoid=sc.avoid,
                    metadata=metadata,
                )
            except InputError as e:
                raise ScenarioError.at(
                    sc.locations.get("mission") or sc.path, e.reason, e.field
                ) from None
        return self._problem

    # -- solving ----------------------------------------------------------------

    def plan(
        self,
        *,
        solver: str = "auto",
        seed: int = 1,
        time_limit: float | None = None,
        progress: Callable[[Any], bool | None] | None = None,
        **solve_kwargs: Any,
    ) -> PlannedMission:
        """Solves the scenario's problem (keyword arguments as for
        :func:`missionplan.solve`) and returns the plan with its paths."""
        problem = self.problem
        t0 = time.perf_counter()
        result = solve(
            problem,
            solver=solver,
            seed=seed,
            time_limit=time_limit,
            progress=progress,
            **solve_kwargs,
        )
        self.timings["solve"] = time.perf_counter() - t0
        return PlannedMission(
            scenario=self.scenario,
            problem=problem,
            result=result,
            legs=self.leg_paths(result.plan_indices),
            roadmap=self.roadmap,
            costs=self.costs,
            roadmap_from_cache=self.roadmap_from_cache,
            timings=dict(self.timings),
            workspace=self.workspace,
        )

    def leg_paths(self, plan_indices: list[int]) -> list[np.ndarray]:
        c = self.costs
        legs: list[np.ndarray] = []
        prev = None
        for i in plan_indices:
            legs.append(np.asarray(c.start_paths[i] if prev is None else c.paths[prev][i]))
            prev = i
        return legs


def plan_scenario(
    scenario: Scenario | str | os.PathLike[str],
    *,
    cache: RoadmapCache | bool | None = None,
    roadmap_seed: int | None = None,
    **solve_kwargs: Any,
) -> PlannedMission:
    """Loads (if given a path) and plans a scenario in one call."""
    return ScenarioPlanner(scenario, cache=cache, roadmap_seed=roadmap_seed).plan(**solve_kwargs)


# -- the workspace --------------------------------------------------------------


def build_workspace(scenario: Scenario) -> _core.Workspace:
    """The FCL world: bounds, robot disc, map cells (unknown as occupied),
    boxes, polygons and the keepout mask."""
    sc = scenario
    try:
        ws = _core.Workspace(sc.bounds, sc.robot_radius)
    except InputError as e:
        loc = sc.locations.get("robot radius" if "radius" in str(e) else "bounds")
        raise ScenarioError.at(loc or sc.path, e.reason, e.field) from None
    if sc.map is not None:
        m = sc.map
        try:
            ws.add_occupancy_grid(m.blocked, m.resolution, m.origin)
        except InputError as e:
            raise ScenarioError.at(sc.locations.get("map") or sc.path, e.reason, "map") from None
    for b in sc.boxes:
        try:
            ws.add_box(b.xmin, b.ymin, b.xmax, b.ymax)
        except InputError as e:
            raise ScenarioError.at(b.location, e.reason, "box") from None
    for p in sc.polygons:
        try:
            ws.add_polygon(list(p.points))
        except InputError as e:
            raise ScenarioError.at(p.location, f"bad polygon: {e.reason}", "polygon") from None
    if sc.keepout is not None:
        k = sc.keepout
        ws.add_keepout_grid(k.marked, k.resolution, k.origin)
    return ws


def check_points(scenario: Scenario, ws: _core.Workspace) -> None:
    """The start and every site must be where the robot can stand (and,
    unless avoided, outside keepout regions)."""
    sc = scenario
    entries = [("the start", "start", sc.start, sc.locations.get("start"))]
    entries += [(f"site {s.name}", f"site {s.name}", s.point, s.location) for s in sc.sites]
    for what, field_name, point, loc in entries:
        reason = point_problem(sc, ws, what, field_name, point)
        if reason:
            raise ScenarioError.at(loc, reason, field_name)


def point_problem(
    scenario: Scenario,
    ws: _core.Workspace,
    what: str,
    field_name: str,
    point: tuple[float, float],
) -> str | None:
    """Why the robot cannot stand at ``point`` (the start, or the site
    ``field_name`` = ``"site NAME"``): off the map, on an unknown cell,
    inside an obstacle, too close to one, or inside a keepout region; None
    when it can. ``what`` names it in the reason (``"site A"``). Shared by
    :func:`check_points` and the web page (missionplan.web)."""
    sc = scenario
    r = sc.robot_radius
    x, y = point
    where = f"{what} at ({x:g}, {y:g})"
    xmin, ymin, xmax, ymax = ws.bounds
    if not (xmin + r <= x <= xmax - r and ymin + r <= y <= ymax - r):
        return (
            f"{where} is off the map: the robot (radius {r:g} m) must fit in "
            f"x {xmin:g}..{xmax:g}, y {ymin:g}..{ymax:g}"
        )
    if not ws.is_valid(x, y):
        if sc.map is not None and sc.map.value_at(x, y) == UNKNOWN:
            return f"{where} is on an unknown cell of the map (unknown space is not traversable)"
        clearance = ws.clearance(x, y)
        if clearance <= 0:
            return f"{where} is inside an obstacle"
        return (
            f"{where} is too close to an obstacle: clearance {clearance:.2f} m < "
            f"robot radius {r:g} m"
        )
    avoided = field_name.startswith("site ") and field_name[5:] in sc.avoid
    if not avoided and ws.in_keepout(x, y):
        return f"{where} is inside a keepout region of the mask"
    return None


def _relocate(sc: Scenario, e: InputError, names: list[str]) -> ScenarioError:
    """A geometry error naming a point ('start' or a site) -> at its line."""
    name = e.field
    if name == "start" and "start" not in sc.site_names:
        return ScenarioError.at(sc.locations.get("start") or sc.path, e.reason, "start")
    for s in sc.sites:
        if s.name == name or e.reason.startswith(f"{s.name} "):
            return ScenarioError.at(s.location, e.reason, f"site {s.name}")
    return ScenarioError.at(sc.path, e.reason if not e.field else f"{e.field}: {e.reason}", e.field)
