"""Send a plan exported by missionplan to a robot running Nav2.

    missionplan export examples/depot.mission --format nav2 -o depot_plan.yaml
    python examples/nav2_follow_plan.py depot_plan.yaml

The file is a FollowWaypoints goal (a list of geometry_msgs/PoseStamped, one
per visit, in the map frame). This script loads it, waits until Nav2 is
active and sends the poses with nav2_simple_commander's
BasicNavigator.followWaypoints, printing which waypoint the robot is on.

It needs a ROS 2 installation (Humble or later) with Nav2, sourced in the
shell (`source /opt/ros/jazzy/setup.bash`): rclpy, geometry_msgs and
nav2_simple_commander come from there, not from pip. Without it, the script
says so and exits with status 2.

The same file works without this script:

    ros2 action send_goal /follow_waypoints nav2_msgs/action/FollowWaypoints "$(cat depot_plan.yaml)"

Dwell times and site actions are not part of the FollowWaypoints goal (Nav2
waits the same time at every waypoint with its `wait_at_waypoint` plugin);
they are in `missionplan plan --json` and in the VDA 5050 export.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

import yaml


def load_goal(path: str) -> list[dict[str, Any]]:
    """The goal's poses as plain dicts: ``frame_id``, ``x``, ``y``, ``z`` and
    the quaternion ``qx``, ``qy``, ``qz``, ``qw``."""
    with open(path, encoding="utf-8") as f:
        doc = yaml.safe_load(f)
    if not isinstance(doc, dict) or not isinstance(doc.get("poses"), list) or not doc["poses"]:
        raise ValueError(f"{path}: expected a FollowWaypoints goal with a non-empty 'poses' list")
    out = []
    for i, p in enumerate(doc["poses"]):
        try:
            pos, q = p["pose"]["position"], p["pose"]["orientation"]
            out.append({
                "frame_id": p["header"]["frame_id"],
                "x": float(pos["x"]), "y": float(pos["y"]), "z": float(pos.get("z", 0.0)),
                "qx": float(q["x"]), "qy": float(q["y"]), "qz": float(q["z"]), "qw": float(q["w"]),
            })  # fmt: skip
        except (KeyError, TypeError, ValueError) as e:
            raise ValueError(f"{path}: poses[{i}]: not a PoseStamped ({e})") from None
    return out


def to_pose_stamped(poses: list[dict[str, Any]], navigator: Any) -> list[Any]:
    from geometry_msgs.msg import PoseStamped

    now = navigator.get_clock().now().to_msg()
    msgs = []
    for p in poses:
        m = PoseStamped()
        m.header.frame_id = p["frame_id"]
        m.header.stamp = now
        m.pose.position.x, m.pose.position.y, m.pose.position.z = p["x"], p["y"], p["z"]
        o = m.pose.orientation
        o.x, o.y, o.z, o.w = p["qx"], p["qy"], p["qz"], p["qw"]
        msgs.append(m)
    return msgs


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("plan", help="the FollowWaypoints goal written by missionplan export")
    args = parser.parse_args(argv)
    try:
        poses = load_goal(args.plan)
    except (OSError, ValueError, yaml.YAMLError) as e:
        print(f"nav2_follow_plan: error: {e}", file=sys.stderr)
        return 2
    try:
        import rclpy
        from nav2_simple_commander.robot_navigator import BasicNavigator, TaskResult
    except ImportError:
        print("nav2_follow_plan: error: needs ROS 2 with Nav2 (rclpy, nav2_simple_commander): "
              "source your ROS 2 installation, e.g. source /opt/ros/jazzy/setup.bash",
              file=sys.stderr)  # fmt: skip
        return 2
    rclpy.init()
    navigator = BasicNavigator()
    navigator.waitUntilNav2Active()
    navigator.followWaypoints(to_pose_stamped(poses, navigator))
    last = -1
    while not navigator.isTaskComplete():
        feedback = navigator.getFeedback()
        if feedback is not None and feedback.current_waypoint != last:
            last = feedback.current_waypoint
            print(f"driving to waypoint {last + 1} of {len(poses)}")
    result = navigator.getResult()
    print({TaskResult.SUCCEEDED: "plan done", TaskResult.CANCELED: "plan canceled",
           TaskResult.FAILED: "plan failed"}.get(result, f"plan ended: {result}"))  # fmt: skip
    rclpy.shutdown()
    return 0 if result == TaskResult.SUCCEEDED else 1


if __name__ == "__main__":
    sys.exit(main())
