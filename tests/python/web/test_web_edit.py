"""missionplan.web.edit: the page's edits change only the lines they touch,
keep comments, and give text that the scenario parser reads as meant."""

from __future__ import annotations

import math

import pytest
from prop_support import EXAMPLES

from missionplan.errors import InputError
from missionplan.scenario import parse_scenario
from missionplan.web import edit

TEXT = """\
# a small room
bounds: 0 0 10 8
robot radius: 0.3
start: 1 1            # the dock

site A: 2 2           # first
site B: 5 5 heading 90 dwell 3
box: 4 0 4.5 3

mission:
    A            # then
    B
avoid: C
site C: 8 6

[planner]
milestones: 300
seed: 2
"""


def parse(text: str):
    return parse_scenario(text, "t.mission")


def test_moving_a_site_rewrites_only_its_line_and_keeps_its_comment_and_options():
    out = edit.set_site(TEXT, "B", 6.25, 4)
    before, after = TEXT.splitlines(), out.splitlines()
    changed = [i for i, (a, b) in enumerate(zip(before, after, strict=True)) if a != b]
    assert len(changed) == 1
    assert after[changed[0]] == "site B: 6.25 4 heading 90 dwell 3"
    sc = parse(out)
    b = sc.site("B")
    assert (b.x, b.y, b.dwell) == (6.25, 4, 3)
    assert math.isclose(math.degrees(b.heading), 90)
    assert "site A: 2 2           # first" in out


def test_heading_is_set_removed_or_kept():
    out = edit.set_site(TEXT, "A", 2, 2, heading=math.radians(-45))
    assert "site A: 2 2 heading 315 # first" in out
    assert math.isclose(parse(out).site("A").heading, math.radians(315))
    out = edit.set_site(out, "A", 2, 2, heading=None)
    assert parse(out).site("A").heading is None


def test_a_new_site_goes_after_the_last_site_line():
    out = edit.set_site(TEXT, "D", 3, 7, heading=None)
    lines = out.splitlines()
    assert lines[lines.index("site C: 8 6") + 1] == "site D: 3 7"
    assert parse(out).site("D").point == (3, 7)


def test_rename_renames_in_avoid_and_refuses_a_taken_name():
    out = edit.set_site(TEXT, "C", 8, 6, new_name="Wet")
    sc = parse(out)
    assert "Wet" in sc.site_names and sc.avoid == ["Wet"]
    with pytest.raises(InputError, match="already a site A"):
        edit.set_site(TEXT, "B", 1, 1, new_name="A")
    with pytest.raises(InputError, match="not a site name"):
        edit.set_site(TEXT, "B", 1, 1, new_name="2x")


def test_delete_site_removes_its_line_and_its_avoid_entry():
    out = edit.delete_site(TEXT, "C")
    assert "site C" not in out and "avoid" not in out
    assert parse(out).site_names == ["A", "B"]
    with pytest.raises(InputError, match="no site Q"):
        edit.delete_site(TEXT, "Q")


def test_start_keeps_its_comment():
    out = edit.set_start(TEXT, 1.5, 2.0004)
    assert "start: 1.5 2 # the dock" in out
    assert parse(out).start == (1.5, 2.0)


def test_mission_block_round_trip_keeps_comments_and_maps_columns():
    block = edit.mission_block(TEXT)
    assert block.lines == ["A            # then", "B"]
    out, nb = edit.set_mission(TEXT, ["A | C2", "B"])
    assert "    A | C2" in out and "avoid: C" in out and "[planner]" in out
    with pytest.raises(Exception) as e:
        parse(out)
    err = e.value
    assert err.line == nb.first_line and nb.editor_position(err.line, err.column) == (0, 4)


def test_mission_on_the_mission_line_stays_there_when_one_line():
    text = TEXT.replace("mission:\n    A            # then\n    B\n", "mission: A ; B   # both\n")
    block = edit.mission_block(text)
    assert block.inline and block.lines == ["A ; B"]
    out, _ = edit.set_mission(text, ["B ; A"])
    assert "mission: B ; A # both" in out
    assert parse(out).mission == "B ; A"
    out, _ = edit.set_mission(text, ["B", "A"])
    assert parse(out).mission == "B ; A"


def test_avoid_and_boxes():
    out = edit.set_avoid(TEXT, ["C", "A"])
    assert parse(out.replace("    A            # then\n", "    C2\n").replace("C2", "B")).avoid == [
        "C",
        "A",
    ]
    out = edit.add_box(TEXT, 7, 3, 6, 1)
    assert "box: 6 1 7 3" in out
    assert len(parse(out).boxes) == 2
    out = edit.delete_box(out, 0)
    assert [b.xmin for b in parse(out).boxes] == [6]
    with pytest.raises(InputError, match="width and a height"):
        edit.add_box(TEXT, 1, 1, 1, 5)


def test_every_example_survives_an_identity_edit():
    for path in sorted(EXAMPLES.glob("*.mission")):
        text = path.read_text()
        sc = parse_scenario(text, str(path), base_dir=str(EXAMPLES))
        out = text
        for s in sc.sites:
            out = edit.set_site(out, s.name, s.x, s.y)
        out, _ = edit.set_mission(out, edit.mission_block(out).lines)
        again = parse_scenario(out, str(path), base_dir=str(EXAMPLES))
        assert again.mission == sc.mission, path.name
        assert [(s.name, s.point, s.heading) for s in again.sites] == [
            (s.name, s.point, s.heading) for s in sc.sites
        ], path.name
        assert out.count("#") == text.count("#"), path.name


def test_preview_reads_points_of_a_file_that_does_not_parse():
    broken = TEXT.replace("    B\n", "    B &\n")
    p = edit.preview(broken)
    assert [s["name"] for s in p["sites"]] == ["A", "B", "C"]
    assert p["start"]["x"] == 1 and p["avoid"] == ["C"]


def test_bad_numbers_name_the_field():
    with pytest.raises(InputError) as e:
        edit.set_site(TEXT, "A", "x", 1)
    assert e.value.field == "x"
    with pytest.raises(InputError) as e:
        edit.set_start(TEXT, 1, float("nan"))
    assert e.value.field == "y"
