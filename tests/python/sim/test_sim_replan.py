"""Replanning when a site stays blocked: the rest of the mission, the new
plan checked by the verifier against the original mission, and stopping
when the rest cannot be done without the site."""

from __future__ import annotations

import numpy as np
import pytest
from sim_worlds import two_rooms

import missionplan as mp
from missionplan.planning import RoadmapCache
from missionplan.sim import Route, SimConfig, rest_of_mission, simulate


@pytest.fixture
def cache(tmp_path_factory):
    return RoadmapCache(tmp_path_factory.mktemp("sim-cache"))


def problem(mission: str, sites=("L1", "L2", "L3", "R1", "R2", "A", "B", "C", "H", "L")):
    n = len(sites)
    return mp.Problem(list(sites), [1.0] * n, (1.0 - np.eye(n)).tolist(), mission)


@pytest.mark.parametrize(
    ("task", "seen", "residual"),
    [
        ("A & B | C", ["A"], "(<>B | <>C)"),
        ("!A & B", ["A"], "false"),
        ("atleast(2, A, B, C)", ["B"], "(<>A | <>C)"),
        ("atleast(2, A, B, C, H)", [], "atleast(2, <>A, <>B, <>C, <>H)"),
    ],
)
def test_the_current_task_keeps_its_seen_atoms_as_true(task, seen, residual):
    rest = problem(task).mission.rest_after(seen)
    assert rest.current == 0 and rest.residual is not None
    assert rest.residual.text == residual
    # A later task keeps its text (a negated atleast in parentheses).
    later = problem(f"H ; {task} ; !atleast(2, A, B, C)").mission.rest_after([])
    assert [f.text for f in later.remaining][-1] == "!(atleast(2, <>A, <>B, <>C))"


@pytest.mark.parametrize(
    ("visits", "rest", "done"),
    [
        (
            [],
            "(((<>L1 & <>L2) & <>L3) & !<>L) ; (<>R1 | <>R2) ; (atleast(2, <>A, <>B, <>C) & <>H)",
            0,
        ),
        (["L1", "L3"], "(<>L2 & !<>L) ; (<>R1 | <>R2) ; (atleast(2, <>A, <>B, <>C) & <>H)", 0),
        (["L1", "L2", "L3"], "(<>R1 | <>R2) ; (atleast(2, <>A, <>B, <>C) & <>H)", 1),
        # The site completing a task does not count for the next one (Algorithm 2).
        (["L1", "L2", "L3", "R2", "A"], "((<>B | <>C) & <>H)", 2),
        (["L1", "L2", "L3", "R2", "A", "H", "C"], None, 3),
    ],
)
def test_rest_of_mission(visits, rest, done):
    p = problem("<>((L1 & L2 & L3 & !L) & <>((R1 | R2) & <>(atleast(2, A, B, C) & H)))")
    r = rest_of_mission(p, visits)
    assert r.text == rest and r.completed == done
    if rest is not None:
        # Satisfying the rest after the visits = satisfying the original mission.
        p_rest = problem(rest)
        tail = mp.solve(p_rest, solver="exact").plan
        assert mp.verify(p_rest, tail).valid
        assert mp.verify(p, visits + tail).valid


def test_rest_is_impossible_after_a_forbidden_visit():
    p = problem("(L1 & !L) ; H")
    assert rest_of_mission(p, ["L"]).impossible


def test_blocked_site_replan_satisfies_the_original_mission(cache):
    sc = two_rooms()
    # Someone walks to A and stays there.
    cfg = SimConfig(block_timeout=5.0, routes=[Route([(12.0, 7.0), (10.0, 6.5)])])
    res = simulate(sc, cfg, cache=cache)
    m = res.metrics
    assert m.plan[0] == "A"  # the first plan went to A
    assert len(m.replans) == 1 and "A blocked" in m.replans[0]
    visits = [n for n, _ in m.visits]
    assert "A" not in visits and visits[0] == "B"
    original = mp.Problem(sc.site_names, [1, 1, 1], (1 - np.eye(3)).tolist(), sc.mission)
    assert mp.verify(original, visits).valid
    assert m.success and m.verified and m.collisions == []
    assert len(res.guides) == 2 and res.guides[1][1][0].name == "B"


def test_site_unavailable_mid_run(cache):
    cfg = SimConfig(block_timeout=2.0, unavailable={"A": 3.0})
    res = simulate(two_rooms(), cfg, cache=cache)
    m = res.metrics
    assert m.success and m.verified and len(m.replans) == 1
    assert [n for n, _ in m.visits] == ["B", "C"]
    assert res.guides[1][0] >= 3.0 + 2.0 - 1e-9  # replanned after the timeout


def test_rest_cannot_be_done_without_the_site(cache):
    cfg = SimConfig(block_timeout=2.0, unavailable={"A": 0.0})
    res = simulate(two_rooms(mission="A ; C"), cfg, cache=cache)
    m = res.metrics
    assert not m.success
    assert "cannot be done without A" in m.stop_reason
    assert m.visits == []


def test_no_replanning_stops(cache):
    cfg = SimConfig(block_timeout=2.0, unavailable={"A": 0.0}, replan=False)
    m = simulate(two_rooms(), cfg, cache=cache).metrics
    assert not m.success and "replanning is off" in m.stop_reason


def test_the_scenarios_site_dwell_is_kept(cache):
    """A site's own dwell (scenario ``site A2: 3 6.5 dwell 6``) holds the
    robot there that long before the next leg."""
    from sim_worlds import TWO_ROOMS

    from missionplan.scenario import parse_scenario

    text = TWO_ROOMS.replace("site C: 3 6.5", "site A2: 3 6.5 dwell 6").replace(
        "mission:\n    A | B\n    C\n", "mission:\n    A2\n    A | B\n"
    )
    res = simulate(parse_scenario(text, "dwell.mission"), SimConfig(), cache=cache)
    m = res.metrics
    assert m.success and m.visits[0][0] == "A2", m.summary()
    t_a2 = m.visits[0][1]
    tr = res.trajectory
    during = (tr[:, 0] > t_a2 + 0.8) & (tr[:, 0] < t_a2 + 5.8)  # after braking
    assert during.sum() > 45 and np.abs(tr[during, 4]).max() < 1e-9
    after = tr[:, 0] > t_a2 + 6.5
    assert np.abs(tr[after, 4]).max() > 0.3  # then it drove on
