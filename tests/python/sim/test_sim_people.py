"""The social force model's known behaviour (Helbing and Molnár 1995;
Moussaïd et al. 2009): people walking head-on pass without contact, a group
gets through a door, nobody enters a wall; bodies are solid."""

from __future__ import annotations

import numpy as np
import pytest
from prop_support import EXAMPLES
from sim_worlds import DOOR_WALL, door_world, two_rooms

from missionplan.sim import Agents, Route, SimConfig, StaticMap
from missionplan.sim.people import WallIndex

FAR = (100.0, 100.0)  # the robot, out of everyone's way


def walk(static: StaticMap, cfg: SimConfig, seconds: float, robot=FAR, robot_radius=0.3):
    agents = Agents(static, cfg, np.random.default_rng(cfg.seed))
    positions = [agents.pos.copy()]
    for k in range(round(seconds / cfg.dt)):
        agents.step(k * cfg.dt, cfg.dt, robot, robot_radius)
        positions.append(agents.pos.copy())
    return agents, np.array(positions)


def min_pair_gap(positions: np.ndarray, radii: np.ndarray) -> float:
    diff = positions[:, :, None, :] - positions[:, None, :, :]
    d = np.hypot(diff[..., 0], diff[..., 1])
    gap = d - radii[None, :, None] - radii[None, None, :]
    n = len(radii)
    gap[:, np.arange(n), np.arange(n)] = np.inf
    return float(gap.min())


def test_wall_index_signed_distance_and_normal():
    static = door_world()
    index = WallIndex(static)
    d, n = index.nearest(np.array([[9.5, 1.0], [10.0, 1.0], [5.0, 0.1], [10.0, 3.0]]))
    assert d[0] == pytest.approx(0.3)  # left of the wall at x = 9.8
    assert n[0] == pytest.approx([-1.0, 0.0])
    assert d[1] == pytest.approx(-0.2)  # inside the wall, 0.2 m from either face
    assert abs(n[1][0]) == pytest.approx(1.0)
    assert d[2] == pytest.approx(0.1)  # the bottom edge of the bounds
    assert n[2] == pytest.approx([0.0, 1.0])
    assert d[3] == pytest.approx(0.5)  # the middle of the door
    # The same distance as the exact (slow) one within the index's reach
    # (where wall forces matter); never less than it beyond.
    pts = np.random.default_rng(1).uniform((0, 0), (20, 6), (400, 2))
    exact = static.clearance_many(pts)
    d, _ = index.nearest(pts)
    near = exact <= index.reach
    np.testing.assert_allclose(np.maximum(d, 0.0)[near], exact[near], atol=1e-9)
    assert (d[~near] >= exact[~near] - 1e-9).all()


@pytest.mark.parametrize("offset", [0.0, 0.05])
def test_head_on_pass_without_contact(offset):
    """Two people walking at each other along one line step aside and pass."""
    static = StaticMap.from_boxes((0, 0, 20, 6), [], 0.3)
    cfg = SimConfig(
        routes=[
            Route([(2.0, 3.0), (18.0, 3.0)], speed=1.2),
            Route([(18.0, 3.0 + offset), (2.0, 3.0 + offset)], speed=1.2),
        ]
    )
    agents, pos = walk(static, cfg, 25.0)
    assert min_pair_gap(pos, agents.radius) > 0.05
    # Both got where they were going, and did not wander far off the line.
    assert pos[-1, 0] == pytest.approx([18.0, 3.0], abs=0.3)
    assert pos[-1, 1] == pytest.approx([2.0, 3.0 + offset], abs=0.3)
    assert np.abs(pos[:, :, 1] - 3.0).max() < 1.5


def test_group_through_a_door_and_nobody_enters_a_wall():
    """Six people in the west room all walk to a point in the east room
    through the 1 m door; all get there and nobody is ever inside a wall
    or another person."""
    static = door_world()
    starts = [(3.0, 1.5), (3.0, 3.0), (3.0, 4.5), (5.0, 2.2), (5.0, 3.8), (7.0, 3.0)]
    routes = [
        Route([s, (10.0, 3.0), (15.0 + (k % 3), 1.8 + k * 0.45)], speed=1.1)
        for k, s in enumerate(starts)
    ]
    cfg = SimConfig(routes=routes)
    agents, pos = walk(static, cfg, 40.0)
    assert (pos[-1, :, 0] > 14.0).all(), pos[-1]
    clear = static.clearance_many(pos.reshape(-1, 2)).reshape(pos.shape[:2])
    assert (clear >= agents.radius[None, :] - 1e-6).all()
    assert min_pair_gap(pos, agents.radius) > -1e-6


def test_people_avoid_the_robot_and_never_enter_it():
    """A person walking straight at a standing robot goes round it, with
    room to spare; a walker (who ignores the robot) is stopped by its body
    instead of walking through it."""
    static = StaticMap.from_boxes((0, 0, 20, 6), [], 0.3)
    robot = (10.0, 3.0)
    route = [Route([(2.0, 3.02), (18.0, 3.02)], speed=1.2)]
    _, pos = walk(static, SimConfig(routes=route), 20.0, robot=robot)
    gap = np.hypot(*(pos[:, 0] - robot).T) - 0.25 - 0.3
    assert gap.min() > 0.25
    assert pos[-1, 0, 0] == pytest.approx(18.0, abs=0.3)
    walkers = SimConfig(routes=route, people_model="walkers")
    _agents, pos = walk(static, walkers, 20.0, robot=robot)
    gap = np.hypot(*(pos[:, 0] - robot).T) - 0.25 - 0.3
    assert gap.min() > -1e-6


def test_a_walker_who_bumps_into_the_robot_walks_round_it():
    """Walkers ignore the robot until they touch it; then they go round it
    (exactly head-on: by their right) and walk on, instead of pressing on
    its body."""
    static = StaticMap.from_boxes((0, 0, 20, 6), [], 0.3)
    robot = (10.0, 3.0)
    cfg = SimConfig(routes=[Route([(2.0, 3.0), (18.0, 3.0)], speed=1.0)], people_model="walkers")
    _agents, pos = walk(static, cfg, 20.0, robot=robot)
    gap = np.hypot(*(pos[:, 0] - robot).T) - 0.25 - 0.3
    assert gap.min() > -1e-6
    assert pos[-1, 0, 0] == pytest.approx(18.0, abs=0.05)
    # Round it by the right of a walker heading +x: below the robot.
    beside = np.abs(pos[:, 0, 0] - robot[0]) < 0.1
    assert (pos[beside, 0, 1] < robot[1]).all()
    # Slowed by at most the way round (16 m at 1 m/s, plus half the disc).
    arrived = int(np.flatnonzero(np.abs(pos[:, 0, 0] - 18.0) < 0.05)[0])
    assert arrived * cfg.dt < 16.0 + np.pi * 0.55


@pytest.mark.parametrize(("patience", "give_up"), [(3.0, 8.0), (1.0, 8.0), (100.0, 2.0)])
def test_walkers_pressed_on_the_robot_in_a_corridor_turn_back(patience, give_up):
    """In a corridor the robot fills, a random walker who walked into it
    turns back after person_patience (3 s by default; not the 8 s,
    person_give_up, a walker waits without progress when pressed by others),
    or after person_give_up if that comes first."""
    from missionplan.planning import RoadmapCache, ScenarioPlanner

    planner = ScenarioPlanner(two_rooms(), cache=RoadmapCache(enabled=False))
    static = StaticMap.from_workspace(planner.workspace)
    cfg = SimConfig(
        people=1,
        seed=4,
        people_model="walkers",
        person_pause=0.0,
        person_patience=patience,
        person_give_up=give_up,
    )
    agents = Agents(static, cfg, np.random.default_rng(4), planner.roadmap, (1.5, 4.0))
    robot = (7.0, 3.6)  # standing in the 1.2 m door: nobody gets past
    pressed = 0.0  # touching the robot on the way to the same waypoint
    longest = 0.0
    turns = 0
    target = agents.target[0].copy()
    for k in range(3000):
        agents.step(k * cfg.dt, cfg.dt, robot, 0.3)
        gap = float(np.hypot(*(agents.pos[0] - robot)) - 0.25 - 0.3)
        if not np.array_equal(agents.target[0], target):
            turns += pressed > 0
            pressed = 0.0
            target = agents.target[0].copy()
        pressed = pressed + cfg.dt if gap < 1e-3 else 0.0
        longest = max(longest, pressed)
    assert longest > 0.5 and turns >= 3  # it did walk into the robot, more than once
    assert longest <= min(patience, give_up) + 3 * cfg.dt  # the steps of detecting it


def test_a_walker_turning_back_from_the_robot_takes_a_way_round_it():
    """In the TurtleBot3 sandbox a walker wedged between a pillar and the
    robot (which stands in the cell beyond the gap) turns back by a way
    that does not go through the robot. Its shortest ways to nearly every
    destination lead through the robot's cell, and it used to take one of
    them after eight random tries: it walked into the robot again at once
    and stood there for half a minute, turning back every 3 s."""
    from missionplan.planning import RoadmapCache, ScenarioPlanner
    from missionplan.scenario import load_scenario
    from missionplan.sim.world import _clear_of

    scenario = load_scenario(EXAMPLES / "tb3_sandbox.mission")
    planner = ScenarioPlanner(scenario, cache=RoadmapCache(enabled=False))
    static = StaticMap.from_workspace(planner.workspace)
    cfg = SimConfig(people=1, seed=1, people_model="walkers")
    agents = Agents(static, cfg, np.random.default_rng(1), planner.roadmap, (-1.65, -0.55))
    robot = (-0.63, -0.45)
    wedged = (-1.07, -0.40)  # touching the robot and the pillar at (-1.1, 0)
    assert np.hypot(*np.subtract(wedged, robot)) == pytest.approx(0.45, abs=0.01)
    assert static.clearance(*wedged) == pytest.approx(0.25, abs=0.03)
    disc = (*robot, 0.2 + 0.25 - 0.02)  # what _unstick keeps the way out of
    for _ in range(20):
        agents.pos[0] = wedged
        agents.at_dest[0] = agents.to_dest[0] = -1
        agents._new_goal(0, away_from=disc)
        assert len(agents.paths[0]) >= 2  # it walks off
        assert _clear_of(agents.paths[0], disc)


def test_random_walkers_stop_in_open_places():
    """Random walkers' destinations keep destination_clearance from the
    walls (not in the door), as long as enough vertices are that open."""
    from missionplan.planning import RoadmapCache, ScenarioPlanner

    planner = ScenarioPlanner(two_rooms(), cache=RoadmapCache(enabled=False))
    static = StaticMap.from_workspace(planner.workspace)
    for clearance in (0.5, 1.0):
        cfg = SimConfig(people=5, seed=2, destination_clearance=clearance)
        agents = Agents(static, cfg, np.random.default_rng(2), planner.roadmap, (1.5, 4.0))
        assert len(agents.dest) >= 24
        assert (static.clearance_many(agents.dest) >= clearance).all()
    # Asking for more room than the map has: the most open vertices.
    cfg = SimConfig(people=5, seed=2, destination_clearance=50.0)
    agents = Agents(static, cfg, np.random.default_rng(2), planner.roadmap, (1.5, 4.0))
    clear = static.clearance_many(np.asarray(planner.roadmap.vertices))
    assert static.clearance_many(agents.dest).min() >= np.sort(clear)[-len(agents.dest)] - 1e-12


def test_inattentive_people_do_not_see_the_robot():
    static = StaticMap.from_boxes((0, 0, 20, 6), [], 0.3)
    routes = [Route([(2.0, 3.1), (18.0, 3.1)], speed=1.2)]
    robot = (10.0, 3.0)
    _, seen = walk(static, SimConfig(routes=routes), 12.0, robot=robot)
    _, unseen = walk(static, SimConfig(routes=routes, inattentive=1.0), 12.0, robot=robot)
    # The attentive one swerves and passes with room; the inattentive one
    # walks on until the robot's body stops it, and slides round it.
    assert np.hypot(*(seen[:, 0] - robot).T).min() - 0.55 > 0.25
    assert np.hypot(*(unseen[:, 0] - robot).T).min() - 0.55 < 0.01
    before = unseen[:, 0, 0] < 9.0
    assert np.abs(unseen[before, 0, 1] - 3.1).max() < 0.01


def test_random_people_on_a_map_stay_out_of_walls():
    """Roadmap walkers under the default model in the two-room world:
    nobody is ever inside a wall, anyone else or the robot, over a minute."""
    from missionplan.planning import RoadmapCache, ScenarioPlanner

    planner = ScenarioPlanner(two_rooms(), cache=RoadmapCache(enabled=False))
    static = StaticMap.from_workspace(planner.workspace)
    cfg = SimConfig(people=10, seed=3)
    robot = (7.0, 3.6)  # standing in the door
    agents = Agents(static, cfg, np.random.default_rng(3), planner.roadmap, (1.5, 4.0))
    for k in range(600):
        agents.step(k * cfg.dt, cfg.dt, robot, 0.3)
        clear = static.clearance_many(agents.pos)
        assert (clear >= agents.radius - 1e-6).all()
        gap = np.hypot(*(agents.pos - robot).T) - agents.radius - 0.3
        assert gap.min() > -1e-6
    assert agents.path_requests > 10  # they did walk about


def test_door_wall_constant_matches_the_world():
    assert door_world().boxes.tolist() == [list(b) for b in DOOR_WALL]


def test_a_walker_passes_by_a_waypoint_the_robot_stands_on():
    """The robot stands on a point of a random walker's way: the walker
    walks round it and on to the next point (it used to circle the robot
    trying to reach the point under it until it turned back)."""
    from missionplan.planning import RoadmapCache, ScenarioPlanner

    planner = ScenarioPlanner(two_rooms(), cache=RoadmapCache(enabled=False))
    static = StaticMap.from_workspace(planner.workspace)
    cfg = SimConfig(people=1, seed=2, people_model="walkers", person_pause=0.0)
    agents = Agents(static, cfg, np.random.default_rng(2), planner.roadmap, (1.5, 4.0))
    path = agents.paths[0]
    assert len(path) >= 3 and static.clearance(*path[1]) > 1.0  # a point in the open
    robot = (float(path[1][0]), float(path[1][1]))
    touching = longest = 0.0
    passed = None
    for k in range(100):
        agents.step(k * cfg.dt, cfg.dt, robot, 0.3)
        gap = float(np.hypot(*(agents.pos[0] - robot)) - 0.25 - 0.3)
        touching = touching + cfg.dt if gap < 0.05 else 0.0
        longest = max(longest, touching)
        if passed is None and agents.paths[0] is path and agents.index[0] >= 2:
            passed = k * cfg.dt
    assert passed is not None and passed < 5.0  # on to the next point of the same way
    assert longest < cfg.person_patience  # it did not press on the robot until turning back
