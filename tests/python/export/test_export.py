"""`missionplan export --format F` and the Python exports: Nav2 goal and RViz
panel waypoints, VDA 5050 orders (validated against the published schemas),
Route Server graphs (read with the same code as navigation2's own graphs),
and the errors: unknown format, unwritable output, no map name, no partial
file left behind."""

from __future__ import annotations

import copy
import json
import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from export_support import ROOMS, rooms_planned, schemas_dir
from prop_support import EXAMPLES

from missionplan.errors import InputError
from missionplan.export import export_text
from missionplan.export.geojson import read_route_graph
from missionplan.export.nav2 import goal_poses, read_rviz_waypoints
from missionplan.poses import Pose

SCHEMAS = schemas_dir()
needs_schemas = pytest.mark.skipif(
    SCHEMAS is None, reason="shared schemas not found (set MISSIONPLAN_SCHEMAS)"
)


@pytest.fixture(scope="module")
def planned():
    return rooms_planned()


@pytest.fixture
def rooms_file(tmp_path, monkeypatch):
    monkeypatch.setenv("MISSIONPLAN_CACHE_DIR", str(tmp_path / "cache"))
    path = tmp_path / "rooms.mission"
    path.write_text(ROOMS)
    return path


# -- Nav2 ------------------------------------------------------------------------------


def _message_fields(typename: str) -> dict:
    """The field tree of a ROS 2 message (from rosbags' Jazzy definitions)."""
    pytest.importorskip("rosbags")
    from rosbags.typesys import Stores, get_typestore

    ts = get_typestore(Stores.ROS2_JAZZY)

    def tree(t):
        return {n: (tree(spec) if kind == 2 else None) for n, (kind, spec) in ts.fielddefs[t][1]}

    return tree(typename)


def _shape(d):
    return {k: (_shape(v) if isinstance(v, dict) else None) for k, v in d.items()}


def test_nav2_goal_is_a_list_of_pose_stamped(planned):
    goal = yaml.safe_load(planned.export("nav2"))
    assert goal == planned.to_nav2() and list(goal) == ["poses"]
    pose_stamped = _message_fields("geometry_msgs/msg/PoseStamped")
    for p, v in zip(goal["poses"], planned.visits, strict=True):
        assert _shape(p) == pose_stamped  # exactly the message's fields, nothing else
        assert p["header"]["frame_id"] == "map"
        assert (p["pose"]["position"]["x"], p["pose"]["position"]["y"]) == (v.pose.x, v.pose.y)
    frames_poses = goal_poses(goal)
    assert [f for f, _ in frames_poses] == ["map"] * 3
    for (_, pose), v in zip(frames_poses, planned.visits, strict=True):
        assert math.isclose(pose.yaw, v.pose.yaw, abs_tol=1e-12)


def test_nav2_goal_header_comments_name_the_sites(planned):
    text = planned.export("nav2")
    assert "poses[2]: site C (dwell 2.5 s, action photograph)" in text
    assert "nav2_msgs/action/FollowWaypoints" in text


def test_rviz_waypoints_round_trip(planned, tmp_path):
    path = tmp_path / "waypoints.yaml"
    planned.export("nav2", path, layout="rviz")
    back = read_rviz_waypoints(path)
    assert [(p.x, p.y) for p in back] == [(v.pose.x, v.pose.y) for v in planned.visits]
    assert np.allclose([p.yaw for p in back], [v.pose.yaw for v in planned.visits])
    # w first: B faces +y, so w = z = sqrt(1/2) and x = y = 0.
    wp1 = yaml.safe_load(path.read_text())["waypoints"]["waypoint1"]
    assert wp1["orientation"] == pytest.approx([0.5**0.5, 0, 0, 0.5**0.5])


@needs_schemas
def test_rviz_example_file_reads_and_writes_back_the_same():
    from missionplan.export.nav2 import poses_to_rviz

    example = SCHEMAS / "nav2" / "rviz_panel_waypoints_example.yaml"
    poses = read_rviz_waypoints(example)
    assert len(poses) == 3
    assert poses[0] == Pose(1.5, 12.25, 0.0)
    assert math.isclose(poses[1].yaw, math.pi / 2)
    original = yaml.safe_load(example.read_text())
    written = {"waypoints": poses_to_rviz(poses)}
    assert list(written["waypoints"]) == list(original["waypoints"])
    for key, w in original["waypoints"].items():
        assert written["waypoints"][key]["pose"] == pytest.approx(w["pose"])
        assert written["waypoints"][key]["orientation"] == pytest.approx(w["orientation"])


def test_rviz_reader_names_the_bad_waypoint(tmp_path):
    path = tmp_path / "wp.yaml"
    path.write_text("waypoints:\n  waypoint0:\n    pose: [1, 2, 0]\n    orientation: [1, 0, 0]\n")
    with pytest.raises(InputError, match=r"wp.yaml: waypoints.waypoint0: expected pose"):
        read_rviz_waypoints(path)


def test_rviz_layout_refuses_another_frame():
    pm = rooms_planned(ROOMS.replace("map name: floor_2\n", "map name: floor_2\nframe: odom\n"))
    with pytest.raises(InputError, match="always in frame 'map'"):
        pm.export("nav2", layout="rviz")
    assert pm.to_nav2()["poses"][0]["header"]["frame_id"] == "odom"


# -- VDA 5050 --------------------------------------------------------------------------


def _strict(schema):
    """The schema with ``additionalProperties: false`` on every object that
    lists its properties: the published files allow any extra key, so this
    also catches a key of the wrong version (startNodeId in 3.0.0)."""
    schema = copy.deepcopy(schema)

    def walk(node):
        if isinstance(node, dict):
            if "properties" in node and node.get("type") == "object":
                node.setdefault("additionalProperties", False)
            for v in node.values():
                walk(v)
        elif isinstance(node, list):
            for v in node:
                walk(v)

    walk(schema)
    return schema


def _validator(version, strict=False):
    jsonschema = pytest.importorskip("jsonschema")
    schema = json.loads((SCHEMAS / "vda5050" / version / "order.schema").read_text())
    return jsonschema.Draft202012Validator(_strict(schema) if strict else schema)


@needs_schemas
@pytest.mark.parametrize("version", ["2.1.0", "3.0.0"])
def test_vda5050_order_is_valid(planned, version):
    order = planned.to_vda5050(version, timestamp="2026-01-31T08:00:00Z")
    for strict in (False, True):
        errors = list(_validator(version, strict).iter_errors(order))
        assert not errors, [e.message for e in errors]
    assert order["version"] == version and order["timestamp"] == "2026-01-31T08:00:00.000Z"
    nodes, edges = order["nodes"], order["edges"]
    assert [n["sequenceId"] for n in nodes] == list(range(0, 2 * len(nodes), 2))
    assert [e["sequenceId"] for e in edges] == list(range(1, 2 * len(nodes) - 1, 2))
    assert all(n["released"] for n in nodes) and all(e["released"] for e in edges)
    assert {n["nodePosition"]["mapId"] for n in nodes} == {"floor_2"}
    # The sites, in plan order, among the path points.
    sites = [n for n in nodes if n["nodeId"] in ("A", "B", "C")]
    assert [n["nodeId"] for n in sites] == planned.plan
    for n, v in zip(sites, planned.visits, strict=True):
        pos = n["nodePosition"]
        assert (pos["x"], pos["y"], pos["theta"]) == (v.pose.x, v.pose.y, v.pose.yaw)
    assert sites[0]["actions"] == []
    (wait,) = sites[1]["actions"]
    assert wait["actionType"] == "wait" and wait["blockingType"] == "HARD"
    assert wait["actionParameters"] == [{"key": "duration", "value": 4.0}]
    assert [a["actionType"] for a in sites[2]["actions"]] == ["photograph", "wait"]
    # Edges join consecutive nodes; their lengths add up to the plan's cost.
    if version == "2.1.0":
        for e, a, b in zip(edges, nodes[:-1], nodes[1:], strict=True):
            assert (e["startNodeId"], e["endNodeId"]) == (a["nodeId"], b["nodeId"])
    else:
        assert all("startNodeId" not in e for e in edges)
    assert sum(e["length"] for e in edges) == pytest.approx(planned.cost)


@needs_schemas
def test_vda5050_schema_catches_a_broken_order(planned):
    """The validation is not vacuous: a missing field and a theta out of
    range are rejected by the published schema."""
    order = planned.to_vda5050("2.1.0")
    bad = copy.deepcopy(order)
    del bad["nodes"][1]["sequenceId"]
    bad["nodes"][2]["nodePosition"]["theta"] = 4.0
    messages = [e.message for e in _validator("2.1.0").iter_errors(bad)]
    assert any("sequenceId" in m for m in messages) and any("4.0" in m for m in messages)


def test_vda5050_same_plan_same_order(planned):
    a = planned.to_vda5050(timestamp="2026-01-31T08:00:00Z")
    b = rooms_planned().to_vda5050(timestamp="2026-01-31T08:00:00Z")
    assert a == b and a["orderId"].startswith("rooms-")


def test_vda5050_needs_a_map_name():
    pm = rooms_planned(ROOMS.replace("map name: floor_2\n", ""))
    with pytest.raises(
        InputError, match=r"rooms.mission: map name: a VDA 5050 order needs a mapId"
    ):
        pm.to_vda5050()


# -- Route Server graphs ---------------------------------------------------------------


@needs_schemas
@pytest.mark.parametrize(
    "name, nodes, edges",
    [
        ("route_sample_graph.geojson", 9, 24),
        ("route_turtlebot3_graph.geojson", 20, 65),
    ],
)
def test_reads_navigation2_graphs(name, nodes, edges):
    g = read_route_graph(SCHEMAS / "nav2" / name)
    assert (len(g.nodes), len(g.edges)) == (nodes, edges)
    for s, e, *_ in g.edges.values():
        assert s in g.nodes and e in g.nodes


@needs_schemas
def test_sample_graph_metadata_and_operations():
    g = read_route_graph(SCHEMAS / "nav2" / "route_sample_graph.geojson")
    assert (
        g.nodes[0][2] == "map" and g.nodes[0][3]["region"]["properties"]["number_of_lights"] == 10
    )
    start, end, cost, meta, ops = g.edges[9]
    assert (start, end, cost, meta["speed_limit"]) == (0, 1, 10.0, 0.85)
    assert ops["open_door"]["trigger"] == "ON_ENTER"


def _structure(doc):
    """Top-level keys, and per geometry type the property keys every such
    feature has."""
    kinds: dict[str, set] = {}
    for f in doc["features"]:
        keys = set(f["properties"])
        t = f["geometry"]["type"]
        kinds[t] = keys if t not in kinds else kinds[t] & keys
    return set(doc) - {"date_generated"}, kinds


@needs_schemas
def test_exported_graph_has_the_structure_of_navigation2s(planned, tmp_path):
    path = tmp_path / "graph.geojson"
    planned.export("geojson", path)
    ours = json.loads(path.read_text())
    theirs = json.loads((SCHEMAS / "nav2" / "route_sample_graph.geojson").read_text())
    top, kinds = _structure(ours)
    their_top, their_kinds = _structure(theirs)
    assert top == their_top and ours["crs"] == theirs["crs"]
    assert kinds["Point"] >= their_kinds["Point"] == {"id", "frame"}
    assert kinds["MultiLineString"] >= their_kinds["MultiLineString"]
    assert {"id", "startid", "endid", "cost"} <= kinds["MultiLineString"]
    # Nothing the loader takes for an edge besides the edges: the route is skipped.
    assert set(kinds) == {"Point", "MultiLineString", "GeometryCollection"}
    g = read_route_graph(path)
    rm = planned.roadmap
    assert len(g.nodes) == rm.num_vertices
    assert len(g.edges) % 2 == 0 and 0 < len(g.edges) <= 2 * rm.num_edges
    ids = list(g.nodes) + list(g.edges)
    assert len(set(ids)) == len(ids)  # node and edge ids are distinct
    assert g.route()[0] == (1.0, 1.0) and g.route()[-1] == (10.0, 6.0)


def test_graph_leaves_out_edges_into_the_avoided_disc(planned, tmp_path):
    path = tmp_path / "graph.geojson"
    planned.export("geojson", path)
    g = read_route_graph(path)
    lx, ly, r = 3.0, 3.0, 0.8  # site L, avoided, keepout radius 0.8
    for s, e, cost, *_ in g.edges.values():
        a, b = np.array(g.nodes[s][:2]), np.array(g.nodes[e][:2])
        d = b - a
        u = np.clip(np.dot([lx, ly] - a, d) / max(np.dot(d, d), 1e-18), 0, 1)
        assert np.hypot(*(a + u * d - [lx, ly])) >= r - 1e-3  # coordinates to 0.1 mm
        assert cost == pytest.approx(np.hypot(*d), abs=1e-3)
    # Both directions of every roadmap edge that is left.
    pairs = {(s, e) for s, e, *_ in g.edges.values()}
    assert all((e, s) in pairs for s, e in pairs)
    names = {m.get("name") for *_, m in g.nodes.values()}
    assert {"start", "A", "B", "C", "L"} <= names


def test_graph_reader_names_a_bad_edge(tmp_path):
    doc = {
        "type": "FeatureCollection",
        "features": [
            {
                "type": "Feature",
                "properties": {"id": 0},
                "geometry": {"type": "Point", "coordinates": [0, 0]},
            },
            {
                "type": "Feature",
                "properties": {"id": 1, "startid": 0, "endid": 7},
                "geometry": {"type": "LineString", "coordinates": [[0, 0], [1, 1]]},
            },
        ],
    }
    path = tmp_path / "g.geojson"
    path.write_text(json.dumps(doc))
    with pytest.raises(
        InputError, match=r"g.geojson: features\[1\].properties.endid: no node has id 7"
    ):
        read_route_graph(path)


# -- the command line ------------------------------------------------------------------


def test_default_format_is_the_problem_file(cli, rooms_file, tmp_path):
    status, out, _ = cli("export", rooms_file)
    assert status == 0 and json.loads(out)["schema"] == "missionplan.problem/1"
    status, _, _ = cli("export", rooms_file, "--format", "problem", "-o", tmp_path / "p.json")
    assert status == 0 and json.loads((tmp_path / "p.json").read_text()) == json.loads(out)


@pytest.mark.parametrize("fmt", ["nav2", "vda5050", "geojson"])
def test_cli_matches_python(cli, rooms_file, tmp_path, fmt, planned):
    out = tmp_path / f"out.{fmt}"
    extra = ["--timestamp", "2026-01-31T08:00:00Z"] if fmt == "vda5050" else []
    status, _, err = cli("export", rooms_file, "-f", fmt, "-o", out, *extra)
    assert status == 0, err
    options = {"timestamp": "2026-01-31T08:00:00Z"} if fmt == "vda5050" else {}
    want = export_text(planned, fmt, **options)
    if fmt == "nav2":  # the header names the scenario file
        want = want.replace("rooms.mission", rooms_file.name)
    assert out.read_text() == want


def test_vda_version_flag(cli, rooms_file):
    status, out, _ = cli("export", rooms_file, "-f", "vda5050", "--vda-version", "3.0.0")
    assert status == 0 and json.loads(out)["version"] == "3.0.0"


@pytest.mark.parametrize(
    "args, message",
    [
        (["-f", "kml"], "invalid choice: 'kml'"),
        (
            ["-f", "nav2", "-o", "/no/such/folder/plan.yaml"],
            "--output: cannot write /no/such/folder",
        ),
        (["-f", "rosbag2"], "--output: a rosbag2 export is binary"),
        (["-f", "vda5050", "--timestamp", "soon"], "--timestamp: expected an ISO 8601 time"),
    ],
)
def test_cli_errors_exit_2(cli, rooms_file, args, message):
    status, out, err = cli("export", rooms_file, *args)
    assert status == 2 and message in err and "Traceback" not in err and out == ""


def test_cli_no_map_name_for_vda5050(cli, tmp_path, monkeypatch):
    monkeypatch.setenv("MISSIONPLAN_CACHE_DIR", str(tmp_path / "cache"))
    path = tmp_path / "nomap.mission"
    path.write_text(ROOMS.replace("map name: floor_2\n", ""))
    status, _, err = cli("export", path, "-f", "vda5050", "-o", tmp_path / "order.json")
    assert status == 2 and f"{path}: map name: a VDA 5050 order needs a mapId" in err
    assert not (tmp_path / "order.json").exists()


def test_unwritable_output_leaves_the_old_file(cli, rooms_file, tmp_path):
    out = tmp_path / "plan.yaml"
    out.write_text("old\n")
    folder = tmp_path / "ro"
    folder.mkdir()
    status, _, err = cli("export", rooms_file, "-f", "nav2", "-o", folder)
    assert status == 2 and "it is a folder" in err
    assert out.read_text() == "old\n"


def test_failed_write_leaves_no_partial_file(planned, tmp_path, monkeypatch):
    from missionplan.export import files

    out = tmp_path / "order.json"
    out.write_text("old\n")

    def broken(self, *a, **k):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(Path, "write_text", broken)
    with pytest.raises(InputError, match="cannot write .*No space left on device"):
        files.write_text(out, "new")
    monkeypatch.undo()
    assert out.read_text() == "old\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["order.json"]


def test_export_python_errors(planned):
    with pytest.raises(InputError, match="format: unknown export format 'kml'"):
        planned.export("kml")
    with pytest.raises(InputError, match="layout: unknown nav2 layout"):
        planned.export("nav2", layout="x")
    with pytest.raises(InputError, match="colour: not an option of the geojson export"):
        planned.export("geojson", colour="red")
    with pytest.raises(InputError, match="vda_version: unknown VDA 5050 version '1.1'"):
        planned.to_vda5050("1.1")


def _example():
    import importlib.util

    path = EXAMPLES / "nav2_follow_plan.py"
    spec = importlib.util.spec_from_file_location("nav2_follow_plan", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_nav2_example_reads_the_export(planned, tmp_path, capsys):
    example = _example()
    path = tmp_path / "plan.yaml"
    planned.export("nav2", path)
    poses = example.load_goal(str(path))
    assert [(p["frame_id"], p["x"], p["y"]) for p in poses] == [
        ("map", v.pose.x, v.pose.y) for v in planned.visits
    ]
    for p, v in zip(poses, planned.visits, strict=True):
        assert (p["qx"], p["qy"], p["qz"], p["qw"]) == pytest.approx(v.pose.quaternion)
    bad = tmp_path / "bad.yaml"
    bad.write_text("waypoints: {}\n")
    assert example.main([str(bad)]) == 2
    assert "expected a FollowWaypoints goal" in capsys.readouterr().err
    try:
        import rclpy  # noqa: F401
    except ImportError:
        assert example.main([str(path)]) == 2  # no ROS 2 here: it says so
        assert "needs ROS 2 with Nav2" in capsys.readouterr().err


# -- a real map: the Nav2 depot with its keepout mask ------------------------------------


@pytest.fixture(scope="module")
def depot(tmp_path_factory):
    from missionplan.planning import RoadmapCache, ScenarioPlanner
    from missionplan.scenario import load_scenario

    cache = RoadmapCache(tmp_path_factory.mktemp("cache"))
    return ScenarioPlanner(load_scenario(EXAMPLES / "depot.mission"), cache=cache).plan()


def test_depot_graph_keeps_out_of_the_keepout_mask(depot, tmp_path):
    path = tmp_path / "depot.geojson"
    depot.export("geojson", path)
    g = read_route_graph(path)
    assert 0 < len(g.edges) < 2 * depot.roadmap.num_edges  # some edges are left out
    # Points every 2 cm along every edge, looked up in the mask itself.
    mask = depot.scenario.keepout
    ends = np.array([[g.nodes[s][:2], g.nodes[e][:2]] for s, e, *_ in g.edges.values()])
    a, b = ends[:, 0], ends[:, 1]
    n = np.maximum(2, np.ceil(np.hypot(*(b - a).T) / 0.02).astype(int))
    k = np.repeat(np.arange(len(a)), n)
    t = (np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n) + 0.5) / np.repeat(n, n)
    pts = a[k] + t[:, None] * (b[k] - a[k])
    cell = (pts - np.asarray(mask.origin)) / mask.resolution
    on_line = (np.abs(cell - np.round(cell)) < 1e-6).any(axis=1)  # a cell's border
    rows, cols = np.floor(cell[:, 1]).astype(int), np.floor(cell[:, 0]).astype(int)
    ok = (rows >= 0) & (rows < mask.shape[0]) & (cols >= 0) & (cols < mask.shape[1]) & ~on_line
    assert not mask.marked[rows[ok], cols[ok]].any()
    names = {m["name"]: nid for nid, (*_, m) in g.nodes.items() if "name" in m}
    assert g.nodes[names["QA1"]][3] == {
        "name": "QA1",
        "heading": 0.0,
        "dwell": 30.0,
        "action": "inspect",
    }


@needs_schemas
def test_depot_order_is_valid_and_names_the_map(depot):
    for version in ("2.1.0", "3.0.0"):
        order = depot.to_vda5050(version)
        assert not list(_validator(version, strict=True).iter_errors(order))
        assert {n["nodePosition"]["mapId"] for n in order["nodes"]} == {"depot"}
        qa = next(n for n in order["nodes"] if n["nodeId"] in ("QA1", "QA2"))
        assert [a["actionType"] for a in qa["actions"]] == ["inspect", "wait"]
