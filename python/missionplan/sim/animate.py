"""Pictures of a run (matplotlib, off screen with Agg, no pyplot):
:func:`plot_run` (the driven trajectory over the plan) and :func:`animate_run`
(a GIF written with Pillow: the robot with its heading and sensor cone among
people and robots, sites marked done as they are reached, a counter of sites
done against the plan in force, recoveries captioned and marked as they
happen).

Both are cropped to the map's known area (:func:`missionplan.plot.view_bounds`)
and draw the keep-out regions and discs the run was bound by (the avoided
sites' discs among them), avoided sites crossed out and sites negated in a
task marked apart, with labels that overlap neither each other nor the
markers (:func:`missionplan.labels.place_labels`).
"""

from __future__ import annotations

import math
import os
from typing import Any

import numpy as np

from ..labels import marker_box, place_labels
from ..plot import (
    START,
    START_LABEL,
    draw_keepouts,
    draw_map,
    draw_site_marker,
    label_props,
    legend,
    legend_handle,
    require_matplotlib,
    scenario_negated_sites,
    tight_layout,
    view_bounds,
)

__all__ = ["animate_run", "plot_run", "site_counter"]

PERSON = "#e07b00"
OTHER_ROBOT = "#7b3fb5"
ROBOT = "#0d2f8f"
CONE = "#2979ff"
NOSE = "#ffeb3b"
CONE_ALPHA = 0.18
RECOVERY = "#c2185b"
DONE = "#2ca02c"
TODO = "#d62728"
_GUIDES = ["#4a90c8", "#26a69a", "#8d6e63", "#7e57c2"]


def _view(result: Any) -> tuple[float, float, float, float]:
    if result.scenario is not None:
        return view_bounds(result.scenario)
    xmin, ymin, xmax, ymax = (float(v) for v in result.static.bounds)
    return xmin, ymin, xmax, ymax


def _figure(result: Any, width: float, dpi: float, extra_height: float, side: float = 1.0):
    """A Figure ``width`` inches wide whose axes, ``side`` inches narrower,
    hold the view at equal aspect, with ``extra_height`` inches for the
    title, labels and legend."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    xmin, ymin, xmax, ymax = _view(result)
    aspect = (ymax - ymin) / max(xmax - xmin, 1e-9)
    fig = Figure(figsize=(width, max(3.0, (width - side) * aspect + extra_height)), dpi=dpi)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(1, 1, 1)
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    return fig, ax


def _draw_static(ax: Any, result: Any) -> list[str]:
    """The map and the keep-outs; returns the legend entries for them."""
    sc = result.scenario
    rects = result.keepout_rects
    if sc is not None:
        # The keep-out regions the run was bound by, when the result has
        # them; the scenario's mask otherwise.
        draw_map(ax, sc, keepout=rects is None)
    else:
        from matplotlib.collections import PatchCollection
        from matplotlib.patches import Rectangle

        b = result.static.boxes
        ax.add_collection(
            PatchCollection(
                [Rectangle((x0, y0), x1 - x0, y1 - y0) for x0, y0, x1, y1 in b],
                facecolor="0.15",
                edgecolor="none",
                zorder=1,
            )
        )
        for s in result.static.segments:
            ax.plot(s[[0, 2]], s[[1, 3]], color="0.15", linewidth=1.5, zorder=1)
    discs = result.keepout_discs if result.keepout_discs is not None else np.zeros((0, 3))
    if result.keepout_discs is None and sc is not None and sc.keepout_radius > 0:
        discs = [(*sc.site(n).point, sc.keepout_radius) for n in sc.avoid]
    draw_keepouts(ax, discs, rects if rects is not None else ())
    entries = []
    if (rects is not None and len(rects)) or (rects is None and sc is not None and sc.keepout):
        entries.append("keep-out region")
    if len(discs):
        entries.append("avoided")
    return entries


def _plan_sites(result: Any) -> dict[str, tuple[float, float]]:
    sites: dict[str, tuple[float, float]] = {}
    for _, legs in result.guides:
        for leg in legs:
            sites.setdefault(leg.name, (float(leg.point[0]), float(leg.point[1])))
    return sites


def _other_sites(result: Any, plan_sites: dict) -> list[tuple[str, tuple[float, float], str]]:
    """The scenario's avoided sites and the sites negated in a task that
    the plan does not visit: (name, point, kind)."""
    sc = result.scenario
    if sc is None:
        return []
    out = [(n, sc.site(n).point, "avoided site") for n in sc.avoid]
    negated = scenario_negated_sites(sc) - set(sc.avoid) - set(plan_sites)
    out += [(s.name, s.point, "negated in a task") for s in sc.sites if s.name in negated]
    return out


def _draw_guides(ax: Any, result: Any, alpha: float = 1.0) -> None:
    for k, (t, legs) in enumerate(result.guides):
        label = "plan" if k == 0 else f"replan at {t:.0f} s"
        style = "-" if k == 0 else "--"
        for j, leg in enumerate(legs):
            p = np.asarray(leg.path)
            ax.plot(
                p[:, 0],
                p[:, 1],
                style,
                color=_GUIDES[k % len(_GUIDES)],
                linewidth=1.6,
                alpha=0.6 * alpha,
                zorder=3,
                label=label if j == 0 else None,
            )


def _labels_and_marks(ax: Any, result: Any, plan_names: dict[str, str], size: float = 40):
    """Start and site markers (those of ``plan_names``, name -> label, are
    left to the caller as they change colour) and every label, placed."""
    plan_sites = _plan_sites(result)
    obstacles = []
    labels = []
    x, y = result.start
    ax.scatter(
        [x], [y], marker="*", s=150, color=START, edgecolors="white", linewidths=0.8, zorder=6
    )
    obstacles.append(marker_box(ax, x, y, 150))
    labels.append(("start", (x, y), dict(START_LABEL, zorder=7)))
    for name, p in plan_sites.items():
        obstacles.append(marker_box(ax, *p, size))
        labels.append((plan_names[name], p, dict(label_props("mission site"), zorder=7)))
    kinds = set()
    for name, p, kind in _other_sites(result, plan_sites):
        draw_site_marker(ax, *p, kind, zorder=6)
        kinds.add(kind)
        obstacles.append(marker_box(ax, *p, 60))
        labels.append((name, p, dict(label_props(kind), zorder=7)))
    place_labels(ax, labels, obstacles)
    return plan_sites, sorted(kinds, reverse=True)


def site_counter(result: Any) -> tuple[np.ndarray, np.ndarray]:
    """Per step of the run: the sites done (visits made by then) and the
    sites of the plan in force (the first plan, then after each replan the
    visits made before it plus the new legs), as two int arrays (T,). At
    the end of a successful run they are equal."""
    t = result.trajectory[:, 0]
    visit_times = np.sort(np.array([vt for _, vt in result.metrics.visits], dtype=float))
    done = np.searchsorted(visit_times, t + 1e-9, side="right")
    total = np.full(len(t), len(result.guides[0][1]) if result.guides else 0, dtype=int)
    for when, legs in result.guides[1:]:
        before = int(np.searchsorted(visit_times, when + 1e-9, side="right"))
        total[t >= when - 1e-9] = before + len(legs)
    return done.astype(int), total


def plot_run(
    result: Any,
    path: str | os.PathLike[str] | None = None,
    *,
    dpi: int = 130,
    title: str | None = None,
):
    """The map, the keep-outs, the plan's legs (and any replans, dashed), the
    driven trajectory coloured by speed, visits numbered, collisions and
    recoveries marked. Returns the Figure."""
    require_matplotlib()
    fig, ax = _figure(result, 9.0, 100, 1.6, side=2.0)
    entries = _draw_static(ax, result)
    _draw_guides(ax, result)
    tr = result.trajectory
    sc = ax.scatter(
        tr[:, 1],
        tr[:, 2],
        c=tr[:, 4],
        s=2,
        cmap="viridis",
        zorder=4,
        vmin=min(0.0, float(tr[:, 4].min())),
        vmax=result.config.max_speed,
    )
    fig.colorbar(sc, ax=ax, fraction=0.03, pad=0.01, label="speed (m/s)")
    m = result.metrics
    visited = [n for n, _ in m.visits]
    plan_sites = _plan_sites(result)
    for name, (x, y) in plan_sites.items():
        ax.scatter(
            [x],
            [y],
            marker="o",
            s=40,
            zorder=6,
            color=DONE if name in visited else TODO,
            edgecolors="white",
            linewidths=0.6,
        )
    handles = [h for h in ax.get_lines() if not h.get_label().startswith("_")]
    if m.collisions:
        c = np.array([(c.x, c.y) for c in m.collisions])
        handles.append(
            ax.scatter(
                c[:, 0],
                c[:, 1],
                marker="x",
                s=50,
                color="red",
                zorder=8,
                label=f"collision ({len(c)})",
            )
        )
    if m.recoveries:
        r = np.array([(e["x"], e["y"]) for e in m.recoveries])
        handles.append(
            ax.scatter(
                r[:, 0],
                r[:, 1],
                marker="D",
                s=28,
                color=RECOVERY,
                zorder=8,
                edgecolors="white",
                linewidths=0.5,
                label=f"recovery ({len(r)})",
                gid="recovery",
            )
        )
    ax.set_title(title or _title(result), fontsize=9)
    kinds = [k for n, _, k in _other_sites(result, plan_sites)]
    todo = [_done_handle(False)] if set(plan_sites) - set(visited) else []
    legend(
        ax,
        handles
        + [_done_handle(True)]
        + todo
        + [legend_handle(k) for k in sorted(set(kinds), reverse=True)]
        + [legend_handle(e) for e in ["start"] + entries],
        rows=2,
    )
    tight_layout(fig)
    names = {
        n: n
        + (
            f" ({order})"
            if (order := ",".join(str(i + 1) for i, v in enumerate(visited) if v == n))
            else ""
        )
        for n in plan_sites
    }
    _labels_and_marks(ax, result, names)
    if path is not None:
        fig.savefig(os.fspath(path), dpi=dpi)
    return fig


def _done_handle(done: bool) -> Any:
    from matplotlib.lines import Line2D

    return Line2D(
        [],
        [],
        linestyle="none",
        marker="o",
        markersize=6.5,
        markerfacecolor=DONE if done else TODO,
        markeredgecolor="white",
        label="site done" if done else "site to do",
    )


def _title(result: Any) -> str:
    m = result.metrics
    name = getattr(result.scenario, "name", None) or "run"
    return (
        f"{name}: {'success' if m.success else 'failed'}, {m.time:.0f} s, {m.distance:.1f} m "
        f"(plan {m.plan_cost:.1f} m), {_count(len(m.collisions), 'collision')}, "
        f"{_count(len(m.replans), 'replan')}"
    )


def _count(n: int, what: str) -> str:
    return f"{n} {what}" + ("" if n == 1 else "s")


def animate_run(
    result: Any,
    path: str | os.PathLike[str],
    *,
    fps: int = 10,
    frame_dt: float | None = None,
    max_frames: int = 200,
    width_px: int = 800,
    dpi: int = 80,
) -> int:
    """Writes a GIF ``width_px`` wide (at least 800); one frame every
    ``frame_dt`` simulated seconds (default: as many as fit in
    ``max_frames``, at least one per 0.5 s), plus one at the start of each
    recovery. Returns the number of frames."""
    from .gif import GifWriter

    for name, value in (("fps", fps), ("frame_dt", frame_dt), ("max_frames", max_frames)):
        if value is not None and not value > 0:
            raise ValueError(f"animate_run: {name} must be > 0 (got {value!r})")
    require_matplotlib()
    animation = Animation(result, width_px=max(800, int(width_px)), dpi=dpi)
    frames = animation.frames(frame_dt, max_frames)
    with GifWriter(path, fps, animation.palette()) as gif:
        for k in frames:
            gif.add(animation.render(k))
    return len(frames)


class Animation:
    """The figure of an animation, drawn once; :meth:`render` draws step k's
    moving parts over it (blitting), the captions with Pillow, and returns
    the frame. ``caption`` holds the texts of the last frame rendered
    (``clock``, ``state``, ``counter``)."""

    def __init__(self, result: Any, *, width_px: int = 800, dpi: int = 80) -> None:
        from matplotlib.collections import EllipseCollection
        from matplotlib.patches import Circle, Polygon

        self.result = r = result
        self.tr = r.trajectory
        self.fig, self.ax = fig, ax = _figure(r, width_px / dpi, dpi, 1.5)
        entries = _draw_static(ax, r)
        _draw_guides(ax, r, alpha=0.8)
        plan_sites = _plan_sites(r)
        self.names = list(plan_sites)
        pts = np.array([plan_sites[n] for n in self.names]).reshape(-1, 2)
        self.site_dots = ax.scatter(
            pts[:, 0], pts[:, 1], s=40, color=TODO, zorder=6, edgecolors="white", linewidths=0.6
        )
        self.visit_times: dict[str, float] = {}
        for n, t in r.metrics.visits:
            self.visit_times.setdefault(n, t)
        (self.trail,) = ax.plot([], [], color="black", linewidth=1.0, zorder=5)
        self.radius = radius = r.robot_radius
        self.cone = Polygon(
            np.zeros((3, 2)), closed=True, facecolor=CONE, alpha=CONE_ALPHA, zorder=4, linewidth=0
        )
        self.halo = Circle(r.start, radius, fill=False, edgecolor=ROBOT, linewidth=1.4, zorder=9)
        self.body = Circle(
            r.start, radius, facecolor=ROBOT, edgecolor="white", linewidth=0.8, zorder=10
        )
        (self.nose,) = ax.plot([], [], color=NOSE, linewidth=2.0, zorder=11, solid_capstyle="round")
        (self.goal,) = ax.plot([], [], "+", color=ROBOT, markersize=8, zorder=9)
        for a in (self.cone, self.halo, self.body):
            ax.add_patch(a)
        kinds = np.array(
            r.agent_kinds
            if r.agent_kinds is not None
            else [lab.split()[0] for lab in r.agent_labels],
            dtype=object,
        )
        d = 2 * np.asarray(r.agent_radii, dtype=float)
        self.agents = EllipseCollection(
            d,
            d,
            np.zeros(len(d)),
            units="x",
            offsets=np.zeros((len(d), 2)),
            offset_transform=ax.transData,
            facecolors=[PERSON if k == "person" else OTHER_ROBOT for k in kinds],
            edgecolors="white",
            linewidths=0.4,
            zorder=8,
        )
        if len(d):
            ax.add_collection(self.agents)
        m = r.metrics
        self.collisions = np.array([(c.time, c.x, c.y) for c in m.collisions]).reshape(-1, 3)
        self.recoveries = np.array(
            [(e["time"], e["x"], e["y"]) for e in m.recoveries], dtype=float
        ).reshape(-1, 3)
        self.collision_marks = ax.scatter(
            np.zeros(0), np.zeros(0), marker="x", s=50, color="red", zorder=7, linewidths=1.5
        )
        self.recovery_marks = ax.scatter(
            np.zeros(0),
            np.zeros(0),
            marker="D",
            s=30,
            color=RECOVERY,
            zorder=7,
            edgecolors="white",
            linewidths=0.5,
        )
        self.done, self.total = site_counter(r)
        # Room for the captions above the axes; Pillow writes them per frame
        # (far cheaper than matplotlib's text), where these placeholders are.
        style = {"transform": ax.transAxes, "fontsize": 9, "va": "bottom"}
        holders = [
            ax.text(0.0, 1.012, "t = 000.0 s   v = 0.00 m/s", ha="left", **style),
            ax.text(0.5, 1.012, "RECOVERY: BACK UP", ha="center", **style),
            ax.text(1.0, 1.012, "sites done: 00/00", ha="right", **style),
        ]
        name = getattr(r.scenario, "name", None) or "run"
        who = ", ".join(f"{n} {w}" for n, w in ((m.people, "people"), (m.robots, "robots")) if n)
        ax.set_title(
            f"{name}" + (f", among {who}" if who else "") + f", seed {m.seed}", fontsize=9, pad=20
        )
        legend(
            ax,
            [_robot_handle(), _agent_handle("person", PERSON)]
            + ([_agent_handle("other robot", OTHER_ROBOT)] if (kinds != "person").any() else [])
            + [_done_handle(True), _done_handle(False)]
            + [
                legend_handle(k)
                for k in sorted({k for _, _, k in _other_sites(r, plan_sites)}, reverse=True)
            ]
            + [_recovery_handle(), _collision_handle()]
            + [legend_handle(k) for k in ("start", *entries)],
            rows=2,
        )
        tight_layout(fig, pad=1.0)
        _labels_and_marks(ax, r, {n: n for n in self.names})
        renderer = fig.canvas.get_renderer()
        height = fig.bbox.height
        frame = ax.get_window_extent(renderer)
        base = height - holders[0].get_window_extent(renderer).y0  # Pillow's y grows downwards
        self._places = (frame.x0, (frame.x0 + frame.x1) / 2, frame.x1, base)
        for h in holders:
            h.remove()
        self.dynamic = [
            self.cone,
            self.trail,
            self.site_dots,
            self.goal,
            self.halo,
            self.body,
            self.nose,
            self.collision_marks,
            self.recovery_marks,
        ] + ([self.agents] if len(d) else [])
        for a in self.dynamic:
            a.set_animated(True)
        # The halo stands out at any zoom: at least 7 pixels beyond the body.
        px = ax.transData.transform([(0, 0), (1, 0)])
        per_m = max(abs(px[1, 0] - px[0, 0]), 1e-9)
        self.halo.set_radius(radius + max(0.5 * radius, 7 / per_m))
        canvas = fig.canvas
        canvas.draw()
        self.background = canvas.copy_from_bbox(fig.bbox)
        self._fonts = _fonts(9 * dpi / 72)
        self.caption: dict[str, str] = {}

    @property
    def size(self) -> tuple[int, int]:
        w, h = self.fig.canvas.get_width_height()
        return int(w), int(h)

    def palette(self) -> list[tuple[int, int, int]]:
        """The GIF's colours: the background's, as they are and under the
        translucent sensor cone, and those of the moving parts blended over
        white, grey and black (their edges' antialiasing)."""
        from matplotlib.colors import to_rgb
        from PIL import Image

        from .gif import blends

        still = np.asarray(self.fig.canvas.buffer_rgba())[..., :3].astype(float)
        coned = (1 - CONE_ALPHA) * still + CONE_ALPHA * 255 * np.array(to_rgb(CONE))
        both = np.vstack([still, coned]).round().astype(np.uint8)
        q = Image.fromarray(both, "RGB").quantize(colors=150, method=Image.Quantize.FASTOCTREE)
        palette = q.getpalette()
        assert palette is not None  # an "RGB" image quantized: a palette image
        base = np.array(palette[: 3 * 150], dtype=int).reshape(-1, 3)
        moving = [
            PERSON,
            OTHER_ROBOT,
            ROBOT,
            RECOVERY,
            DONE,
            TODO,
            "#ff0000",
            NOSE,
            "#000000",
            "#ffffff",
        ]
        return [tuple(c) for c in base] + blends(moving, ("#ffffff", "#9e9e9e", "#000000"))

    def frames(self, frame_dt: float | None = None, max_frames: int = 200) -> list[int]:
        """The steps drawn: every ``frame_dt`` s, the last step, and the
        first step of each recovery."""
        tr = self.tr
        total = float(tr[-1, 0]) if len(tr) else 0.0
        dt = self.result.config.dt
        if frame_dt is None:
            frame_dt = max(0.5, total / max(1, max_frames))
        stride = max(1, round(frame_dt / dt))
        steps = set(range(0, len(tr), stride)) | {len(tr) - 1}
        states = self.result.states or []
        for k in range(1, len(states)):
            if states[k].startswith("recovery") and states[k] != states[k - 1]:
                steps.add(k)
        return sorted(steps)

    def render(self, k: int) -> Any:
        """Draws step ``k``; returns the frame as a Pillow RGB image."""
        from PIL import Image, ImageDraw

        r, tr = self.result, self.tr
        t, x, y, th, v = tr[k, 0], tr[k, 1], tr[k, 2], tr[k, 3], tr[k, 4]
        self.trail.set_data(tr[: k + 1, 1], tr[: k + 1, 2])
        self.body.center = self.halo.center = (x, y)
        self.nose.set_data(
            [x, x + 1.6 * self.radius * math.cos(th)], [y, y + 1.6 * self.radius * math.sin(th)]
        )
        gx, gy = r.goals[k] if r.goals is not None else (x, y)
        self.goal.set_data([gx], [gy])
        scan = r.scans[k] if r.scans is not None else None
        if scan is not None and np.isfinite(scan).all():
            a, rng = scan[:, 0], np.minimum(scan[:, 1], r.config.sensor_range)
            self.cone.set_xy(np.vstack([[x, y], np.c_[x + rng * np.cos(a), y + rng * np.sin(a)]]))
            self.cone.set_visible(True)
        else:
            self.cone.set_visible(False)
        if len(r.agent_radii):
            self.agents.set_offsets(r.agents[k])
        done = np.array([self.visit_times.get(n, math.inf) <= t + 1e-9 for n in self.names])
        self.site_dots.set_facecolor(np.where(done, DONE, TODO))
        self.collision_marks.set_offsets(self.collisions[self.collisions[:, 0] <= t + 1e-9, 1:])
        # A recovery's time is that of the command starting it; its state is
        # the next step's.
        self.recovery_marks.set_offsets(self.recoveries[self.recoveries[:, 0] < t - 1e-9, 1:])
        state = r.states[k] if r.states is not None else "driving"
        recovering = state.startswith("recovery")
        self.halo.set_edgecolor(RECOVERY if recovering else ROBOT)
        self.halo.set_linewidth(2.4 if recovering else 1.4)
        canvas = self.fig.canvas
        canvas.restore_region(self.background)
        for a in self.dynamic:
            if a.get_visible():
                self.ax.draw_artist(a)
        w, h = self.size
        im = Image.frombuffer("RGBA", (w, h), canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
        im = im.convert("RGB")
        self.caption = {
            "clock": f"t = {t:5.1f} s   v = {v:.2f} m/s",
            "state": state.upper() if recovering else state,
            "counter": f"sites done: {self.done[k]}/{self.total[k]}",
        }
        left, middle, right, base = self._places
        regular, bold = self._fonts
        draw = ImageDraw.Draw(im)
        draw.text((left, base), self.caption["clock"], fill="black", font=regular, anchor="ls")
        draw.text((right, base), self.caption["counter"], fill="black", font=bold, anchor="rs")
        if recovering:
            box = draw.textbbox((middle, base), self.caption["state"], font=bold, anchor="ms")
            draw.rounded_rectangle(
                (box[0] - 4, box[1] - 3, box[2] + 4, box[3] + 3), radius=3, fill=RECOVERY
            )
        draw.text(
            (middle, base),
            self.caption["state"],
            font=bold,
            anchor="ms",
            fill="white" if recovering else "#404040",
        )
        return im


def _fonts(size_px: float) -> tuple[Any, Any]:
    """matplotlib's own sans font (DejaVu Sans), regular and bold, for Pillow."""
    from matplotlib import font_manager
    from PIL import ImageFont

    px = max(6, round(size_px))
    out: list[Any] = []
    for weight in ("normal", "bold"):
        try:
            path = font_manager.findfont(
                font_manager.FontProperties(family="DejaVu Sans", weight=weight)
            )
            out.append(ImageFont.truetype(path, px))
        except OSError:  # pragma: no cover - matplotlib ships DejaVu Sans
            out.append(ImageFont.load_default())
    return out[0], out[1]


def _robot_handle() -> Any:
    from matplotlib.lines import Line2D

    return Line2D(
        [],
        [],
        linestyle="none",
        marker="o",
        markersize=9,
        markerfacecolor=ROBOT,
        markeredgecolor="white",
        label="robot (heading, sensor cone)",
    )


def _recovery_handle() -> Any:
    from matplotlib.lines import Line2D

    return Line2D(
        [],
        [],
        linestyle="none",
        marker="D",
        markersize=5.5,
        color=RECOVERY,
        markeredgecolor="white",
        label="recovery",
    )


def _agent_handle(label: str, colour: str) -> Any:
    from matplotlib.lines import Line2D

    return Line2D(
        [],
        [],
        linestyle="none",
        marker="o",
        markersize=6.5,
        markerfacecolor=colour,
        markeredgecolor="white",
        label=label,
    )


def _collision_handle() -> Any:
    from matplotlib.lines import Line2D

    return Line2D(
        [],
        [],
        linestyle="none",
        marker="x",
        markersize=6,
        color="red",
        markeredgewidth=1.5,
        label="collision",
    )
