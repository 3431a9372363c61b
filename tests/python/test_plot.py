"""The plan plot (missionplan.plot): cropped to the map's known area, labels
that overlap neither each other nor the start and stay inside the axes,
keep-out regions and discs drawn, negated sites marked apart."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from missionplan.labels import label_extent, marker_box
from missionplan.maps import load_map
from missionplan.mission import compile_mission
from missionplan.planning import RoadmapCache, ScenarioPlanner
from missionplan.plot import (
    NEGATED,
    known_bounds,
    negated_sites,
    plot_scenario,
    view_bounds,
)
from missionplan.scenario import load_scenario, parse_scenario

ROOT = Path(__file__).resolve().parents[2]
SANDBOX = ROOT / "examples" / "maps" / "tb3_sandbox.yaml"

# The TurtleBot3 sandbox (Nav2): a 5.7 m arena in a 19.2 m image. Sites close
# to each other and to the start, long names at the arena's east and west
# edges: the cases seen ("start" over "PACK", "LAB_A (2)" over "LAB_B",
# "start" cut at the frame's edge).
CLOSE_SITES = f"""\
name: Sandbox, close sites
map: {SANDBOX}
robot radius: 0.1
start: -2.0 -0.5
site PACK: -1.9 -0.45
site LAB_A: 0.55 0.45
site LAB_B: 0.55 0.5
site CHARGER_EAST: 2.45 0.4
site WEST_ENTRANCE: -2.55 0.25
site DOOR: -0.5 -1.6
site WET: 0.5 1.6
avoid: WET
keepout radius: 0.3
mission:
    PACK & LAB_A & LAB_B & !DOOR
    CHARGER_EAST ; WEST_ENTRANCE

[planner]
milestones: 400
"""


def close_sites():
    return parse_scenario(CLOSE_SITES, "close.mission")


def labels(fig):
    ax = fig.axes[0]
    return [t for t in ax.texts if t.get_gid() == "label"]


def test_view_is_the_known_area_of_the_sandbox_with_a_margin():
    m = load_map(SANDBOX)
    kx0, ky0, kx1, ky1 = known_bounds(m)
    # Every known cell is inside the box, and the box is tight.
    rows, cols = np.nonzero(m.cells != -1)
    x = m.origin[0] + (cols + 0.5) * m.resolution
    y = m.origin[1] + (rows + 0.5) * m.resolution
    assert (kx0 < x.min() < kx0 + m.resolution) and (kx1 - m.resolution < x.max() < kx1)
    assert (ky0 < y.min() < ky0 + m.resolution) and (ky1 - m.resolution < y.max() < ky1)
    sc = close_sites()
    x0, y0, x1, y1 = view_bounds(sc)
    assert x0 < kx0 and y0 < ky0 and x1 > kx1 and y1 > ky1  # a margin
    mx0, my0, mx1, my1 = m.bounds
    # The arena fills most of the view, the view a small part of the image.
    assert (kx1 - kx0) * (ky1 - ky0) / ((x1 - x0) * (y1 - y0)) > 0.75
    assert (x1 - x0) * (y1 - y0) < 0.15 * (mx1 - mx0) * (my1 - my0)
    fig = plot_scenario(sc)
    ax = fig.axes[0]
    assert ax.get_xlim() == pytest.approx((x0, x1)) and ax.get_ylim() == pytest.approx((y0, y1))


def test_view_without_a_map_is_the_bounds():
    sc = parse_scenario(
        "bounds: 0 0 12 8\nrobot radius: 0.3\nstart: 1 1\nsite A: 6 4\nmission:\n    A\n",
        "b.mission",
    )
    assert view_bounds(sc) == (0.0, 0.0, 12.0, 8.0)


def test_labels_overlap_neither_each_other_nor_the_start_and_stay_inside(tmp_path):
    sc = close_sites()
    planned = ScenarioPlanner(sc, cache=RoadmapCache(tmp_path)).plan(solver="exact")
    assert planned.valid
    fig = planned.plot(tmp_path / "plan.png")
    ax = fig.axes[0]
    renderer = fig.canvas.get_renderer()
    texts = labels(fig)
    names = [t.get_text() for t in texts]
    # Every site, the start, and the visit numbers are labelled.
    assert set(sc.site_names) | {"start"} <= set(names)
    assert sum(n.replace(",", "").isdigit() for n in names) == len(set(planned.plan))
    boxes = [label_extent(t, renderer) for t in texts]
    frame = ax.get_window_extent(renderer)
    start = next(
        c
        for c in ax.collections
        if len(c.get_offsets()) == 1
        and np.allclose(c.get_offsets()[0], sc.start)
        and c.get_sizes()[0] > 100
    )
    star = marker_box(ax, *sc.start, start.get_sizes()[0])
    for (na, a), (nb, b) in itertools.combinations(zip(names, boxes, strict=True), 2):
        assert not a.overlaps(b), f"{na!r} overlaps {nb!r}"
    for n, b in zip(names, boxes, strict=True):
        assert not b.overlaps(star), f"{n!r} covers the start"
        assert frame.x0 - 0.5 <= b.x0 and b.x1 <= frame.x1 + 0.5, f"{n!r} leaves the axes"
        assert frame.y0 - 0.5 <= b.y0 and b.y1 <= frame.y1 + 0.5, f"{n!r} leaves the axes"
    # The case is a real one: at one fixed offset (as before) labels collide.
    naive = [
        ax.annotate(n, s, xytext=(5, 4), textcoords="offset points", fontsize=7)
        for n, s in (
            ("LAB_A (2)", sc.site("LAB_A").point),
            ("LAB_B", sc.site("LAB_B").point),
            ("start", sc.start),
            ("PACK", sc.site("PACK").point),
            ("CHARGER_EAST", sc.site("CHARGER_EAST").point),
        )
    ]
    nb = [t.get_window_extent(renderer) for t in naive]
    assert nb[0].overlaps(nb[1]) and nb[2].overlaps(nb[3]) and nb[4].x1 > frame.x1


def test_keepout_mask_and_avoided_discs_drawn_and_negated_sites_marked_apart():
    sc = load_scenario(ROOT / "examples" / "depot.mission")  # mask, avoid SPILL, !DESK
    fig = plot_scenario(sc)
    ax = fig.axes[0]
    regions = [a for a in ax.get_children() if a.get_gid() == "keepout-region"]
    assert regions  # the mask's tint and outline
    discs = [c for c in ax.collections if c.get_gid() == "keepout-disc"]
    assert len(discs) == 1 and len(discs[0].get_paths()) == 1
    v = discs[0].get_paths()[0].vertices
    spill = np.array(sc.site("SPILL").point)
    assert np.hypot(*(v - spill).T).min() == pytest.approx(sc.keepout_radius)  # on the curve

    def marker_at(name):
        p = sc.site(name).point
        return [
            c
            for c in ax.collections
            if len(c.get_offsets()) == 1 and np.allclose(c.get_offsets()[0], p)
        ]

    desk = marker_at("DESK")
    assert any(np.allclose(c.get_edgecolor()[0][:3], _rgb(NEGATED)) for c in desk)
    for name in ("QA1", "IN1"):  # mission sites: not in the negated style
        assert not any(
            np.allclose(c.get_edgecolor()[0][:3], _rgb(NEGATED)) for c in marker_at(name)
        )
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert {"negated in a task", "avoided site", "keep-out region", "keep-out disc"} <= set(legend)


def _rgb(colour):
    from matplotlib.colors import to_rgb

    return to_rgb(colour)


def test_negated_sites_are_those_under_an_odd_number_of_nots():
    m = compile_mission(
        "!(A & !B) | atleast(1, !C, D) ; !(E | F) ; G & !G2", list("ABCDEFG") + ["G2"]
    )
    assert negated_sites(m) == {"A", "C", "E", "F", "G2"}
    sc = load_scenario(ROOT / "examples" / "office_mission8.mission")
    assert negated_sites(compile_mission(sc.mission, sc.site_names, sc.avoid)) == {"L"}


@pytest.mark.parametrize(
    ("name", "message"),
    [
        ("plan.xyz", "--plot: expected a file name ending in"),
        ("nowhere/plan.png", "--plot: cannot write"),
    ],
)
def test_plot_to_a_bad_file_name_exit_2(tmp_path, cli, name, message):
    path = tmp_path / "close.mission"
    path.write_text(CLOSE_SITES)
    status, out, err = cli("plan", path, "--plot", tmp_path / name)
    assert status == 2 and out == "" and message in err and "Traceback" not in err
