"""A plan for a scenario with the geometry behind it (leg paths, poses),
and its outputs: the result JSON with extensions, the exports, the plot."""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..poses import Pose, Visit, plan_poses
from ..problem import Problem
from ..result import Result
from ..scenario import Scenario
from .workspace import build_workspace

__all__ = ["PlannedMission"]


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
        from ..export.nav2 import follow_waypoints_goal

        return follow_waypoints_goal(self)

    def to_rviz_waypoints(self) -> dict[str, Any]:
        """The waypoint file of Nav2's RViz panel (quaternions w first)."""
        from ..export.nav2 import rviz_waypoints

        return rviz_waypoints(self)

    def to_vda5050(self, version: str = "2.1.0", **options: Any) -> dict[str, Any]:
        """A VDA 5050 order message (``version`` 2.1.0 or 3.0.0; options
        ``manufacturer``, ``serial_number``, ``order_id``, ``header_id``,
        ``order_update_id``, ``timestamp``)."""
        from ..export.vda5050 import order

        return order(self, version, **options)

    def to_geojson(self) -> dict[str, Any]:
        """The roadmap as a Nav2 Route Server graph, with the route."""
        from ..export.geojson import route_graph

        if self.workspace is None:
            self.workspace = build_workspace(self.scenario)
        return route_graph(self, self.workspace)

    def write_bag(self, path: str | os.PathLike[str]) -> None:
        """A ROS 2 bag (MCAP) of the map, route, sites and markers: one .mcap
        file, or a rosbag2 folder for a path without that suffix; needs
        ``pip install 'missionplan[ros]'``."""
        from ..export.rosbag import write_plan_bag

        write_plan_bag(self, path)

    def export(
        self, format: str, path: str | os.PathLike[str] | None = None, **options: Any
    ) -> str | None:
        """Writes the export ``format`` (problem, nav2, vda5050, geojson,
        rosbag2) to ``path`` atomically, or returns its text when ``path``
        is None (not for rosbag2)."""
        from ..export import export, export_text

        if path is None:
            return export_text(self, format, **options)
        export(self, format, path, **options)
        return None

    def plot(self, path: str | os.PathLike[str] | None = None, **kwargs: Any):
        """Draws the map, roadmap, legs and sites (see :func:`missionplan.plot.plot_plan`)."""
        from ..plot import plot_plan

        return plot_plan(self, path, **kwargs)
