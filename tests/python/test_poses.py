"""Poses in the plan: yaw and quaternion, the direction of arrival for sites
without a heading, leg poses, the scenario's frame, map name, dwell and
action, and what `plan --json` prints of them."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest
from export_support import ROOMS, rooms_planned, rooms_scenario

from missionplan.poses import (
    Pose,
    arrival_yaw,
    leg_poses,
    normalize_angle,
    plan_poses,
    quaternion_from_yaw,
    yaw_from_quaternion,
)
from missionplan.scenario import ScenarioError, Site, parse_scenario


@pytest.mark.parametrize("yaw", [0.0, 0.3, math.pi / 2, -2.0, math.pi, 3.0])
def test_quaternion_round_trip(yaw):
    q = quaternion_from_yaw(yaw)
    assert q[0] == q[1] == 0.0
    assert math.isclose(sum(c * c for c in q), 1.0)
    assert math.isclose(yaw_from_quaternion(*q), yaw, abs_tol=1e-12)


def test_quaternion_of_a_quarter_turn():
    assert np.allclose(quaternion_from_yaw(math.pi / 2), (0, 0, math.sqrt(0.5), math.sqrt(0.5)))


def test_normalize_angle_is_in_the_half_open_interval():
    assert normalize_angle(-math.pi) == math.pi
    assert math.isclose(normalize_angle(3 * math.pi / 2), -math.pi / 2)
    assert math.isclose(normalize_angle(7.0), 7.0 - 2 * math.pi)


def test_arrival_is_the_last_segment_with_a_length():
    path = [[0, 0], [1, 0], [1, 1], [1, 1]]  # ends with a repeated point
    assert math.isclose(arrival_yaw(path, 0.0), math.pi / 2)
    assert arrival_yaw([[2, 2]], 0.7) == 0.7  # no segment: the fallback
    assert arrival_yaw([[2, 2], [2, 2]], -0.5) == -0.5


def test_leg_points_face_the_next_point_and_the_last_has_the_visit_yaw():
    p = leg_poses([[0, 0], [0, 0], [2, 0], [2, 3]], end_yaw=1.0)
    assert p[:, :2].tolist() == [[0, 0], [0, 0], [2, 0], [2, 3]]
    assert p[0, 2] == 0.0 and p[1, 2] == 0.0  # the repeated point faces on
    assert math.isclose(p[2, 2], math.pi / 2)
    assert p[3, 2] == 1.0


def test_a_site_at_the_same_place_keeps_the_robot_yaw():
    sites = [Site("A", 2, 0), Site("B", 2, 0), Site("C", 2, 2, heading=math.radians(180))]
    start, visits, poses = plan_poses(
        (0, 0),
        None,
        sites,
        ["A", "B", "C"],
        [[[0, 0], [2, 0]], [[2, 0]], [[2, 0], [2, 2]]],
        [2.0, 0.0, 2.0],
    )
    assert start == Pose(0.0, 0.0, 0.0)  # no start heading: along the first segment
    assert [v.facing for v in visits] == ["arrival", "arrival", "heading"]
    assert visits[0].pose.yaw == 0.0 and visits[1].pose.yaw == 0.0
    assert visits[2].pose.yaw == math.pi
    assert poses[2][-1, 2] == math.pi


def test_start_without_heading_faces_the_first_move():
    sites = [Site("A", 0, 3)]
    start, _, _ = plan_poses((0, 0), None, sites, ["A"], [[[0, 0], [0, 3]]], [3.0])
    assert math.isclose(start.yaw, math.pi / 2)


def test_planned_mission_poses():
    pm = rooms_planned()
    assert pm.frame_id == "map" and pm.map_name == "floor_2"
    assert pm.start_pose == Pose(1.0, 1.0, 0.0)
    a, b, c = pm.visits
    # A has no heading: the direction of its leg's last segment.
    last = pm.legs[0][-2:]
    want = math.atan2(last[1, 1] - last[0, 1], last[1, 0] - last[0, 0])
    assert (a.site, a.facing) == ("A", "arrival") and math.isclose(a.pose.yaw, want)
    assert (b.facing, b.pose.yaw, b.dwell, b.action) == ("heading", math.pi / 2, 4.0, None)
    assert (c.dwell, c.action) == (2.5, "photograph")
    assert [v.cost for v in pm.visits] == pytest.approx(list(pm.result.leg_costs))
    for leg, poses, v in zip(pm.legs, pm.leg_poses, pm.visits, strict=True):
        assert np.array_equal(poses[:, :2], leg)
        assert poses[-1, 2] == v.pose.yaw and (v.pose.x, v.pose.y) == tuple(leg[-1])


def test_plan_json_carries_poses(tmp_path, monkeypatch):
    monkeypatch.setenv("MISSIONPLAN_CACHE_DIR", str(tmp_path / "cache"))
    path = tmp_path / "rooms.mission"
    path.write_text(ROOMS.replace("map name: floor_2\n", "map name: floor_2\nframe: odom\n"))
    out = subprocess.run(
        [sys.executable, "-m", "missionplan", "plan", str(path), "--json"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    d = json.loads(out)
    assert d["frame_id"] == "odom" and d["map_name"] == "floor_2"
    assert d["start"]["yaw"] == 0.0 and d["start"]["orientation"]["w"] == 1.0
    assert [v["site"] for v in d["visits"]] == d["plan"] == ["A", "B", "C"]
    b = d["visits"][1]
    assert (b["x"], b["y"], b["facing"], b["dwell"]) == (10.0, 1.0, "heading", 4.0)
    assert b["orientation"] == pytest.approx({"x": 0, "y": 0, "z": 0.5**0.5, "w": 0.5**0.5})
    assert d["visits"][2]["action"] == "photograph"
    for leg, v in zip(d["legs"], d["visits"], strict=True):
        assert [p[:2] for p in leg["poses"]] == leg["path"]
        assert leg["poses"][-1] == [v["x"], v["y"], v["yaw"]]


def test_scenario_frame_map_name_dwell_action():
    sc = rooms_scenario()
    assert sc.frame_id == "map" and sc.map_name == "floor_2" and sc.map_id == "floor_2"
    b, c = sc.site("B"), sc.site("C")
    assert (b.dwell, b.action, c.dwell, c.action) == (4.0, None, 2.5, "photograph")
    sc = rooms_scenario(ROOMS.replace("map name: floor_2\n", "frame: base_map\n"))
    assert sc.frame_id == "base_map" and sc.map_id is None


@pytest.mark.parametrize(
    "line, message",
    [
        ("site C: 10 6 dwell -1", "dwell in seconds must be >= 0"),
        ("site C: 10 6 dwell 1 dwell 2", "duplicate 'dwell' for site C"),
        ("site C: 10 6 action", "expected an action name after 'action'"),
        ("site C: 10 6 speed 2", "unexpected 'speed' after the point of site C"),
        ("frame: /map", "frame must be one ROS frame id"),
        ("frame: my map", "frame must be one ROS frame id"),
    ],
)
def test_bad_site_options_and_frame_name_the_line(line, message):
    text = ROOMS.replace("site C: 10 6 action photograph dwell 2.5", line)
    if line.startswith("frame"):
        text = ROOMS.replace("map name: floor_2", line)
    with pytest.raises(ScenarioError, match=message) as e:
        parse_scenario(text, "rooms.mission")
    assert str(e.value).startswith("rooms.mission:")
