"""Labels next to points on a matplotlib Axes that overlap neither each
other nor given obstacles (markers) and stay inside the axes:
:func:`place_labels`, a greedy choice among candidate offsets scored on the
labels' rendered extents."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

__all__ = ["label_extent", "marker_box", "place_labels"]

# Unit directions of the candidate offsets, tried in this order at each
# distance: right-above, right-below, left-above, left-below, above, below,
# right, left.
_DIRECTIONS = ((1, 0.6), (1, -0.6), (-1, 0.6), (-1, -0.6), (0, 1), (0, -1), (1, 0), (-1, 0))


def label_extent(text: Any, renderer: Any) -> Any:
    """The display-space Bbox a text covers, its box (``bbox=``) included."""
    from matplotlib.transforms import Bbox

    box = text.get_window_extent(renderer)
    patch = text.get_bbox_patch()
    if patch is not None:
        text.update_bbox_position_size(renderer)
        box = Bbox.union([box, patch.get_window_extent(renderer)])
    return box


def marker_box(ax: Any, x: float, y: float, size: float) -> Any:
    """The display-space Bbox of a scatter marker of area ``size`` (points^2) at (x, y)."""
    from matplotlib.transforms import Bbox

    cx, cy = ax.transData.transform((x, y))
    h = math.sqrt(size) / 2 * ax.figure.dpi / 72
    return Bbox.from_extents(cx - h, cy - h, cx + h, cy + h)


def place_labels(
    ax: Any,
    labels: Sequence[tuple[str, tuple[float, float], dict]],
    obstacles: Sequence[Any] = (),
    *,
    distances: Sequence[float] = (4, 8, 13, 20),
    pad: float = 1.5,
    ambiguous: float = 40.0,
) -> list[Any]:
    """Adds each label ``(text, (x, y), text properties)`` next to its point,
    greedily, in order: the first candidate offset (eight directions at each
    of ``distances`` points) whose rendered extent, grown by ``pad`` points,
    meets no label placed before and no ``obstacles`` (display-space Bboxes,
    such as :func:`marker_box`), lies inside the axes and is nearer its own
    point than any other label's; when none is clear, the one that costs
    least (pixels overlapped, a hundredfold outside the axes, ``ambiguous``
    for being nearer another point). Measure the final layout: place labels
    after ``tight_layout`` and the limits. Returns the annotations (gid
    "label")."""
    fig = ax.figure
    renderer = fig.canvas.get_renderer()
    ax.apply_aspect()
    f = ax.get_window_extent(renderer)
    frame = (f.x0, f.y0, f.x1, f.y1)
    grow = pad * fig.dpi / 72
    # The boxes taken so far (x0, y0, x1, y1), obstacles first.
    taken = np.zeros((len(obstacles) + len(labels), 4))
    for i, b in enumerate(obstacles):
        taken[i] = (b.x0, b.y0, b.x1, b.y1)
    n_taken = len(obstacles)
    anchors = np.unique(ax.transData.transform([p for _, p, _ in labels]).reshape(-1, 2), axis=0)
    # Candidate offsets (points) and alignments, in the order they are tried.
    cands = [(ux * d, uy * d, ux, uy) for d in distances for ux, uy in _DIRECTIONS]
    off = np.array([(dx, dy) for dx, dy, _, _ in cands]) * fig.dpi / 72
    sx = np.array([np.sign(ux) for _, _, ux, _ in cands])
    sy = np.array([np.sign(uy) for _, _, _, uy in cands])
    placed = []
    for text, (x, y), props in labels:
        ann = ax.annotate(
            text,
            (x, y),
            xytext=(0, 0),
            textcoords="offset points",
            annotation_clip=False,
            ha="left",
            va="bottom",
            **props,
        )
        ann.set_gid("label")
        own = ax.transData.transform((x, y))
        # The extent at the anchor, aligned left and bottom; the others are
        # shifts of it (the box's padding is the same on every side).
        e = label_extent(ann, renderer)
        w, h = e.width, e.height
        px, py = own[0] - e.x0, own[1] - e.y0
        x0 = own[0] + off[:, 0] + np.where(sx > 0, -px, np.where(sx < 0, px - w, -w / 2))
        y0 = own[1] + off[:, 1] + np.where(sy > 0, -py, np.where(sy < 0, py - h, -h / 2))
        boxes = np.c_[x0 - grow, y0 - grow, x0 + w + grow, y0 + h + grow]
        cost = 100.0 * (_areas(boxes) - _overlaps(boxes, np.array([frame]))[:, 0])
        if n_taken:
            cost += _overlaps(boxes, taken[:n_taken]).sum(axis=1)
        others = anchors[np.hypot(*(anchors - own).T) > 0.5]
        if len(others):
            mine = _distances(boxes, own[None])[:, 0]
            cost += ambiguous * (_distances(boxes, others).min(axis=1) < mine)
        clear = np.flatnonzero(cost <= 0)
        best = int(clear[0]) if len(clear) else int(np.argmin(cost))
        dx, dy, ux, uy = cands[best]
        ann.xyann = (dx, dy)
        ann.set_horizontalalignment("left" if ux > 0 else "right" if ux < 0 else "center")
        ann.set_verticalalignment("bottom" if uy > 0 else "top" if uy < 0 else "center")
        b = label_extent(ann, renderer)  # as drawn
        taken[n_taken] = (b.x0 - grow, b.y0 - grow, b.x1 + grow, b.y1 + grow)
        n_taken += 1
        placed.append(ann)
    return placed


def _areas(b: np.ndarray) -> np.ndarray:
    return (b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1])


def _overlaps(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Areas of overlap (len(a), len(b)) of boxes (x0, y0, x1, y1)."""
    w = np.minimum(a[:, None, 2], b[None, :, 2]) - np.maximum(a[:, None, 0], b[None, :, 0])
    h = np.minimum(a[:, None, 3], b[None, :, 3]) - np.maximum(a[:, None, 1], b[None, :, 1])
    return np.clip(w, 0, None) * np.clip(h, 0, None)


def _distances(b: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """Distances (len(b), len(pts)) from boxes (x0, y0, x1, y1) to points."""
    px, py = pts[None, :, 0], pts[None, :, 1]
    dx = np.clip(np.maximum(b[:, None, 0] - px, px - b[:, None, 2]), 0.0, None)
    dy = np.clip(np.maximum(b[:, None, 1] - py, py - b[:, None, 3]), 0.0, None)
    return np.hypot(dx, dy)
