"""Pictures of scenarios and plans (matplotlib, drawn off screen with Agg).

:func:`plot_plan` draws the map cropped to its known area (free white,
obstacles black, unknown grey), the keep-out regions (red), the roadmap
(faint), the keep-out discs of avoided sites, the plan's legs in visiting
order (colour from first to last, the order numbered at each visit), the
sites (mission sites blue, sites negated in a task orange, avoided ones
crossed out in red, others grey) and the start, with a legend.

The pieces are shared with :mod:`missionplan.sim.animate`:
:func:`view_bounds` (the crop), :func:`negated_sites`, :func:`draw_keepouts`
and the legend; labels are placed by :mod:`missionplan.labels`.

matplotlib is an optional dependency (``pip install 'missionplan[plot]'``);
without it these functions raise :class:`PlotUnavailable`.
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

from .labels import marker_box, place_labels
from .maps import FREE, OCCUPIED, UNKNOWN

__all__ = [
    "PlotUnavailable",
    "check_picture_path",
    "draw_keepouts",
    "known_bounds",
    "negated_sites",
    "plot_plan",
    "plot_scenario",
    "require_matplotlib",
    "view_bounds",
]

# Colours shared by the plan plot and the run pictures.
AVOID = "#d62728"
NEGATED = "#e65100"
MISSION = "#1f77b4"
START = "#2ca02c"
KEEPOUT_FACE = (0.9, 0.15, 0.15, 0.3)
DISC_FACE = (0.9, 0.2, 0.2, 0.12)
DISC_EDGE = (0.8, 0.1, 0.1, 0.85)


class PlotUnavailable(ImportError):
    """matplotlib is not installed."""


def require_matplotlib() -> None:
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        raise PlotUnavailable(
            "drawing needs matplotlib, which is not installed: pip install 'missionplan[plot]' "
            "(or pip install matplotlib)"
        ) from None


def check_picture_path(path: str | os.PathLike[str], flag: str, *, animation: bool = False) -> None:
    """Raises :class:`~missionplan.InputError` naming ``flag`` when no
    picture can be written to ``path``: its folder does not exist, or its
    extension is not a format matplotlib writes (``.png``, ``.svg``,
    ``.pdf``, ...) or, for an ``animation``, not ``.gif``. Call it before the
    work whose result is drawn."""
    from .errors import InputError

    p = os.fspath(path)
    folder = os.path.dirname(p) or "."
    if not os.path.isdir(folder):
        raise InputError.of(flag, f"cannot write {p}: the folder {folder} does not exist")
    ext = os.path.splitext(p)[1].lower()
    if animation:
        if ext != ".gif":
            raise InputError.of(flag, f"expected a .gif file name (got {p})")
        return
    require_matplotlib()
    from matplotlib.backend_bases import FigureCanvasBase

    formats = sorted(FigureCanvasBase.get_supported_filetypes())
    if ext[1:] not in formats:
        raise InputError.of(
            flag, f"expected a file name ending in .{', .'.join(formats)} (got {p})"
        )


def plot_plan(planned: Any, path: str | os.PathLike[str] | None = None, **kwargs: Any):
    """Draws a :class:`~missionplan.planning.PlannedMission`; writes ``path``
    (PNG, SVG, PDF by its extension) when given. Returns the Figure."""
    r = planned.result
    kwargs.setdefault(
        "title",
        f"{planned.scenario.name or os.path.basename(planned.scenario.path or 'scenario')}: "
        + (f"cost {r.cost:.2f}, {len(r.plan)} visits" if r.valid else "no valid plan found"),
    )
    return plot_scenario(
        planned.scenario,
        path,
        roadmap=planned.roadmap,
        legs=planned.legs,
        plan=planned.plan,
        mission_sites=list(planned.problem.mission.named_sites),
        negated=negated_sites(planned.problem.mission),
        **kwargs,
    )


def plot_scenario(
    scenario: Any,
    path: str | os.PathLike[str] | None = None,
    *,
    roadmap: Any = None,
    legs: Sequence[np.ndarray] = (),
    plan: Sequence[str] = (),
    mission_sites: Sequence[str] | None = None,
    negated: Iterable[str] | None = None,
    title: str | None = None,
    ax: Any = None,
    dpi: int = 150,
    margin: float | None = None,
):
    """Draws a scenario, optionally with a roadmap and a plan's legs, cropped
    to :func:`view_bounds`. ``negated``: the sites negated in a task (by
    default read from the scenario's mission). With ``ax`` given, draws into
    it; otherwise makes a Figure (no pyplot, no screen). Returns the Figure."""
    require_matplotlib()
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    sc = scenario
    xmin, ymin, xmax, ymax = view_bounds(sc, margin)
    if ax is None:
        w, h = xmax - xmin, ymax - ymin
        scale = 8.0 / max(w, h)
        fig = Figure(figsize=(max(5.0, w * scale + 1.2), max(4.0, h * scale + 1.6)))
        FigureCanvasAgg(fig)
        ax = fig.add_subplot(1, 1, 1)
    else:
        fig = ax.figure
    if negated is None:
        negated = scenario_negated_sites(sc)
    negated = set(negated) - set(sc.avoid)

    draw_map(ax, sc)
    if roadmap is not None:
        _draw_roadmap(ax, roadmap)
    if sc.keepout_radius > 0 and sc.avoid:
        draw_keepouts(ax, discs=[(*sc.site(n).point, sc.keepout_radius) for n in sc.avoid])
    _draw_legs(ax, legs)
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    if title:
        ax.set_title(title, fontsize=10)
    named = set(mission_sites) if mission_sites is not None else set(sc.site_names)
    kinds = {s.name: site_kind(s.name, sc.avoid, negated, named) for s in sc.sites}
    legend(
        ax,
        sorted(set(kinds.values()), key=list(_KIND_STYLE).index)
        + ["start"]
        + (["keep-out region"] if sc.keepout is not None else [])
        + (["avoided"] if sc.avoid and sc.keepout_radius > 0 else []),
    )
    tight_layout(fig)
    # Labels last: their placement measures the final layout.
    _draw_sites(ax, sc, plan, kinds)
    if path is not None:
        fig.savefig(os.fspath(path), dpi=dpi)
    return fig


# -- the crop ------------------------------------------------------------------


def known_bounds(m: Any) -> tuple[float, float, float, float] | None:
    """(xmin, ymin, xmax, ymax) of an occupancy map's known cells (free or
    occupied), or None when every cell is unknown."""
    known = m.cells != UNKNOWN
    rows = np.flatnonzero(known.any(axis=1))
    cols = np.flatnonzero(known.any(axis=0))
    if not len(rows):
        return None
    ox, oy = m.origin
    r = m.resolution
    return (ox + cols[0] * r, oy + rows[0] * r, ox + (cols[-1] + 1) * r, oy + (rows[-1] + 1) * r)


def view_bounds(sc: Any, margin: float | None = None) -> tuple[float, float, float, float]:
    """What is worth drawing of a scenario: the box of its map's known cells
    (all of ``bounds`` without a map), grown to hold the sites, the start and
    the obstacles, plus ``margin`` metres on each side (default 4 % of the
    larger side, at least 0.3 m), kept within ``bounds``."""
    bx0, by0, bx1, by1 = (float(v) for v in sc.bounds)
    x0, y0, x1, y1 = bx0, by0, bx1, by1
    if sc.map is not None:
        known = known_bounds(sc.map)
        if known is not None:
            x0, y0, x1, y1 = (
                max(bx0, known[0]),
                max(by0, known[1]),
                min(bx1, known[2]),
                min(by1, known[3]),
            )
            if x0 >= x1 or y0 >= y1:
                x0, y0, x1, y1 = bx0, by0, bx1, by1
    pts = [s.point for s in sc.sites] + [tuple(sc.start)]
    pts += [(b.xmin, b.ymin) for b in sc.boxes] + [(b.xmax, b.ymax) for b in sc.boxes]
    pts += [p for poly in sc.polygons for p in poly.points]
    p = np.asarray(pts, dtype=float).reshape(-1, 2)
    p = p[(p[:, 0] >= bx0) & (p[:, 0] <= bx1) & (p[:, 1] >= by0) & (p[:, 1] <= by1)]
    if len(p):
        x0, y0 = min(x0, p[:, 0].min()), min(y0, p[:, 1].min())
        x1, y1 = max(x1, p[:, 0].max()), max(y1, p[:, 1].max())
    if margin is None:
        margin = max(0.3, 0.04 * max(x1 - x0, y1 - y0))
    return (
        max(bx0, x0 - margin),
        max(by0, y0 - margin),
        min(bx1, x1 + margin),
        min(by1, y1 + margin),
    )


# -- negated sites -------------------------------------------------------------


def negated_sites(mission: Any) -> set[str]:
    """The sites that appear negated (under an odd number of ``!``) in some
    task of a compiled :class:`~missionplan.Mission`, read from the tasks'
    formula trees."""
    from .mission import fold_formula

    def combine(node: Any, kids: list[list[tuple[str, bool]]]) -> list[tuple[str, bool]]:
        if node.kind == "atom":
            return [(node.site, False)]
        if node.kind == "not":
            return [(n, not neg) for n, neg in kids[0]]
        return [x for k in kids for x in k]

    out: set[str] = set()
    for task in mission.tasks:
        out.update(n for n, neg in fold_formula(task.formula, combine) if neg)
    return out


def scenario_negated_sites(sc: Any) -> set[str]:
    """:func:`negated_sites` of a scenario's mission (empty if it does not
    compile)."""
    from .mission import compile_mission

    try:
        return negated_sites(compile_mission(sc.mission, sc.site_names, list(sc.avoid)))
    except ValueError:
        return set()


# -- legend --------------------------------------------------------------------

_KIND_STYLE: dict[str, dict[str, Any]] = {
    "mission site": {
        "marker": "o",
        "s": 42,
        "color": MISSION,
        "edgecolors": "white",
        "linewidths": 0.8,
        "zorder": 8,
    },
    "negated in a task": {
        "marker": "o",
        "s": 46,
        "facecolors": "#ffe0b2",
        "edgecolors": NEGATED,
        "linewidths": 1.6,
        "zorder": 8,
    },
    "avoided site": {
        "marker": "X",
        "s": 60,
        "color": AVOID,
        "edgecolors": "white",
        "linewidths": 0.5,
        "zorder": 8,
    },
    "other site": {
        "marker": "o",
        "s": 22,
        "facecolors": "white",
        "edgecolors": "0.45",
        "linewidths": 0.8,
        "zorder": 7,
    },
}
_KIND_TEXT = {
    "mission site": ("#0b3c6b", "bold", "normal"),
    "negated in a task": (NEGATED, "bold", "italic"),
    "avoided site": (AVOID, "bold", "normal"),
    "other site": ("0.35", "normal", "normal"),
}
START_LABEL = {
    "fontsize": 7,
    "color": "#1b6e1b",
    "fontweight": "bold",
    "zorder": 9,
    "bbox": {"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.75},
}
_START: dict[str, Any] = {
    "marker": "*",
    "s": 160,
    "color": START,
    "edgecolors": "white",
    "linewidths": 0.8,
    "zorder": 9,
}


def site_kind(name: str, avoid: Iterable[str], negated: Iterable[str], named: Iterable[str]) -> str:
    if name in avoid:
        return "avoided site"
    if name in negated:
        return "negated in a task"
    return "mission site" if name in named else "other site"


def draw_site_marker(ax: Any, x: float, y: float, kind: str, **over: Any) -> Any:
    style = dict(_KIND_STYLE[kind], **over)
    art = ax.scatter([x], [y], **style)
    if kind == "negated in a task":  # a bar across: "not"
        ax.scatter(
            [x],
            [y],
            marker="_",
            s=style["s"] * 0.7,
            color=NEGATED,
            linewidths=1.6,
            zorder=style["zorder"] + 0.1,
        )
    return art


def legend_handle(kind: str) -> Any:
    """A proxy artist for the legend entry ``kind``."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    if kind in _KIND_STYLE:
        st = _KIND_STYLE[kind]
        face = st.get("facecolors", st.get("color"))
        edge = st.get("edgecolors", "none")
        if kind == "avoided site":
            edge = face
        if kind == "negated in a task":  # the circle and its bar
            return (
                Line2D(
                    [],
                    [],
                    linestyle="none",
                    marker="o",
                    markersize=math.sqrt(st["s"]),
                    markerfacecolor=face,
                    markeredgecolor=edge,
                    markeredgewidth=1.4,
                    label=kind,
                ),
                Line2D(
                    [],
                    [],
                    linestyle="none",
                    marker="_",
                    markersize=math.sqrt(st["s"]) * 0.8,
                    markeredgecolor=edge,
                    markeredgewidth=1.4,
                ),
            )
        return Line2D(
            [],
            [],
            linestyle="none",
            marker=st["marker"],
            markersize=math.sqrt(st["s"]),
            markerfacecolor=face,
            markeredgecolor=edge,
            label=kind,
        )
    if kind == "start":
        return Line2D(
            [],
            [],
            linestyle="none",
            marker="*",
            markersize=11,
            color=START,
            markeredgecolor="white",
            label="start",
        )
    if kind == "keep-out region":
        return Patch(facecolor=KEEPOUT_FACE, edgecolor=DISC_EDGE, label=kind)
    if kind == "avoided":
        return Patch(
            facecolor=DISC_FACE, edgecolor=DISC_EDGE, linestyle="--", label="keep-out disc"
        )
    raise KeyError(kind)


def legend(ax: Any, entries: Sequence[Any], rows: int = 2, fontsize: float = 7) -> Any:
    """A legend at the bottom of the figure, in ``rows``. ``entries``: names for
    :func:`legend_handle` or artists with labels. Lay the figure out with
    :func:`tight_layout` afterwards, which keeps the room it takes."""
    handles = [legend_handle(e) if isinstance(e, str) else e for e in entries]
    labels = [(h[0] if isinstance(h, tuple) else h).get_label() for h in handles]
    return ax.figure.legend(
        handles,
        labels,
        loc="lower center",
        bbox_to_anchor=(0.5, 0.0),
        ncol=max(1, math.ceil(len(handles) / rows)),
        fontsize=fontsize,
        frameon=False,
        handletextpad=0.4,
        columnspacing=1.2,
        borderaxespad=0.2,
    )


def tight_layout(fig: Any, pad: float = 1.08) -> None:
    """``fig.tight_layout`` above the figure's legend (if any)."""
    bottom = 0.0
    if fig.legends:
        renderer = fig.canvas.get_renderer()
        h = max(leg.get_window_extent(renderer).y1 for leg in fig.legends)
        bottom = min(0.5, h / fig.bbox.height)
    fig.tight_layout(pad=pad, rect=(0.0, bottom, 1.0, 1.0))


# -- drawing -------------------------------------------------------------------


def draw_map(ax: Any, sc: Any, keepout: bool = True) -> None:
    """The occupancy map (or the bounds), boxes and polygons; with
    ``keepout``, the scenario's keep-out mask over them."""
    from matplotlib.patches import Polygon as PolygonPatch
    from matplotlib.patches import Rectangle

    if sc.map is not None:
        m = sc.map
        img = np.full(m.cells.shape + (3,), 0.62)  # unknown: grey
        img[m.cells == FREE] = 1.0
        img[m.cells == OCCUPIED] = 0.0
        x0, y0, x1, y1 = m.bounds
        ax.imshow(img, origin="lower", extent=(x0, x1, y0, y1), interpolation="nearest", zorder=0)
    if keepout and sc.keepout is not None:
        k = sc.keepout
        marked = k.cells == OCCUPIED
        rgba = np.zeros(k.cells.shape + (4,))
        rgba[marked] = KEEPOUT_FACE
        x0, y0, x1, y1 = k.bounds
        im = ax.imshow(
            rgba, origin="lower", extent=(x0, x1, y0, y1), interpolation="nearest", zorder=1
        )
        im.set_gid("keepout-region")
        if marked.any():
            cs = ax.contour(
                marked.astype(float),
                levels=[0.5],
                origin="lower",
                extent=(x0, x1, y0, y1),
                colors=[DISC_EDGE],
                linewidths=0.8,
                zorder=1,
            )
            cs.set_gid("keepout-region")
    for b in sc.boxes:
        ax.add_patch(
            Rectangle((b.xmin, b.ymin), b.xmax - b.xmin, b.ymax - b.ymin, color="0.15", zorder=1)
        )
    for p in sc.polygons:
        ax.add_patch(PolygonPatch(np.array(p.points), closed=True, color="0.15", zorder=1))


def draw_keepouts(ax: Any, discs: Any = (), rects: Any = (), zorder: float = 3) -> list[Any]:
    """Keep-out discs (K, 3: x, y, radius; dashed red circles, gid
    "keepout-disc") and rectangles (K, 4: xmin, ymin, xmax, ymax; red,
    gid "keepout-region"). Returns the collections added."""
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle, Rectangle

    out = []
    d = np.asarray(discs, dtype=float).reshape(-1, 3)
    r = np.asarray(rects, dtype=float).reshape(-1, 4)
    if len(r):
        c = PatchCollection(
            [Rectangle((x0, y0), x1 - x0, y1 - y0) for x0, y0, x1, y1 in r],
            facecolor=KEEPOUT_FACE,
            edgecolor="none",
            zorder=zorder,
        )
        c.set_gid("keepout-region")
        out.append(ax.add_collection(c))
    if len(d):
        c = PatchCollection(
            [Circle((x, y), rad) for x, y, rad in d],
            facecolor=DISC_FACE,
            edgecolor=DISC_EDGE,
            linestyle="--",
            linewidth=0.9,
            zorder=zorder,
        )
        c.set_gid("keepout-disc")
        out.append(ax.add_collection(c))
    return out


def _draw_roadmap(ax: Any, roadmap: Any) -> None:
    from matplotlib.collections import LineCollection

    v = np.asarray(roadmap.vertices)
    e = np.asarray(roadmap.edges)
    if len(e):
        segments = v[e]
        ax.add_collection(
            LineCollection(segments, colors=(0.35, 0.55, 0.85, 0.18), linewidths=0.4, zorder=2)
        )
    if len(v):
        ax.scatter(v[:, 0], v[:, 1], s=0.8, color=(0.35, 0.55, 0.85, 0.35), zorder=2, linewidths=0)


def _draw_legs(ax: Any, legs: Sequence[np.ndarray]) -> None:
    from matplotlib import colormaps

    if not legs:
        return
    cmap = colormaps["plasma"]
    n = len(legs)
    for i, leg in enumerate(legs):
        leg = np.asarray(leg)
        if len(leg) < 2:
            continue
        color = cmap(0.1 + 0.75 * (i / max(1, n - 1)))
        ax.plot(leg[:, 0], leg[:, 1], color=color, linewidth=1.8, zorder=5, solid_capstyle="round")
        mid = len(leg) // 2
        a, b = leg[max(mid - 1, 0)], leg[mid] if mid < len(leg) else leg[-1]
        if np.linalg.norm(b - a) > 1e-9:
            ax.annotate(
                "",
                xy=(b + a) / 2 + (b - a) * 0.01,
                xytext=(b + a) / 2 - (b - a) * 0.01,
                arrowprops={"arrowstyle": "-|>", "color": color, "lw": 1.2},
                zorder=6,
            )


def label_props(kind: str) -> dict[str, Any]:
    color, weight, style = _KIND_TEXT[kind]
    return {
        "fontsize": 7,
        "color": color,
        "fontweight": weight,
        "fontstyle": style,
        "zorder": 9,
        "bbox": {"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.75},
    }


def _draw_sites(ax: Any, sc: Any, plan: Sequence[str], kinds: dict[str, str]) -> None:
    order: dict[str, list[int]] = {}
    for k, name in enumerate(plan, start=1):
        order.setdefault(name, []).append(k)
    x0, x1 = ax.get_xlim()
    off = (x1 - x0) * 0.008
    obstacles = []
    labels: list[tuple[str, tuple[float, float], dict]] = []
    x, y = sc.start
    ax.scatter([x], [y], **_START)
    obstacles.append(marker_box(ax, x, y, _START["s"]))
    labels.append(("start", (x, y), START_LABEL))
    for s in sc.sites:
        kind = kinds[s.name]
        draw_site_marker(ax, s.x, s.y, kind)
        obstacles.append(marker_box(ax, s.x, s.y, _KIND_STYLE[kind]["s"]))
        color = _KIND_TEXT[kind][0]
        if s.heading is not None:
            ax.arrow(
                s.x,
                s.y,
                2.5 * off * np.cos(s.heading),
                2.5 * off * np.sin(s.heading),
                width=off * 0.25,
                color=color,
                zorder=8,
                length_includes_head=True,
            )
        labels.append((s.name, s.point, label_props(kind)))
    for s in sc.sites:
        if s.name in order:
            labels.append(
                (
                    ",".join(map(str, order[s.name])),
                    s.point,
                    {
                        "fontsize": 7,
                        "color": "white",
                        "zorder": 10,
                        "bbox": {"boxstyle": "round,pad=0.2", "fc": "#6a1b9a", "ec": "none"},
                    },
                )
            )
    place_labels(ax, labels, obstacles)
