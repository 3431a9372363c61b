"""The world the robot drives in: static obstacles (:class:`StaticMap`) and
the people and other robots walking about (:class:`Agents`).

Walls are axis-aligned boxes (the map's occupied cells merged by the core,
``Workspace.obstacle_boxes``, plus the scenario's boxes), polygon edges, and
the map's bounds. People and other robots are discs. Random walkers go from
roadmap vertex to roadmap vertex along the core's shortened roadmap paths,
so nobody walks through walls; people on given routes walk straight lines
between their points, which are checked against the walls.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import _core
from ..errors import InputError
from .config import Route, SimConfig
from .people import WallIndex, social_forces

__all__ = ["Agents", "StaticMap"]


def _point_box_distance(p: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """(P, B) distances from points to boxes (0 inside)."""
    dx = np.maximum(
        np.maximum(boxes[None, :, 0] - p[:, None, 0], 0.0), p[:, None, 0] - boxes[None, :, 2]
    )
    dy = np.maximum(
        np.maximum(boxes[None, :, 1] - p[:, None, 1], 0.0), p[:, None, 1] - boxes[None, :, 3]
    )
    return np.hypot(dx, dy)


def _point_segment_distance(p: np.ndarray, seg: np.ndarray) -> np.ndarray:
    a = seg[None, :, 0:2]
    e = seg[None, :, 2:4] - seg[None, :, 0:2]
    ap = p[:, None, :] - a
    ee = np.maximum((e * e).sum(-1), 1e-18)
    u = np.clip((ap * e).sum(-1) / ee, 0.0, 1.0)
    d = ap - u[..., None] * e
    return np.hypot(d[..., 0], d[..., 1])


def _clear_of(path: np.ndarray, disc: tuple[float, float, float]) -> bool:
    """The polyline keeps out of the disc (x, y, radius)."""
    seg = np.hstack([path[:-1], path[1:]])
    centre = np.asarray(disc[:2], dtype=float)[None, :]
    return bool(_point_segment_distance(centre, seg).min() >= disc[2])


@dataclass
class StaticMap:
    """Walls: ``bounds`` (xmin, ymin, xmax, ymax), ``boxes`` (B, 4),
    ``segments`` (S, 4) (polygon edges) and the core's ``workspace`` (for
    exact line-of-sight and validity checks with the robot's disc)."""

    bounds: tuple[float, float, float, float]
    boxes: np.ndarray
    segments: np.ndarray
    workspace: Any = field(repr=False)

    @classmethod
    def from_workspace(cls, workspace: Any, polygons: Sequence[Any] = ()) -> StaticMap:
        segs: list[np.ndarray] = []
        for poly in polygons:
            pts = np.asarray(poly, dtype=float)
            segs.extend(np.hstack([pts, np.roll(pts, -1, axis=0)]))
        boxes = np.asarray(workspace.obstacle_boxes, dtype=float).reshape(-1, 4)
        xmin, ymin, xmax, ymax = (float(b) for b in workspace.bounds)
        return cls(
            (xmin, ymin, xmax, ymax),
            boxes,
            np.asarray(segs, dtype=float).reshape(-1, 4),
            workspace,
        )

    @classmethod
    def from_boxes(
        cls, bounds: tuple[float, float, float, float], boxes: Any, robot_radius: float
    ) -> StaticMap:
        """A hand-made box world (the core's Workspace is built from it)."""
        ws = _core.Workspace(tuple(bounds), robot_radius)
        for b in boxes:
            ws.add_box(*b)
        return cls.from_workspace(ws)

    def boxes_near(self, x: float, y: float, r: float) -> np.ndarray:
        b = self.boxes
        if len(b) == 0:
            return b
        dx = np.maximum(np.maximum(b[:, 0] - x, 0.0), x - b[:, 2])
        dy = np.maximum(np.maximum(b[:, 1] - y, 0.0), y - b[:, 3])
        return b[dx * dx + dy * dy < r * r]

    def clearance_many(self, points: Any) -> np.ndarray:
        """Distance from each point (P, 2) to the nearest wall or edge of the
        bounds (0 inside a box or outside the bounds)."""
        p = np.asarray(points, dtype=float).reshape(-1, 2)
        xmin, ymin, xmax, ymax = self.bounds
        d = np.minimum.reduce(
            [p[:, 0] - xmin, xmax - p[:, 0], p[:, 1] - ymin, ymax - p[:, 1]]
        ).clip(min=0.0)
        if len(self.boxes):
            d = np.minimum(d, _point_box_distance(p, self.boxes).min(axis=1))
        if len(self.segments):
            d = np.minimum(d, _point_segment_distance(p, self.segments).min(axis=1))
        return d

    def clearance(self, x: float, y: float) -> float:
        return float(self.clearance_many([(x, y)])[0])

    def visible(self, a: tuple[float, float], b: tuple[float, float]) -> bool:
        """The robot's disc can drive straight from a to b (walls only)."""
        return bool(self.workspace.motion_valid(a, b))

    def polyline_clear(self, points: np.ndarray, radius: float, step: float = 0.05) -> int | None:
        """The index of the first segment of the polyline along which a disc
        of ``radius`` would touch a wall, or None when it is clear."""
        pts = np.asarray(points, dtype=float)
        for i in range(len(pts) - 1):
            n = max(2, math.ceil(np.linalg.norm(pts[i + 1] - pts[i]) / step) + 1)
            s = np.linspace(0.0, 1.0, n)[:, None]
            if (self.clearance_many(pts[i] + s * (pts[i + 1] - pts[i])) < radius - 1e-9).any():
                return i
        return None


class Agents:
    """People and other robots, as arrays: ``pos`` (N, 2), ``radius`` (N,),
    ``kind`` (N,: "person" or "robot"), ``label`` (N,: "person 3", "robot 1").

    Each agent follows a list of waypoints. Route agents come first (their
    :class:`Route`), then ``config.people`` random walking people, then
    ``config.robots`` random robots; a random walker picks a roadmap vertex,
    walks the core's roadmap path to it, pauses, and picks another.
    """

    def __init__(
        self,
        static: StaticMap,
        config: SimConfig,
        rng: np.random.Generator,
        roadmap: Any = None,
        robot_start: tuple[float, float] = (0.0, 0.0),
    ) -> None:
        self.static = static
        self.config = config
        self.rng = rng
        self.roadmap = roadmap
        cfg = config
        n_random = cfg.people + cfg.robots
        if n_random and roadmap is None:
            raise InputError.of(
                "people", "random people and robots walk on a roadmap; this world has none"
            )
        self.vertices = np.asarray(roadmap.vertices) if roadmap is not None else np.zeros((0, 2))
        kinds: list[str] = []
        radii: list[float] = []
        speeds: list[float] = []
        paths: list[np.ndarray] = []
        routes: list[Route | None] = []
        lo, hi = cfg.person_speed
        for k, route in enumerate(cfg.routes):
            radius = cfg.person_radius if route.kind == "person" else cfg.other_robot_radius
            pts = np.asarray(route.points, dtype=float)
            bad = static.polyline_clear(pts, radius)
            if len(pts) == 1 and static.clearance(*pts[0]) < radius - 1e-9:
                bad = 0
            if bad is not None:
                raise InputError.of(
                    f"routes[{k}]",
                    f"the walk from {tuple(pts[bad])} to {tuple(pts[min(bad + 1, len(pts) - 1)])} "
                    f"goes through a wall (or closer to one than the {route.kind}'s radius "
                    f"{radius:g} m)",
                )
            kinds.append(route.kind)
            radii.append(radius)
            speed = route.speed or (
                float(rng.uniform(lo, hi)) if route.kind == "person" else cfg.other_robot_speed
            )
            speeds.append(speed)
            paths.append(pts)
            routes.append(route)
        start = np.asarray(robot_start, dtype=float)
        far = (
            self.vertices[np.hypot(*(self.vertices - start).T) >= cfg.min_start_distance]
            if len(self.vertices)
            else self.vertices
        )
        if n_random and len(far) == 0:
            far = self.vertices
        for i in range(n_random):
            kind = "person" if i < cfg.people else "robot"
            kinds.append(kind)
            radii.append(cfg.person_radius if kind == "person" else cfg.other_robot_radius)
            speeds.append(float(rng.uniform(lo, hi)) if kind == "person" else cfg.other_robot_speed)
            paths.append(far[rng.integers(len(far))][None, :].copy())
            routes.append(None)
        n = len(kinds)
        self.kind = np.array(kinds, dtype=object)
        counters = {"person": 0, "robot": 0}
        self.label = []
        for kind in kinds:
            counters[kind] += 1
            self.label.append(f"{kind} {counters[kind]}")
        self.radius = np.array(radii, dtype=float)
        self.speed = np.array(speeds, dtype=float)
        self.react = np.array(
            [cfg.people_react if k == "person" else cfg.robots_react for k in kinds], dtype=bool
        )
        self.routes: list[Route | None] = routes
        self.paths: list[np.ndarray] = paths
        self.index = np.zeros(n, dtype=int)  # the waypoint each walks to
        self.direction = np.ones(n, dtype=int)  # +1 / -1 along a ping-pong route
        self.pos = np.array([p[0] for p in paths], dtype=float).reshape(n, 2)
        self.target = self.pos.copy()
        self.heading = np.zeros(n)
        self.vel = np.zeros((n, 2))  # over the last step
        self.held_since = np.full(n, np.nan)  # waiting for the robot since
        self.wait_until = np.zeros(n)
        self.stopped = np.zeros(n, dtype=bool)  # finished a route with loop "none"
        self.path_requests = 0
        # Who sees the robot (a separate stream, so that the walks of a seed
        # do not depend on the share).
        att_rng = np.random.default_rng((cfg.seed, 0x5F))
        self.attentive = ~((att_rng.random(n) < cfg.inattentive) & (self.kind == "person"))
        self.intent_vel = np.zeros((n, 2))  # before the bodies were made solid
        self.best_dist = np.full(n, np.inf)  # to the current waypoint
        self.progress_t = np.zeros(n)
        self.touch_since = np.full(n, np.nan)  # touching the robot since
        self._walls: WallIndex | None = None  # built when first needed
        self._walls_cache: tuple[np.ndarray, np.ndarray] | None = None
        self._destinations(n_random)
        self.at_dest = np.full(n, -1)  # the destination a walker stands at
        self.to_dest = np.full(n, -1)  # the destination it walks to
        for i, r in enumerate(routes):
            if r is not None:
                self.wait_until[i] = r.start_time + r.wait(0)
                self._advance_route(i, arrived=0)
            else:
                self.wait_until[i] = float(rng.uniform(0.0, cfg.person_pause))
                self._new_goal(i)

    def __len__(self) -> int:
        return len(self.pos)

    @property
    def walls(self) -> WallIndex:
        """The walls near each cell, for everyone's nearest-wall query
        (built on first use: a world with nobody about never needs it)."""
        if self._walls is None:
            self._walls = WallIndex(self.static)
        return self._walls

    # -- walking ----------------------------------------------------------------

    def _advance_route(self, i: int, arrived: int) -> None:
        r = self.routes[i]
        assert r is not None
        n = len(r.points)
        nxt = arrived + self.direction[i]
        if nxt >= n or nxt < 0:
            if r.loop == "none" or n == 1:
                self.stopped[i] = True
                self.target[i] = r.points[arrived]
                return
            if r.loop == "repeat":
                nxt = 0
            else:
                self.direction[i] = -self.direction[i]
                nxt = arrived + self.direction[i]
        self.index[i] = nxt
        self.target[i] = r.points[nxt]

    def _search(
        self,
        i: int,
        here: tuple[float, float],
        goal: tuple[float, float],
        away_from: tuple[float, float, float] | None = None,
    ) -> np.ndarray | None:
        """The core's roadmap path from where walker i stands to goal (from
        the nearest vertex when the robot's disc would not fit here). With
        ``away_from`` the path keeps out of that disc (a keep-out of the
        search; the nearest vertex is taken outside it), or there is none:
        the shortest way to most destinations may lead through the robot
        one turns back from."""
        v = self.vertices
        d = np.hypot(*(v - self.pos[i]).T)
        if away_from is not None:
            d = np.where(np.hypot(*(v - away_from[:2]).T) < away_from[2], np.inf, d)
        for start, prefix in ((here, None), (tuple(v[d.argmin()]), self.pos[i])):
            self.path_requests += 1
            try:
                c = _core.compute_costs(
                    self.static.workspace,
                    self.roadmap,
                    start,
                    [("goal", goal)],
                    k_attach=4,
                    keepout_discs=[away_from] if away_from is not None else [],
                    threads=1,
                )
            except InputError:
                continue
            if not np.isfinite(c.start_costs[0]):
                return None
            path = np.asarray(c.start_paths[0], dtype=float)
            if prefix is not None:
                path = np.vstack([prefix, path])
            return path if len(path) >= 2 else None
        return None

    def _destinations(self, n_random: int) -> None:
        """Where random walkers go: up to 48 roadmap vertices (doors, desks,
        corners, whatever the roadmap covers), with the core's shortened
        roadmap paths between every two computed at once (one call), so
        that a walk from one destination to the next costs no search."""
        self.dest = np.zeros((0, 2))
        self.dest_paths: list[list[Any]] = []
        self.dest_cost = np.zeros((0, 0))
        v = self.vertices
        if not n_random or len(v) < 2:
            return
        # People stop in open places, not in doorways or the gaps between
        # pillars: vertices at least destination_clearance from the walls
        # (the most open ones when too few are).
        clear = self.static.clearance_many(v)
        open_ = np.flatnonzero(clear >= self.config.destination_clearance)
        k = min(len(v), max(24, min(48, 2 * n_random)))
        if len(open_) < k:
            open_ = np.argsort(-clear, kind="stable")[:k]
        pick = open_[self.rng.choice(len(open_), k, replace=False)]
        self.dest = v[pick]
        self.path_requests += 1
        try:
            c = _core.compute_costs(
                self.static.workspace,
                self.roadmap,
                tuple(self.dest[0]),
                [(f"d{j}", tuple(p)) for j, p in enumerate(self.dest)],
                k_attach=4,
                threads=1,
            )
        except InputError:
            self.dest = np.zeros((0, 2))
            return
        self.dest_paths = c.paths
        self.dest_cost = np.asarray(c.costs, dtype=float).reshape(k, k)

    def _walk_to(self, i: int, path: np.ndarray) -> None:
        self.paths[i] = path
        self.index[i] = 1
        self.target[i] = path[1]

    def _new_goal(self, i: int, away_from: tuple[float, float, float] | None = None) -> None:
        """A random walker's next trip: a destination some metres away (3 m,
        or 60 % of the farthest in a small arena), along the core's shortened
        roadmap path (from the destination it stands at: precomputed; from
        elsewhere: searched now). Without destinations, any roadmap vertex.
        ``away_from`` (x, y, radius): a disc the way should not go through
        (the robot someone turns back from), if another way can be found."""
        here = tuple(self.pos[i])
        have_dest = len(self.dest) > 0
        pts = self.dest if have_dest else self.vertices
        dist = np.hypot(*(pts - self.pos[i]).T)
        ok = dist >= min(3.0, 0.6 * float(dist.max()))
        a = int(self.at_dest[i])
        if have_dest and a >= 0:
            ok &= np.isfinite(self.dest_cost[a]) & (np.arange(len(self.dest)) != a)
            cand = np.flatnonzero(ok)
            if len(cand):
                j = int(cand[self.rng.integers(len(cand))])
                path = np.asarray(self.dest_paths[a][j], dtype=float)
                if len(path) >= 2:
                    self.at_dest[i], self.to_dest[i] = -1, j
                    self._walk_to(i, path)
                    return
        cand = np.flatnonzero(ok)
        fallback = None
        tries = (4 if have_dest else 8) * (2 if away_from is not None else 1)
        for _ in range(tries if len(cand) else 0):
            j = int(cand[self.rng.integers(len(cand))])
            found = self._search(i, here, tuple(pts[j]), away_from)
            if found is None:
                continue
            if away_from is not None and not _clear_of(found, away_from):
                fallback = fallback or (j, found)
                continue
            self.at_dest[i], self.to_dest[i] = -1, (j if have_dest else -1)
            self._walk_to(i, found)
            return
        if fallback is not None:
            j, path = fallback
            self.at_dest[i], self.to_dest[i] = -1, (j if have_dest else -1)
            self._walk_to(i, path)
            return
        self.paths[i] = self.pos[i][None, :].copy()  # stay (try again after a pause)
        self.index[i] = 0
        self.target[i] = self.pos[i]

    def step(
        self,
        t: float,
        dt: float,
        robot_xy: tuple[float, float],
        robot_radius: float,
        robot_vel: tuple[float, float] = (0.0, 0.0),
    ) -> None:
        """Moves everyone by one time step (vectorised; only those who reach
        a waypoint are handled one by one), then makes the bodies solid."""
        n = len(self.pos)
        if n == 0:
            return
        cfg = self.config
        before = self.pos.copy()
        moving = (t >= self.wait_until) & ~self.stopped
        if cfg.people_model == "walkers":
            self._walk(t, dt, moving, robot_xy, robot_radius)
        else:
            self._social_force(
                t,
                dt,
                moving,
                np.asarray(robot_xy, dtype=float),
                robot_radius,
                np.asarray(robot_vel, dtype=float),
            )
        self.intent_vel = (self.pos - before) / dt
        self._solid(np.asarray(robot_xy, dtype=float), robot_radius)
        self.vel = (self.pos - before) / dt
        self._unstick(t, moving, np.asarray(robot_xy, dtype=float), robot_radius)

    def _walk(
        self, t: float, dt: float, moving: np.ndarray, robot_xy: Any, robot_radius: float
    ) -> None:
        """The walkers model: straight to the waypoint at the person's speed."""
        if self.react.any():
            d = np.asarray(robot_xy) - self.pos
            dist = np.hypot(d[:, 0], d[:, 1])
            ahead = (np.cos(self.heading) * d[:, 0] + np.sin(self.heading) * d[:, 1]) > 0.5 * dist
            close = dist - self.radius - robot_radius < self.config.react_distance
            held = self.react & ahead & close
            # Wait for the robot at most react_wait seconds, then walk on
            # (two who wait for each other would wait forever).
            self.held_since[~held] = np.nan
            start = held & np.isnan(self.held_since)
            self.held_since[start] = t
            moving = moving & ~(held & (t - self.held_since < self.config.react_wait))
        delta = self.target - self.pos
        dist = np.hypot(delta[:, 0], delta[:, 1])
        stride = self.speed * dt
        arrive = moving & (dist <= stride)
        # A point of the way that the robot or someone else stands on is
        # passed by, as in the social force model (near it is there: within
        # 0.5 m of a point on the way, or touching the robot on it; 1 m of
        # the walk's end), instead of circling the body that covers it.
        passed = moving & ~arrive & (dist <= 1.0)
        if passed.any():
            passed &= self._covered(np.asarray(robot_xy, dtype=float), robot_radius)
        for i in np.flatnonzero(passed):
            end = int(self.index[i]) + 1 >= len(self.paths[i])
            near = 1.0 if end else max(0.5, robot_radius + self.radius[i] + 0.05)
            passed[i] = self.routes[i] is None and dist[i] <= near
        go = moving & ~arrive & ~passed & (dist > 0)
        if go.any():
            step = delta[go] / dist[go, None] * stride[go, None]
            step = self._slide(
                np.flatnonzero(go), step, np.asarray(robot_xy, dtype=float), robot_radius
            )
            self.pos[go] += step
            self.heading[go] = np.arctan2(step[:, 1], step[:, 0])
        for i in np.flatnonzero(arrive):
            self.pos[i] = self.target[i]
            self._arrived(int(i), t)
        for i in np.flatnonzero(passed):
            self._arrived(int(i), t)

    def _covered(self, robot_xy: np.ndarray, robot_radius: float) -> np.ndarray:
        """Whose waypoint lies under a body: the robot's, or another's."""
        d_robot = np.hypot(*(self.target - robot_xy).T)
        covered = d_robot < robot_radius + self.radius
        if len(self.pos) > 1:
            occ = np.hypot(*(self.target[:, None, :] - self.pos[None, :, :]).transpose(2, 0, 1))
            np.fill_diagonal(occ, np.inf)
            covered |= (occ < self.radius[None, :] + self.radius[:, None]).any(axis=1)
        return covered

    def _slide(
        self, idx: np.ndarray, step: np.ndarray, robot_xy: np.ndarray, robot_radius: float
    ) -> np.ndarray:
        """Walkers do not see the robot or each other, but one who bumps
        into a body (touching it, the step going into it) walks around it:
        the step round the body's edge at the same speed, on the side of
        the way on (exactly head-on: to the right), instead of pressing on
        until they give up (``person_give_up``)."""
        centers = np.vstack([robot_xy[None, :], self.pos])
        radii = np.concatenate([[robot_radius], self.radius])
        rel = centers[None, :, :] - self.pos[idx][:, None, :]  # walker -> body
        d = np.hypot(rel[..., 0], rel[..., 1])
        gap = d - radii[None, :] - self.radius[idx][:, None]
        gap[np.arange(len(idx)), idx + 1] = np.inf  # not oneself
        nearest = gap.argmin(axis=1)
        out = step.copy()
        for row in np.flatnonzero(gap[np.arange(len(idx)), nearest] <= 1e-3):
            j = int(nearest[row])
            n = rel[row, j] / max(d[row, j], 1e-9)  # towards the body
            s = step[row]
            into = float(s @ n)
            if into <= 0:
                continue
            tang = s - into * n
            norm = float(np.hypot(*tang))
            if norm < 0.2 * float(np.hypot(*s)):
                tang = np.array([n[1], -n[0]])  # to the right of the way into it
                norm = 1.0
            # Along the edge: the stride round the body, staying in touch
            # (a straight tangent step would leave it and touch again at the
            # next step, one contact counted as many).
            i = int(idx[row])
            moved = self.pos[i] + tang / norm * float(np.hypot(*s)) - centers[j]
            reach = radii[j] + self.radius[i]
            out[row] = centers[j] + moved / max(float(np.hypot(*moved)), 1e-9) * reach - self.pos[i]
        return out

    def _social_force(
        self,
        t: float,
        dt: float,
        moving: np.ndarray,
        robot_xy: np.ndarray,
        robot_radius: float,
        robot_vel: np.ndarray,
    ) -> None:
        """One step of the social force model (see :mod:`missionplan.sim.people`)."""
        cfg = self.config
        # Waypoints reached: within a stride of a route's point or a walk's
        # end, within 0.5 m of a point on the way.
        delta = self.target - self.pos
        dist = np.hypot(delta[:, 0], delta[:, 1])
        last = np.array(
            [
                self.routes[i] is not None or int(self.index[i]) + 1 >= len(self.paths[i])
                for i in range(len(self.pos))
            ]
        )
        reach = np.where(last, np.maximum(self.speed * dt, 0.15), 0.5)
        if len(self.pos) > 1 and last.any():
            # Someone already stands at a walker's final point: near it is
            # there (a given route's points are kept exactly).
            occ = np.hypot(*(self.target[:, None, :] - self.pos[None, :, :]).transpose(2, 0, 1))
            np.fill_diagonal(occ, np.inf)
            taken = (occ < self.radius[None, :] + self.radius[:, None]).any(axis=1)
            walker = np.array([r is None for r in self.routes])
            reach = np.where(last & taken & walker, 1.0, reach)
        for i in np.flatnonzero(moving & (dist <= reach)):
            self._arrived(int(i), t)
        moving = moving & (t >= self.wait_until) & ~self.stopped
        delta = self.target - self.pos
        dist = np.hypot(delta[:, 0], delta[:, 1])
        e = delta / np.maximum(dist, 1e-9)[:, None]
        # Slow down into a final point rather than overshoot it.
        v0 = np.where(
            moving, np.minimum(self.speed, np.where(last, dist / cfg.sf_tau, np.inf)), 0.0
        )
        force = (v0[:, None] * e - self.vel) / cfg.sf_tau
        kw: dict[str, Any] = dict(
            lam=cfg.sf_lambda, gamma=cfg.sf_gamma, n=cfg.sf_n, n_prime=cfg.sf_n_prime
        )
        force += social_forces(
            self.pos,
            self.vel,
            self.radius,
            self.pos,
            self.vel,
            self.radius,
            cfg.sf_strength,
            same=True,
            **kw,
        )
        if self.attentive.any() and cfg.sf_robot_strength > 0:
            a = np.where(self.attentive, cfg.sf_robot_strength, 0.0)[:, None]
            force += social_forces(
                self.pos,
                self.vel,
                self.radius,
                robot_xy[None, :],
                robot_vel[None, :],
                np.array([robot_radius]),
                a,
                **kw,
            )
        if self._walls_cache is None:
            self._walls_cache = self.walls.nearest(self.pos)
        d_w, n_w = self._walls_cache  # where everyone stands now (from _solid)
        gap = d_w - self.radius
        force += (cfg.sf_wall_strength * np.exp(-np.maximum(gap, 0.0) / cfg.sf_wall_range))[
            :, None
        ] * n_w
        if self.attentive.any():
            # The robot is also an obstacle: the wall force from its edge.
            rel = self.pos - robot_xy
            dist = np.maximum(np.hypot(rel[:, 0], rel[:, 1]), 1e-9)
            gap_r = np.maximum(dist - self.radius - robot_radius, 0.0)
            push = cfg.sf_wall_strength * np.exp(-gap_r / cfg.sf_wall_range) * self.attentive
            force += (push / dist)[:, None] * rel
        vel = self.vel + force * dt
        speed = np.hypot(vel[:, 0], vel[:, 1])
        cap = cfg.sf_max_speed * self.speed
        vel *= np.minimum(1.0, cap / np.maximum(speed, 1e-9))[:, None]
        # Someone standing (waiting at a point of their walk, or at its end)
        # stays put: a person asked to stand on a site or in a corridor does
        # so; only bodies push them (see _solid).
        vel[~moving] = 0.0
        self.pos += vel * dt
        self.vel = vel
        going = np.hypot(vel[:, 0], vel[:, 1]) > 0.05
        self.heading[going] = np.arctan2(vel[going, 1], vel[going, 0])

    def _solid(self, robot_xy: np.ndarray, robot_radius: float) -> None:
        """Nobody inside a wall, the robot or another person."""
        pos, r = self.pos, self.radius
        n = len(pos)
        if n > 1:
            diff = pos[:, None, :] - pos[None, :, :]
            dist = np.hypot(diff[..., 0], diff[..., 1])
            overlap = r[:, None] + r[None, :] - dist
            np.fill_diagonal(overlap, 0.0)
            if (overlap > 0).any():
                u = diff / np.maximum(dist, 1e-9)[..., None]
                push = np.where(overlap > 0, overlap / 2, 0.0)[..., None] * u
                pos += push.sum(axis=1)
        d_w, n_w = self.walls.nearest(pos)
        inside = d_w < r
        if inside.any():
            pos[inside] += (r[inside] - d_w[inside])[:, None] * n_w[inside]
            d_w = np.where(inside, r, d_w)
        # The next step's wall forces use these (the robot's push below
        # moves people by millimetres along its edge).
        self._walls_cache = (d_w, n_w)
        rel = pos - robot_xy
        dist = np.hypot(rel[:, 0], rel[:, 1])
        touch = dist < r + robot_radius
        if touch.any():
            u = rel[touch] / np.maximum(dist[touch], 1e-9)[:, None]
            pos[touch] = robot_xy + u * (r[touch] + robot_radius)[:, None]

    def _unstick(
        self, t: float, moving: np.ndarray, robot_xy: np.ndarray, robot_radius: float
    ) -> None:
        """A random walker who has not come 0.3 m nearer its waypoint for
        ``person_give_up`` s (pressed against others in a doorway, or pushed
        off its way), or has touched the robot for ``person_patience`` s on
        end, picks a new goal from where it stands."""
        dist = np.hypot(*(self.target - self.pos).T)
        better = dist < self.best_dist - 0.3
        self.best_dist[better] = dist[better]
        self.progress_t[better | ~moving] = t
        self.best_dist[~moving] = dist[~moving]
        # Someone touching the robot for person_patience (3 s) on end (who
        # bumped into it where it fills a door or a gap, and could not get
        # round it) turns back, as people do.
        # (Within 5 cm counts as still at the robot: someone wedged between it
        # and a wall is pushed off and back at every other step.)
        rel = self.pos - robot_xy
        gap = np.hypot(rel[:, 0], rel[:, 1]) - self.radius - robot_radius
        touching = gap < 1e-3
        self.touch_since[gap > 0.05] = np.nan
        self.touch_since[touching & np.isnan(self.touch_since)] = t
        pressed = ~np.isnan(self.touch_since) & (t - self.touch_since > self.config.person_patience)
        for i in np.flatnonzero(
            moving & ((t - self.progress_t > self.config.person_give_up) | pressed)
        ):
            self.progress_t[i] = t
            self.touch_since[i] = np.nan
            self.best_dist[i] = np.inf
            if self.routes[i] is None:
                self.at_dest[i] = self.to_dest[i] = -1
                # Stuck at the robot: a way that does not go through it.
                away = (
                    (*robot_xy, robot_radius + self.radius[i] - 0.02)
                    if pressed[i] or gap[i] < 0.05
                    else None
                )
                self._new_goal(int(i), away)

    def _arrived(self, i: int, t: float) -> None:
        r = self.routes[i]
        if r is not None:
            k = int(self.index[i])
            self.wait_until[i] = t + r.wait(k)
            self._advance_route(i, arrived=k)
            return
        path = self.paths[i]
        k = int(self.index[i])
        if k + 1 < len(path):
            self.index[i] = k + 1
            self.target[i] = path[k + 1]
        else:
            if self.to_dest[i] >= 0 and np.hypot(*(self.pos[i] - self.dest[self.to_dest[i]])) < 1.2:
                self.at_dest[i] = self.to_dest[i]
            self.to_dest[i] = -1
            self.wait_until[i] = t + float(self.rng.uniform(0.0, self.config.person_pause))
            self._new_goal(i)
