"""ROS 2 bags (MCAP) of a plan and of a simulated run, read back with
rosbags: topics, types, counts and values; the missing-extra message; no
partial bag after a failure."""

from __future__ import annotations

import math
import sys

import numpy as np
import pytest
from export_support import ROOMS, rooms_planned
from prop_support import EXAMPLES

from missionplan.errors import InputError

pytest.importorskip("rosbags")

from missionplan.export import rosbag
from missionplan.export.rosbag import read_bag, scenario_grid

PLAN_TOPICS = {
    "/map": "nav_msgs/msg/OccupancyGrid",
    "/plan": "nav_msgs/msg/Path",
    "/sites": "geometry_msgs/msg/PoseArray",
    "/markers": "visualization_msgs/msg/MarkerArray",
}


@pytest.fixture(scope="module")
def planned():
    return rooms_planned()


def _types(bag):
    return {topic: {t for _, t, _ in msgs} for topic, msgs in bag.items()}


@pytest.mark.parametrize("name", ["plan.mcap", "plan_bag"])
def test_plan_bag_reads_back(planned, tmp_path, name):
    path = tmp_path / name
    planned.write_bag(path)
    assert path.is_file() if name.endswith(".mcap") else (path / "metadata.yaml").is_file()
    bag = read_bag(path)
    assert _types(bag) == {k: {v} for k, v in PLAN_TOPICS.items()}
    assert all(len(msgs) == 1 for msgs in bag.values())

    ((_, _, grid),) = bag["/map"]
    cells, res, origin = scenario_grid(planned.scenario)
    assert (grid.info.width, grid.info.height) == (cells.shape[1], cells.shape[0])
    assert math.isclose(grid.info.resolution, res, rel_tol=1e-6)
    assert (grid.info.origin.position.x, grid.info.origin.position.y) == origin
    assert np.array_equal(np.asarray(grid.data).reshape(cells.shape), cells)

    # The wall box 5.8..6.2 x 0..6.8 is occupied, the room beside it free.
    def cell(x, y):
        return cells[int((y - origin[1]) / res), int((x - origin[0]) / res)]

    assert cell(6.0, 3.0) == 100 and cell(3.0, 3.0) == 0

    ((_, _, path_msg),) = bag["/plan"]
    assert path_msg.header.frame_id == "map"
    xy = np.array([[p.pose.position.x, p.pose.position.y] for p in path_msg.poses])
    want = np.concatenate([planned.legs[0]] + [leg[1:] for leg in planned.legs[1:]])
    assert np.allclose(xy, want)
    last = path_msg.poses[-1].pose.orientation
    yaw = math.atan2(2 * last.w * last.z, 1 - 2 * last.z**2)
    assert math.isclose(yaw, planned.visits[-1].pose.yaw, abs_tol=1e-9)

    ((_, _, sites),) = bag["/sites"]
    assert [(p.position.x, p.position.y) for p in sites.poses] == [
        s.point for s in planned.scenario.sites
    ]
    ((_, _, markers),) = bag["/markers"]
    by_ns: dict[str, list] = {}
    for m in markers.markers:
        by_ns.setdefault(m.ns, []).append(m)
    assert [m.text for m in by_ns["site_labels"]] == ["A", "B", "C (photograph)", "L (avoid)"]
    (avoided,) = by_ns["avoided"]
    (disc,) = by_ns["keepout"]
    assert (disc.pose.position.x, disc.pose.position.y, disc.scale.x) == (3.0, 3.0, 1.6)
    assert avoided.text == "L" and disc.type == 3  # a cylinder


def test_keepout_mask_gets_its_own_topic(tmp_path, monkeypatch):
    from missionplan.planning import ScenarioPlanner
    from missionplan.scenario import load_scenario

    monkeypatch.setenv("MISSIONPLAN_CACHE_DIR", str(tmp_path / "cache"))
    sc = load_scenario(EXAMPLES / "depot.mission")
    planned = ScenarioPlanner(sc).plan(seed=1)
    path = tmp_path / "depot.mcap"
    planned.write_bag(path)
    bag = read_bag(path)
    ((_, _, mask),) = bag["/keepout_filter_mask"]
    ((_, _, grid),) = bag["/map"]
    assert (mask.info.width, mask.info.height) == sc.keepout.cells.shape[::-1]
    assert np.array_equal(np.asarray(grid.data).reshape(sc.map.cells.shape), sc.map.cells)


def test_cli_rosbag2(cli, tmp_path, monkeypatch):
    monkeypatch.setenv("MISSIONPLAN_CACHE_DIR", str(tmp_path / "cache"))
    scenario = tmp_path / "rooms.mission"
    scenario.write_text(ROOMS)
    status, _, err = cli("export", scenario, "-f", "rosbag2", "-o", tmp_path / "r.mcap")
    assert status == 0, err
    assert set(read_bag(tmp_path / "r.mcap")) == set(PLAN_TOPICS)


def test_missing_rosbags_says_how_to_install(cli, tmp_path, monkeypatch):
    monkeypatch.setenv("MISSIONPLAN_CACHE_DIR", str(tmp_path / "cache"))
    scenario = tmp_path / "rooms.mission"
    scenario.write_text(ROOMS)
    for mod in [m for m in sys.modules if m == "rosbags" or m.startswith("rosbags.")]:
        monkeypatch.delitem(sys.modules, mod)
    monkeypatch.setitem(sys.modules, "rosbags", None)  # import rosbags -> ImportError
    status, _, err = cli("export", scenario, "-f", "rosbag2", "-o", tmp_path / "r.mcap")
    assert status == 2 and "pip install 'missionplan[ros]'" in err and "Traceback" not in err
    assert list(tmp_path.glob("r.mcap*")) == []


@pytest.mark.parametrize("name", ["plan.mcap", "plan_bag"])
def test_failed_bag_leaves_nothing(planned, tmp_path, monkeypatch, name):
    path = tmp_path / name
    if name.endswith(".mcap"):
        path.write_bytes(b"old")
    calls = []

    def failing(self, topic, *args, **kwargs):
        calls.append(topic)
        if len(calls) == 3:
            raise OSError(28, "No space left on device")
        return original(self, topic, *args, **kwargs)

    original = rosbag._Bag.write
    monkeypatch.setattr(rosbag._Bag, "write", failing)
    with pytest.raises(OSError):
        planned.write_bag(path)
    left = sorted(p.name for p in tmp_path.iterdir())
    assert left == (["plan.mcap"] if name.endswith(".mcap") else [])
    if name.endswith(".mcap"):
        assert path.read_bytes() == b"old"


def test_bag_folder_is_never_overwritten(planned, tmp_path):
    (tmp_path / "b").mkdir()
    with pytest.raises(InputError, match="it is a folder"):
        planned.write_bag(tmp_path / "b")


def test_grid_of_inline_obstacles_draws_polygons():
    from missionplan.scenario import parse_scenario

    sc = parse_scenario(
        "bounds: 0 0 10 10\npolygon: 2 2, 8 2, 5 8\nrobot radius: 0.2\nstart: 1 1\n"
        "site A: 9 9\nmission: A\n",
        "tri.mission",
    )
    cells, res, origin = scenario_grid(sc)
    assert res == 0.05 and origin == (0.0, 0.0) and cells.shape == (200, 200)
    assert cells[int(4 / res), int(5 / res)] == 100  # inside the triangle
    assert cells[int(7 / res), int(3 / res)] == 0  # beside it
    area = (cells == 100).sum() * res * res
    assert area == pytest.approx(0.5 * 6 * 6, rel=0.02)


# -- simulated runs --------------------------------------------------------------------


def _run(tmp_path, **config):
    from sim_worlds import two_rooms

    from missionplan.planning import RoadmapCache
    from missionplan.sim import SimConfig, simulate

    return simulate(two_rooms(), SimConfig(**config), cache=RoadmapCache(tmp_path / "c"))


def test_run_bag_holds_the_robot_agents_and_visits(tmp_path):
    result = _run(tmp_path, people=2, robots=1, seed=3)
    path = tmp_path / "run.mcap"
    rosbag.write_run_bag(result, path)
    bag = read_bag(path)
    steps = len(result.trajectory)
    assert {k: len(v) for k, v in bag.items() if k not in PLAN_TOPICS} == {
        "/robot_pose": steps,
        "/tf": steps,
        "/agents": steps,
        "/visits": len(result.metrics.visits),
        "/trajectory": 1,
    }
    assert set(PLAN_TOPICS) <= set(bag)
    t_ns = [t for t, _, _ in bag["/robot_pose"]]
    assert t_ns == [round(t * 1e9) for t in result.trajectory[:, 0]]
    xyt = np.array(
        [
            [
                m.pose.position.x,
                m.pose.position.y,
                2 * math.atan2(m.pose.orientation.z, m.pose.orientation.w),
            ]
            for _, _, m in bag["/robot_pose"]
        ]
    )
    assert np.allclose(xyt[:, :2], result.trajectory[:, 1:3])
    assert np.allclose(np.cos(xyt[:, 2] - result.trajectory[:, 3]), 1.0)
    (_, _, tf0), *_ = bag["/tf"]
    assert tf0.transforms[0].child_frame_id == "base_link"
    assert tf0.transforms[0].header.frame_id == "map"
    k = steps // 2
    _, _, agents = bag["/agents"][k]
    assert [m.text for m in agents.markers] == result.agent_labels
    assert [m.ns for m in agents.markers] == ["people", "people", "robots"]
    got = np.array([[m.pose.position.x, m.pose.position.y] for m in agents.markers])
    assert np.allclose(got, result.agents[k])
    texts = [m.text for _, _, ma in bag["/visits"] for m in ma.markers if m.type == 9]
    assert texts == [f"{i + 1}. {n} at {t:.1f} s" for i, (n, t) in enumerate(result.metrics.visits)]
    visit_ns = [t for t, _, _ in bag["/visits"]]
    assert visit_ns == [round(t * 1e9) for _, t in result.metrics.visits]
    ((_, _, traj),) = bag["/trajectory"]
    assert len(traj.poses) == steps


def test_run_bag_has_a_plan_per_replan(tmp_path):
    result = _run(tmp_path, block_timeout=2.0, unavailable={"A": 3.0})
    assert len(result.guides) == 2  # the first plan, then the replan around A
    path = tmp_path / "run_bag"
    rosbag.write_run_bag(result, path)
    plans = read_bag(path)["/plan"]
    assert [t for t, _, _ in plans] == [round(t * 1e9) for t, _ in result.guides]
    for (_, _, msg), (_, legs) in zip(plans, result.guides, strict=True):
        end = legs[-1].path[-1]
        assert (msg.poses[-1].pose.position.x, msg.poses[-1].pose.position.y) == tuple(end)


def test_simulate_bag_flag(cli, tmp_path, monkeypatch):
    from sim_worlds import TWO_ROOMS

    monkeypatch.setenv("MISSIONPLAN_CACHE_DIR", str(tmp_path / "cache"))
    scenario = tmp_path / "two.mission"
    scenario.write_text(TWO_ROOMS)
    status, out, err = cli("simulate", scenario, "--people", "1", "--bag", tmp_path / "run.mcap")
    assert status == 0, err
    assert f"Bag: {tmp_path / 'run.mcap'}" in out
    assert len(read_bag(tmp_path / "run.mcap")["/robot_pose"]) > 10
    status, _, err = cli("simulate", scenario, "--bag", tmp_path / "no" / "run.mcap")
    assert status == 2 and "--bag: cannot write" in err
    for mod in [m for m in sys.modules if m == "rosbags" or m.startswith("rosbags.")]:
        monkeypatch.delitem(sys.modules, mod)
    monkeypatch.setitem(sys.modules, "rosbags", None)
    status, _, err = cli("simulate", scenario, "--bag", tmp_path / "again.mcap")
    assert status == 2 and "--bag: " in err and "pip install 'missionplan[ros]'" in err
