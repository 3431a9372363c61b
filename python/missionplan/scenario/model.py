"""What a scenario file says, as plain values: :class:`Scenario`."""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field

from ..maps import OccupancyMap
from .errors import Location

__all__ = ["DEFAULT_FRAME", "Box", "PlannerSettings", "Polygon", "Scenario", "Site", "TaskLine"]

DEFAULT_KEEPOUT_RADIUS = 1.0
DEFAULT_FRAME = "map"


@dataclass(frozen=True)
class Site:
    """A named point; ``heading`` in radians (None when not given: the robot
    then faces the direction it arrives from). ``dwell`` is the time to
    stay there (seconds) and ``action`` the work done there (a free-form
    name such as ``photograph``, or None); both travel with every visit into
    the exports."""

    name: str
    x: float
    y: float
    heading: float | None = None
    location: Location | None = field(default=None, compare=False, repr=False)
    dwell: float = 0.0
    action: str | None = None

    @property
    def point(self) -> tuple[float, float]:
        return (self.x, self.y)


@dataclass(frozen=True)
class Box:
    """An axis-aligned rectangular obstacle."""

    xmin: float
    ymin: float
    xmax: float
    ymax: float
    location: Location | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Polygon:
    """A simple polygon obstacle, vertices in order."""

    points: tuple[tuple[float, float], ...]
    location: Location | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class TaskLine:
    """One piece of the mission text and where it came from: ``text`` starts
    at ``offset`` (0-based, characters) in :attr:`Scenario.mission` and at
    ``location`` in the file."""

    text: str
    offset: int
    location: Location


@dataclass
class PlannerSettings:
    """The ``[planner]`` section: the roadmap and how sites attach to it.

    ``milestones`` sampled PRM milestones; ``neighbors`` the k of k-nearest
    connection; sampler weights for the uniform, bridge-test, Gaussian and
    obstacle-based samplers; ``seed`` the roadmap's seed; ``expansion`` the
    most milestones added to connect the sites; ``attach`` the roadmap
    vertices each site is joined to; ``shortcut`` whether leg paths are
    shortened (their length is the cost).
    """

    milestones: int = 1000
    neighbors: int = 10
    uniform: float = 0.5
    bridge: float = 0.3
    gaussian: float = 0.2
    obstacle: float = 0.0
    seed: int = 1
    expansion: int = 2000
    attach: int = 10
    shortcut: bool = True


@dataclass
class Scenario:
    """A parsed scenario file (see docs/scenarios.md).

    ``bounds`` is (xmin, ymin, xmax, ymax): the map's extent unless given.
    ``mission`` is the mission text as the core compiles it (task lines
    joined with ``" ; "``); ``task_lines`` map its columns back to the file.
    ``frame_id`` is the frame that coordinates are in (``frame:``, default
    ``map``); ``map_name`` the ``map name:`` entry (see :attr:`map_id`).
    """

    path: str | None
    robot_radius: float
    start: tuple[float, float]
    sites: list[Site]
    mission: str
    bounds: tuple[float, float, float, float]
    name: str | None = None
    map_path: str | None = None
    map: OccupancyMap | None = field(default=None, repr=False)
    keepout_path: str | None = None
    keepout: OccupancyMap | None = field(default=None, repr=False)
    boxes: list[Box] = field(default_factory=list)
    polygons: list[Polygon] = field(default_factory=list)
    avoid: list[str] = field(default_factory=list)
    keepout_radius: float = DEFAULT_KEEPOUT_RADIUS
    planner: PlannerSettings = field(default_factory=PlannerSettings)
    start_heading: float | None = None
    task_lines: list[TaskLine] = field(default_factory=list, repr=False)
    frame_id: str = DEFAULT_FRAME
    map_name: str | None = None
    warnings: list[str] = field(default_factory=list, repr=False)
    locations: dict[str, Location] = field(default_factory=dict, repr=False, compare=False)

    @property
    def site_names(self) -> list[str]:
        return [s.name for s in self.sites]

    def site(self, name: str) -> Site:
        for s in self.sites:
            if s.name == name:
                return s
        raise KeyError(name)

    @property
    def map_id(self) -> str | None:
        """The map's name, as exports give it (VDA 5050's ``mapId``): the
        ``map name:`` entry, else the map file's name without ``.yaml``;
        None for a scenario with inline obstacles only and no ``map name:``."""
        if self.map_name:
            return self.map_name
        if self.map_path:
            return os.path.splitext(os.path.basename(self.map_path))[0] or None
        return None

    @property
    def site_points(self) -> dict[str, tuple[float, float]]:
        return {s.name: s.point for s in self.sites}

    def mission_location(self, column: int) -> Location | None:
        """Where the mission text's 1-based ``column`` is in the file."""
        if not self.task_lines:
            return self.locations.get("mission")
        offset = column - 1
        best = self.task_lines[0]
        for piece in self.task_lines:
            if piece.offset <= offset:
                best = piece
        within = min(max(offset - best.offset, 0), len(best.text))
        return Location(best.location.path, best.location.line, best.location.column + within)

    def describe(self) -> str:
        """A one-paragraph summary, for logs."""
        where = f"map {self.map_path}" if self.map_path else "inline obstacles"
        w = self.bounds[2] - self.bounds[0]
        h = self.bounds[3] - self.bounds[1]
        heading = (
            "" if self.start_heading is None else f" heading {math.degrees(self.start_heading):g}"
        )
        return (
            f"{self.name or self.path or 'scenario'}: {where} ({w:g} m x {h:g} m), robot radius "
            f"{self.robot_radius:g} m, start {self.start[0]:g} {self.start[1]:g}{heading}, "
            f"{len(self.sites)} sites, mission {self.mission!r}"
            + (f", avoid {', '.join(self.avoid)}" if self.avoid else "")
        )
