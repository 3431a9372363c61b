"""Pictures of a run (missionplan.sim.animate): the animation is at least
800 px wide, shows the keep-outs on every frame, the robot in its own colour
with its sensor cone, a counter of sites done that matches the plan (also
after a replan), and recoveries as they happen; the trajectory plot draws
the keep-outs and the recoveries."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from prop_support import ROOT

pytest.importorskip("matplotlib")

from matplotlib.colors import to_rgb
from PIL import Image
from sim_worlds import corridor_world

from missionplan.labels import label_extent
from missionplan.planning import RoadmapCache
from missionplan.scenario import load_scenario
from missionplan.sim import Leg, Route, SimConfig, Simulation, simulate
from missionplan.sim.animate import (
    PERSON,
    RECOVERY,
    ROBOT,
    Animation,
    animate_run,
    plot_run,
    site_counter,
)

SANDBOX = ROOT / "examples" / "maps" / "tb3_sandbox.yaml"
# A keep-out region (the mask's black cells) in the sandbox's south-east.
REGION = (1.3, -1.8, 1.7, -1.45)

SCENARIO = """\
name: Sandbox run
map: {map}
keepout: mask.yaml
robot radius: 0.1
start: -2.0 -0.5
site PACK: -1.6 -0.3
site LAB: 0.55 0.45
site EAST: 2.2 0.4
site WEST: -2.4 0.25
site DOOR: -0.5 -1.6
site WET: 0.5 1.6
avoid: WET
keepout radius: 0.3
mission:
    PACK & !DOOR
    LAB | (EAST & WEST)

[planner]
milestones: 400
"""


@pytest.fixture(scope="module")
def sandbox(tmp_path_factory):
    """The scenario file (with its keepout mask) and a roadmap cache."""
    d = tmp_path_factory.mktemp("sandbox")
    mask = np.full((384, 384), 254, dtype=np.uint8)  # free: imposes nothing
    x0, y0, x1, y1 = REGION
    c0, c1 = round((x0 + 10) / 0.05), round((x1 + 10) / 0.05)
    r0, r1 = 384 - round((y1 + 10) / 0.05), 384 - round((y0 + 10) / 0.05)  # row 0 at the top
    mask[r0:r1, c0:c1] = 0
    Image.fromarray(mask, "L").save(d / "mask.pgm")
    (d / "mask.yaml").write_text(
        "image: mask.pgm\nresolution: 0.05\norigin: [-10.0, -10.0, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n"
    )
    path = d / "run.mission"
    path.write_text(SCENARIO.format(map=SANDBOX))
    return load_scenario(path), RoadmapCache(d / "cache")


@pytest.fixture(scope="module")
def run(sandbox):
    sc, cache = sandbox
    res = simulate(sc, SimConfig(people=2, seed=1), cache=cache, baseline=False)
    assert res.metrics.success, res.metrics.summary()
    return res


def pixel(anim: Animation, image, x: float, y: float) -> np.ndarray:
    """The RGB (0..255) at (x, y) metres in an image of the animation."""
    px, py = anim.ax.transData.transform((x, y))
    h = anim.size[1]
    return np.asarray(image.convert("RGB"), dtype=int)[int(h - py), int(px)]


def pink(rgb) -> bool:
    r, g, b = rgb
    return r >= 200 and g >= 140 and abs(g - b) <= 25 and r - g >= 12


def near(rgb, colour: str, tol: int = 40) -> bool:
    return bool(np.abs(np.asarray(rgb) - 255 * np.array(to_rgb(colour))).max() <= tol)


def test_animation_is_800_px_wide_and_every_frame_shows_the_keepouts(run, tmp_path):
    from matplotlib.path import Path as MplPath

    assert len(run.keepout_rects) and len(run.keepout_discs)  # the mask's and WET's
    gif = tmp_path / "run.gif"
    n = animate_run(run, gif)
    anim = Animation(run)  # the same layout, for the frames' coordinates
    frames = anim.frames()
    x0, y0, x1, y1 = REGION
    region = [
        (x, y)
        for x in np.linspace(x0 + 0.05, x1 - 0.05, 4)
        for y in np.linspace(y0 + 0.05, y1 - 0.05, 3)
    ]
    wx, wy = run.scenario.site("WET").point
    ring = [
        (wx + 0.24 * np.cos(a), wy + 0.24 * np.sin(a)) for a in np.linspace(0, 2 * np.pi, 17)[:-1]
    ]
    renderer = anim.fig.canvas.get_renderer()
    label_boxes = [t.get_window_extent(renderer) for t in anim.ax.texts if t.get_gid() == "label"]
    checked = 0
    with Image.open(gif) as im:
        assert im.size[0] >= 800 and im.size == anim.size
        assert im.n_frames == n == len(frames) > 10
        for i, k in enumerate(frames):
            im.seek(i)
            anim.render(k)  # where the moving parts are in this frame

            def hidden(p, k=k):
                """Covered by someone, the robot, its cone or a label."""
                c = np.vstack([run.agents[k].reshape(-1, 2), run.trajectory[k, 1:3]])
                r = np.append(run.agent_radii, 2 * run.robot_radius)
                near_p = np.asarray(p) + [(0, 0), (0.03, 0), (-0.03, 0), (0, 0.03), (0, -0.03)]
                cone = (
                    anim.cone.get_visible()
                    and MplPath(anim.cone.get_xy()).contains_points(near_p).any()
                )  # its antialiased edge too
                d = anim.ax.transData.transform(p)
                return bool(
                    (np.hypot(*(c - p).T) < r + 0.05).any()
                    or cone
                    or any(b.contains(*d) for b in label_boxes)
                )

            seen = [p for p in region if not hidden(p)]
            on_disc = [p for p in ring if not hidden(p)]
            assert all(pink(pixel(anim, im, *p)) for p in seen), f"frame {i}: no keep-out region"
            assert all(pink(pixel(anim, im, *p)) for p in on_disc), f"frame {i}: no WET disc"
            checked += bool(seen) and len(on_disc) >= 4
            # Outside the keep-outs the floor is white, not pink.
            if not hidden((-0.5, 1.9)):
                assert not pink(pixel(anim, im, -0.5, 1.9))
    assert checked >= 0.8 * n


def test_robot_in_its_own_colour_with_its_sensor_cone(run):
    anim = Animation(run)
    k = next(
        k
        for k, s in enumerate(run.states)
        if s == "driving" and k > 20 and np.isfinite(run.scans[k]).all()
    )
    image = anim.render(k)
    x, y, th = run.trajectory[k, 1:4]
    r = run.robot_radius
    body = pixel(anim, image, x - 0.5 * r * np.cos(th), y - 0.5 * r * np.sin(th))
    assert near(body, ROBOT) and not near(body, PERSON)
    # The cone: light blue to the robot's sides, within the scanned range.
    reach = min(0.5, 0.8 * float(run.scans[k, :, 1].min()))
    sides = [
        pixel(anim, image, x + reach * np.cos(th + a), y + reach * np.sin(th + a))
        for a in (-1.2, -1.0, 1.0, 1.2)
    ]
    assert sum(b > rr + 15 and b > g for rr, g, b in sides) >= 3, sides


def test_counter_of_sites_done_matches_the_plan_and_the_replan(sandbox):
    """LAB becomes unavailable: after waiting 2 s for it the robot replans
    to EAST and WEST; the counter goes from 0/2 (PACK, LAB) to 3/3."""
    sc, cache = sandbox
    cfg = SimConfig(seed=1, unavailable={"LAB": 0.0}, block_timeout=2.0)
    res = simulate(sc, cfg, cache=cache, baseline=False)
    m = res.metrics
    assert m.success and len(res.guides) == 2, m.summary()
    assert m.plan == ["PACK", "LAB"] and [n for n, _ in m.visits] in (
        ["PACK", "EAST", "WEST"],
        ["PACK", "WEST", "EAST"],
    )
    anim = Animation(res)
    last = len(res.trajectory) - 1
    replan = int(np.searchsorted(res.trajectory[:, 0], res.guides[1][0]))
    texts = {}
    for k in (0, replan - 1, replan + 1, last):
        anim.render(k)
        texts[k] = anim.caption["counter"]
    assert texts[0] == "sites done: 0/2"
    assert texts[replan - 1] == "sites done: 1/2"
    assert texts[replan + 1] == "sites done: 1/3"
    assert texts[last] == "sites done: 3/3"
    done, total = site_counter(res)
    assert (np.diff(done) >= 0).all() and (done <= total).all()


def test_recoveries_shown_as_they_happen():
    """Someone stands in the middle of a corridor too narrow to pass them
    (a robot of radius 0.5 m) for 20 s: the robot waits (a recovery); that
    frame is drawn, captioned and marked, and the ones before are not."""
    person = Route([(10.0, 3.0), (17.5, 3.0), (17.5, 0.8)], waits=[20.0, 0.0, 0.0], speed=1.0)
    legs = [Leg("B", np.array([(1.0, 3.0), (19.0, 3.0)]))]
    res = Simulation(
        corridor_world(),
        legs,
        SimConfig(routes=[person], people_model="walkers"),
        start=(1.0, 3.0, 0.0),
        robot_radius=0.5,
    ).run()
    assert res.metrics.recoveries, res.metrics.summary()
    k0 = next(k for k, s in enumerate(res.states) if s.startswith("recovery"))
    anim = Animation(res)
    assert k0 in anim.frames()
    h = anim.size[1]
    band = slice(0, int(h - anim.ax.get_window_extent().y1))  # the captions above the map

    def caption_pixels(image):
        rgb = np.asarray(image, dtype=int)[band]
        return int((np.abs(rgb - 255 * np.array(to_rgb(RECOVERY))).max(axis=2) < 30).sum())

    before = anim.render(k0 - 1)
    assert not anim.caption["state"].startswith("RECOVERY")
    assert caption_pixels(before) == 0 and len(anim.recovery_marks.get_offsets()) == 0
    during = anim.render(k0 + 1)
    assert anim.caption["state"] == "RECOVERY: " + res.states[k0 + 1].split(": ")[1].upper()
    assert caption_pixels(during) > 50 and len(anim.recovery_marks.get_offsets()) == 1
    fig = plot_run(res)
    assert any(c.get_gid() == "recovery" for c in fig.axes[0].collections)


def test_trajectory_plot_draws_the_keepouts_and_crops(run, tmp_path):
    fig = plot_run(run, tmp_path / "run.png")
    ax = fig.axes[0]
    gids = {c.get_gid() for c in ax.collections}
    assert {"keepout-region", "keepout-disc"} <= gids
    discs = next(c for c in ax.collections if c.get_gid() == "keepout-disc")
    centres = [(p.vertices.min(axis=0) + p.vertices.max(axis=0)) / 2 for p in discs.get_paths()]
    assert any(np.allclose(c, run.scenario.site("WET").point, atol=0.02) for c in centres)
    x0, x1 = ax.get_xlim()
    assert x1 - x0 < 7.0  # the 5.7 m arena, not the 19.2 m image
    texts = [t for t in ax.texts if t.get_gid() == "label"]
    assert {"start", "PACK", "LAB", "WET", "DOOR"} <= {t.get_text().split(" (")[0] for t in texts}
    renderer = fig.canvas.get_renderer()
    boxes = [label_extent(t, renderer) for t in texts]
    assert not any(a.overlaps(b) for a, b in itertools.combinations(boxes, 2))
    frame = ax.get_window_extent(renderer)
    assert all(
        frame.x0 <= b.x0 and b.x1 <= frame.x1 and frame.y0 <= b.y0 and b.y1 <= frame.y1
        for b in boxes
    )


@pytest.mark.parametrize(
    ("flag", "name", "message"),
    [
        ("--animate", "run.png", "--animate: expected a .gif file name"),
        ("--animate", "nowhere/run.gif", "--animate: cannot write"),
        ("--plot", "run.xyz", "--plot: expected a file name ending in"),
    ],
)
def test_bad_picture_file_names_exit_2_before_the_run(cli, tmp_path, flag, name, message):
    status, out, err = cli("simulate", tmp_path / "never-read.mission", flag, tmp_path / name)
    # Reported before the scenario is even read (it does not exist).
    assert status == 2 and out == "" and message in err and "Traceback" not in err
    assert not list(tmp_path.glob("run*"))
