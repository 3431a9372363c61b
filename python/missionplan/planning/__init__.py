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

from .cache import CACHE_EDGE_SAMPLES, RoadmapCache, default_cache_dir
from .planned import PlannedMission
from .planner import ScenarioPlanner, finite_costs, plan_scenario, roadmap_key, roadmap_params
from .workspace import build_workspace, check_points, grid_cell, point_problem, required_points

__all__ = [
    "CACHE_EDGE_SAMPLES",
    "PlannedMission",
    "RoadmapCache",
    "ScenarioPlanner",
    "build_workspace",
    "check_points",
    "default_cache_dir",
    "finite_costs",
    "grid_cell",
    "plan_scenario",
    "point_problem",
    "required_points",
    "roadmap_key",
    "roadmap_params",
]
