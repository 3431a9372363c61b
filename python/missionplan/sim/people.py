"""How people walk: the social force model, vectorised with numpy.

Each person ``i`` is a disc of radius ``r_i`` with position ``x_i`` and
velocity ``v_i``. Its acceleration is the sum of (all vectors, all people at
once):

* the **driving force** of Helbing and Molnár (1995), relaxing the velocity
  towards the desired one, ``(v0_i e_i - v_i) / tau``, where ``e_i`` points
  at the next waypoint of the person's walk and ``v0_i`` is their preferred
  speed (0 while they stand);
* the **interaction with other people and the robot** of Moussaïd, Helbing,
  Garnier, Johansson, Combe and Theraulaz (2009, "Experimental study of the
  behavioural mechanisms underlying self-organization in human crowds",
  Proc. R. Soc. B 276), the usual extension of the 1995 model: with
  ``e_ij`` the unit vector from i to j and ``d_ij`` their distance,
  ``D_ij = lambda (v_i - v_j) + e_ij``, ``t_ij = D_ij / |D_ij|``, ``n_ij``
  the left normal of ``t_ij``, ``theta_ij`` the angle from ``t_ij`` to
  ``e_ij`` and ``B = gamma |D_ij|``::

      f_ij = -A exp(-d_ij / B) [exp(-(n' B theta)^2) t_ij
                                + sign(theta) exp(-(n B theta)^2) n_ij]

  (``A`` 4.5, ``gamma`` 0.35, ``n`` 2, ``n'`` 3, ``lambda`` 2 as fitted in
  that paper; ``sign(0)`` is taken as +1, so that two people exactly
  head-on both step to their right rather than stop nose to nose). The distance used is the gap between the two discs plus
  0.5 m, so that two people of the default radius see their centre distance
  as in the paper and a larger robot is kept as far away edge to edge;
* the **wall force** of the 1995 model, ``A_w exp(-(d_w - r_i) / sigma) n_w``
  from the nearest wall point (``d_w`` its distance, ``n_w`` the unit vector
  from it to the person).

The velocity is then capped at ``sf_max_speed`` times the preferred speed
(Helbing and Molnár's ``v_max = 1.3 v0``) and the position advanced by one
time step (semi-implicit Euler). Bodies are solid: after the move, anyone
inside a wall is put back on its surface, anyone overlapping the robot is put
back on its edge (the robot does not yield to a push), and two people who
overlap are moved apart by half the overlap each.

*Inattentive* people (a share ``inattentive`` of them, drawn per person)
do not see the robot: they still avoid walls and each other but walk on
when the robot is in their way (and are stopped by its body). The
``walkers`` model is the older one: people walk their route at their speed
ignoring everyone (optionally stopping for the robot, ``people_react``),
but they cannot walk through walls or the robot either.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

__all__ = ["WallIndex", "social_forces", "wall_distance"]


def _left(v: np.ndarray) -> np.ndarray:
    return np.stack([-v[..., 1], v[..., 0]], axis=-1)


class WallIndex:
    """The walls near each cell of a grid over the map, for the nearest-wall
    query of every person at once: the boxes within ``reach`` of a cell are
    listed for it (padded to the longest list), so a query reads only those.
    Polygon edges (few) and the bounds are checked for everyone."""

    def __init__(self, static: Any, cell: float = 1.0, reach: float = 1.5) -> None:
        self.bounds = tuple(float(b) for b in static.bounds)
        self.segments = np.asarray(static.segments, dtype=float).reshape(-1, 4)
        boxes = np.asarray(static.boxes, dtype=float).reshape(-1, 4)
        self.boxes = boxes
        xmin, ymin, xmax, ymax = self.bounds
        self.cell = float(cell)
        self.nx = max(1, math.ceil((xmax - xmin) / cell))
        self.ny = max(1, math.ceil((ymax - ymin) / cell))
        lists: list[np.ndarray] = []
        if len(boxes):
            for iy in range(self.ny):
                y0 = ymin + iy * cell
                x0 = xmin + np.arange(self.nx) * cell  # the row's cells
                # Rectangle-to-rectangle distance, cells x boxes.
                dx = np.maximum(
                    np.maximum(boxes[None, :, 0] - (x0[:, None] + cell), 0.0),
                    x0[:, None] - boxes[None, :, 2],
                )
                dy = np.maximum(
                    np.maximum(boxes[None, :, 1] - (y0 + cell), 0.0), y0 - boxes[None, :, 3]
                )
                near = dx * dx + dy * dy <= reach * reach
                lists.extend(np.flatnonzero(row) for row in near)
        else:
            lists = [np.zeros(0, dtype=int)] * (self.nx * self.ny)
        width = max(1, max((len(x) for x in lists), default=1))
        self.table = np.full((self.nx * self.ny, width), -1, dtype=int)
        for k, ids in enumerate(lists):
            self.table[k, : len(ids)] = ids
        self.reach = float(reach)

    def nearest(self, pos: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """For points (N, 2): the signed distance to the nearest wall surface
        (negative inside a wall: minus the depth) and the unit vector from
        that wall point to the point (out of the wall). Boxes farther than
        ``reach`` from the point's cell are not looked at."""
        p = np.asarray(pos, dtype=float).reshape(-1, 2)
        n = len(p)
        xmin, ymin, xmax, ymax = self.bounds
        # The bounds: four edges, normals pointing inwards.
        edge_d = np.stack([p[:, 0] - xmin, xmax - p[:, 0], p[:, 1] - ymin, ymax - p[:, 1]], 1)
        edge_n = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]])
        k = edge_d.argmin(axis=1)
        best_d = edge_d[np.arange(n), k]
        best_n = edge_n[k]
        if len(self.boxes):
            ix = np.clip(((p[:, 0] - xmin) / self.cell).astype(int), 0, self.nx - 1)
            iy = np.clip(((p[:, 1] - ymin) / self.cell).astype(int), 0, self.ny - 1)
            ids = self.table[iy * self.nx + ix]  # (N, K)
            valid = ids >= 0
            b = self.boxes[np.maximum(ids, 0)]  # (N, K, 4)
            px, py = p[:, 0:1], p[:, 1:2]
            qx = np.clip(px, b[..., 0], b[..., 2])
            qy = np.clip(py, b[..., 1], b[..., 3])
            ox, oy = px - qx, py - qy
            out = np.hypot(ox, oy)
            inside = out <= 1e-12
            # Inside: the depth to the nearest face, pushed out through it.
            faces = np.stack([px - b[..., 0], b[..., 2] - px, py - b[..., 1], b[..., 3] - py], -1)
            f = faces.argmin(axis=-1)
            depth = np.take_along_axis(faces, f[..., None], -1)[..., 0]
            d = np.where(inside, -depth, out)
            d = np.where(valid, d, np.inf)
            j = d.argmin(axis=1)
            rows = np.arange(n)
            dj = d[rows, j]
            with np.errstate(invalid="ignore", divide="ignore"):
                nx_out = ox[rows, j] / np.maximum(out[rows, j], 1e-12)
                ny_out = oy[rows, j] / np.maximum(out[rows, j], 1e-12)
            face_n = -edge_n[f[rows, j]]  # out through the face: the opposite of inward
            normal = np.where(inside[rows, j][:, None], face_n, np.stack([nx_out, ny_out], 1))
            better = dj < best_d
            best_d = np.where(better, dj, best_d)
            best_n = np.where(better[:, None], normal, best_n)
        if len(self.segments):
            s = self.segments
            a = s[None, :, 0:2]
            e = s[None, :, 2:4] - a
            ap = p[:, None, :] - a
            u = np.clip((ap * e).sum(-1) / np.maximum((e * e).sum(-1), 1e-18), 0.0, 1.0)
            off = ap - u[..., None] * e
            dist = np.hypot(off[..., 0], off[..., 1])
            j = dist.argmin(axis=1)
            rows = np.arange(n)
            dj = dist[rows, j]
            normal = off[rows, j] / np.maximum(dj, 1e-12)[:, None]
            better = dj < best_d
            best_d = np.where(better, dj, best_d)
            best_n = np.where(better[:, None], normal, best_n)
        return best_d, best_n


def wall_distance(index: WallIndex, pos: np.ndarray) -> np.ndarray:
    return index.nearest(pos)[0]


def social_forces(
    pos: np.ndarray,
    vel: np.ndarray,
    radius: np.ndarray,
    others_pos: np.ndarray,
    others_vel: np.ndarray,
    others_radius: np.ndarray,
    strength: np.ndarray | float,
    *,
    lam: float,
    gamma: float,
    n: float,
    n_prime: float,
    cutoff: float = 4.0,
    same: bool = False,
) -> np.ndarray:
    """Moussaïd et al. (2009) interaction forces on each of ``pos`` (N, 2)
    from each of ``others_pos`` (M, 2), summed over the others: (N, 2).
    ``strength`` A, scalar or (N, M) (0 where i does not see j). ``same``:
    the two sets are the same people (the diagonal is left out)."""
    if len(pos) == 0 or len(others_pos) == 0:
        return np.zeros((len(pos), 2))
    diff = others_pos[None, :, :] - pos[:, None, :]  # i -> j
    dist = np.hypot(diff[..., 0], diff[..., 1])
    e = diff / np.maximum(dist, 1e-9)[..., None]
    gap = dist - radius[:, None] - others_radius[None, :]
    d = np.maximum(gap, 0.0) + 0.5
    D = lam * (vel[:, None, :] - others_vel[None, :, :]) + e
    Dn = np.hypot(D[..., 0], D[..., 1])
    t = D / np.maximum(Dn, 1e-9)[..., None]
    theta = np.arctan2(e[..., 1], e[..., 0]) - np.arctan2(t[..., 1], t[..., 0])
    theta = (theta + np.pi) % (2 * np.pi) - np.pi
    B = np.maximum(gamma * Dn, 1e-6)
    base = np.exp(-d / B)
    fv = np.exp(-((n_prime * B * theta) ** 2))
    # sign(0) taken as +1: exactly head-on, both step to their right (the
    # model has no other way to break the tie).
    fa = np.where(theta >= 0, 1.0, -1.0) * np.exp(-((n * B * theta) ** 2))
    f = -(np.asarray(strength) * base)[..., None] * (fv[..., None] * t + fa[..., None] * _left(t))
    mask = dist < cutoff
    if same:
        np.fill_diagonal(mask, False)
    f = np.where(mask[..., None], f, 0.0)
    return f.sum(axis=1)
