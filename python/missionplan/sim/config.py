"""Every setting of a simulation, with its default: :class:`SimConfig`.

The scenario language has no section for simulation settings (its parser
rejects unknown sections), so they live here: a dataclass validated in
``__post_init__`` (a bad value raises :class:`~missionplan.InputError`
naming the parameter), loadable from the settings file
(``SimConfig.from_toml``: the ``[simulation]`` and ``[robot]`` sections of a
``missionplan.toml``, or the older file of fields at the top level; read by
:mod:`missionplan.config`). The robot's radius comes from the scenario
unless ``robot_radius`` is set.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import InputError

__all__ = ["LIMITS", "PEOPLE_MODELS", "RECOVERIES", "Route", "SimConfig"]

PEOPLE_MODELS = ("social-force", "walkers")
RECOVERIES = ("wait", "backup", "spin", "reroute")
# Bounds on sizes, checked before a run starts (a run's memory grows with
# steps x (people + rays)).
LIMITS = {
    "steps": 2_000_000,  # max_time / dt
    "num_rays": 3600,
    "people": 500,
    "robots": 100,
    "routes": 500,
    "max_time": 1e6,  # seconds
    "dwell_time": 1e5,
    "stop_steps": 1000,  # max(max_speed, backup_speed) / (max_decel dt)
}


@dataclass
class Route:
    """A given walk for one person (or robot): ``points`` in order, straight
    lines between them (they must be free: nobody walks through walls).
    ``waits[i]`` seconds are spent standing at ``points[i]``; ``start_time``
    is when the walk begins (standing at ``points[0]`` until then); ``loop``
    is "none" (stand at the last point), "repeat" or "pingpong". ``speed``
    in m/s (None: the person's sampled speed)."""

    points: list[tuple[float, float]]
    waits: list[float] | None = None
    start_time: float = 0.0
    loop: str = "none"
    speed: float | None = None
    kind: str = "person"

    def wait(self, k: int) -> float:
        """The seconds spent standing at ``points[k]``."""
        assert self.waits is not None  # filled in by __post_init__
        return self.waits[k]

    def __post_init__(self) -> None:
        try:
            self.points = [(float(x), float(y)) for x, y in self.points]
        except (TypeError, ValueError):
            raise InputError.of("route.points", "expected a list of (x, y) points") from None
        if not self.points:
            raise InputError.of("route.points", "a route needs at least one point")
        if self.waits is None:
            self.waits = [0.0] * len(self.points)
        try:
            self.waits = [float(w) for w in self.waits]
        except (TypeError, ValueError):
            raise InputError.of(
                "route.waits", "expected a list of seconds, one per point"
            ) from None
        if len(self.waits) != len(self.points):
            raise InputError.of("route.waits", "expected one wait per point")
        if any(not math.isfinite(w) or w < 0 for w in self.waits):
            raise InputError.of("route.waits", "waits must be >= 0 seconds")
        check_number("route.start_time", self.start_time, minimum=0.0)
        if self.loop not in ("none", "repeat", "pingpong"):
            raise InputError.of(
                "route.loop", f"expected 'none', 'repeat' or 'pingpong' (got {self.loop!r})"
            )
        if self.speed is not None:
            check_number("route.speed", self.speed, positive=True)
        if self.kind not in ("person", "robot"):
            raise InputError.of("route.kind", f"expected 'person' or 'robot' (got {self.kind!r})")


def check_number(
    name: str,
    value: Any,
    *,
    minimum: float | None = None,
    positive: bool = False,
    maximum: float | None = None,
) -> None:
    """Raises InputError naming ``name`` unless ``value`` is a finite number
    within the bounds (also used for the [sim] keys of missionplan.toml)."""
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise InputError.of(name, f"expected a finite number (got {value!r})")
    if positive and value <= 0:
        raise InputError.of(name, f"must be > 0 (got {value:g})")
    if minimum is not None and value < minimum:
        raise InputError.of(name, f"must be >= {minimum:g} (got {value:g})")
    if maximum is not None and value > maximum:
        raise InputError.of(name, f"must be <= {maximum:g} (got {value:g})")


@dataclass
class SimConfig:
    """Simulation settings (SI units: metres, seconds, radians).

    Robot (a unicycle):
      ``robot_radius`` None = the scenario's; ``max_speed`` 0.8 m/s;
      ``max_angular_speed`` 1.5 rad/s; ``max_accel`` 1.0 m/s^2 (also the
      comfortable braking the speed law plans with); ``max_decel`` 2.5 m/s^2
      (the hardest braking, used by the collision monitors: Nav2's velocity
      smoother's default);
      ``max_angular_accel`` 4.0 rad/s^2; ``dt`` 0.1 s time step.
    Sensor (a planar range finder centred on the robot):
      ``sensor_range`` 5 m; ``cone_angle`` 180 deg (the full opening of the
      cone around the goal direction); ``num_rays`` 37.
    Navigator:
      ``clearance_threshold`` 1.5 m (clearances are capped here: every
      direction at least this free counts as "free enough");
      ``safety_margin`` 0.05 m (added to the robot's radius when a direction's
      clearance is computed; dropped when no direction is free with it); ``stop_distance`` 0.15 m (free distance ahead
      at which the robot stops); ``slow_distance`` 0.8 m (free distance from
      which it drives at full speed); ``heading_gain`` 2.5 (rad/s per rad);
      ``heading_commitment`` 0.75 (when no direction is free up to the cap,
      the robot keeps its heading while that is at least this share as free
      as the best direction and within 60 deg of the goal's; 0 = off);
      ``site_tolerance`` 0.25 m; ``dwell_time`` 0 s at each site;
      ``lookahead`` 15 m of guide searched for the farthest visible point;
      ``predict_time`` 0.5 s (people and robots coming closer are also sensed
      where they will be after half and all of this time; 0 = off).
    Replanning:
      ``replan`` True; ``block_timeout`` 15 s that a site must stay blocked
      (the robot within ``block_radius`` 3 m of it and someone standing on
      it, or the site unavailable) before the rest of the mission is planned
      again without it; ``unavailable`` {site: time} marks sites unavailable
      from that time on.
    People and other robots:
      ``people`` 0, ``robots`` 0 (counts of random walkers);
      ``person_radius`` 0.25 m; ``person_speed`` (0.6, 1.3) m/s (sampled
      per person); ``person_pause`` 4 s (the longest stop at a goal);
      ``person_patience`` 3 s (a random walker who stays at the robot, within
      5 cm of its body, this long on end turns back and picks another goal);
      ``person_give_up`` 8 s (a random walker who has not come 0.3 m nearer
      its waypoint for this long, pressed in a doorway or pushed off its
      way, picks another goal from where it stands);
      ``people_react`` False (when True a person stops while the robot is
      within ``react_distance`` 1.2 m ahead, for at most ``react_wait`` 3 s,
      then walks on); ``other_robot_radius`` 0.3 m;
      ``other_robot_speed`` 0.5 m/s; ``robots_react`` True; ``routes`` given
      walks (:class:`Route`), in addition to the random walkers;
      ``min_start_distance`` 2 m (random walkers start this far from the
      robot); ``destination_clearance`` 0.5 m (random walkers stop only at
      roadmap vertices this far from the walls: not in doorways or gaps;
      the most open vertices when too few are).
    People model (see :mod:`missionplan.sim.people`):
      ``people_model`` "social-force" (Helbing and Molnár 1995 with the
      interaction of Moussaïd et al. 2009: people avoid walls, each other and
      the robot) or "walkers" (they walk their route ignoring everyone, but
      cannot walk through walls or the robot); ``inattentive`` 0 (the share of
      people, drawn per person, who do not see the robot); ``sf_tau`` 0.5 s
      (relaxation time); ``sf_strength`` 4.5 m/s^2 (A, between people);
      ``sf_robot_strength`` 10 m/s^2 (A for the robot: people give a machine a
      little more room); ``sf_lambda`` 2.0; ``sf_gamma`` 0.35; ``sf_n`` 2.0;
      ``sf_n_prime`` 3.0; ``sf_wall_strength`` 10 m/s^2; ``sf_wall_range``
      0.2 m; ``sf_max_speed`` 1.3 (the speed cap as a multiple of the
      preferred speed).
    Recovery (see :mod:`missionplan.sim.recovery`):
      ``stall_time`` 8 s without ``stall_progress`` 0.3 m of progress along
      the guide is a stall; ``recoveries`` ("wait", "backup", "spin",
      "reroute") are then tried in turn: wait ``recovery_wait`` 3 s; back up
      ``backup_distance`` 0.4 m at ``backup_speed`` 0.15 m/s when the space
      behind is clear; turn to the most open direction and drive up to 0.5 m
      there; take another roadmap route with the blockage
      (``reroute_radius`` 1 m around the point ahead) kept out; when all
      fail, blocked-site replanning takes over.
    Social behaviour and keep-outs:
      ``personal_space`` 0.5 m (a person closer than this to the robot's edge
      is an intrusion, counted in the metrics); ``social_distance`` 1.0 m and
      ``social_speed`` 0.5 m/s (the robot drives at most this fast while a
      person is within that distance); ``keepout_margin`` 0.05 m (the robot's
      centre keeps this much farther out than the keep-out regions and the
      discs of avoided sites).
    Run:
      ``seed`` 1 (people, robots, the solver when replanning);
      ``max_time`` None = 3 x the plan's cost / max_speed + 120 s;
      ``record_every`` 1 (log every step).
    """

    robot_radius: float | None = None
    max_speed: float = 0.8
    max_angular_speed: float = 1.5
    max_accel: float = 1.0
    max_decel: float = 2.5
    max_angular_accel: float = 4.0
    dt: float = 0.1
    sensor_range: float = 5.0
    cone_angle: float = math.radians(180.0)
    num_rays: int = 37
    clearance_threshold: float = 1.5
    safety_margin: float = 0.05
    stop_distance: float = 0.15
    slow_distance: float = 0.8
    heading_gain: float = 2.5
    heading_commitment: float = 0.75
    site_tolerance: float = 0.25
    dwell_time: float = 0.0
    lookahead: float = 15.0
    predict_time: float = 0.5
    replan: bool = True
    block_timeout: float = 15.0
    block_radius: float = 3.0
    unavailable: dict[str, float] = field(default_factory=dict)
    people: int = 0
    robots: int = 0
    person_radius: float = 0.25
    person_speed: tuple[float, float] = (0.6, 1.3)
    person_pause: float = 4.0
    person_patience: float = 3.0
    person_give_up: float = 8.0
    people_react: bool = False
    react_distance: float = 1.2
    react_wait: float = 3.0
    other_robot_radius: float = 0.3
    other_robot_speed: float = 0.5
    robots_react: bool = True
    routes: list[Route] = field(default_factory=list)
    min_start_distance: float = 2.0
    destination_clearance: float = 0.5
    people_model: str = "social-force"
    inattentive: float = 0.0
    sf_tau: float = 0.5
    sf_strength: float = 4.5
    sf_robot_strength: float = 10.0
    sf_lambda: float = 2.0
    sf_gamma: float = 0.35
    sf_n: float = 2.0
    sf_n_prime: float = 3.0
    sf_wall_strength: float = 10.0
    sf_wall_range: float = 0.2
    sf_max_speed: float = 1.3
    stall_time: float = 8.0
    stall_progress: float = 0.3
    recoveries: tuple[str, ...] = RECOVERIES
    recovery_wait: float = 3.0
    backup_distance: float = 0.4
    backup_speed: float = 0.15
    reroute_radius: float = 1.0
    personal_space: float = 0.5
    social_distance: float = 1.0
    social_speed: float = 0.5
    keepout_margin: float = 0.05
    seed: int = 1
    max_time: float | None = None
    record_every: int = 1

    def __post_init__(self) -> None:
        if self.robot_radius is not None:
            check_number("robot_radius", self.robot_radius, positive=True)
        for name in (
            "max_speed",
            "max_angular_speed",
            "max_accel",
            "max_decel",
            "max_angular_accel",
            "dt",
            "sensor_range",
            "clearance_threshold",
            "slow_distance",
            "heading_gain",
            "site_tolerance",
            "lookahead",
            "block_timeout",
            "block_radius",
            "person_radius",
            "other_robot_radius",
            "other_robot_speed",
            "react_distance",
            "react_wait",
            "person_give_up",
        ):
            check_number(name, getattr(self, name), positive=True)
        for name in (
            "safety_margin",
            "stop_distance",
            "dwell_time",
            "person_pause",
            "person_patience",
            "min_start_distance",
            "predict_time",
            "destination_clearance",
            "heading_commitment",
        ):
            check_number(name, getattr(self, name), minimum=0.0)
        check_number("heading_commitment", self.heading_commitment, maximum=1.0)
        check_number("dt", self.dt, maximum=1.0)
        check_number("cone_angle", self.cone_angle, positive=True, maximum=2 * math.pi)
        for name in ("replan", "people_react", "robots_react"):
            v = getattr(self, name)
            if not isinstance(v, bool | np.bool_):
                raise InputError.of(name, f"expected true or false (got {v!r})")
            setattr(self, name, bool(v))
        for name in (
            "sf_tau",
            "sf_lambda",
            "sf_gamma",
            "sf_n",
            "sf_n_prime",
            "sf_wall_range",
            "stall_time",
            "recovery_wait",
            "backup_speed",
            "reroute_radius",
            "social_distance",
            "social_speed",
        ):
            check_number(name, getattr(self, name), positive=True)
        for name in (
            "sf_strength",
            "sf_robot_strength",
            "sf_wall_strength",
            "stall_progress",
            "backup_distance",
            "personal_space",
            "keepout_margin",
        ):
            check_number(name, getattr(self, name), minimum=0.0)
        check_number("sf_max_speed", self.sf_max_speed, minimum=1.0, maximum=10.0)
        check_number("inattentive", self.inattentive, minimum=0.0, maximum=1.0)
        if self.people_model not in PEOPLE_MODELS:
            raise InputError.of(
                "people_model",
                f"expected one of {', '.join(PEOPLE_MODELS)} (got {self.people_model!r})",
            )
        if not isinstance(self.recoveries, list | tuple) or not all(
            isinstance(r, str) for r in self.recoveries
        ):
            raise InputError.of("recoveries", f"expected a list of {', '.join(RECOVERIES)}")
        self.recoveries = tuple(self.recoveries)
        for r in self.recoveries:
            if r not in RECOVERIES:
                raise InputError.of(
                    "recoveries", f"unknown recovery {r!r} (known: {', '.join(RECOVERIES)})"
                )
        check_number("dwell_time", self.dwell_time, maximum=LIMITS["dwell_time"])
        for name in ("num_rays", "people", "robots", "record_every", "seed"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int):
                raise InputError.of(name, f"expected an integer (got {v!r})")
        if self.num_rays < 3:
            raise InputError.of("num_rays", f"must be >= 3 (got {self.num_rays})")
        for name in ("people", "robots", "seed"):
            if getattr(self, name) < 0:
                raise InputError.of(name, f"must be >= 0 (got {getattr(self, name)})")
        for name in ("num_rays", "people", "robots"):
            if getattr(self, name) > LIMITS[name]:
                raise InputError.of(name, f"must be <= {LIMITS[name]} (got {getattr(self, name)})")
        if self.seed >= 2**64:
            raise InputError.of("seed", f"must be < 2^64 (got {self.seed})")
        if self.record_every < 1:
            raise InputError.of("record_every", f"must be >= 1 (got {self.record_every})")
        if self.stop_distance >= self.slow_distance:
            raise InputError.of(
                "slow_distance",
                f"must be greater than stop_distance ({self.slow_distance:g} <= "
                f"{self.stop_distance:g})",
            )
        try:
            lo, hi = (float(v) for v in self.person_speed)
        except (TypeError, ValueError):
            raise InputError.of("person_speed", "expected (min, max) in m/s") from None
        check_number("person_speed", lo, positive=True)
        check_number("person_speed", hi, positive=True)
        if lo > hi:
            raise InputError.of("person_speed", f"min {lo:g} > max {hi:g}")
        self.person_speed = (lo, hi)
        # The wall monitor brakes a copy of the robot to a standstill every
        # step: that takes top speed / (max_decel dt) steps, bounded here.
        stop = max(self.max_speed, self.backup_speed) / (self.max_decel * self.dt)
        if stop > LIMITS["stop_steps"]:
            raise InputError.of(
                "max_decel",
                f"braking from {max(self.max_speed, self.backup_speed):g} m/s at "
                f"{self.max_decel:g} m/s^2 takes {stop:.3g} steps of {self.dt:g} s "
                f"(at most {LIMITS['stop_steps']:,}): brake harder, drive slower or "
                "take longer steps",
            )
        if self.max_time is not None:
            check_number("max_time", self.max_time, positive=True, maximum=LIMITS["max_time"])
            if self.max_time / self.dt > LIMITS["steps"]:
                raise InputError.of(
                    "max_time",
                    f"{self.max_time:g} s at a time step of {self.dt:g} s is "
                    f"{self.max_time / self.dt:.3g} steps (at most {LIMITS['steps']:,})",
                )
        if not isinstance(self.unavailable, dict):
            raise InputError.of("unavailable", "expected {site: time}")
        for site, t in self.unavailable.items():
            if not isinstance(site, str):
                raise InputError.of("unavailable", f"expected site names (got {site!r})")
            check_number(f"unavailable[{site}]", t, minimum=0.0)
        if not isinstance(self.routes, list | tuple):
            raise InputError.of("routes", f"expected a list of routes (got {self.routes!r})")
        if len(self.routes) > LIMITS["routes"]:
            raise InputError.of(
                "routes", f"at most {LIMITS['routes']} routes (got {len(self.routes)})"
            )
        routes: list[Route] = []
        for k, given in enumerate(self.routes):
            if isinstance(given, Route):
                routes.append(given)
            elif isinstance(given, dict):
                try:
                    routes.append(Route(**given))
                except TypeError as e:
                    raise InputError.of(f"routes[{k}]", str(e)) from None
            else:
                raise InputError.of(
                    f"routes[{k}]", f"expected a table of route settings (got {given!r})"
                )
        self.routes = routes

    def check_sites(self, names: Any) -> None:
        """Every site named in the settings (``unavailable``) exists."""
        known = set(names)
        for site in self.unavailable:
            if site not in known:
                raise InputError.of(
                    f"unavailable[{site}]",
                    f"unknown site {site!r} (the scenario's sites: {', '.join(sorted(known))})",
                )

    @classmethod
    def from_toml(cls, path: str | os.PathLike[str], **overrides: Any) -> SimConfig:
        """Reads the fields from a settings file: a ``missionplan.toml``
        (its ``[simulation]`` and ``[robot]`` sections, see
        docs/configuration.md) or the older file of simulation settings at
        the top level; ``overrides`` win. Angles in the file are in degrees
        for ``cone_angle``."""
        from ..config import Config

        return Config.load(path).sim_config(overrides)
