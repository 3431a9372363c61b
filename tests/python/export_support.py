"""A small scenario and its plan, shared by the pose and export tests, and
where the shared interchange schemas are (``$MISSIONPLAN_SCHEMAS``, else
``../shared/schemas`` beside the repository, as for the benchmarks)."""

from __future__ import annotations

import os
from pathlib import Path

from missionplan.planning import ScenarioPlanner
from missionplan.scenario import parse_scenario

ROOT = Path(__file__).resolve().parents[2]

# Two rooms joined by a gap at the top of the wall; A has no heading (it faces
# the way the robot arrives), B has one, dwell and action travel with C.
ROOMS = """\
name: export rooms
map name: floor_2
bounds: 0 0 12 8
box: 5.8 0 6.2 6.8          # the wall between the rooms (gap above y = 6.8)
robot radius: 0.25
start: 1 1 heading 0
site A: 3 6
site B: 10 1 heading 90 dwell 4
site C: 10 6 action photograph dwell 2.5
site L: 3 3
avoid: L
keepout radius: 0.8
mission:
    A
    B
    C

[planner]
milestones: 300
seed: 2
"""


def rooms_scenario(text: str = ROOMS, name: str = "rooms.mission"):
    return parse_scenario(text, name)


def rooms_planned(text: str = ROOMS):
    return ScenarioPlanner(rooms_scenario(text), cache=False).plan(seed=1)


def schemas_dir() -> Path | None:
    """The shared schemas folder (``vda5050/``, ``nav2/``), or None."""
    env = os.environ.get("MISSIONPLAN_SCHEMAS")
    candidates = [Path(env)] if env else []
    candidates += [p / "shared" / "schemas" for p in ROOT.parents]
    for c in candidates:
        if (c / "vda5050").is_dir() and (c / "nav2").is_dir():
            return c
    return None
