"""Ray casting (boxes, segments, bounds, discs), the clearance of a
direction for a disc, and the world's static clearance."""

from __future__ import annotations

import math

import numpy as np
import pytest
from sim_worlds import door_world

from missionplan.sim.navigator import direction_clearance, resample
from missionplan.sim.sensor import (
    RangeSensor,
    Scan,
    cast_bounds,
    cast_boxes,
    cast_discs,
    cast_segments,
)
from missionplan.sim.world import StaticMap


def test_boxes_slab_method():
    boxes = np.array([[2.0, -1.0, 3.0, 1.0], [-4.0, -1.0, -3.0, 1.0]])
    angles = np.array([0.0, math.pi, math.pi / 2, math.atan2(1, 2.5)])
    d = cast_boxes(0.0, 0.0, angles, boxes, 10.0)
    assert d[0] == pytest.approx(2.0)
    assert d[1] == pytest.approx(3.0)
    assert d[2] == pytest.approx(10.0)  # straight up: nothing
    # Towards (2.5, 1): enters the box's left face at x = 2, y = 0.8.
    assert d[3] == pytest.approx(math.hypot(2.0, 0.8))
    # From inside a box: 0.
    assert cast_boxes(2.5, 0.0, angles, boxes, 10.0).max() == 0.0


def test_axis_parallel_rays_and_range():
    boxes = np.array([[-0.5, 4.0, 0.5, 5.0]])
    d = cast_boxes(0.0, 0.0, np.array([math.pi / 2, -math.pi / 2]), boxes, 10.0)
    assert d[0] == pytest.approx(4.0) and d[1] == 10.0
    assert cast_boxes(0.0, 0.0, np.array([math.pi / 2]), boxes, 3.0)[0] == 3.0


def test_segments_and_bounds():
    seg = np.array([[1.0, -1.0, 1.0, 1.0]])
    d = cast_segments(0.0, 0.0, np.array([0.0, math.pi / 4, math.pi]), seg, 5.0)
    assert d[0] == pytest.approx(1.0) and d[1] == pytest.approx(math.sqrt(2)) and d[2] == 5.0
    b = cast_bounds(
        1.0, 1.0, np.array([0.0, math.pi / 2, math.pi, -math.pi / 2]), (0, 0, 4, 3), 9.0
    )
    assert b == pytest.approx([3.0, 2.0, 1.0, 1.0])


def test_discs_nearest_and_index():
    centers = np.array([[3.0, 0.0], [6.0, 0.0], [0.0, -2.0]])
    radii = np.array([0.5, 0.5, 0.25])
    d, idx = cast_discs(0.0, 0.0, np.array([0.0, math.pi / 2, -math.pi / 2]), centers, radii, 10.0)
    assert d[0] == pytest.approx(2.5) and idx[0] == 0
    assert d[1] == 10.0 and idx[1] == -1
    assert d[2] == pytest.approx(1.75) and idx[2] == 2


def test_sensor_combines_walls_and_people():
    world = door_world()
    sensor = RangeSensor(world, 5, math.radians(40), 8.0)
    s = sensor.scan(5.0, 1.5, 0.0, np.array([[7.0, 1.5]]), np.array([0.25]))
    assert s.ranges[2] == pytest.approx(1.75)  # the person, straight ahead
    assert s.agent[2] == 0 and s.static[2] == pytest.approx(4.8)  # the wall at x = 9.8 behind
    assert (s.ranges <= s.static + 1e-12).all()


def test_direction_clearance_for_a_disc():
    # A single point 2 m ahead: straight ahead a disc of radius 0.5 stops at 1.5;
    # sideways (90 degrees) it is never touched.
    scan = Scan(np.array([0.0]), np.array([2.0]), np.array([2.0]), np.array([-1]))
    c = direction_clearance(scan, np.array([0.0, math.pi / 2, math.atan2(0.3, 2.0)]), 0.5, 5.0)
    assert c[0] == pytest.approx(1.5)
    assert c[1] == 5.0
    lat = 2.0 * math.sin(math.atan2(0.3, 2.0))
    fwd = 2.0 * math.cos(math.atan2(0.3, 2.0))
    assert c[2] == pytest.approx(fwd - math.sqrt(0.25 - lat * lat))


def test_static_clearance_and_resample():
    world = door_world()
    assert world.clearance(5.0, 3.0) == pytest.approx(3.0)  # the floor and ceiling at 3 m
    assert world.clearance(9.0, 1.0) == pytest.approx(0.8)
    assert world.clearance(10.0, 1.0) == 0.0
    seg = StaticMap((0, 0, 10, 10), np.zeros((0, 4)), np.array([[5.0, 0, 5, 10]]), None)
    assert seg.clearance(4.0, 5.0) == pytest.approx(1.0)
    r = resample(np.array([(0, 0), (1, 0), (1, 1)]), 0.3)
    assert np.allclose(r[0], (0, 0)) and np.allclose(r[-1], (1, 1))
    assert np.hypot(*np.diff(r, axis=0).T).max() <= 0.3 + 1e-12
