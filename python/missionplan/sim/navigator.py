"""The paper's hybrid deliberative and reactive navigation (Kala et al.,
CEC 2018, Sec. III-E).

The deliberative part is the guide: the plan's legs (roadmap paths) in
visiting order. At each step the **local goal** is the farthest point of the
current leg, within ``lookahead`` metres of the robot's progress, that the
robot's disc can reach in a straight line past the walls (the core's exact
motion check; people and robots are ignored here). The reactive part scans a
cone of ``cone_angle`` around the direction of the local goal with the range
sensor. For each ray direction the **clearance** is how far the robot's disc
(radius + ``safety_margin``) could drive that way before touching a sensed
point. Clearances are capped at ``clearance_threshold`` (and at the distance
to the local goal); the heading is the direction of maximum capped clearance
closest to the goal direction; when two are equally close (one either side)
it is the middle of the largest run of maximal directions. The linear speed
scales with the clearance along the heading (and along the robot's current
heading) from 0 at ``stop_distance`` to ``max_speed`` at ``slow_distance``,
and never exceeds what the robot can stop within; it also falls as the
heading error grows.

Beyond the paper: people and robots are tracked, so the sensor also sees
each moving one where it will be ``predict_time / 2`` and ``predict_time``
seconds later (at its current velocity); a person about to cross the path
then blocks it before they are in it. ``predict_time = 0`` turns this off.

A site counts as reached within ``site_tolerance``; the robot then stands for
``dwell_time`` (or the site's own ``dwell`` from the scenario, if longer). A site is *blocked* while it is unavailable, or while the
robot is within ``block_radius`` and someone stands on it (their disc
overlapping the robot's disc placed at the site); after ``block_timeout``
seconds blocked, the navigator asks for a new plan (see
:mod:`missionplan.sim.replan`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from itertools import pairwise

import numpy as np

from .config import SimConfig
from .recovery import Recovery, StallDetector
from .robot import Robot, wrap_angle
from .sensor import RangeSensor, Scan, cast_boxes, cast_discs
from .world import StaticMap

__all__ = ["Command", "Leg", "Navigator", "resample"]

# Someone is on a collision course when their straight walk relative to the
# robot passes within ONCOMING_MISS of its edge and they would meet within
# ONCOMING_TTC seconds; the robot then keeps ONCOMING_MARGIN of braking room.
ONCOMING_MISS = 0.2
ONCOMING_TTC = 1.5
ONCOMING_MARGIN = 0.15
# Near someone who could reach the robot before it stops, it drives towards
# them at most CONTACT_CLOSING m/s (the benchmark counts a contact with the
# robot closing faster than 0.05 m/s as one while it moved towards them);
# CONTACT_MARGIN (m), a fast stride, is added to the reach (someone standing
# at the robot's side can start walking into it).
CONTACT_CLOSING = 0.03
CONTACT_MARGIN = 0.05
CONTACT_START = 0.5
# Among people the robot keeps a heading within COMMIT_ANGLE of the goal's
# (see SimConfig.heading_commitment).
COMMIT_ANGLE = math.radians(60.0)


@dataclass
class Leg:
    """Drive along ``path`` (P, 2) to the site ``name`` at its last point."""

    name: str
    path: np.ndarray

    @property
    def point(self) -> np.ndarray:
        return self.path[-1]


@dataclass
class Command:
    v: float
    w: float
    heading: float
    goal: tuple[float, float]
    clearance: float
    scan: Scan | None = None
    state: str = "driving"  # driving, dwelling, waiting, done
    events: list[str] = field(default_factory=list)


def resample(path: np.ndarray, step: float) -> np.ndarray:
    """The polyline with points at most ``step`` apart (its vertices kept)."""
    path = np.asarray(path, dtype=float).reshape(-1, 2)
    if len(path) < 2:
        return path.copy()
    out = []
    for a, b in pairwise(path):
        n = max(1, math.ceil(np.hypot(*(b - a)) / step))
        out.append(a + np.linspace(0.0, 1.0, n, endpoint=False)[:, None] * (b - a))
    out.append(path[-1:])
    return np.vstack(out)


def direction_clearance(
    scan: Scan, directions: np.ndarray, rho: float, max_range: float
) -> np.ndarray:
    """How far a disc of radius ``rho`` at the sensor could drive along each
    direction before touching a sensed point (hits at ``max_range`` are no
    hits). Vectorised over directions x rays."""
    # The points: what the rays hit first, and the walls behind people (the
    # map is known, so a person in front of a wall does not hide it).
    ranges = np.concatenate([scan.ranges, scan.static])
    angles = np.concatenate([scan.angles, scan.angles])
    hit = ranges < max_range - 1e-9
    if not hit.any():
        return np.full(directions.shape, max_range)
    # A point at the sensor itself (someone overlapping the robot) blocks
    # the directions towards it, not every direction.
    r = np.maximum(ranges[hit], 1e-3)
    rel = angles[hit][None, :] - directions[:, None]
    fwd = r[None, :] * np.cos(rel)
    lat = np.abs(r[None, :] * np.sin(rel))
    blocking = (fwd > 0) & (lat < rho)
    contact = fwd - np.sqrt(np.maximum(rho * rho - lat * lat, 0.0))
    c = np.where(blocking, contact, max_range).min(axis=1)
    return np.clip(c, 0.0, max_range)


def _inside(
    x: float, y: float, discs: np.ndarray, rects: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Which keep-out discs (K, 3) and rectangles (K, 4) contain (x, y)."""
    in_d = (
        np.hypot(discs[:, 0] - x, discs[:, 1] - y) < discs[:, 2]
        if len(discs)
        else np.zeros(0, bool)
    )
    in_r = (
        (rects[:, 0] < x) & (x < rects[:, 2]) & (rects[:, 1] < y) & (y < rects[:, 3])
        if len(rects)
        else np.zeros(0, bool)
    )
    return in_d, in_r


def keepout_clearance(
    x: float,
    y: float,
    angles: np.ndarray,
    discs: np.ndarray,
    rects: np.ndarray,
    max_range: float,
) -> np.ndarray:
    """How far the robot's centre can go along each direction before it
    enters a keep-out disc or rectangle (already inflated by the margin).
    Shapes that contain the centre are left out, so that it can leave them."""
    out = np.full(angles.shape, max_range)
    in_d, in_r = _inside(x, y, discs, rects)
    if len(discs) and (~in_d).any():
        d = discs[~in_d]
        out = np.minimum(out, cast_discs(x, y, angles, d[:, :2], d[:, 2], max_range)[0])
    if len(rects) and (~in_r).any():
        out = np.minimum(out, cast_boxes(x, y, angles, rects[~in_r], max_range))
    return out


def segments_enter_keepouts(
    a: np.ndarray, b: np.ndarray, discs: np.ndarray, rects: np.ndarray
) -> np.ndarray:
    """For segments from the point ``a`` to each of ``b`` (P, 2): whether
    the segment enters a keep-out disc or rectangle (one that does not
    already contain ``a``)."""
    b = np.asarray(b, dtype=float).reshape(-1, 2)
    hit = np.zeros(len(b), dtype=bool)
    in_d, in_r = _inside(float(a[0]), float(a[1]), discs, rects)
    e = b - a  # (P, 2)
    ee = np.maximum((e * e).sum(-1), 1e-18)
    if len(discs) and (~in_d).any():
        d = discs[~in_d]
        ac = d[None, :, :2] - a  # (1, K, 2)
        u = np.clip((ac * e[:, None, :]).sum(-1) / ee[:, None], 0.0, 1.0)
        near = a + u[..., None] * e[:, None, :]
        dist = np.hypot(*(near - d[None, :, :2]).transpose(2, 0, 1))
        hit |= (dist < d[None, :, 2]).any(axis=1)
    if len(rects) and (~in_r).any():
        r = rects[~in_r]
        # Liang-Barsky clipping of each segment against each rectangle.
        t0 = np.zeros((len(b), len(r)))
        t1 = np.ones((len(b), len(r)))
        ok = np.ones((len(b), len(r)), dtype=bool)
        for p_, q_ in (
            (-e[:, 0:1], a[0] - r[None, :, 0]),
            (e[:, 0:1], r[None, :, 2] - a[0]),
            (-e[:, 1:2], a[1] - r[None, :, 1]),
            (e[:, 1:2], r[None, :, 3] - a[1]),
        ):
            p_ = np.broadcast_to(p_, t0.shape)
            q_ = np.broadcast_to(q_, t0.shape)
            par = np.abs(p_) < 1e-12
            ok &= ~(par & (q_ < 0))
            with np.errstate(divide="ignore", invalid="ignore"):
                tt = np.where(par, 0.0, q_ / np.where(par, 1.0, p_))
            t0 = np.where(~par & (p_ < 0), np.maximum(t0, tt), t0)
            t1 = np.where(~par & (p_ > 0), np.minimum(t1, tt), t1)
        hit |= (ok & (t0 < t1 - 1e-9)).any(axis=1)
    return hit


class Navigator:
    """Follows a guide of :class:`Leg` objects; :meth:`command` gives the
    (v, w) command for one step and records visits."""

    def __init__(
        self,
        static: StaticMap,
        config: SimConfig,
        robot: Robot,
        legs: list[Leg],
        reguide: Callable[..., np.ndarray | None] | None = None,
        keepout_discs: np.ndarray | None = None,
        keepout_rects: np.ndarray | None = None,
    ) -> None:
        self.static = static
        self.config = config
        self.robot = robot
        self.sensor = RangeSensor(static, config.num_rays, config.cone_angle, config.sensor_range)
        # A full circle, for the spin recovery and the check behind the robot.
        self.around = RangeSensor(static, 72, 2 * math.pi * (1 - 1 / 72), config.sensor_range)
        self.reguide = reguide
        m = config.keepout_margin
        kd = np.asarray(keepout_discs if keepout_discs is not None else [], dtype=float)
        kr = np.asarray(keepout_rects if keepout_rects is not None else [], dtype=float)
        self.keepout_discs = kd.reshape(-1, 3) + np.array([0.0, 0.0, m])
        self.keepout_rects = kr.reshape(-1, 4) + np.array([-m, -m, m, m])
        self.visits: list[tuple[str, float]] = []
        self.blocked_for = 0.0
        self.blocked_site: str | None = None  # set when the timeout passes
        self.site_unavailable = False  # the current site is declared unavailable
        self.dwell_until: float | None = None
        self.reguides = 0
        self.last_reguide = -math.inf
        self.recovery = Recovery(tuple(config.recoveries))
        self.stall = StallDetector(config.stall_time, config.stall_progress)
        self.stall_exhausted = False  # set when every recovery was tried
        self.t = 0.0
        self.site_dwell: dict[str, float] = {}  # the scenario's per-site dwell times
        self.set_legs(legs)

    # -- the guide ----------------------------------------------------------------

    def set_legs(self, legs: list[Leg]) -> None:
        self.legs = list(legs)
        self.leg = 0
        self.blocked_for = 0.0
        self.blocked_since: float | None = None
        self.blocked_site = None
        self.stall_exhausted = False
        self._load_leg()
        self.stall.reset(self.t, math.inf)

    def _load_leg(self) -> None:
        if self.leg < len(self.legs):
            self._set_path(self.legs[self.leg].path)

    def _set_path(self, path: np.ndarray) -> None:
        pts = resample(path, 0.2)
        self.points = pts
        seg = np.hypot(*np.diff(pts, axis=0).T) if len(pts) > 1 else np.zeros(0)
        self.arc = np.concatenate([[0.0], np.cumsum(seg)])
        self.progress = 0

    @property
    def done(self) -> bool:
        return self.leg >= len(self.legs)

    @property
    def target(self) -> Leg | None:
        return None if self.done else self.legs[self.leg]

    def remaining(self) -> float:
        """The length of the current leg still to drive, from the robot's
        nearest guide point (what the stall detector watches)."""
        if self.done:
            return 0.0
        r = self.robot
        p = self.points[self.progress]
        return float(self.arc[-1] - self.arc[self.progress] + math.hypot(p[0] - r.x, p[1] - r.y))

    def remaining_guide(self) -> list[np.ndarray]:
        """The rest of the current leg, then the later legs."""
        if self.done:
            return []
        return [self.points[self.progress :]] + [leg.path for leg in self.legs[self.leg + 1 :]]

    # -- one step ------------------------------------------------------------------

    def local_goal(self) -> np.ndarray:
        r = self.robot
        here = np.array([r.x, r.y])
        pts = self.points
        window = slice(self.progress, min(len(pts), self.progress + 60))
        d = np.hypot(*(pts[window] - here).T)
        self.progress += int(d.argmin())
        far = int(
            np.searchsorted(self.arc, self.arc[self.progress] + self.config.lookahead, "right")
        )
        here_t = (r.x, r.y)
        cand = np.arange(far - 1, self.progress - 1, -1)
        if len(self.keepout_discs) or len(self.keepout_rects):
            # The straight line must not cut through a keep-out either.
            bad = segments_enter_keepouts(here, pts[cand], self.keepout_discs, self.keepout_rects)
            cand = cand[~bad]
        last = len(pts) - 1
        for j in cand:
            if self.static.visible(here_t, (pts[j, 0], pts[j, 1])):
                # Only a point beside the robot is in sight (pushed off the
                # guide behind a corner or a door jamb): a new path to the
                # site, at most every 2 s, unless the site itself is there.
                if (
                    j == last
                    or math.hypot(pts[j, 0] - r.x, pts[j, 1] - r.y) > 0.5
                    or not self._reguide(here_t)
                ):
                    return pts[j]
                return self.points[min(1, len(self.points) - 1)]
        # Nothing ahead is in sight: a new path to the site, else head for
        # the next guide point.
        if self._reguide(here_t):
            return self.points[min(1, len(self.points) - 1)]
        return pts[min(self.progress + 1, len(pts) - 1)]

    def _reguide(
        self, here: tuple[float, float], extra: list | None = None, force: bool = False
    ) -> bool:
        """Asks for a new roadmap path from here to the current site (with
        the keep-outs, and ``extra`` discs kept out); True when one was set."""
        if self.reguide is None or self.target is None:
            return False
        if not force and self.t - self.last_reguide < 2.0:
            return False
        self.last_reguide = self.t
        new = self.reguide(here, self.target.name, extra or [])
        if new is None or len(new) < 2:
            return False
        self.reguides += 1
        self._set_path(new)
        self.stall.rebase(self.remaining())
        return True

    def command(
        self, t: float, centers: np.ndarray, radii: np.ndarray, velocities: np.ndarray | None = None
    ) -> Command:
        cfg = self.config
        r = self.robot
        self.t = t
        here = np.array([r.x, r.y])
        if self.done:
            return Command(0.0, 0.0, r.theta, (r.x, r.y), math.inf, state="done")
        if self.dwell_until is not None:
            if t < self.dwell_until:
                return Command(0.0, 0.0, r.theta, (r.x, r.y), math.inf, state="dwelling")
            self.dwell_until = None
            self._next_leg()
            if self.done:
                return Command(0.0, 0.0, r.theta, (r.x, r.y), math.inf, state="done")
        leg = self.legs[self.leg]
        events: list[str] = []
        if np.hypot(*(leg.point - here)) <= cfg.site_tolerance:
            self.visits.append((leg.name, t))
            events.append(f"reached {leg.name}")
            self.blocked_for = 0.0
            self.blocked_since = None
            dwell = max(cfg.dwell_time, self.site_dwell.get(leg.name, 0.0))
            if dwell > 0:
                self.dwell_until = t + dwell
            else:
                self._next_leg()
            if self.done or self.dwell_until is not None:
                state = "done" if self.done else "dwelling"
                return Command(0.0, 0.0, r.theta, (r.x, r.y), math.inf, state=state, events=events)
            leg = self.legs[self.leg]
        self._update_blocked(t, leg, centers, radii, velocities)

        goal = self.local_goal()
        # The stall detector and the recovery behaviours.
        progressed, stalled = self.stall.update(t, self.remaining())
        if progressed:
            self.recovery.progressed()
        elif stalled and self.recovery.active is None:
            name = self.recovery.start(t, r.x, r.y)
            self.stall.reset(t, self.remaining())
            if name is None:
                self.stall_exhausted = True
                events.append("stalled: every recovery tried")
            else:
                events.append(f"stalled: recovery {name}")
        if self.recovery.active is not None:
            cmd = self._recover(t, here, goal, centers, radii, velocities)
            if cmd is not None:
                cmd.v, cmd.w = self._wall_safe(cmd.v, cmd.w)
                cmd.events = events + cmd.events
                return cmd
            self.stall.reset(t, self.remaining())

        cmd = self._drive(here, goal, leg, centers, radii, velocities)
        cmd.events = events + cmd.events
        return cmd

    def _sensed(
        self, centers: np.ndarray, radii: np.ndarray, velocities: np.ndarray | None
    ) -> tuple[np.ndarray, np.ndarray]:
        """People and robots as the navigator sees them: where they are and,
        when tracked and moving, where they will be shortly."""
        cfg = self.config
        if velocities is None or not len(centers) or cfg.predict_time <= 0:
            return centers, radii
        # Only those coming closer (people walking away or giving way do not
        # block the directions they are leaving).
        r = self.robot
        rel = centers - (r.x, r.y)
        closing = -(velocities * rel).sum(axis=1) / np.maximum(np.hypot(rel[:, 0], rel[:, 1]), 1e-9)
        moving = (np.hypot(velocities[:, 0], velocities[:, 1]) > 0.05) & (closing > 0.1)
        if not moving.any():
            return centers, radii
        steps = [cfg.predict_time / 2, cfg.predict_time]
        seen_c = np.vstack([centers] + [centers[moving] + velocities[moving] * s for s in steps])
        seen_r = np.concatenate([radii] + [radii[moving]] * len(steps))
        return seen_c, seen_r

    def _clearances(self, scan: Scan, dirs: np.ndarray) -> np.ndarray:
        """How far the robot can drive along each direction: its disc against
        what the scan sees, its centre against the keep-outs."""
        cfg = self.config
        r = self.robot
        rho = r.radius + cfg.safety_margin
        clear = direction_clearance(scan, dirs, rho, cfg.sensor_range)
        if clear[:-1].max() <= cfg.stop_distance and cfg.safety_margin > 0:
            # No way out with the margin (a gap barely wider than the robot,
            # which the roadmap says it fits through): drop the margin.
            clear = direction_clearance(scan, dirs, r.radius + 0.005, cfg.sensor_range)
        if len(self.keepout_discs) or len(self.keepout_rects):
            clear = np.minimum(
                clear,
                keepout_clearance(
                    r.x, r.y, dirs, self.keepout_discs, self.keepout_rects, cfg.sensor_range
                ),
            )
        return clear

    def _speed(self, c_drive: float, err: float, centers: np.ndarray, radii: np.ndarray) -> float:
        """The paper's speed law: from 0 at stop_distance to max_speed at
        slow_distance, what the robot can stop within, falling with the
        heading error; at most social_speed near people."""
        cfg = self.config
        r = self.robot
        span = cfg.slow_distance - cfg.stop_distance
        v = cfg.max_speed * min(max((c_drive - cfg.stop_distance) / span, 0.0), 1.0)
        v = min(v, math.sqrt(2 * r.max_accel * max(c_drive - cfg.stop_distance, 0.0)))
        v *= max(0.0, math.cos(err)) ** 2 if abs(err) < math.pi / 2 else 0.0
        if len(centers):
            gaps = np.hypot(centers[:, 0] - r.x, centers[:, 1] - r.y) - radii - r.radius
            if (gaps < cfg.social_distance).any():
                v = min(v, cfg.social_speed)
        return v

    def _drive(
        self,
        here: np.ndarray,
        goal: np.ndarray,
        leg: Leg,
        centers: np.ndarray,
        radii: np.ndarray,
        velocities: np.ndarray | None,
    ) -> Command:
        cfg = self.config
        r = self.robot
        to_goal = goal - here
        goal_dist = float(np.hypot(*to_goal))
        goal_dir = math.atan2(to_goal[1], to_goal[0]) if goal_dist > 1e-9 else r.theta
        seen_c, seen_r = self._sensed(centers, radii, velocities)
        scan = self.sensor.scan(r.x, r.y, goal_dir, seen_c, seen_r)
        dirs = np.append(scan.angles, r.theta)
        clear = self._clearances(scan, dirs)
        if clear.max() <= cfg.stop_distance and len(seen_c) > len(centers):
            # Boxed in by where people will be: steer by where they are
            # (the contact cap and the monitor below still keep the robot
            # from driving into anyone who comes on).
            scan = self.sensor.scan(r.x, r.y, goal_dir, centers, radii)
            clear = self._clearances(scan, dirs)
        c_dirs, c_now = clear[:-1], float(clear[-1])
        cap = min(cfg.clearance_threshold, max(goal_dist, 1e-3))
        capped = np.minimum(c_dirs, cap)
        best = capped.max()
        i = self._choose(capped >= best - 1e-9)
        heading = float(scan.angles[i])
        c_heading = float(c_dirs[i])
        keep = cfg.heading_commitment
        if keep > 0 and best < cap - 1e-9:
            # Among people (no direction free to the cap) the most open
            # direction jumps from step to step as they move, and a robot
            # that turns to each one dithers on the spot: keep the current
            # heading while it is nearly as open as the best and not far
            # off the goal's.
            off = abs(wrap_angle(r.theta - goal_dir))
            good = min(c_now, cap)
            if off <= COMMIT_ANGLE and good >= max(keep * best, cfg.stop_distance + 0.05):
                heading, c_heading = r.theta, c_now

        err = wrap_angle(heading - r.theta)
        w = cfg.heading_gain * err
        c_drive = min(c_heading, c_now) if abs(err) < math.pi / 2 else c_heading
        v = self._speed(c_drive, err, centers, radii)
        site_dist = float(np.hypot(*(leg.point - here)))
        v = min(v, math.sqrt(2 * r.max_accel * site_dist) + 0.05)
        v = min(v, self._oncoming_cap(centers, radii, velocities))
        v = min(v, self._contact_cap(w, centers, radii, velocities))
        v = self._monitor(v, w, centers, radii, velocities)
        v, w = self._wall_safe(v, w)
        state = "driving" if v > 1e-3 or abs(err) > 0.05 else "waiting"
        return Command(v, w, heading, (float(goal[0]), float(goal[1])), c_heading, scan, state)

    def _monitor(
        self,
        v: float,
        w: float,
        centers: np.ndarray,
        radii: np.ndarray,
        velocities: np.ndarray | None,
    ) -> float:
        """A collision monitor (as Nav2's): 0 when driving at ``v`` for the
        next step would bring the robot's disc within 1 cm of someone, who
        keeps walking at their velocity."""
        if v <= 0:
            return v
        r = self.robot
        dt = self.config.dt
        th = r.theta + w * dt / 2
        if not len(centers):
            return v
        nxt = np.array([r.x + v * dt * math.cos(th), r.y + v * dt * math.sin(th)])
        there = centers + (velocities * dt if velocities is not None else 0.0)
        gap_next = np.hypot(*(there - nxt).T) - radii - r.radius
        gap_now = np.hypot(*(there - (r.x, r.y)).T) - radii - r.radius
        # Only those it would get closer to: moving away from someone it
        # already touches is allowed.
        if ((gap_next < 0.01) & (gap_next < gap_now)).any():
            return 0.0
        return v

    def _oncoming_cap(
        self, centers: np.ndarray, radii: np.ndarray, velocities: np.ndarray | None
    ) -> float:
        """The fastest the robot may go with someone on a collision course:
        it must be able to brake (at ``max_decel``) to a stop before they meet, while the other
        keeps coming (v^2 / 2a + v c / a <= gap - 0.3 m, c their closing
        speed). Only people whose straight walk, relative to the robot, comes
        within 0.2 m of its edge count."""
        if velocities is None or not len(centers):
            return math.inf
        r = self.robot
        a = r.max_decel or r.max_accel
        rel = centers - (r.x, r.y)
        dist = np.hypot(rel[:, 0], rel[:, 1])
        own = np.array([r.v * math.cos(r.theta), r.v * math.sin(r.theta)])
        vrel = velocities - own
        closing = -(velocities * rel).sum(axis=1) / np.maximum(dist, 1e-9)
        vv = (vrel * vrel).sum(axis=1)
        t_star = np.where(vv > 1e-9, -(rel * vrel).sum(axis=1) / np.maximum(vv, 1e-9), 0.0)
        miss = np.hypot(*(rel + np.maximum(t_star, 0.0)[:, None] * vrel).T)
        gap_now = dist - radii - r.radius
        course = (
            (closing > 0.1)
            & (t_star > 0)
            & (miss < radii + r.radius + ONCOMING_MISS)
            & (gap_now < ONCOMING_TTC * (closing + max(r.v, 0.0)))
        )
        if not course.any():
            return math.inf
        gap = np.maximum(gap_now[course] - ONCOMING_MARGIN, 0.0)
        c = closing[course]
        return float(np.min(-c + np.sqrt(c * c + 2 * a * gap)))

    def _contact_cap(
        self,
        w: float,
        centers: np.ndarray,
        radii: np.ndarray,
        velocities: np.ndarray | None,
        reverse: bool = False,
    ) -> float:
        """The fastest the robot may drive towards the people about it so
        that it could still slow to CONTACT_CLOSING m/s towards each of
        them (braking at ``max_decel``) before they meet, should they turn
        towards it at their speed (at least CONTACT_START), with
        CONTACT_MARGIN to spare; from someone nearer than that it may drive
        at most CONTACT_CLOSING m/s towards them. "Towards" is by their
        bearing at the end of the step, where they may have walked round the
        robot's edge and the robot turned. Someone who walks into the robot
        then meets one standing or moving aside, not one driving at them."""
        if not len(centers):
            return math.inf
        r = self.robot
        dt = self.config.dt
        a = r.max_decel or r.max_accel
        rel = centers - (r.x, r.y)
        dist = np.maximum(np.hypot(rel[:, 0], rel[:, 1]), 1e-9)
        gap = dist - radii - r.radius
        # Whatever their heading, they may come at their walking speed (a
        # walker turns at a point of its way at full speed: towards the robot
        # from beside it or ahead of it), and at CONTACT_START if slower
        # (someone standing may set off towards it).
        closing = (
            np.maximum(np.hypot(velocities[:, 0], velocities[:, 1]), CONTACT_START)
            if velocities is not None
            else np.full(len(rel), CONTACT_START)
        )
        # Their bearing off the heading, the nearer of mid-step and the
        # step's end (the robot turning towards them), less the arc they can
        # walk round the robot in the step: someone beside it who slides
        # round its edge, or whom it turns to, comes into its way within the
        # step, and a robot that drove by the bearing at the step's start met
        # them at more than a crawl.
        back = math.pi if reverse else 0.0
        bearing = np.arctan2(rel[:, 1], rel[:, 0])
        off = np.minimum(
            np.abs(wrap_angle(bearing - (r.theta + w * dt / 2 + back))),
            np.abs(wrap_angle(bearing - (r.theta + w * dt + back))),
        )
        cos = np.cos(np.clip(off - closing * dt / dist, 0.0, math.pi))
        ahead = cos > CONTACT_CLOSING / self.config.max_speed
        if not ahead.any():
            return math.inf
        cos, gap, closing = cos[ahead], gap[ahead], closing[ahead]
        # The robot at speed v closes v cos (dt + v / 2a) while braking, the
        # other closing (dt + v / a + dt): the largest v with both within
        # the gap less the margin (a quadratic in v).
        qa = cos / (2 * a)
        qb = closing / a + cos * dt
        qc = closing * 2 * dt + CONTACT_MARGIN - gap
        disc = np.maximum(qb * qb - 4 * qa * qc, 0.0)
        v = np.where(qc < 0, (-qb + np.sqrt(disc)) / (2 * qa), 0.0)
        return float(np.maximum(v, CONTACT_CLOSING / cos).min())

    def _wall_safe(self, v: float, w: float) -> tuple[float, float]:
        """The collision monitor for walls, as a filter on the command: the
        first of (v, w), (v/2, w), (v/4, w), (0, w) after which the robot
        could still brake to a stop before touching a wall, else (0, 0).

        "Could still brake" is checked by driving a copy of the robot: one
        step at the command, then (0, 0) until it stands, each step's move
        checked with the core's exact motion check (and 1 cm past the stop).
        Braking with (0, 0) is the continuation the previous step checked,
        so the fallback is always safe; the robot's turn while it brakes
        (its angular speed falls at max_angular_accel) is in the check. The
        sensor's rays sample the walls; this check does not."""
        r = self.robot
        if v == 0.0 and r.v == 0.0:
            return v, w  # turning on the spot moves no part of a disc
        if not self.static.workspace.is_valid(r.x, r.y):
            return v, w  # already touching: the speed law decides
        for u in [u for u in (v, v / 2, v / 4) if abs(u) >= 0.02] + [0.0]:
            if self._stops_clear(u, w):
                return u, w
        return 0.0, 0.0

    def _stops_clear(self, v: float, w: float) -> bool:
        """Whether one step at (v, w), then braking with (0, 0), keeps the
        robot's disc off the walls (see :meth:`_wall_safe`)."""
        dt = self.config.dt
        bot = replace(self.robot)
        pts = [(bot.x, bot.y)]
        bot.step(v, w, dt)
        pts.append((bot.x, bot.y))
        going = bot.v  # forwards or backwards
        while bot.v != 0.0:  # |v| / (max_decel dt) steps: braking ends at exactly 0
            bot.step(0.0, 0.0, dt)
            pts.append((bot.x, bot.y))
        if going:
            x, y = pts[-1]
            ahead = math.copysign(0.01, going)
            pts.append((x + ahead * math.cos(bot.theta), y + ahead * math.sin(bot.theta)))
        return all(self.static.visible(a, b) for a, b in pairwise(pts) if a != b)

    # -- recovery behaviours -----------------------------------------------------------

    def _recover(
        self,
        t: float,
        here: np.ndarray,
        goal: np.ndarray,
        centers: np.ndarray,
        radii: np.ndarray,
        velocities: np.ndarray | None = None,
    ) -> Command | None:
        """One step of the running recovery behaviour, or None when it is
        over (the navigator then drives normally again)."""
        cfg = self.config
        r = self.robot
        rec = self.recovery
        name = rec.active
        elapsed = t - rec.started
        goal_t = (float(goal[0]), float(goal[1]))
        state = f"recovery: {name}"
        if name == "wait":
            if elapsed < cfg.recovery_wait:
                return Command(0.0, 0.0, r.theta, goal_t, 0.0, state=state)
        elif name == "backup":
            moved = math.hypot(r.x - rec.origin[0], r.y - rec.origin[1])
            limit = cfg.backup_distance / cfg.backup_speed + 2.0
            if moved < cfg.backup_distance and elapsed < limit and self._rear_clear(centers, radii):
                # Not backing towards someone who could walk into it.
                v = min(cfg.backup_speed, self._contact_cap(0.0, centers, radii, velocities, True))
                if v >= cfg.backup_speed - 1e-9:
                    return Command(-v, 0.0, r.theta, goal_t, 0.0, state=state)
        elif name == "spin":
            if rec.heading is None:
                scan = self.around.scan(r.x, r.y, r.theta, *self._sensed(centers, radii, None))
                clear = self._clearances(scan, np.append(scan.angles, r.theta))[:-1]
                goal_dir = math.atan2(goal[1] - r.y, goal[0] - r.x)
                # The most open direction; among those, the one nearest the goal's.
                open_ = np.minimum(clear, cfg.clearance_threshold)
                near = open_ >= open_.max() - 1e-9
                off = np.abs(np.vectorize(wrap_angle)(scan.angles - goal_dir))
                rec.heading = float(scan.angles[np.flatnonzero(near)[off[near].argmin()]])
            err = wrap_angle(rec.heading - r.theta)
            moved = math.hypot(r.x - rec.origin[0], r.y - rec.origin[1])
            if elapsed < 8.0 and moved < 0.5:
                if abs(err) > 0.1:
                    return Command(
                        0.0, cfg.heading_gain * err, rec.heading, goal_t, 0.0, state=state
                    )
                # It drives on while it turns the last of the error away:
                # the caps judge the step with that turn.
                w = cfg.heading_gain * err
                scan = self.sensor.scan(r.x, r.y, rec.heading, *self._sensed(centers, radii, None))
                c = float(self._clearances(scan, np.array([rec.heading, r.theta]))[0])
                v = self._speed(c, err, centers, radii)
                v = min(v, self._oncoming_cap(centers, radii, velocities))
                v = min(v, self._contact_cap(w, centers, radii, velocities))
                v = self._monitor(v, w, centers, radii, velocities)
                if v > 1e-3:
                    return Command(v, w, rec.heading, goal_t, c, scan, state)
        elif name == "reroute":
            self._reroute(here)
        rec.finish()
        return None

    def _rear_clear(self, centers: np.ndarray, radii: np.ndarray) -> bool:
        """The robot can back up one more step: the disc swept a step and a
        margin behind it stays clear of walls, keep-outs and people."""
        cfg = self.config
        r = self.robot
        step = cfg.backup_speed * cfg.dt + cfg.safety_margin + 0.05
        back = (r.x - step * math.cos(r.theta), r.y - step * math.sin(r.theta))
        if not self.static.visible((r.x, r.y), back):
            return False
        if (len(self.keepout_discs) or len(self.keepout_rects)) and segments_enter_keepouts(
            np.array([r.x, r.y]), np.array([back]), self.keepout_discs, self.keepout_rects
        )[0]:
            return False
        if len(centers):
            a = np.array([r.x, r.y])
            e = np.array(back) - a
            u = np.clip(((centers - a) @ e) / max(float(e @ e), 1e-12), 0.0, 1.0)
            near = a + u[:, None] * e
            d = np.hypot(*(centers - near).T)
            # Only people behind (those in front are what the robot backs away from).
            behind = ((centers - a) @ e) > 0
            if ((d < radii + r.radius + cfg.safety_margin) & behind).any():
                return False
        return True

    def _reroute(self, here: np.ndarray) -> bool:
        """Another roadmap path with a disc around the blocked point ahead
        kept out."""
        cfg = self.config
        r = self.robot
        pts = self.points
        d = np.hypot(*(pts[self.progress :] - here).T)
        ahead = np.flatnonzero(d >= cfg.reroute_radius + r.radius + 0.1)
        if not len(ahead):
            return False
        p = pts[self.progress + int(ahead[0])]
        # Not the site itself: that is the blocked-site replanning's job.
        if math.hypot(*(p - self.legs[self.leg].point)) < cfg.reroute_radius + r.radius:
            return False
        return self._reguide(
            (r.x, r.y), [(float(p[0]), float(p[1]), cfg.reroute_radius)], force=True
        )

    def _choose(self, best: np.ndarray) -> int:
        """The maximal direction closest to the goal direction (the cone's
        middle); on a tie between two, the middle of the largest run."""
        offsets = np.abs(self.sensor.offsets)
        idx = np.flatnonzero(best)
        close = offsets[idx]
        nearest = idx[close <= close.min() + 1e-9]
        if len(nearest) == 1:
            return int(nearest[0])
        # Runs of consecutive maximal directions; take the largest.
        breaks = np.flatnonzero(np.diff(idx) > 1)
        starts = np.concatenate([[0], breaks + 1])
        ends = np.concatenate([breaks, [len(idx) - 1]])
        k = int(np.argmax(ends - starts))
        return int(idx[(starts[k] + ends[k]) // 2])

    def _next_leg(self) -> None:
        self.leg += 1
        self.blocked_for = 0.0
        self.blocked_since = None
        self._load_leg()
        self.stall.reset(self.t, math.inf)
        self.recovery.progressed()
        self.stall_exhausted = False

    def _update_blocked(
        self,
        t: float,
        leg: Leg,
        centers: np.ndarray,
        radii: np.ndarray,
        velocities: np.ndarray | None = None,
    ) -> None:
        cfg = self.config
        r = self.robot
        since = cfg.unavailable.get(leg.name)
        self.site_unavailable = since is not None and t >= since
        blocked = self.site_unavailable
        if not blocked and len(centers):
            near = math.hypot(leg.point[0] - r.x, leg.point[1] - r.y) <= cfg.block_radius
            if near:
                d = np.hypot(*(centers - leg.point).T)
                on = d < radii + r.radius
                if velocities is not None and len(velocities) == len(centers):
                    # Someone standing there (people walking through a
                    # busy spot do not block it).
                    on &= np.hypot(velocities[:, 0], velocities[:, 1]) < 0.2
                blocked = bool(on.any())
        if not blocked:
            self.blocked_since = None
        elif self.blocked_since is None:
            self.blocked_since = t
        self.blocked_for = 0.0 if self.blocked_since is None else t - self.blocked_since
        if blocked and self.blocked_for >= cfg.block_timeout - 1e-9:
            self.blocked_site = leg.name
