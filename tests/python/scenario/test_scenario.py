"""The scenario language: what it reads, and every error at file:line:column."""

from __future__ import annotations

import math

import pytest
from prop_support import EXAMPLES

import missionplan as mp
from missionplan.scenario import ScenarioError, load_scenario, parse_scenario

FULL = """\
# A full scenario
name: Two rooms
bounds: 0 0 10 10
box: 4 0 5 8                 # a wall
polygon: 6 6, 7 6, 6.5 7
Robot Radius 0.2             # colon optional, keywords in any case
start: (1, 1) heading 45
site A: 8 1
site B 8, 9 heading -90
site L: 2 8
avoid: L
keepout radius: 0.8
mission:
    A & B
    (A |
       B)                    # an open parenthesis continues the task
    <>B ; A

[planner]
milestones: 300
k: 8
sampler: uniform 0.6, bridge 0.4
seed: 3
expansion: 500
attach: 6
shortcut: no
"""


def parse(text: str, path: str = "s.mission", base_dir: str | None = None):
    return parse_scenario(text, path, base_dir=base_dir)


def test_full_scenario():
    sc = parse(FULL)
    assert sc.name == "Two rooms"
    assert sc.bounds == (0, 0, 10, 10)
    assert [(b.xmin, b.ymin, b.xmax, b.ymax) for b in sc.boxes] == [(4, 0, 5, 8)]
    assert sc.polygons[0].points == ((6, 6), (7, 6), (6.5, 7))
    assert sc.robot_radius == 0.2
    assert sc.start == (1, 1) and sc.start_heading == pytest.approx(math.pi / 4)
    assert sc.site_names == ["A", "B", "L"]
    assert sc.site("B").point == (8, 9) and sc.site("B").heading == pytest.approx(-math.pi / 2)
    assert sc.site("A").heading is None
    assert sc.avoid == ["L"] and sc.keepout_radius == 0.8
    assert sc.mission == "A & B ; (A | B) ; <>B ; A"
    p = sc.planner
    assert (p.milestones, p.neighbors, p.seed, p.expansion, p.attach, p.shortcut) == (
        300,
        8,
        3,
        500,
        6,
        False,
    )
    assert (p.uniform, p.bridge, p.gaussian, p.obstacle) == (0.6, 0.4, 0.0, 0.0)
    assert sc.site("A").location.line == 8
    assert sc.warnings == []


def test_mission_on_one_line_and_nested_form():
    base = "bounds: 0 0 5 5\nrobot radius: 0.1\nstart: 1 1\nsite A: 2 2\nsite B: 3 3\n"
    assert parse(base + "mission: A ; B\n").mission == "A ; B"
    sc = parse(base + "mission: <>((A) & <>(B))\n")
    assert mp.compile_mission(sc.mission, sc.site_names).num_tasks == 2
    # A trailing operator continues onto the next line.
    assert parse(base + "mission:\n  A &\n  B\n  A\n").mission == "A & B ; A"


def test_mission_columns_map_back_to_the_file():
    sc = parse(FULL)
    # "B)" is on line 16 at column 8; in the mission text it starts at offset 12.
    col = sc.mission.index("B)") + 1
    loc = sc.mission_location(col)
    assert (loc.line, loc.column) == (16, 8)


def test_headings_and_defaults():
    sc = parse(
        "bounds: 0 0 5 5\nrobot radius: 0.1\nstart: 1 1\nsite A: 2 2 heading 180\nmission: A\n"
    )
    assert sc.site("A").heading == pytest.approx(math.pi)
    assert sc.avoid == [] and sc.planner.milestones == 1000 and sc.keepout_radius == 1.0


def test_warnings_are_located():
    sc = parse(
        "bounds: 0 0 5 5\nrobot radius: 0.1\nstart: 1 1\nsite A: 2 2\nsite B: 3 3\n"
        "mission:\n    B & A | B\n"
    )
    assert len(sc.warnings) == 1 and sc.warnings[0].startswith("s.mission:7:")


BASE = """\
bounds: 0 0 10 10
robot radius: 0.2
start: 1 1
site A1: 8 1
site R2: 8 9
"""


@pytest.mark.parametrize(
    ("extra", "line", "column", "reason"),
    [
        # Unknown sites in the mission, with a suggestion, on the right line.
        ("mission:\n    A1 ;\n    R2 & R3\n", 8, 10, "unknown site 'R3'; did you mean 'R2'?"),
        ("mission: A1 & A2\n", 6, 15, "unknown site 'A2'; did you mean 'A1'?"),
        ("mission:\n    A1 & (R2 |\n      Q9)\n", 8, 7, "unknown site 'Q9'"),
        # The mission's own syntax errors, and tasks that can never be done.
        ("mission:\n    A1 &\n", 7, 9, "expected a site name"),
        ("mission:\n    A1 ; ;\n    R2\n", 7, 10, "empty task"),
        ("mission:\n    A1\n    R2 & !R2\n", 8, 5, "task 2 (R2 & !R2) can never be done"),
        ("avoid: R2\nmission:\n    A1\n    R2\n", 9, 5, "needs the avoided site R2"),
        ("mission:\n", 6, 9, "expected the mission"),
        # Sites.
        ("site A1: 2 2\nmission: A1\n", 6, 6, "duplicate site 'A1' (first defined at line 4)"),
        ("site B: 2 x\nmission: A1\n", 6, 11, "expected a number (site B y), found 'x'"),
        ("site B: 2.5.1 2\nmission: A1\n", 6, 9, "expected a number (site B x), found '2.5.1'"),
        ("site 9B: 2 2\nmission: A1\n", 6, 6, "expected a site name"),
        ("site B: 2 2 3\nmission: A1\n", 6, 13, "unexpected '3'"),
        ("site B: (2, 2\nmission: A1\n", 6, 14, "expected ')'"),
        ("site B: 2 2 heading east\nmission: A1\n", 6, 21, "heading in degrees"),
        # Other entries.
        ("sites B: 2 2\nmission: A1\n", 6, 1, "unknown entry 'sites'; did you mean 'site'?"),
        ("start: 2 2\nmission: A1\n", 6, 1, "duplicate 'start' (first given at line 3)"),
        ("avoid: Q1\nmission: A1\n", 6, 8, "unknown site 'Q1' in avoid"),
        ("keepout radius: -1\nmission: A1\n", 6, 17, "must be >= 0"),
        ("box: 1 1 0 2\nmission: A1\n", 6, 6, "XMIN < XMAX"),
        ("polygon: 1 1, 2 2\nmission: A1\n", 6, 10, "at least 3 points"),
        ("robot: 1\nmission: A1\n", 6, 6, "expected 'robot radius: R'"),
        ("map: nowhere.yaml\nmission: A1\n", 6, 6, "map file not found: nowhere.yaml"),
        # [planner].
        ("mission: A1\n[planner]\nmilestones: 2.5\n", 8, 13, "expected a whole number"),
        ("mission: A1\n[planner]\nmilestones: 0\n", 8, 13, "must be at least 1"),
        ("mission: A1\n[planner]\nsampler: uniform 0\n", 8, 10, "at least one sampler weight"),
        ("mission: A1\n[planner]\nsampler: magic 1\n", 8, 10, "unknown sampler 'magic'"),
        ("mission: A1\n[planner]\nshortcut: maybe\n", 8, 11, "expected yes or no"),
        ("mission: A1\n[planner]\nsite X: 1 1\n", 8, 1, "scenario entries go before"),
        ("mission: A1\n[planner]\nmilestone: 10\n", 8, 1, "did you mean 'milestones'?"),
        ("mission: A1\n[solver]\n", 7, 2, "unknown section [solver]"),
    ],
)
def test_located_errors(extra, line, column, reason):
    with pytest.raises(ScenarioError) as e:
        parse(BASE + extra)
    err = e.value
    assert isinstance(err, mp.InputError)
    assert reason in str(err), str(err)
    assert (err.line, err.column) == (line, column), str(err)
    assert str(err).startswith(f"s.mission:{line}:{column}: ")


@pytest.mark.parametrize(
    ("text", "reason"),
    [
        (
            "robot radius: 0.2\nstart: 1 1\nsite A: 1 1\nmission: A\n",
            "missing 'map: FILE.yaml' or 'bounds",
        ),
        ("bounds: 0 0 1 1\nstart: 1 1\nsite A: 1 1\nmission: A\n", "missing 'robot radius"),
        ("bounds: 0 0 1 1\nrobot radius: 0.1\nsite A: 1 1\nmission: A\n", "missing 'start"),
        ("bounds: 0 0 1 1\nrobot radius: 0.1\nstart: 1 1\nsite A: 1 1\n", "missing 'mission:'"),
        ("bounds: 0 0 1 1\nrobot radius: 0.1\nstart: 1 1\nmission: A\n", "no sites"),
    ],
)
def test_missing_entries_name_the_file(text, reason):
    with pytest.raises(ScenarioError) as e:
        parse(text)
    assert str(e.value).startswith("s.mission: ") and reason in str(e.value)


def test_malformed_map_yaml_is_reported_in_the_map_file(tmp_path):
    (tmp_path / "m.yaml").write_text("image: m.pgm\nresolution: fast\norigin: [0, 0, 0]\n")
    with pytest.raises(ScenarioError) as e:
        parse(BASE + "map: m.yaml\nmission: A1\n", base_dir=str(tmp_path))
    msg = str(e.value)
    assert msg.startswith(f"{tmp_path / 'm.yaml'}:2:13: resolution: expected a number")
    assert "the map named at s.mission:6:6" in msg


def test_files(tmp_path):
    with pytest.raises(ScenarioError, match="scenario file not found"):
        load_scenario(tmp_path / "none.mission")
    with pytest.raises(ScenarioError, match="is a directory"):
        load_scenario(tmp_path)
    (tmp_path / "bin.mission").write_bytes(b"\xff\xfe\x00")
    with pytest.raises(ScenarioError, match="not a UTF-8"):
        load_scenario(tmp_path / "bin.mission")


def test_map_path_is_relative_to_the_scenario_file(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    sc = load_scenario(EXAMPLES / "office_mission7.mission")
    assert sc.map is not None and sc.bounds == (0.0, 0.0, 40.0, 26.0)


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.mission")), ids=lambda p: p.name)
def test_examples_parse(path):
    sc = load_scenario(path)
    assert sc.sites and sc.mission and sc.name
    assert sc.warnings == []
    if path.name.startswith(("depot", "warehouse")):
        assert len(sc.sites) >= 10


def test_office_examples_hold_the_papers_missions():
    texts = {p.stem: load_scenario(p).mission for p in EXAMPLES.glob("office_*.mission")}
    assert texts["office_mission7"] == "<>((L1 & L2 & L3) & <>((R1 | R2) & <>(H)))"
    assert texts["office_mission8"] == "(S1 | S2) & (P1 | P2) & !L ; (M1 | M2) & !L ; O & !L"
    assert texts["office_mission9"] == "atleast(2, A1, A2, A3) & (R1 | R2) ; C ; H"
    assert load_scenario(EXAMPLES / "office_mission9.mission").avoid == ["L"]
    assert texts["office_task3"] == "L1 & L2 & L3"
    assert texts["office_task4"] == "atleast(2, A1, A2, A3) & (R1 | R2) & !L"
    assert texts["office_task5"] == "(S1 | S2) & (P1 | P2)"


def test_an_indented_entry_ends_the_mission():
    sc = parse(BASE + "mission:\n    A1\n    R2\n    site X: 1 2\n    avoid: X\n")
    assert sc.mission == "A1 ; R2" and sc.avoid == ["X"] and sc.site("X").point == (1, 2)
