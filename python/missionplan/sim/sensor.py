"""A planar range sensor, vectorised with numpy: rays against axis-aligned
boxes (the map's merged cells and inline boxes), segments (polygon edges),
the map's bounds and discs (people, other robots). Every function takes all
the rays at once; there is no loop over rays or obstacles in Python."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["RangeSensor", "Scan", "cast_bounds", "cast_boxes", "cast_discs", "cast_segments"]

_BIG = 1e18


def _directions(angles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return np.cos(angles), np.sin(angles)


def cast_boxes(
    ox: float, oy: float, angles: np.ndarray, boxes: np.ndarray, max_range: float
) -> np.ndarray:
    """Distance along each ray (R,) to the first box (B, 4: xmin, ymin, xmax,
    ymax), ``max_range`` when none is hit; 0 when the origin is inside one
    (slab method, R x B at once)."""
    out = np.full(angles.shape, max_range)
    if len(boxes) == 0:
        return out
    c, s = _directions(angles)
    with np.errstate(divide="ignore", invalid="ignore"):
        ix = np.where(np.abs(c) > 1e-12, 1.0 / c, _BIG)[:, None]
        iy = np.where(np.abs(s) > 1e-12, 1.0 / s, _BIG)[:, None]
        tx1 = (boxes[None, :, 0] - ox) * ix
        tx2 = (boxes[None, :, 2] - ox) * ix
        ty1 = (boxes[None, :, 1] - oy) * iy
        ty2 = (boxes[None, :, 3] - oy) * iy
    # A ray parallel to an axis: its slab is everything if the origin is
    # within it, else nothing.
    par_x = np.abs(c) <= 1e-12
    if par_x.any():
        inside = (boxes[:, 0] <= ox) & (ox <= boxes[:, 2])
        tx1[par_x] = np.where(inside, -_BIG, _BIG)[None, :]
        tx2[par_x] = np.where(inside, _BIG, _BIG)[None, :]
    par_y = np.abs(s) <= 1e-12
    if par_y.any():
        inside = (boxes[:, 1] <= oy) & (oy <= boxes[:, 3])
        ty1[par_y] = np.where(inside, -_BIG, _BIG)[None, :]
        ty2[par_y] = np.where(inside, _BIG, _BIG)[None, :]
    tmin = np.maximum(np.minimum(tx1, tx2), np.minimum(ty1, ty2))
    tmax = np.minimum(np.maximum(tx1, tx2), np.maximum(ty1, ty2))
    hit = (tmax >= np.maximum(tmin, 0.0)) & (tmin < max_range)
    t = np.where(hit, np.maximum(tmin, 0.0), max_range)
    return np.minimum(out, t.min(axis=1))


def cast_segments(
    ox: float, oy: float, angles: np.ndarray, segments: np.ndarray, max_range: float
) -> np.ndarray:
    """Distance along each ray to the first segment (S, 4: x1, y1, x2, y2)."""
    out = np.full(angles.shape, max_range)
    if len(segments) == 0:
        return out
    c, s = _directions(angles)
    c, s = c[:, None], s[:, None]
    ax, ay = segments[None, :, 0] - ox, segments[None, :, 1] - oy
    ex, ey = (
        segments[None, :, 2] - segments[None, :, 0],
        segments[None, :, 3] - segments[None, :, 1],
    )
    den = c * ey - s * ex  # cross(d, e)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (ax * ey - ay * ex) / den  # along the ray
        u = (ax * s - ay * c) / den  # along the segment
    hit = (np.abs(den) > 1e-12) & (t >= 0) & (u >= 0) & (u <= 1)
    t = np.where(hit, t, max_range)
    return np.minimum(out, t.min(axis=1))


def cast_bounds(
    ox: float,
    oy: float,
    angles: np.ndarray,
    bounds: tuple[float, float, float, float],
    max_range: float,
) -> np.ndarray:
    """Distance along each ray from a point inside ``bounds`` to its edge."""
    c, s = _directions(angles)
    xmin, ymin, xmax, ymax = bounds
    with np.errstate(divide="ignore", invalid="ignore"):
        tx = np.where(c > 1e-12, (xmax - ox) / c, np.where(c < -1e-12, (xmin - ox) / c, _BIG))
        ty = np.where(s > 1e-12, (ymax - oy) / s, np.where(s < -1e-12, (ymin - oy) / s, _BIG))
    return np.clip(np.minimum(tx, ty), 0.0, max_range)


def cast_discs(
    ox: float,
    oy: float,
    angles: np.ndarray,
    centers: np.ndarray,
    radii: np.ndarray,
    max_range: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Distance along each ray to the first disc and the disc's index (-1
    when none is hit)."""
    out = np.full(angles.shape, max_range)
    idx = np.full(angles.shape, -1)
    if len(centers) == 0:
        return out, idx
    c, s = _directions(angles)
    dx = centers[None, :, 0] - ox
    dy = centers[None, :, 1] - oy
    b = c[:, None] * dx + s[:, None] * dy  # projection of the centre on the ray
    q = dx * dx + dy * dy - radii[None, :] ** 2
    disc = b * b - q
    with np.errstate(invalid="ignore"):
        t = np.where(q <= 0, 0.0, b - np.sqrt(np.maximum(disc, 0.0)))
    hit = (disc >= 0) & ((b >= 0) | (q <= 0)) & (t < max_range)
    t = np.where(hit, t, max_range)
    j = t.argmin(axis=1)
    best = t[np.arange(len(angles)), j]
    found = best < max_range
    out = np.minimum(out, best)
    idx[found] = j[found]
    return out, idx


@dataclass
class Scan:
    """One reading: ``angles`` (R,) in the world frame, ``ranges`` (R,),
    ``static`` (R,) the ranges against walls only, ``agent`` (R,) the index
    of the disc each ray hit first (-1 when a wall or nothing)."""

    angles: np.ndarray
    ranges: np.ndarray
    static: np.ndarray
    agent: np.ndarray


class RangeSensor:
    """``num_rays`` rays spread evenly over ``cone_angle`` around a
    direction, up to ``max_range``. Obstacles farther than the range are
    left out before casting (a vectorised distance test)."""

    def __init__(self, static_map, num_rays: int, cone_angle: float, max_range: float) -> None:
        self.map = static_map
        self.max_range = float(max_range)
        self.cone_angle = float(cone_angle)
        self.offsets = np.linspace(-cone_angle / 2, cone_angle / 2, num_rays)

    def scan(
        self, x: float, y: float, direction: float, centers: np.ndarray, radii: np.ndarray
    ) -> Scan:
        angles = direction + self.offsets
        r = self.max_range
        m = self.map
        boxes = m.boxes_near(x, y, r)
        static = cast_boxes(x, y, angles, boxes, r)
        if len(m.segments):
            static = np.minimum(static, cast_segments(x, y, angles, m.segments, r))
        static = np.minimum(static, cast_bounds(x, y, angles, m.bounds, r))
        near = np.abs(centers - (x, y)).max(axis=1) < r + radii if len(centers) else []
        if np.any(near):
            dyn, j = cast_discs(x, y, angles, centers[near], radii[near], r)
            ids = np.flatnonzero(near)
            agent = np.where((j >= 0) & (dyn < static), ids[np.maximum(j, 0)], -1)
            ranges = np.minimum(static, dyn)
        else:
            agent = np.full(angles.shape, -1)
            ranges = static
        return Scan(angles, ranges, static, agent)
