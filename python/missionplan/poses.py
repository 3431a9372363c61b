"""Poses in the map frame: where the robot is and which way it faces at the
start, at every visit and along every leg of a plan.

A pose is (x, y, yaw) in the scenario's frame (``frame:``, default ``map``),
yaw in radians in (-pi, pi], counter-clockwise from the x axis; its
quaternion is the rotation about z: (x, y, z, w) = (0, 0, sin(yaw/2),
cos(yaw/2)).

Which way the robot faces:

- at a site with a ``heading``: that heading;
- at a site without one: the direction it arrives from, i.e. the direction
  of the last segment of its leg that has a length (a site at the same place
  as the one before keeps the robot's yaw: it does not move);
- at the start: the scenario's start heading, else the direction of the
  first segment of the plan that has a length, else 0;
- along a leg: every point but the last faces along the segment leaving it
  (towards the next point that is not at the same place); the last point is
  the visit's pose.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = [
    "Pose",
    "Visit",
    "arrival_yaw",
    "leg_poses",
    "normalize_angle",
    "plan_poses",
    "quaternion_from_yaw",
    "yaw_from_quaternion",
]

# Segments shorter than this (metres) have no direction.
_MIN_SEGMENT = 1e-9


def normalize_angle(a: float) -> float:
    """``a`` in (-pi, pi]."""
    a = math.remainder(float(a), math.tau)
    return math.pi if a == -math.pi else a


def quaternion_from_yaw(yaw: float) -> tuple[float, float, float, float]:
    """(x, y, z, w) of the rotation by ``yaw`` about z."""
    return (0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))


def yaw_from_quaternion(x: float, y: float, z: float, w: float) -> float:
    """The rotation about z of a quaternion (x, y, z, w), in (-pi, pi]."""
    return normalize_angle(math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)))


@dataclass(frozen=True)
class Pose:
    """A planar pose: ``x``, ``y`` in metres, ``yaw`` in radians."""

    x: float
    y: float
    yaw: float

    @property
    def quaternion(self) -> tuple[float, float, float, float]:
        """(x, y, z, w), as geometry_msgs/Quaternion orders it."""
        return quaternion_from_yaw(self.yaw)

    def to_dict(self) -> dict[str, Any]:
        """``{"x", "y", "yaw", "orientation": {"x", "y", "z", "w"}}``."""
        qx, qy, qz, qw = self.quaternion
        return {
            "x": self.x,
            "y": self.y,
            "yaw": self.yaw,
            "orientation": {"x": qx, "y": qy, "z": qz, "w": qw},
        }


@dataclass(frozen=True)
class Visit:
    """One stop of a plan: the ``order``-th visit (1-based) is to ``site``,
    reached by leg ``order - 1`` at cost ``cost``, with the robot at
    ``pose``. ``facing`` says where its yaw comes from: ``"heading"`` (the
    site's) or ``"arrival"`` (the direction of arrival). ``dwell`` (seconds)
    and ``action`` (or None) are the site's, from the scenario."""

    order: int
    site: str
    pose: Pose
    facing: str
    cost: float
    dwell: float = 0.0
    action: str | None = None

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"order": self.order, "site": self.site}
        d.update(self.pose.to_dict())
        d["facing"] = self.facing
        d["cost"] = self.cost
        d["dwell"] = self.dwell
        d["action"] = self.action
        return d


def _directions(path: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per segment: its yaw and whether it has a length."""
    d = np.diff(path, axis=0)
    return np.arctan2(d[:, 1], d[:, 0]), np.hypot(d[:, 0], d[:, 1]) > _MIN_SEGMENT


def arrival_yaw(path: Any, fallback: float) -> float:
    """The direction of the last segment of ``path`` (P, 2) that has a
    length, else ``fallback``."""
    p = np.asarray(path, dtype=float).reshape(-1, 2)
    if len(p) < 2:
        return normalize_angle(fallback)
    yaw, moving = _directions(p)
    idx = np.flatnonzero(moving)
    return normalize_angle(float(yaw[idx[-1]]) if idx.size else fallback)


def leg_poses(path: Any, end_yaw: float) -> np.ndarray:
    """(P, 3) poses x, y, yaw along ``path`` (P, 2): each point faces the
    next point at another place; the last point (and any at the same place
    as it) has ``end_yaw``."""
    p = np.asarray(path, dtype=float).reshape(-1, 2)
    out = np.empty((len(p), 3))
    out[:, :2] = p
    if len(p) == 0:
        return out
    out[:, 2] = normalize_angle(end_yaw)
    if len(p) > 1:
        yaw, moving = _directions(p)
        segments = np.flatnonzero(moving)
        # Point k faces along the first segment with a length at or after k.
        first = np.searchsorted(segments, np.arange(len(p) - 1))
        ks = np.flatnonzero(first < segments.size)
        out[ks, 2] = _normalized(yaw[segments[first[ks]]])
    return out


def _normalized(yaw: np.ndarray) -> np.ndarray:
    """arctan2's [-pi, pi] as (-pi, pi]."""
    return np.where(yaw <= -math.pi, math.pi, yaw)


def plan_poses(
    start: Sequence[float],
    start_heading: float | None,
    sites: Sequence[Any],
    plan: Sequence[str],
    legs: Sequence[Any],
    leg_costs: Sequence[float],
) -> tuple[Pose, list[Visit], list[np.ndarray]]:
    """The start pose, one :class:`Visit` per plan entry and the (P, 3) poses
    of every leg. ``sites`` are the scenario's :class:`~missionplan.scenario.Site`
    objects (name, x, y, heading, dwell, action); ``legs[i]`` is the path of
    the leg to ``plan[i]``."""
    by_name = {s.name: s for s in sites}
    if start_heading is not None:
        yaw = normalize_angle(start_heading)
    else:
        yaw = 0.0
        for leg in legs:
            p = np.asarray(leg, dtype=float).reshape(-1, 2)
            if len(p) > 1:
                seg_yaw, moving = _directions(p)
                idx = np.flatnonzero(moving)
                if idx.size:
                    yaw = normalize_angle(float(seg_yaw[idx[0]]))
                    break
    start_pose = Pose(float(start[0]), float(start[1]), yaw)
    visits: list[Visit] = []
    poses: list[np.ndarray] = []
    for i, (name, leg) in enumerate(zip(plan, legs, strict=True)):
        site = by_name[name]
        if site.heading is not None:
            yaw, facing = normalize_angle(site.heading), "heading"
        else:
            yaw, facing = arrival_yaw(leg, yaw), "arrival"
        pose = Pose(float(site.x), float(site.y), yaw)
        visits.append(
            Visit(i + 1, name, pose, facing, float(leg_costs[i]), float(site.dwell), site.action)
        )
        poses.append(leg_poses(leg, yaw))
    return start_pose, visits, poses
