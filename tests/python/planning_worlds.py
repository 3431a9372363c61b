"""A small scenario and its helpers, shared by the planning tests (and
the command-line tests that plan)."""

from __future__ import annotations

from pathlib import Path

from missionplan.scenario import parse_scenario

# Two rooms joined by a 1 m gap at the top of a wall; C sits behind a second
# wall in the east room, so the west-to-east legs cannot go straight.
TWO_ROOMS = """\
name: two rooms
bounds: 0 0 12 8
box: 5.8 0 6.2 6.8          # the wall between the rooms (gap above y = 6.8)
box: 8 2 8.3 8              # a wall in the east room
robot radius: 0.25
start: 1 1
site A: 3 6
site B: 10 1
site C: 10.5 6.5
site D: 2 2
site L: 3 3
avoid: L
keepout radius: 0.8
mission:
    A | D
    B & C
    !L & D

[planner]
milestones: 400
seed: 2
"""


def scenario(text: str = TWO_ROOMS, tmp_path: Path | None = None):
    return parse_scenario(text, "two.mission", base_dir=str(tmp_path) if tmp_path else None)


def write(tmp_path: Path, text: str = TWO_ROOMS, name: str = "two.mission") -> str:
    p = tmp_path / name
    p.write_text(text)
    return str(p)
