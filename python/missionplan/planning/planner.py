"""The stages of planning a scenario (workspace -> roadmap -> cost matrix
-> problem -> solve), each computed once, and the roadmap queries the
simulator makes from where the robot stands."""

from __future__ import annotations

import hashlib
import json
import os
import time
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from .. import _core
from ..errors import InputError
from ..problem import Problem
from ..scenario import Scenario, ScenarioError, load_scenario
from ..solve import solve
from .cache import CACHE_EDGE_SAMPLES, CACHE_FORMAT, RoadmapCache
from .planned import PlannedMission
from .workspace import build_workspace, check_points, grid_cell, relocate, required_points

__all__ = [
    "ScenarioPlanner",
    "finite_costs",
    "plan_scenario",
    "roadmap_key",
    "roadmap_params",
]


def finite_costs(start_costs: Any, costs: Any) -> tuple[np.ndarray, np.ndarray]:
    """Copies of a cost matrix with the infinite entries (legs touching an
    avoided site that stay blocked, sites out of reach) replaced by a large
    finite cost: ten times (the largest finite cost + 1) times (sites + 1),
    more than any plan without them, so no valid plan uses them."""
    start = np.array(start_costs, dtype=float)
    matrix = np.array(costs, dtype=float)
    finite = np.concatenate([start[np.isfinite(start)], matrix[np.isfinite(matrix)]])
    big = 10.0 * (float(finite.max()) + 1.0) * (len(start) + 1) if finite.size else 1e6
    start[~np.isfinite(start)] = big
    matrix[~np.isfinite(matrix)] = big
    return start, matrix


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
        "format": CACHE_FORMAT,
        "core": getattr(_core, "__version__", ""),
        "map": scenario.map.content_hash if scenario.map else None,
        "keepout": scenario.keepout.content_hash if scenario.keepout else None,
        "bounds": [repr(float(b)) for b in scenario.bounds],
        "boxes": [[repr(b.xmin), repr(b.ymin), repr(b.xmax), repr(b.ymax)] for b in scenario.boxes],
        "polygons": [[[repr(x), repr(y)] for x, y in p.points] for p in scenario.polygons],
        "robot_radius": repr(float(scenario.robot_radius)),
        "params": repr(params),
        "points": [[repr(x), repr(y)] for x, y in required_points(scenario)],
    }
    return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()[:32]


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

    @classmethod
    def from_planned(
        cls,
        planned: PlannedMission,
        *,
        cache: RoadmapCache | bool | None = None,
        roadmap_seed: int | None = None,
    ) -> ScenarioPlanner:
        """A planner whose roadmap, costs and problem are those of an earlier
        plan (nothing is built again): for replanning what it planned."""
        planner = cls(planned.scenario, cache=cache, roadmap_seed=roadmap_seed)
        planner._roadmap, planner._costs, planner._problem = (
            planned.roadmap,
            planned.costs,
            planned.problem,
        )
        planner.roadmap_from_cache = planned.roadmap_from_cache
        return planner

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
                    rm = _core.build_roadmap(ws, params, required_points(sc), names)
                except InputError as e:
                    raise relocate(sc, e, ["start"] + sc.site_names) from None
                if rm.stats.get("unconnected"):
                    # A sampled roadmap can miss a narrow way: search the grid
                    # before calling a site unreachable (issue 15).
                    rm, reasons = _core.connect_by_grid(
                        rm, ws, required_points(sc), names, grid_cell(sc)
                    )
                    self._unreachable = dict(zip(rm.stats["unconnected"], reasons, strict=True))
                return rm

            def check(roadmap: _core.Roadmap) -> str:
                return _core.check_roadmap(
                    roadmap, ws, CACHE_EDGE_SAMPLES, required_points(sc), names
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
                required_points(sc),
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
                raise relocate(sc, e, ["start"] + sc.site_names) from None
            self.timings["costs"] = time.perf_counter() - t0
        return self._costs

    @property
    def problem(self) -> Problem:
        """The matrix problem, with infinite entries (legs touching an
        avoided site that stay blocked) replaced by a large finite cost: no
        valid plan uses them."""
        if self._problem is None:
            sc = self.scenario
            start_costs, costs = finite_costs(self.costs.start_costs, self.costs.costs)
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

    # -- queries from where the robot stands (the simulator's) ----------------------

    def costs_from(self, position: tuple[float, float]) -> _core.CostMatrixResult:
        """The costs and paths from ``position`` (instead of the start) to
        every site, and between the sites, with the scenario's roadmap
        settings and avoided sites. Raises InputError when the robot cannot
        stand at ``position`` or reach the roadmap from it."""
        sc = self.scenario
        return _core.compute_costs(
            self.workspace,
            self.roadmap,
            position,
            [(s.name, s.point) for s in sc.sites],
            k_attach=sc.planner.attach,
            shortcut=sc.planner.shortcut,
            avoid=list(sc.avoid),
            avoid_radius=sc.keepout_radius if sc.avoid else 0.0,
        )

    def path_to(
        self,
        position: tuple[float, float],
        site: str,
        keepout: Sequence[tuple[float, float, float]] = (),
    ) -> np.ndarray | None:
        """The roadmap path from ``position`` to ``site`` that keeps out of
        the other avoided sites' discs and the ``keepout`` discs (x, y,
        radius), or None when there is none (or the robot cannot stand at
        ``position``)."""
        sc = self.scenario
        avoid = [a for a in sc.avoid if a != site]
        names = [s.name for s in sc.sites if s.name == site or s.name in avoid]
        try:
            c = _core.compute_costs(
                self.workspace,
                self.roadmap,
                position,
                [(s.name, s.point) for s in sc.sites if s.name in names],
                k_attach=sc.planner.attach,
                avoid=avoid,
                avoid_radius=sc.keepout_radius if avoid else 0.0,
                keepout_discs=[(float(x), float(y), float(r)) for x, y, r in keepout],
                threads=1,
            )
        except InputError:
            return None
        i = names.index(site)
        if not np.isfinite(c.start_costs[i]):
            return None
        return np.asarray(c.start_paths[i], dtype=float)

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
