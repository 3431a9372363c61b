"""The HTTP API of ``missionplan serve`` (missionplan.web.app), through
Starlette's TestClient: every endpoint, bad input answered with a message
naming the field, files only from the served folder, the token."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import time
import warnings

import pytest
from prop_support import EXAMPLES

pytest.importorskip(
    "starlette", reason="the web extra is not installed: pip install 'missionplan[web]'"
)
with warnings.catch_warnings():
    # Starlette >= 1.10 wants httpx2 and only warns about httpx.
    warnings.simplefilter("ignore")
    TestClient = pytest.importorskip(
        "starlette.testclient", reason="Starlette's TestClient needs httpx2 (or httpx)"
    ).TestClient

from missionplan.planning import plan_scenario
from missionplan.web.app import MAX_BODY_BYTES, create_app

ROOM = """\
# a room with a wall in the middle and a door
bounds: 0 0 10 6
robot radius: 0.3
start: 1 1      # dock
box: 4.8 0 5.2 4
site A: 2 4
site B: 8 1 heading 180
mission:
    A
    B
[planner]
milestones: 300
"""


@pytest.fixture
def folder(tmp_path, monkeypatch):
    monkeypatch.setenv("MISSIONPLAN_CACHE_DIR", str(tmp_path / "cache"))
    root = tmp_path / "served"
    root.mkdir()
    (root / "room.mission").write_text(ROOM)
    shutil.copytree(EXAMPLES / "maps", root / "maps")
    shutil.copy(EXAMPLES / "office_mission9.mission", root / "office.mission")
    (tmp_path / "secret.txt").write_text("not yours")
    return root


@pytest.fixture
def client(folder):
    return TestClient(create_app(str(folder), "room.mission"))


def wait(client, job, timeout=120):
    t0 = time.monotonic()
    while True:
        r = client.get(f"/api/jobs/{job['id']}")
        assert r.status_code == 200
        j = r.json()
        if j["state"] != "running":
            return j
        assert time.monotonic() - t0 < timeout
        time.sleep(0.05)


def test_page_and_vendored_libraries_are_served(client):
    r = client.get("/")
    assert r.status_code == 200 and "leaflet.js" in r.text and "codemirror.js" in r.text
    for path in (
        "/static/app.js",
        "/static/vendor/leaflet/leaflet.js",
        "/static/vendor/codemirror/codemirror.js",
        "/static/vendor/leaflet/LICENSE",
    ):
        assert client.get(path).status_code == 200, path


def test_files_lists_scenarios_and_maps(client):
    f = client.get("/api/files").json()
    assert f["initial"] == "room.mission"
    assert "room.mission" in f["scenarios"] and "office.mission" in f["scenarios"]
    assert "maps/office.yaml" in f["maps"]


def test_file_gives_the_scenario_checked(client):
    v = client.get("/api/file", params={"path": "office.mission"}).json()
    assert v["errors"] == []
    sc = v["scenario"]
    assert sc["start"] == {"x": 1.5, "y": 12.25, "heading": None}
    assert {s["name"] for s in sc["sites"] if s["avoided"]} == {"L"}
    assert v["map"]["path"] == "maps/office.yaml"
    assert v["map"]["bounds"] == pytest.approx([0, 0, 40, 26])
    assert [t["index"] for t in sc["tasks"]] == [1, 2, 3]
    assert [t["words"] for t in sc["tasks"]] == [
        "at least 2 of A1, A2, A3 and (R1 or R2)",
        "C",
        "H",
    ]
    assert v["points"] == {}


def test_map_image_is_a_png_of_the_grid(client):
    r = client.get("/api/map-image", params={"path": "maps/office.yaml"})
    assert r.status_code == 200 and r.headers["content-type"] == "image/png"
    from io import BytesIO

    from PIL import Image

    img = Image.open(BytesIO(r.content))
    assert img.size == (800, 520)  # 40 m x 26 m at 0.05 m
    r = client.get("/api/map-image", params={"path": "maps/office.yaml", "kind": "x"})
    assert r.status_code == 400 and r.json()["field"] == "kind"


def test_keepout_mask_is_shown_over_the_map(client, folder):
    shutil.copy(EXAMPLES / "depot.mission", folder / "depot.mission")
    v = client.get("/api/file", params={"path": "depot.mission"}).json()
    assert v["errors"] == [] and v["keepout"]["path"] == "maps/depot_keepout.yaml"
    r = client.get("/api/map-image", params={"path": "maps/depot_keepout.yaml", "kind": "keepout"})
    from io import BytesIO

    from PIL import Image

    img = Image.open(BytesIO(r.content))
    assert img.mode == "RGBA"
    alpha = img.getchannel("A")
    assert alpha.getextrema() == (0, 110)  # marked cells tinted, the rest transparent


@pytest.mark.parametrize(
    "path",
    [
        "../secret.txt",
        "maps/../../secret.txt",
        "/etc/passwd",
        "..\\secret.txt",
        "%2e%2e/secret.txt",
    ],
)
def test_path_traversal_is_refused(client, path):
    for url in ("/api/file", "/api/map-image"):
        r = client.get(url, params={"path": path})
        assert r.status_code == 400, (url, path)
        assert r.json()["field"] == "path"
        assert "not yours" not in r.text
    r = client.post("/api/save", json={"path": path, "text": ROOM})
    assert r.status_code == 400


def test_a_map_outside_the_folder_is_not_read(client, folder):
    text = ROOM.replace("bounds: 0 0 10 6", "map: ../secret.txt")
    v = client.post("/api/check", json={"text": text, "path": "room.mission"}).json()
    (err,) = v["errors"]
    assert err["field"] == "map" and err["line"] == 2 and err["column"] == 6
    assert "outside the served folder" in err["message"] and "not yours" not in json.dumps(v)
    text = ROOM.replace("bounds: 0 0 10 6", "map: /etc/hostname")
    r = client.post("/api/plan", json={"text": text, "path": "room.mission"})
    assert r.status_code == 400 and r.json()["field"] == "map"


def test_symlink_out_of_the_folder_is_refused(client, folder):
    (folder / "link.mission").symlink_to(folder.parent / "secret.txt")
    r = client.get("/api/file", params={"path": "link.mission"})
    assert r.status_code == 400 and "outside the served folder" in r.json()["error"]


def test_static_files_do_not_leave_the_package(client):
    r = client.get("/static/../app.py")
    assert r.status_code == 404
    r = client.get("/static/%2e%2e/app.py")
    assert r.status_code == 404


def test_check_reports_mission_errors_in_the_editor(client):
    text = ROOM.replace("    B\n", "    B & Q\n")
    v = client.post("/api/check", json={"text": text, "path": "room.mission"}).json()
    assert v["scenario"] is None
    (err,) = v["errors"]
    assert err["field"] == "mission"
    assert "unknown site 'Q'" in err["reason"]
    assert err["message"].startswith("room.mission:10:9: ")
    assert err["editor"] == {"line": 1, "ch": 4}
    # the sites are still there to draw
    assert [s["name"] for s in v["preview"]["sites"]] == ["A", "B"]


def test_warnings_are_placed_in_the_editor(client):
    text = ROOM.replace("    B\n", "    B | A & B\n")
    v = client.post("/api/check", json={"text": text, "path": "room.mission"}).json()
    assert v["errors"] == []
    (w,) = v["warnings"]
    assert "'&' and '|' are mixed without parentheses" in w["reason"]
    assert w["message"].startswith("room.mission:10:")
    assert w["editor"]["line"] == 1


def test_renaming_a_site_renames_it_in_the_mission(client):
    text = ROOM.replace("    B\n", "    B | (A & !B)   # B again\n")
    op = {"kind": "site", "name": "B", "new_name": "Dock", "x": 8, "y": 1}
    v = client.post("/api/edit", json={"text": text, "path": "room.mission", "op": op}).json()
    assert v["errors"] == [] and v["scenario"]["mission"] == "A ; Dock | (A & !Dock)"
    assert "# B again" in v["text"] and "site Dock: 8 1 heading 180" in v["text"]
    # a site called like an operator is renamed only where it is the site
    text = ROOM.replace("site A:", "site G:").replace("    A\n", "    G & !B\n")
    op = {"kind": "site", "name": "G", "new_name": "Gate", "x": 2, "y": 4}
    v = client.post("/api/edit", json={"text": text, "path": "room.mission", "op": op}).json()
    assert v["errors"] == [] and v["scenario"]["mission"].startswith("Gate & !B")


def test_points_are_checked_with_plans_words(client):
    r = client.post(
        "/api/edit",
        json={
            "text": ROOM,
            "path": "room.mission",
            "op": {"kind": "site", "name": "A", "x": 5, "y": 2},
        },
    )
    v = r.json()
    assert v["points"] == {"site A": "site A at (5, 2) is inside an obstacle"}
    v = client.post(
        "/api/edit", json={"text": ROOM, "op": {"kind": "site", "name": "A", "x": 4.6, "y": 2}}
    ).json()
    assert v["points"]["site A"] == (
        "site A at (4.6, 2) is too close to an obstacle: clearance 0.20 m < robot radius 0.3 m"
    )
    v = client.post(
        "/api/edit", json={"text": ROOM, "op": {"kind": "start", "x": 9.9, "y": 1}}
    ).json()
    assert "the start at (9.9, 1) is off the map" in v["points"]["start"]


def test_edit_then_plan_gives_the_same_cost_as_plan_scenario(client, folder):
    v = client.post(
        "/api/edit",
        json={
            "text": ROOM,
            "path": "room.mission",
            "op": {"kind": "site", "name": "C", "x": 8, "y": 5},
        },
    ).json()
    v = client.post(
        "/api/edit",
        json={
            "text": v["text"],
            "path": "room.mission",
            "op": {"kind": "mission", "lines": ["A", "B | C"]},
        },
    ).json()
    assert v["errors"] == [] and v["scenario"]["mission"] == "A ; B | C"
    job = client.post(
        "/api/plan", json={"text": v["text"], "path": "room.mission", "solver": "exact", "seed": 3}
    ).json()
    j = wait(client, job)
    assert j["state"] == "done", j
    res = j["result"]
    (folder / "edited.mission").write_text(v["text"])
    expected = plan_scenario(str(folder / "edited.mission"), solver="exact", seed=3)
    assert res["cost"] == pytest.approx(expected.cost, rel=1e-12)
    assert res["plan"] == expected.plan and res["optimal"] is True
    assert [leg["cost"] for leg in res["legs"]] == pytest.approx(expected.result.leg_costs)
    assert len(res["legs"][0]["path"]) >= 2


def test_a_running_plan_can_be_stopped_keeping_the_best_so_far(client):
    job = client.post("/api/plan", json={"text": ROOM, "solver": "ga", "generations": 10**7}).json()
    t0 = time.monotonic()
    while not client.get(f"/api/jobs/{job['id']}").json()["progress"]:
        time.sleep(0.02)  # solving
    r = client.post(f"/api/jobs/{job['id']}/stop")
    assert r.status_code == 200 and r.json()["stop_requested"] is True
    j = wait(client, job, timeout=60)
    assert j["state"] == "done" and time.monotonic() - t0 < 60
    res = j["result"]
    assert res["interrupted"] is True and res["valid"] is True and res["plan"] == ["A", "B"]


def test_the_settings_file_beside_the_scenario_is_applied_as_plan_applies_it(client, folder):
    (folder / "missionplan.toml").write_text(
        '[robot]\nradius = 0.45\n\n[solver]\nsolver = "exact"\nseed = 3\n\n[simulation]\npeople = 2\n'
    )
    v = client.get("/api/file", params={"path": "room.mission"}).json()
    assert v["settings"] == {
        "path": "missionplan.toml",
        "solver": {"solver": "exact", "seed": 3},
        "people": 2,
        "sim_seed": None,
        "robot_radius": 0.45,
        "planner": [],
    }
    assert v["scenario"]["robot_radius"] == 0.45
    # the settings' radius is the one the points are checked with
    v = client.post(
        "/api/edit",
        json={
            "text": ROOM,
            "path": "room.mission",
            "op": {"kind": "site", "name": "A", "x": 4.4, "y": 2},
        },
    ).json()
    assert "clearance 0.40 m < robot radius 0.45 m" in v["points"]["site A"]
    job = client.post("/api/plan", json={"text": ROOM, "path": "room.mission"}).json()
    j = wait(client, job)
    assert j["state"] == "done", j
    out = subprocess.run(
        [sys.executable, "-m", "missionplan", "plan", str(folder / "room.mission"), "--json"],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert out.returncode == 0, out.stderr
    expected = json.loads(out.stdout)
    assert (
        (j["result"]["solver"], j["result"]["seed"])
        == (expected["solver"], expected["seed"])
        == ("exact", 3)
    )
    assert j["result"]["cost"] == pytest.approx(expected["cost"], rel=1e-12)
    (folder / "missionplan.toml").write_text("[solver]\nseed = -1\n")
    v = client.get("/api/file", params={"path": "room.mission"}).json()
    assert v["scenario"] is None and "missionplan.toml" in v["errors"][0]["message"]


def test_serve_config_flags_choose_the_settings_file(folder, tmp_path):
    """serve --config FILE applies that file to every scenario of the
    folder (over the one beside it); --no-config reads none."""
    (folder / "missionplan.toml").write_text('[solver]\nsolver = "ga"\nseed = 7\n')
    elsewhere = tmp_path / "elsewhere.toml"
    elsewhere.write_text('[solver]\nsolver = "exact"\nseed = 3\n')
    beside = TestClient(create_app(str(folder), "room.mission"))
    v = beside.get("/api/file", params={"path": "room.mission"}).json()
    assert v["settings"]["solver"] == {"solver": "ga", "seed": 7}
    given = TestClient(create_app(str(folder), "room.mission", config=str(elsewhere)))
    v = given.get("/api/file", params={"path": "room.mission"}).json()
    assert v["settings"]["solver"] == {"solver": "exact", "seed": 3}
    job = given.post("/api/plan", json={"text": ROOM, "path": "room.mission"}).json()
    j = wait(given, job)
    assert (j["result"]["solver"], j["result"]["seed"]) == ("exact", 3)
    none = TestClient(create_app(str(folder), "room.mission", discover_config=False))
    v = none.get("/api/file", params={"path": "room.mission"}).json()
    assert v["settings"] is None


def test_reach_says_unreachable_in_plans_words(client):
    closed = ROOM.replace("box: 4.8 0 5.2 4", "box: 4.8 0 5.2 6")
    r = client.post("/api/reach", json={"text": closed, "path": "room.mission"}).json()
    assert r["reachable"] is False and r["field"] == "site B"
    assert "B is unreachable from the start" in r["message"]
    assert client.post("/api/reach", json={"text": ROOM}).json() == {"reachable": True}


def test_bad_input_names_the_field(client):
    def post(url, body):
        r = client.post(url, json=body)
        assert r.status_code == 400, r.text
        return r.json()

    assert post("/api/plan", {"text": ROOM, "solver": "magic"})["field"] == "solver"
    assert post("/api/plan", {"text": ROOM, "seed": -1})["field"] == "seed"
    assert post("/api/plan", {"text": ROOM, "time_limit": "soon"})["field"] == "time_limit"
    assert post("/api/plan", {"text": ROOM, "time_limit": 0})["field"] == "time_limit"
    assert post("/api/plan", {"text": ROOM, "generations": 0})["field"] == "generations"
    assert post("/api/plan", {"path": "room.mission"})["field"] == "text"
    assert post("/api/simulate", {"text": ROOM, "people": 10**6})["field"] == "people"
    assert post("/api/edit", {"text": ROOM, "op": {"kind": "fly"}})["field"] == "kind"
    assert (
        post("/api/edit", {"text": ROOM, "op": {"kind": "site", "name": "A", "x": "left", "y": 1}})[
            "field"
        ]
        == "x"
    )
    assert post("/api/edit", {"text": ROOM, "op": "site"})["field"] == "op"
    bad_heading = {"kind": "site", "name": "A", "x": 2, "y": 4, "heading": "north"}
    assert post("/api/edit", {"text": ROOM, "op": bad_heading})["field"] == "heading"
    assert (
        post("/api/edit", {"text": ROOM, "op": {"kind": "site", "name": "1A", "x": 2, "y": 4}})[
            "field"
        ]
        == "name"
    )
    assert post("/api/export", {"text": ROOM, "format": "pdf"})["field"] == "format"
    assert post("/api/export", {"text": ROOM, "format": "plan"})["field"] == "job"
    assert post("/api/save", {"text": ROOM, "path": "room.txt"})["field"] == "path"
    err = post("/api/plan", {"text": ROOM.replace("robot radius: 0.3", "robot radius: -1")})
    assert err["field"] == "robot radius" and err["error"].startswith("room.mission:3:")
    r = client.post(
        "/api/check", content=b"{not json", headers={"content-type": "application/json"}
    )
    assert r.status_code == 400 and r.json()["field"] == "body"
    r = client.get("/api/jobs/plan-999")
    assert r.status_code == 400 and r.json()["field"] == "job"


def test_a_body_over_the_limit_is_refused(client):
    big = json.dumps({"text": "#" * (MAX_BODY_BYTES + 10)})
    r = client.post("/api/check", content=big, headers={"content-type": "application/json"})
    assert r.status_code == 413 and r.json()["field"] == "body"


def test_save_writes_the_text_inside_the_folder(client, folder):
    text = ROOM.replace("site A: 2 4", "site A: 2.5 4")
    r = client.post("/api/save", json={"path": "sub.mission", "text": text})
    assert r.status_code == 200 and r.json()["saved"] == "sub.mission"
    assert (folder / "sub.mission").read_text() == text
    r = client.post("/api/save", json={"path": "nofolder/x.mission", "text": text})
    assert r.status_code == 400 and "does not exist" in r.json()["error"]


def test_new_scenario_on_a_map(client):
    v = client.post("/api/new", json={"map": "maps/office.yaml"}).json()
    assert "map: maps/office.yaml" in v["text"]
    assert v["map"]["path"] == "maps/office.yaml"
    assert any(e["field"] == "site" for e in v["errors"])  # no sites yet: it says so
    r = client.post("/api/new", json={"map": "../secret.txt"})
    assert r.status_code == 400 and r.json()["field"] == "map"


def test_upload_a_map_then_plan_on_it(client, folder):
    import base64

    yaml_text = (EXAMPLES / "maps" / "office.yaml").read_text()
    image = (EXAMPLES / "maps" / "office.pgm").read_bytes()
    body = {
        "yaml_name": "floor.yaml",
        "yaml_text": yaml_text.replace("office.pgm", "floor.pgm"),
        "image_name": "floor.pgm",
        "image_base64": base64.b64encode(image).decode(),
    }
    r = client.post("/api/upload-map", json=body)
    assert r.status_code == 200, r.text
    v = r.json()
    assert v["map"]["path"] == "floor.yaml" and v["map"]["bounds"] == pytest.approx([0, 0, 40, 26])
    assert (folder / "floor.pgm").read_bytes() == image
    assert "map: floor.yaml" in v["text"]
    # the same upload again is fine; a different file of that name is refused
    assert client.post("/api/upload-map", json=body).status_code == 200
    other = dict(body, image_base64=base64.b64encode(image[:-10] + b"\x7f" * 10).decode())
    r = client.post("/api/upload-map", json=other)
    assert r.status_code == 400 and r.json()["field"] == "image_name"
    # a YAML naming another image, or a broken one, is refused with the map reader's words
    r = client.post("/api/upload-map", json=dict(body, yaml_name="x.yaml", yaml_text=yaml_text))
    assert r.status_code == 400 and r.json()["field"] == "yaml_text"
    assert r.json()["error"].startswith("x.yaml:") and "office.pgm" in r.json()["error"]
    r = client.post("/api/upload-map", json=dict(body, yaml_name="../x.yaml"))
    assert r.status_code == 400 and r.json()["field"] == "yaml_name"
    r = client.post("/api/upload-map", json=dict(body, image_base64="%%%"))
    assert r.status_code == 400 and r.json()["field"] == "image_base64"


def test_exports_of_a_plan(client):
    job = client.post(
        "/api/plan", json={"text": ROOM, "path": "room.mission", "solver": "exact"}
    ).json()
    assert wait(client, job)["state"] == "done"
    r = client.post("/api/export", json={"text": ROOM, "path": "room.mission", "format": "problem"})
    assert r.status_code == 200 and json.loads(r.text)["schema"] == "missionplan.problem/1"
    assert 'filename="room_problem.json"' in r.headers["content-disposition"]
    r = client.post("/api/export", json={"format": "plan", "job": job["id"], "text": ROOM})
    assert json.loads(r.text)["schema"] == "missionplan.result/1"
    r = client.post("/api/export", json={"format": "nav2", "job": job["id"], "text": ROOM})
    assert r.status_code == 200 and "poses" in r.text
    r = client.post("/api/export", json={"format": "vda5050", "job": job["id"], "text": ROOM})
    assert r.status_code == 400 and r.json()["field"] == "map name"  # no map: VDA 5050 needs one
    r = client.post("/api/export", json={"format": "geojson", "job": job["id"], "text": ROOM})
    assert json.loads(r.text)["type"] == "FeatureCollection"


def test_simulate_sends_the_per_step_record(client):
    job = client.post(
        "/api/simulate",
        json={"text": ROOM, "path": "room.mission", "solver": "exact", "people": 2, "sim_seed": 4},
    ).json()
    j = wait(client, job, timeout=300)
    assert j["state"] == "done", j
    run = j["result"]["run"]
    f = run["frames"]
    n = len(f["t"])
    assert n >= 2 and len(f["x"]) == len(f["y"]) == len(f["theta"]) == len(f["agents"]) == n
    assert len(f["agents"][0]) == 2
    scans = [sc for sc in f["scan"] if sc]
    assert scans and len(scans[0]) == 37  # the range finder's rays, [angle, range]
    assert all(0 <= r <= run["sensor"]["range"] for _, r in scans[0])
    assert run["metrics"]["people"] == 2 and run["metrics"]["seed"] == 4
    assert run["plan"] == j["result"]["plan"]["plan"]
    assert run["metrics"]["success"] is True
    assert [v["site"] for v in run["visits"]] == run["plan"]
    assert 0 < run["visits"][-1]["t"] <= f["t"][-1]


def test_token_is_required_when_set(folder):
    c = TestClient(create_app(str(folder), "room.mission", token="s3cret"))
    assert c.get("/").status_code == 403
    assert c.get("/api/files").status_code == 403
    assert c.get("/static/app.js").status_code == 403
    assert c.get("/api/files", headers={"x-missionplan-token": "wrong"}).status_code == 403
    assert c.get("/api/files", headers={"x-missionplan-token": "s3cret"}).status_code == 200
    r = c.get("/?token=s3cret")
    assert r.status_code == 200
    # the page's cookie then lets its scripts and images load
    assert c.get("/static/app.js").status_code == 200


def test_host_header_is_checked_on_loopback(folder):
    c = TestClient(
        create_app(str(folder), allowed_hosts=["127.0.0.1", "localhost"]),
        base_url="http://evil.example:8765",
    )
    r = c.get("/api/files")
    assert r.status_code == 403 and "not served here" in r.json()["error"]
    c = TestClient(
        create_app(str(folder), allowed_hosts=["127.0.0.1", "localhost"]),
        base_url="http://127.0.0.1:8765",
    )
    assert c.get("/api/files").status_code == 200


def test_edit_missing_a_field_names_it(client):
    """An edit without a field it needs is refused with that field's name,
    not passed on as None."""
    for op, field in (
        ({"kind": "start", "x": 1.0}, "y"),
        ({"kind": "site", "x": 1.0, "y": 2.0}, "name"),
        ({"kind": "box", "xmin": 0, "ymin": 0, "xmax": 1}, "ymax"),
        ({"kind": "delete_box"}, "index"),
    ):
        r = client.post("/api/edit", json={"text": ROOM, "op": op})
        assert r.status_code == 400, op
        assert r.json()["field"] == field and "missing" in r.json()["error"], r.json()
