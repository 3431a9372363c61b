"""Exact reachability before "unreachable" (issue 15): when the sampled
roadmap leaves a site unconnected, a grid search over the free space (the
map's resolution, the robot's disc) either finds a way, and the roadmap is
connected along it, or proves there is none, and the error says so."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from planning_worlds import TWO_ROOMS, scenario, write
from prop_support import EXAMPLES

from missionplan import _core
from missionplan.planning import ScenarioPlanner, grid_cell, required_points, roadmap_params
from missionplan.scenario import ScenarioError, load_scenario


def office(tmp_path, planner_lines: str):
    text = (EXAMPLES / "office_mission7.mission").read_text()
    text = text.replace("map: maps/", f"map: {EXAMPLES / 'maps'}/")
    text = text.split("[planner]")[0] + "[planner]\n" + planner_lines
    path = tmp_path / "office.mission"
    path.write_text(text)
    return load_scenario(path)


def test_a_too_sparse_roadmap_is_connected_along_the_grid(tmp_path):
    # 100 milestones and 50 expansion ones leave most rooms unconnected: the
    # planner used to say "L2 is unreachable from the start".
    sc = office(tmp_path, "milestones: 100\nexpansion: 50\nseed: 1\n")
    ws = ScenarioPlanner(sc, cache=False).workspace
    names = ["start"] + sc.site_names
    sparse = _core.build_roadmap(ws, roadmap_params(sc), required_points(sc), names)
    assert sparse.stats["unconnected"]  # the situation this test is about
    planner = ScenarioPlanner(sc, cache=False)
    planned = planner.plan(seed=1, solver="exact")
    assert planned.valid and planned.plan[-1] == "H"
    rm = planner.roadmap
    assert rm.stats["unconnected"] == []
    assert _core.check_roadmap(rm, planner.workspace, 0, required_points(sc), names) == ""
    labels = rm.component_labels()
    vertex = {tuple(v): i for i, v in enumerate(rm.vertices)}
    assert len({labels[vertex[p]] for p in required_points(sc)}) == 1
    # Each leg is a collision-free polyline.
    for leg in planned.legs:
        for a, b in itertools.pairwise(leg):
            assert planner.workspace.motion_valid(tuple(a), tuple(b))


def test_a_closed_in_site_is_proved_unreachable(tmp_path, cli):
    text = TWO_ROOMS.replace(
        "box: 8 2 8.3 8              # a wall in the east room",
        "box: 8 2 8.3 8\nbox: 9.5 0 9.6 2\nbox: 9.5 1.9 11 2\nbox: 10.9 0 11 2",
    )  # B at (10, 1) is now in a closed box against the map's edge
    with pytest.raises(
        ScenarioError,
        match=r"B is unreachable from the start: no way for the robot's disc from "
        r"the start on a 0\.0625 m grid over the whole free space",
    ):
        _ = ScenarioPlanner(scenario(text), cache=False).costs
    status, _, err = cli("plan", write(tmp_path, text), "--no-cache")
    assert status == 2
    assert "two.mission:" in err and "B is unreachable" in err and "grid" in err


def test_grid_cell_is_the_map_resolution(tmp_path):
    assert grid_cell(office(tmp_path, "seed: 1\n")) == 0.05
    assert grid_cell(scenario()) == pytest.approx(0.25 / 4)


def test_grid_reach_finds_the_gap_between_the_rooms():
    planner = ScenarioPlanner(scenario(), cache=False)
    ws = planner.workspace
    rm = _core.Roadmap(
        np.array([[1.0, 1.0], [10.0, 1.0]]), np.zeros((0, 2), dtype=np.int64), np.zeros(0)
    )
    fake = _core.Roadmap.from_bytes(
        rm.to_bytes().replace(b"stats 0 0 0 0 0 0", b"stats 0 0 0 0 0 1\nB")
    )
    assert fake.stats["unconnected"] == ["B"]
    joined, reasons = _core.connect_by_grid(
        fake, ws, [(1.0, 1.0), (10.0, 1.0)], ["start", "B"], 0.0625
    )
    assert reasons == [] and joined.stats["unconnected"] == []
    assert _core.check_roadmap(joined, ws, 0) == ""
    # The way goes over the wall's gap (y > 6.8) and is a handful of straight moves.
    assert joined.vertices[:, 1].max() > 6.8
    assert joined.num_edges < 20
