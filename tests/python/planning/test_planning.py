"""Planning a scenario end to end: roadmap (and its cache), costs, plan, the
named geometry errors, export -> solve, and the `plan` command."""

from __future__ import annotations

import json
import math
from itertools import pairwise
from pathlib import Path

import numpy as np
import pytest
from planning_worlds import TWO_ROOMS, scenario, write
from prop_support import ROOT

import missionplan as mp
from missionplan.planning import RoadmapCache, ScenarioPlanner, build_workspace
from missionplan.scenario import ScenarioError


@pytest.fixture(autouse=True)
def _cache_dir(tmp_path, monkeypatch):
    monkeypatch.setenv("MISSIONPLAN_CACHE_DIR", str(tmp_path / "cache"))


def test_end_to_end(tmp_path):
    planner = ScenarioPlanner(scenario(), cache=RoadmapCache(tmp_path / "c"))
    planned = planner.plan(seed=1, solver="exact")
    assert planned.valid and planned.result.optimal
    v = mp.verify(planned.problem, planned.plan)
    assert v.valid and v.cost == pytest.approx(planned.cost)
    sc = planner.scenario
    pts = {s.name: np.array(s.point) for s in sc.sites}
    # Each leg starts where the previous one ended and ends at its site.
    here = np.array(sc.start)
    for name, leg in zip(planned.plan, planned.legs):
        assert np.allclose(leg[0], here) and np.allclose(leg[-1], pts[name])
        here = leg[-1]
    # Leg lengths are the costs; the paths are collision-free.
    ws = planner.workspace
    for leg, cost in zip(planned.legs, planned.result.leg_costs):
        assert np.linalg.norm(np.diff(leg, axis=0), axis=1).sum() == pytest.approx(cost, rel=1e-6)
        for a, b in pairwise(leg):
            assert ws.motion_valid(tuple(a), tuple(b))


def test_costs_are_at_least_euclidean_and_symmetric():
    planner = ScenarioPlanner(scenario(), cache=False)
    c = planner.costs
    sc = planner.scenario
    pts = np.array([s.point for s in sc.sites])
    euclid = np.linalg.norm(pts[:, None] - pts[None], axis=2)
    start = np.linalg.norm(pts - np.array(sc.start), axis=1)
    costs = np.array(c.costs)
    finite = np.isfinite(costs)
    assert np.all(costs[finite] >= euclid[finite] - 1e-9)
    assert np.all(np.array(c.start_costs) >= start - 1e-9)
    assert np.allclose(costs[finite], costs.T[finite])
    # West to east goes through the gap: longer than the straight line.
    a, b = sc.site_names.index("A"), sc.site_names.index("B")
    assert costs[a, b] > euclid[a, b] + 0.5


def test_avoided_site_keeps_paths_out_of_its_disc():
    planner = ScenarioPlanner(scenario(), cache=False)
    planned = planner.plan(solver="exact")
    l_site = np.array(planner.scenario.site("L").point)
    for leg in planned.legs:
        # Sample each segment finely: no point within the keep-out radius.
        for a, b in pairwise(leg):
            t = np.linspace(0, 1, 50)[:, None]
            seg = a + t * (b - a)
            assert np.min(np.linalg.norm(seg - l_site, axis=1)) >= 0.8 - 1e-6
    assert "L" not in planned.plan


def test_problem_has_finite_costs_and_the_mission():
    p = ScenarioPlanner(scenario(), cache=False).problem
    assert p.sites == ["A", "B", "C", "D", "L"] and p.avoid == ["L"]
    assert np.all(np.isfinite(p.costs)) and np.all(np.isfinite(p.start_costs))
    assert p.mission.num_tasks == 3


def test_cache_reuses_the_roadmap(tmp_path):
    cache = RoadmapCache(tmp_path / "c")
    first = ScenarioPlanner(scenario(), cache=cache)
    r1 = first.roadmap
    assert (cache.builds, cache.hits, first.roadmap_from_cache) == (1, 0, False)
    second = ScenarioPlanner(scenario(), cache=cache)
    r2 = second.roadmap
    assert (cache.builds, cache.hits, second.roadmap_from_cache) == (1, 1, True)
    assert np.array_equal(r1.vertices, r2.vertices) and np.array_equal(r1.edges, r2.edges)
    # Another seed, radius or site is another roadmap.
    _ = ScenarioPlanner(scenario(), cache=cache, roadmap_seed=7).roadmap
    _ = ScenarioPlanner(scenario(TWO_ROOMS.replace("0.25", "0.2")), cache=cache).roadmap
    moved = TWO_ROOMS.replace("site D: 2 2", "site D: 2 2.5")
    _ = ScenarioPlanner(scenario(moved), cache=cache).roadmap
    assert cache.builds == 4
    # A damaged cache file is rebuilt, not an error.
    for f in (tmp_path / "c").glob("*.roadmap"):
        f.write_text("garbage")
    _ = ScenarioPlanner(scenario(), cache=cache).roadmap
    assert cache.builds == 5


def test_same_seed_same_roadmap():
    a = ScenarioPlanner(scenario(), cache=False).roadmap
    b = ScenarioPlanner(scenario(), cache=False).roadmap
    assert np.array_equal(a.vertices, b.vertices) and np.array_equal(a.edges, b.edges)


def test_default_cache_dir(monkeypatch, tmp_path):
    from missionplan.planning import default_cache_dir

    monkeypatch.delenv("MISSIONPLAN_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert default_cache_dir() == tmp_path / "missionplan"


CLOSED_IN = (
    "box: 8 2 8.3 8\nbox: 9.5 5.5 11.5 5.7\nbox: 9.5 7.3 11.5 7.5\n"
    "box: 9.5 5.5 9.7 7.5\nbox: 11.3 5.5 11.5 7.5"
)


@pytest.mark.parametrize(
    ("change", "line", "reason"),
    [
        (("site B: 10 1", "site B: 6 3"), 8, "site B at (6, 3) is inside an obstacle"),
        (("site B: 10 1", "site B: 13 1"), 8, "site B at (13, 1) is off the map"),
        (("site B: 10 1", "site B: 6.4 3"), 8, "site B at (6.4, 3) is too close to an obstacle"),
        (("start: 1 1", "start: 6 1"), 6, "the start at (6, 1) is inside an obstacle"),
        # C closed in by a box around it.
        (("box: 8 2 8.3 8", CLOSED_IN), 13, "C is unreachable from the start"),
    ],
)
def test_bad_sites_are_named_at_their_line(tmp_path, cli, change, line, reason):
    text = TWO_ROOMS.replace(*change).replace("milestones: 400", "milestones: 400\nexpansion: 200")
    with pytest.raises(ScenarioError) as e:
        _ = ScenarioPlanner(scenario(text), cache=False).costs
    assert reason in str(e.value) and e.value.line == line, str(e.value)
    status, out, err = cli("plan", write(tmp_path, text), "--no-cache")
    assert status == 2 and out == ""
    assert err.startswith("missionplan: error: ") and reason in err and "Traceback" not in err
    assert f"two.mission:{line}:" in err


def test_site_in_a_keepout_region(tmp_path):
    # A keepout mask (1 m cells) marking the band x 0..4, y 3..5 across the west room.
    img = np.full((8, 12), 254, dtype=np.uint8)
    img[3:5, 0:4] = 0  # image rows 3, 4 are y 4..5 and 3..4
    with open(tmp_path / "k.pgm", "wb") as f:
        f.write(b"P5\n12 8\n255\n" + img.tobytes())
    (tmp_path / "k.yaml").write_text("image: k.pgm\nresolution: 1.0\norigin: [0, 0, 0]\n")
    text = TWO_ROOMS.replace("robot radius", "keepout: k.yaml\nrobot radius")
    bad = text.replace("site D: 2 2", "site D: 2 4")
    with pytest.raises(ScenarioError) as e:
        _ = ScenarioPlanner(scenario(bad, tmp_path), cache=False).costs
    assert "site D at (2, 4) is inside a keepout region" in str(e.value)
    # The avoided L may lie in it; the legs (start -> A, say) go around the band.
    planner = ScenarioPlanner(scenario(text, tmp_path), cache=False)
    c = planner.costs
    a = planner.scenario.site_names.index("A")
    assert c.start_costs[a] > math.dist((1, 1), (3, 6)) + 1.0
    for leg in [np.asarray(p) for p in c.start_paths] + [
        np.asarray(p) for row in c.paths for p in row
    ]:
        for p, q in pairwise(leg):
            for t in np.linspace(0, 1, 40):
                x, y = p + t * (q - p)
                assert not (x < 4 - 1e-6 and 3 + 1e-6 < y < 5 - 1e-6) or np.allclose(
                    (x, y), (3, 3), atol=1.0
                )


def test_plan_command_report_and_json(tmp_path, cli):
    path = write(tmp_path)
    status, out, err = cli("plan", path, "--solver", "exact")
    assert status == 0, err
    assert "1. " in out and "total" in out and "Roadmap:" in out
    status, out, _ = cli("plan", path, "--solver", "exact", "--json")
    d = json.loads(out)
    assert d["schema"] == "missionplan.result/1" and d["valid"]
    assert [leg["to"] for leg in d["legs"]] == d["plan"] and d["legs"][0]["from"] == "start"
    assert sum(leg["cost"] for leg in d["legs"]) == pytest.approx(d["cost"])
    assert d["roadmap"]["from_cache"] is True  # the first run stored it


def test_export_then_solve_gives_the_same_plan(tmp_path, cli):
    path = write(tmp_path)
    problem = str(tmp_path / "problem.json")
    assert cli("export", path, "-o", problem)[0] == 0
    doc = json.loads(Path(problem).read_text())
    assert doc["schema"] == "missionplan.problem/1" and doc["avoid"] == ["L"]
    assert len(doc["costs"]) == 5 and "start_costs" in doc
    for solver in ("ga", "exact"):
        s1, out1, _ = cli("plan", path, "--json", "--seed", "5", "--solver", solver)
        s2, out2, _ = cli("solve", problem, "--json", "--seed", "5", "--solver", solver)
        assert s1 == s2 == 0
        a, b = json.loads(out1), json.loads(out2)
        assert a["plan"] == b["plan"]
        assert a["cost"] == pytest.approx(b["cost"], rel=1e-12)


def test_plan_command_bad_input_exit_2(tmp_path, cli):
    status, _, err = cli("plan", str(tmp_path / "none.mission"))
    assert status == 2 and "scenario file not found" in err
    bad = write(tmp_path, TWO_ROOMS.replace("A | D", "A | E"))
    status, _out, err = cli("plan", bad)
    assert status == 2 and "two.mission:15:9: unknown site 'E'" in err
    bad = write(tmp_path, TWO_ROOMS.replace("bounds: 0 0 12 8", "map: gone.yaml"))
    status, _out, err = cli("plan", bad)
    assert status == 2 and "two.mission:2:6: map file not found" in err
    status, _out, err = cli("plan", write(tmp_path), "--time-limit", "0")
    assert status == 2 and "--time-limit" in err


def test_plot_writes_a_picture(tmp_path, cli):
    pytest.importorskip("matplotlib")
    out = tmp_path / "plan.png"
    status, _, err = cli("plan", write(tmp_path), "--plot", str(out))
    assert status == 0, err
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_office_scenario_plans(tmp_path):
    planner = ScenarioPlanner(ROOT / "examples" / "office_mission9.mission", cache=False)
    ws = build_workspace(planner.scenario)
    # A door is 1 m wide: the 0.6 m robot passes through its middle only.
    assert ws.is_valid(4.5, 11.0) and not ws.is_valid(4.5 + 0.4, 11.0)
    planned = planner.plan(solver="exact")
    assert planned.valid and "L" not in planned.plan
    assert planned.plan[-2:] == ["C", "H"]
    assert math.isfinite(planned.cost) and mp.verify(planned.problem, planned.plan).valid


def test_plot_without_matplotlib_says_so(tmp_path, cli, monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import matplotlib -> ImportError
    status, out, err = cli("plan", write(tmp_path), "--plot", str(tmp_path / "p.png"))
    assert status == 2 and out == ""
    assert "--plot: drawing needs matplotlib" in err and "missionplan[plot]" in err


def test_export_to_stdout_and_roadmap_seed(tmp_path, cli):
    path = write(tmp_path)
    status, out, _ = cli("export", path)
    assert status == 0 and json.loads(out)["sites"] == ["A", "B", "C", "D", "L"]
    status, out2, _ = cli("export", path, "--roadmap-seed", "9")
    assert status == 0 and json.loads(out2)["costs"] != json.loads(out)["costs"]
    status, _, err = cli("export", path, "--roadmap-seed", "-1")
    assert status == 2 and "--roadmap-seed" in err


def test_cost_through_a_gap_is_near_the_true_shortest_path():
    # A wall x 4.9..5.1 up to y = 8, the gap above it; robot radius 0.2. Every
    # path crosses x = 4.9 and x = 5.1 at y >= 8.2, so the shortest one is at
    # least |P (4.9, 8.2)| + 0.2 + |(5.1, 8.2) Q|, and that polyline (nudged
    # up) is feasible: the true answer is within a hair of this bound.
    text = (
        "bounds: 0 0 10 10\nbox: 4.9 0 5.1 8\nrobot radius: 0.2\nstart: 2 2\n"
        "site A: 8 2\nsite B: 2 9\nmission: A & B\n[planner]\nmilestones: 600\n"
    )
    planner = ScenarioPlanner(scenario(text), cache=False)
    c = planner.costs
    bound = math.dist((2, 2), (4.9, 8.2)) + 0.2 + math.dist((5.1, 8.2), (8, 2))
    assert bound - 1e-6 <= c.start_costs[0] <= 1.05 * bound
    # B is in plain sight of the start: the straight line.
    assert c.start_costs[1] == pytest.approx(7.0, rel=1e-6)
