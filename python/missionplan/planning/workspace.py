"""The scenario's world for the core: the FCL workspace (map, boxes,
polygons, keepout mask), and the checks that the start and every site are
where the robot can stand. Every error is a
:class:`~missionplan.scenario.ScenarioError` at the line at fault."""

from __future__ import annotations

from .. import _core
from ..errors import InputError
from ..maps import UNKNOWN
from ..scenario import Scenario, ScenarioError

__all__ = [
    "build_workspace",
    "check_points",
    "grid_cell",
    "point_problem",
    "relocate",
    "required_points",
]


def grid_cell(scenario: Scenario) -> float:
    """The grid of the exact reachability search: the map's own resolution,
    or a quarter of the robot's radius without a map."""
    if scenario.map is not None:
        return float(scenario.map.resolution)
    return float(scenario.robot_radius) / 4.0


def required_points(scenario: Scenario) -> list[tuple[float, float]]:
    x, y = scenario.start
    return [(float(x), float(y))] + [s.point for s in scenario.sites]


def build_workspace(scenario: Scenario) -> _core.Workspace:
    """The FCL world: bounds, robot disc, map cells (unknown as occupied),
    boxes, polygons and the keepout mask."""
    sc = scenario
    try:
        ws = _core.Workspace(sc.bounds, sc.robot_radius)
    except InputError as e:
        loc = sc.locations.get("robot radius" if "radius" in str(e) else "bounds")
        raise ScenarioError.at(loc or sc.path, e.reason, e.field) from None
    if sc.map is not None:
        m = sc.map
        try:
            ws.add_occupancy_grid(m.blocked, m.resolution, m.origin)
        except InputError as e:
            raise ScenarioError.at(sc.locations.get("map") or sc.path, e.reason, "map") from None
    for b in sc.boxes:
        try:
            ws.add_box(b.xmin, b.ymin, b.xmax, b.ymax)
        except InputError as e:
            raise ScenarioError.at(b.location, e.reason, "box") from None
    for p in sc.polygons:
        try:
            ws.add_polygon(list(p.points))
        except InputError as e:
            raise ScenarioError.at(p.location, f"bad polygon: {e.reason}", "polygon") from None
    if sc.keepout is not None:
        k = sc.keepout
        ws.add_keepout_grid(k.marked, k.resolution, k.origin)
    return ws


def check_points(scenario: Scenario, ws: _core.Workspace) -> None:
    """The start and every site must be where the robot can stand (and,
    unless avoided, outside keepout regions)."""
    sc = scenario
    entries = [("the start", "start", sc.start, sc.locations.get("start"))]
    entries += [(f"site {s.name}", f"site {s.name}", s.point, s.location) for s in sc.sites]
    for what, field_name, point, loc in entries:
        reason = point_problem(sc, ws, what, field_name, point)
        if reason:
            raise ScenarioError.at(loc, reason, field_name)


def point_problem(
    scenario: Scenario,
    ws: _core.Workspace,
    what: str,
    field_name: str,
    point: tuple[float, float],
) -> str | None:
    """Why the robot cannot stand at ``point`` (the start, or the site
    ``field_name`` = ``"site NAME"``): off the map, on an unknown cell,
    inside an obstacle, too close to one, or inside a keepout region; None
    when it can. ``what`` names it in the reason (``"site A"``). Shared by
    :func:`check_points` and the web page (missionplan.web)."""
    sc = scenario
    r = sc.robot_radius
    x, y = point
    where = f"{what} at ({x:g}, {y:g})"
    xmin, ymin, xmax, ymax = ws.bounds
    if not (xmin + r <= x <= xmax - r and ymin + r <= y <= ymax - r):
        return (
            f"{where} is off the map: the robot (radius {r:g} m) must fit in "
            f"x {xmin:g}..{xmax:g}, y {ymin:g}..{ymax:g}"
        )
    if not ws.is_valid(x, y):
        if sc.map is not None and sc.map.value_at(x, y) == UNKNOWN:
            return f"{where} is on an unknown cell of the map (unknown space is not traversable)"
        clearance = ws.clearance(x, y)
        if clearance <= 0:
            return f"{where} is inside an obstacle"
        return (
            f"{where} is too close to an obstacle: clearance {clearance:.2f} m < "
            f"robot radius {r:g} m"
        )
    avoided = field_name.startswith("site ") and field_name[5:] in sc.avoid
    if not avoided and ws.in_keepout(x, y):
        return f"{where} is inside a keepout region of the mask"
    return None


def relocate(sc: Scenario, e: InputError, names: list[str]) -> ScenarioError:
    """A geometry error naming a point ('start' or a site) -> at its line."""
    name = e.field
    if name == "start" and "start" not in sc.site_names:
        return ScenarioError.at(sc.locations.get("start") or sc.path, e.reason, "start")
    for s in sc.sites:
        if s.name == name or e.reason.startswith(f"{s.name} "):
            return ScenarioError.at(s.location, e.reason, f"site {s.name}")
    return ScenarioError.at(sc.path, e.reason if not e.field else f"{e.field}: {e.reason}", e.field)
