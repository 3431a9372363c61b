"""Nav2 exports: the visits as a FollowWaypoints goal (a list of
geometry_msgs/PoseStamped in the scenario's frame), and the waypoint file of
Nav2's RViz panel (``nav2_rviz_plugins``), with a reader for that file.

The goal file is YAML with the goal's own field names, so it is the text
``ros2 action send_goal /follow_waypoints nav2_msgs/action/FollowWaypoints``
takes, and ``examples/nav2_follow_plan.py`` turns it into the PoseStamped
list that ``nav2_simple_commander``'s ``BasicNavigator.followWaypoints``
takes.

The panel's file orders each quaternion w first (``orientation: [w, x, y,
z]``), unlike ROS messages; its loader sets ``frame_id`` to ``map``.
"""

from __future__ import annotations

import os
from typing import Any

import yaml

from ..errors import InputError
from ..poses import Pose, quaternion_from_yaw, yaw_from_quaternion

__all__ = [
    "follow_waypoints_goal",
    "goal_poses",
    "goal_yaml",
    "read_rviz_waypoints",
    "rviz_waypoints",
    "rviz_yaml",
]


def pose_stamped(pose: Pose, frame_id: str) -> dict[str, Any]:
    """A geometry_msgs/PoseStamped as a dict of its fields (stamp 0: tf2
    takes the latest transform)."""
    qx, qy, qz, qw = quaternion_from_yaw(pose.yaw)
    return {
        "header": {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": frame_id},
        "pose": {
            "position": {"x": float(pose.x), "y": float(pose.y), "z": 0.0},
            "orientation": {"x": qx, "y": qy, "z": qz, "w": qw},
        },
    }


def follow_waypoints_goal(planned: Any) -> dict[str, Any]:
    """``{"poses": [PoseStamped, ...]}``: one pose per visit, in order."""
    _require_valid(planned)
    return {"poses": [pose_stamped(v.pose, planned.frame_id) for v in planned.visits]}


def goal_yaml(planned: Any) -> str:
    """The goal as YAML, headed by comments naming each waypoint."""
    sc = planned.scenario
    source = os.path.basename(sc.path or "a scenario")
    lines = [
        (
            f"# Nav2 FollowWaypoints goal: {len(planned.visits)} waypoints in frame "
            f"'{planned.frame_id}', written by missionplan from {source}"
        ),
        '# ros2 action send_goal /follow_waypoints nav2_msgs/action/FollowWaypoints "$(cat FILE)"',
        "# or: python examples/nav2_follow_plan.py FILE",
    ]
    for v in planned.visits:
        extra = [f"dwell {v.dwell:g} s"] if v.dwell else []
        extra += [f"action {v.action}"] if v.action else []
        tail = f" ({', '.join(extra)})" if extra else ""
        lines.append(f"#   poses[{v.order - 1}]: site {v.site}{tail}")
    body = yaml.safe_dump(follow_waypoints_goal(planned), sort_keys=False, default_flow_style=None)
    return "\n".join(lines) + "\n" + body


def goal_poses(goal: dict[str, Any]) -> list[tuple[str, Pose]]:
    """(frame_id, pose) for each PoseStamped of a goal dict (as loaded
    from :func:`goal_yaml`'s text)."""
    out = []
    for i, p in enumerate(goal.get("poses") or []):
        try:
            pos, q = p["pose"]["position"], p["pose"]["orientation"]
            yaw = yaw_from_quaternion(q["x"], q["y"], q["z"], q["w"])
            out.append((p["header"]["frame_id"], Pose(float(pos["x"]), float(pos["y"]), yaw)))
        except (KeyError, TypeError) as e:
            raise InputError.of(f"poses[{i}]", f"not a PoseStamped: missing {e}") from None
    return out


def rviz_waypoints(planned: Any) -> dict[str, Any]:
    """The RViz panel's layout: ``{"waypoints": {"waypoint0": {"pose": [x, y,
    z], "orientation": [w, x, y, z]}, ...}}``."""
    _require_valid(planned)
    return {"waypoints": poses_to_rviz([v.pose for v in planned.visits])}


def poses_to_rviz(poses: list[Pose]) -> dict[str, Any]:
    out = {}
    for i, p in enumerate(poses):
        qx, qy, qz, qw = quaternion_from_yaw(p.yaw)
        out[f"waypoint{i}"] = {
            "pose": [float(p.x), float(p.y), 0.0],
            "orientation": [qw, qx, qy, qz],
        }
    return out


def rviz_yaml(planned: Any) -> str:
    if planned.frame_id != "map":
        raise InputError.of(
            "frame",
            f"the RViz panel's waypoint file is always in frame 'map'; this scenario's poses "
            f"are in '{planned.frame_id}' (use the FollowWaypoints goal instead)",
            planned.scenario.path,
        )
    return yaml.safe_dump(rviz_waypoints(planned), sort_keys=False, default_flow_style=None)


def read_rviz_waypoints(path: str | os.PathLike[str]) -> list[Pose]:
    """The poses of an RViz panel waypoint file, in order (``waypoint0``,
    ``waypoint1``, ...; frame ``map``). Raises :class:`InputError` naming
    the file and the waypoint for a malformed one."""
    where = str(path)
    try:
        with open(path, encoding="utf-8") as f:
            doc = yaml.safe_load(f)
    except yaml.YAMLError as e:
        raise InputError.of("", f"not YAML: {e}", where) from None
    wps = doc.get("waypoints") if isinstance(doc, dict) else None
    if not isinstance(wps, dict):
        raise InputError.of("waypoints", "expected a map of waypoint0, waypoint1, ...", where)
    poses = []
    for i in range(len(wps)):
        key = f"waypoint{i}"
        w = wps.get(key)
        if not isinstance(w, dict):
            raise InputError.of(
                f"waypoints.{key}", "missing (waypoints are numbered from 0)", where
            )
        pos, q = w.get("pose"), w.get("orientation")
        if not (_numbers(pos, 3) and _numbers(q, 4)):
            raise InputError.of(
                f"waypoints.{key}", "expected pose: [x, y, z] and orientation: [w, x, y, z]", where
            )
        assert pos is not None and q is not None  # checked just above
        qw, qx, qy, qz = (float(c) for c in q)
        poses.append(Pose(float(pos[0]), float(pos[1]), yaw_from_quaternion(qx, qy, qz, qw)))
    return poses


def _numbers(v: Any, n: int) -> bool:
    return (
        isinstance(v, list)
        and len(v) == n
        and all(isinstance(c, int | float) and not isinstance(c, bool) for c in v)
    )


def _require_valid(planned: Any) -> None:
    if not planned.valid:
        raise InputError.of(
            "mission",
            "no valid plan was found, so there is nothing to export",
            planned.scenario.path,
        )
