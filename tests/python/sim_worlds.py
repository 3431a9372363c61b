"""Small hand-made worlds and scenarios shared by the simulation tests."""

from __future__ import annotations

import numpy as np

from missionplan.scenario import parse_scenario
from missionplan.sim import Leg, StaticMap

# A 20 m x 6 m hall split by a wall at x = 10 with a 1 m door at y 2.5..3.5.
DOOR_WALL = [(9.8, 0.0, 10.2, 2.5), (9.8, 3.5, 10.2, 6.0)]


def door_world(radius: float = 0.3) -> StaticMap:
    return StaticMap.from_boxes((0, 0, 20, 6), DOOR_WALL, radius)


def straight_legs() -> list[Leg]:
    """Start (1, 3) -> A (6, 3) -> B (18, 3), through the door."""
    return [
        Leg("A", np.array([(1.0, 3.0), (6.0, 3.0)])),
        Leg("B", np.array([(6.0, 3.0), (10.0, 3.0), (18.0, 3.0)])),
    ]


def corridor_world() -> StaticMap:
    """A 1.6 m wide corridor (y 2.2..3.8) from x = 4 to x = 16."""
    return StaticMap.from_boxes((0, 0, 20, 6), [(4, 0, 16, 2.2), (4, 3.8, 16, 6)], 0.3)


def distance_to_polyline(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    a, b = poly[:-1][None], poly[1:][None]
    p = points[:, None, :]
    e = b - a
    u = np.clip(((p - a) * e).sum(-1) / np.maximum((e * e).sum(-1), 1e-12), 0, 1)
    d = p - (a + u[..., None] * e)
    return np.hypot(d[..., 0], d[..., 1]).min(axis=1)


# Two rooms joined by a 1.2 m door; A (west of B's room) is the cheaper
# choice for the first task, so blocking A forces B.
TWO_ROOMS = """\
name: two rooms (simulation)
bounds: 0 0 14 8
box: 6.8 0 7.2 3.0          # the wall between the rooms, door at y 3..4.2
box: 6.8 4.2 7.2 8
robot radius: 0.3
start: 1.5 4
site A: 10 6.5
site B: 12.5 1.0
site C: 3 6.5
mission:
    A | B
    C

[planner]
milestones: 300
seed: 1
"""


def two_rooms(mission: str | None = None, radius: float | None = None):
    text = TWO_ROOMS
    if mission is not None:
        text = text.replace("    A | B\n    C\n", "".join(f"    {t}\n" for t in mission.split(";")))
    if radius is not None:
        text = text.replace("robot radius: 0.3", f"robot radius: {radius}")
    return parse_scenario(text, "two.mission")
