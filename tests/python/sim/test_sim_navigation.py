"""The navigator on hand-made worlds: a static map, a person crossing, a
corridor blocked for a while, the same seed, and bad parameters."""

from __future__ import annotations

import math

import numpy as np
import pytest
from prop_support import EXAMPLES
from sim_worlds import corridor_world, distance_to_polyline, door_world, straight_legs

from missionplan.errors import InputError
from missionplan.sim import Leg, Route, SimConfig, Simulation
from missionplan.sim.navigator import CONTACT_CLOSING


def run(world, legs, start=(1.0, 3.0, 0.0), **cfg):
    return Simulation(world, legs, SimConfig(**cfg), start=start, robot_radius=0.3).run()


def test_static_map_sites_in_order_no_collision_close_to_plan():
    legs = [
        Leg("A", np.array([(1.0, 3.0), (5.0, 1.2)])),
        Leg("B", np.array([(5.0, 1.2), (10.0, 3.0), (15.0, 4.6)])),
        Leg("C", np.array([(15.0, 4.6), (18.0, 1.0)])),
    ]
    res = run(door_world(), legs)
    m = res.metrics
    assert m.success and [n for n, _ in m.visits] == ["A", "B", "C"]
    assert m.collisions == [] and m.min_clearance_walls > 0
    guide = np.vstack([leg.path for leg in legs])
    assert distance_to_polyline(res.trajectory[:, 1:3], guide).max() < 0.6
    assert m.distance == pytest.approx(m.plan_cost, rel=0.1)
    # Each visit within the tolerance of its site.
    for name, t in m.visits:
        k = round(t / 0.1)
        site = next(leg.point for leg in legs if leg.name == name)
        assert np.hypot(*(res.trajectory[k, 1:3] - site)) <= 0.25 + 1e-9


def test_person_crossing_the_path_no_collision_and_the_robot_resumes():
    # The robot reaches x = 5 at about 5 s; the person crosses y = 3 there then.
    # A walker ignores the robot: the robot must see them and give way.
    person = Route([(5.0, 0.5), (5.0, 5.5)], start_time=3.0, speed=1.0)
    res = run(door_world(), straight_legs(), routes=[person], people_model="walkers")
    m = res.metrics
    assert m.success and m.collisions == []
    assert m.min_clearance_agents > 0
    # It slowed down for the person, then drove on at speed.
    tr = res.trajectory
    crossing = (tr[:, 0] > 3.0) & (tr[:, 0] < 8.0)
    assert tr[crossing, 4].min() < 0.4
    assert tr[tr[:, 0] > 10.0, 4].max() > 0.7
    # The person was seen: the gap got small, but stayed open.
    assert m.min_clearance_agents < 1.0


def test_corridor_blocked_for_a_while_the_robot_waits():
    # A robot stands in the 1.6 m corridor (too narrow to pass it) for 15 s,
    # then drives out of the far end and away.
    blocker = Route(
        [(10.0, 3.0), (17.5, 3.0), (17.5, 0.8)], waits=[15.0, 0.0, 0.0], kind="robot", speed=0.5
    )
    legs = [Leg("B", np.array([(1.0, 3.0), (19.0, 3.0)]))]
    res = run(corridor_world(), legs, routes=[blocker])
    m = res.metrics
    assert m.success and m.collisions == [], m.summary()
    assert m.min_clearance_walls > 0 and m.min_clearance_agents > 0
    tr = res.trajectory
    # It was held up: it waited (nearly stopped) while the corridor was blocked.
    waiting = (tr[:, 0] > 12.5) & (tr[:, 0] < 15.0)
    assert np.ptp(tr[waiting, 1]) < 0.5  # it moved less than half a metre
    assert tr[waiting, 1].max() < 10.0 - 0.6  # and stayed behind the blocker
    # Held up: about 5 s waiting, then behind the blocker (pushed to its
    # top speed, 0.65 m/s, by the robot at its back) to the corridor's end.
    assert m.time > 18.0 / 0.8 + 7.0


def test_same_seed_same_trajectory():
    world = door_world()
    routes = [
        Route([(3.0, 1.0), (3.0, 5.0)], loop="pingpong"),
        Route([(14.0, 5.0), (14.0, 1.0)], loop="pingpong"),
    ]
    a = run(world, straight_legs(), routes=routes, seed=4)
    b = run(world, straight_legs(), routes=routes, seed=4)
    c = run(world, straight_legs(), routes=routes, seed=5)
    assert np.array_equal(a.trajectory, b.trajectory)
    assert np.array_equal(a.agents, b.agents)
    assert not np.array_equal(a.agents, c.agents)  # person speeds are drawn from the seed


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("max_speed", -0.5),
        ("dt", 0.0),
        ("dt", 2.0),
        ("num_rays", 1),
        ("people", -1),
        ("person_patience", -0.5),
        ("person_give_up", 0.0),
        ("site_tolerance", float("nan")),
        ("person_speed", (1.5, 1.0)),
        ("max_accel", "fast"),
    ],
)
def test_bad_parameters_name_the_parameter(field, value):
    with pytest.raises(InputError) as e:
        SimConfig(**{field: value})
    assert e.value.field == field
    assert str(e.value).startswith(f"{field}: ")


def test_robot_wider_than_the_door():
    world = door_world(radius=0.3)
    with pytest.raises(InputError) as e:
        Simulation(
            world, straight_legs(), SimConfig(robot_radius=0.6), start=(1, 3, 0), robot_radius=0.3
        )
    assert e.value.field == "robot_radius"
    assert "does not fit" in str(e.value) and "leg 2" in str(e.value)


def test_route_through_a_wall_is_rejected():
    with pytest.raises(InputError) as e:
        run(door_world(), straight_legs(), routes=[Route([(8.0, 1.0), (12.0, 1.0)])])
    assert e.value.field == "routes[0]" and "wall" in str(e.value)


def test_head_on_with_a_person_in_a_hall_no_contact():
    """A person walks straight at the robot along its line: under the
    default model both give way and pass; nobody touches."""
    world = door_world()
    person = Route([(9.0, 3.0), (1.0, 3.0)], speed=1.0)
    legs = [Leg("A", np.array([(1.0, 3.0), (8.5, 3.0)]))]
    res = run(world, legs, routes=[person])
    m = res.metrics
    assert m.success and m.collisions == [], m.summary()
    assert m.min_clearance_agents > 0.05


def test_person_standing_on_the_path_for_20_s_then_the_robot_carries_on():
    """Someone stands in the middle of the 1.6 m corridor for 20 s (too
    narrow to pass): the robot waits before them (standing, or in its wait
    recovery) and carries on once the person has walked away, without
    touching them."""
    person = Route([(10.0, 3.0), (17.5, 3.0), (17.5, 0.8)], waits=[20.0, 0.0, 0.0], speed=1.0)
    legs = [Leg("B", np.array([(1.0, 3.0), (19.0, 3.0)]))]
    res = run(corridor_world(), legs, routes=[person], people_model="walkers")
    m = res.metrics
    assert m.success, m.summary()
    assert m.collisions_by_robot == []
    tr = res.trajectory
    standing = tr[:, 0] < 20.0
    # Before them until they go: within 1 m for at least 6 s, never past.
    assert (tr[standing, 1] < 10.0 - 0.5).all()
    near = standing & (tr[:, 1] > 10.0 - 1.55)
    assert near.sum() * res.config.dt >= 6.0
    assert m.min_clearance_agents > 0.05 and m.time > 20.0


def test_keepout_disc_the_guide_would_clip_is_respected():
    """The guide cuts across a keep-out disc (an avoided site's): the
    reactive layer steers round it and the run records no entry; given no
    way round, driving in would fail the run and the report says where."""
    from missionplan.sim import StaticMap

    world = StaticMap.from_boxes((0, 0, 20, 6), [], 0.3)
    # The guide (as the roadmap gives it) goes round the disc; the straight
    # line to the site, in sight past the walls, would cut 0.4 m into it.
    legs = [Leg("A", np.array([(1.0, 3.0), (8.5, 2.4), (11.5, 2.4), (19.0, 3.0)]))]
    sim = Simulation(
        world,
        legs,
        SimConfig(),
        start=(1.0, 3.0, 0.0),
        robot_radius=0.3,
        avoid_discs={"X": (10.0, 3.6, 1.0)},
    )
    res = sim.run()
    m = res.metrics
    assert m.success and m.keepout_entries == [], m.summary()
    d = np.hypot(res.trajectory[:, 1] - 10.0, res.trajectory[:, 2] - 3.6)
    assert d.min() >= 1.0
    # Without the reactive layer's keep-out (the navigator told nothing of
    # the disc) the robot cuts the corner through it: the run fails and
    # says where and how deep.
    sim = Simulation(
        world,
        legs,
        SimConfig(),
        start=(1.0, 3.0, 0.0),
        robot_radius=0.3,
        avoid_discs={"X": (10.0, 3.6, 1.0)},
    )
    sim.navigator.keepout_discs = np.zeros((0, 3))
    m = sim.run().metrics
    assert not m.success and m.keepout_entries
    e = m.keepout_entries[0]
    assert "avoided site X" in e.region and e.depth > 0.2
    assert m.stop_reason.startswith("keep-out entered")


def test_backs_up_when_boxed_in_front():
    """Driving into a dead end whose mouth a walker then closes, the robot
    backs up (reversing slowly) as one of its recoveries."""
    person = Route([(9.0, 3.0), (12.0, 3.0)], start_time=0.0, waits=[0.0, 60.0], speed=0.6)
    legs = [Leg("B", np.array([(1.0, 3.0), (19.0, 3.0)]))]
    res = run(corridor_world(), legs, routes=[person], people_model="walkers", max_time=60.0)
    m = res.metrics
    used = [r["behaviour"] for r in m.recoveries]
    assert "backup" in used, m.summary()
    assert (res.trajectory[:, 4] < -0.05).any()  # it did reverse
    assert res.trajectory[:, 4].min() >= -0.15 - 1e-9  # slowly
    assert m.collisions_by_robot == []


def test_crossing_at_a_door_robot_and_person_both_get_through():
    """The robot drives east through the 1 m door while a person walks west
    through it: one waits or gives way, both get through, nobody touches."""
    world = door_world()
    person = Route([(14.0, 3.2), (10.0, 3.0), (4.0, 3.0)], speed=1.1)
    res = run(world, straight_legs(), routes=[person])
    m = res.metrics
    assert m.success and m.collisions == [], m.summary()
    assert res.agents[-1, 0, 0] < 5.0  # the person got through too


@pytest.mark.parametrize(("people", "robots"), [(10, 0), (10, 1)])
def test_the_runs_that_used_to_get_stuck_now_succeed(people, robots):
    """Office mission 7: with 10 people and seed 5 the robot used to stand at
    L2's door jamb until the time limit, and with 10 people and one other
    robot (seed 1) in the corner of L1's room for 500 s."""

    from missionplan.sim import simulate

    seed = 5 if robots == 0 else 1
    mission = EXAMPLES / "office_mission7.mission"
    m = simulate(
        mission, SimConfig(people=people, robots=robots, seed=seed), baseline=False
    ).metrics
    assert m.success, m.summary()
    assert m.collisions_by_robot == []
    assert m.time < 300.0


@pytest.mark.parametrize("wait", [5.5, 5.75, 6.0])
def test_a_walker_stepping_into_the_robot_meets_it_standing(wait):
    """Someone stands just beside the robot's way and, as it comes by,
    walks off across it at 1.3 m/s, not looking: the robot cannot avoid
    being walked into, but it must not be driving towards them when they
    meet (it used to pass at 0.25-0.5 m/s and meet them closing at
    0.15-0.23 m/s)."""
    world = door_world()
    person = Route([(5.0, 2.4), (5.0, 5.5)], waits=[wait, 0.0], speed=1.3)
    legs = [Leg("A", np.array([(1.0, 3.0), (8.5, 3.0)]))]
    m = run(world, legs, routes=[person], people_model="walkers").metrics
    assert m.success, m.summary()
    assert m.collisions_robot_moving_towards == [], m.collisions


def test_a_dense_crowd_in_the_pillar_sandbox_seed_10_now_succeeds():
    """The TurtleBot3 sandbox with 40 people (2 per m^2) who see the robot,
    seed 10: with people predicted 1 s ahead their predicted discs shut the
    robot's cone and it ran out of time (147 s) on the way to NORTH; with
    0.5 s it gets round, touching nobody while driving at them."""

    from missionplan.sim import simulate

    mission = EXAMPLES / "tb3_sandbox.mission"
    m = simulate(mission, SimConfig(people=40, seed=10), baseline=False).metrics
    assert m.success, m.summary()
    assert m.collisions_by_robot == [] and m.collisions_robot_moving_towards == []


def cap_navigator(**cfg):
    """The navigator of a robot of radius 0.3 m at (1, 3) heading east in
    the door world, for the tests of the contact cap and the wall monitor
    (``cfg``: simulation settings)."""
    return Simulation(
        door_world(), straight_legs(), SimConfig(**cfg), start=(1.0, 3.0, 0.0), robot_radius=0.3
    ).navigator


def test_someone_walking_past_close_ahead_slows_the_robot_more_than_someone_standing():
    """A walker turns at a point of its way at full speed, so someone
    walking past just ahead of the robot may come straight at it: the robot
    drives towards them no faster than it could slow to a crawl should they
    turn at their walking speed (it used to assume 0.5 m/s for everyone
    walking past, and in the TurtleBot3 sandbox met one who turned at
    1.2 m/s while it still drove at them)."""
    nav = cap_navigator()
    ahead = np.array([[1.0 + 0.3 + 0.25 + 0.4, 3.0]])  # 0.4 m in front
    radii = np.array([0.25])
    standing = nav._contact_cap(0.0, ahead, radii, np.array([[0.0, 0.0]]))
    strolling = nav._contact_cap(0.0, ahead, radii, np.array([[0.0, 0.5]]))
    walking = nav._contact_cap(0.0, ahead, radii, np.array([[0.0, 1.2]]))
    assert 0.0 < walking < standing
    assert strolling == pytest.approx(standing)  # slower than someone setting off
    # Walking away from the robot as fast: the same cap (they may turn back).
    away = nav._contact_cap(0.0, ahead, radii, np.array([[1.2, 0.0]]))
    assert away == pytest.approx(walking)


@pytest.mark.parametrize("turn", [0.0, 1.5])
def test_someone_beside_the_robot_coming_round_its_edge_meets_a_crawl(turn):
    """Someone touching the robot's side who walks round its edge towards
    its front (or whom the robot turns towards) is in its way by the end of
    the step: driving at the cap for that step, the robot closes on them
    where they are then at no more than the crawl the cap allows
    (CONTACT_CLOSING). The cap used to take the bearing at the middle of the
    step (80 degrees off the heading: 0.17 m/s for someone walking round);
    in the sandbox the robot met such a walker closing at 0.058 m/s."""
    nav = cap_navigator()
    dt = nav.config.dt
    bearing = math.radians(80.0)
    reach = 0.3 + 0.25 + 0.01
    person = np.array([[1.0 + reach * math.cos(bearing), 3.0 + reach * math.sin(bearing)]])
    # Round the robot's edge towards its front at 1.2 m/s (or standing when
    # the robot turns towards them).
    tangent = np.array([[math.sin(bearing), -math.cos(bearing)]])
    vel = tangent * (1.2 if turn == 0.0 else 0.0)
    v = nav._contact_cap(turn, person, np.array([0.25]), vel)
    assert v > 0.0
    # Where they are at the end of the step, against the heading then.
    there = person[0] + vel[0] * dt
    rel = there - (1.0 + v * dt, 3.0)
    heading = turn * dt
    closing = v * (rel @ (math.cos(heading), math.sin(heading))) / np.hypot(*rel)
    assert closing <= CONTACT_CLOSING + 0.002


def test_a_walker_coming_round_the_robot_in_the_sandbox_meets_a_crawl():
    """The TurtleBot3 sandbox with 20 walkers, seed 17: at 216 s a walker
    touching the robot's side slid round it into its way while it drove at
    0.3 m/s, and they met with the robot closing at 0.058 m/s."""

    from missionplan.sim import simulate

    mission = EXAMPLES / "tb3_sandbox.mission"
    cfg = SimConfig(people=20, seed=17, people_model="walkers", max_time=220.0)
    m = simulate(mission, cfg, baseline=False).metrics
    assert m.time > 216.0
    assert m.collisions_robot_moving_towards == [], m.collisions_robot_moving_towards


def test_a_walker_turning_at_the_robot_in_the_sandbox_meets_it_standing():
    """The TurtleBot3 sandbox with 10 walkers, seed 14: at 114.5 s a walker
    beside the robot turned at a point of its way and came at it at
    1.2 m/s while it drove at 0.37 m/s towards them; it could not brake in
    time and met them closing at 0.07 m/s."""

    from missionplan.sim import simulate

    mission = EXAMPLES / "tb3_sandbox.mission"
    cfg = SimConfig(people=10, seed=14, people_model="walkers")
    m = simulate(mission, cfg, baseline=False).metrics
    assert m.success, m.summary()
    assert m.collisions_robot_moving_towards == [], m.collisions


@pytest.mark.parametrize("turn", [-1.5, -0.8, 0.8, 1.5])
@pytest.mark.parametrize("side", [0.005, 0.02, 0.06])
def test_turning_into_a_wall_at_full_speed_the_robot_stops_short_of_it(side, turn):
    """The wall monitor keeps the robot off walls however it is steered:
    a robot told every step to drive at full speed while turning (towards
    the door's wall or away from it, starting beside it or heading at it)
    never touches the wall, without a safety margin. The monitor used to
    check a straight braking distance at the step's heading and let the
    robot brake while it still turned, and once it touched let any
    command through: here it drove into the wall (and in a trial in the
    sandbox without the margin it grazed a pillar 0.6 mm deep)."""
    nav = cap_navigator(safety_margin=0.0)
    robot, static = nav.robot, nav.static
    worst = math.inf
    # Beside the wall's east face (x = 10.2), heading north along it, and
    # in front of its west face heading at it from 45 degrees.
    for x, y, theta in [(10.5 + side, 1.0, math.pi / 2), (9.3 - side, 1.5, math.radians(45))]:
        robot.x, robot.y, robot.theta, robot.v, robot.w = x, y, theta, 0.6, turn
        for _ in range(60):
            v, w = nav._wall_safe(robot.max_speed, turn)
            robot.step(v, w, nav.config.dt)
            worst = min(worst, static.clearance(robot.x, robot.y) - robot.radius)
    assert worst >= -1e-6


def test_the_wall_monitor_looks_past_the_stop_in_the_direction_of_travel():
    """3 mm from a wall in front, backing up slowly is allowed and driving
    on is not; and stopping from a backup there, the robot may turn as it
    stops (the check of where braking ends looks 1 cm on the way the robot
    moves; it used to look forwards when a backing robot was told to stop,
    into the wall, and refused the turn)."""
    nav = cap_navigator(safety_margin=0.0)
    robot = nav.robot
    robot.x, robot.y, robot.theta, robot.v, robot.w = 9.8 - 0.3 - 0.003, 1.5, 0.0, 0.0, 0.0
    assert nav._wall_safe(-0.05, 0.0) == (-0.05, 0.0)
    assert nav._wall_safe(0.05, 0.0) == (0.0, 0.0)
    robot.v = -0.05  # backing up
    assert nav._wall_safe(0.0, 0.5) == (0.0, 0.5)


def test_the_wall_monitor_brakes_to_a_standstill_however_weak_the_brakes():
    """With weak brakes (0.05 m/s^2: 6.4 m to stop from 0.8 m/s) and a wall
    6 m ahead, no command that keeps the robot at speed passes the wall
    monitor: it follows the braking to the stop (it used to give up after
    100 steps, 5.5 m, and let the robot on). Brakes too weak to stop within
    1,000 steps are refused as bad input."""
    nav = cap_navigator(safety_margin=0.0, max_decel=0.05)
    robot = nav.robot
    robot.x, robot.y, robot.theta, robot.v, robot.w = 9.8 - 0.3 - 6.0, 1.5, 0.0, 0.8, 0.0
    assert nav._wall_safe(0.8, 0.0) == (0.0, 0.0)
    robot.x -= 1.0  # 7 m: room to stop
    assert nav._wall_safe(0.8, 0.0) == (0.8, 0.0)
    with pytest.raises(InputError, match="max_decel: braking from 0.8 m/s at 0.001 m/s"):
        SimConfig(max_decel=0.001)
