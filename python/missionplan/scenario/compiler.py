"""The scenario language's compiler: a :class:`~.parser.ScenarioTree` to
the :class:`Scenario` it describes.

Here are the checks across lines: the entries that must be given, the
avoided sites against the sites, the mission (compiled by the core; there is
no second formula parser here, and its errors' columns are mapped back to
the file's lines and columns), and the map files, which are loaded.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable

from ..errors import InputError
from ..maps import MapError, OccupancyMap, load_map
from .errors import ErrorLog, ScenarioError, ScenarioErrors
from .model import DEFAULT_FRAME, DEFAULT_KEEPOUT_RADIUS, Scenario
from .parser import ScenarioTree

__all__ = ["compile_checked", "compile_scenario"]

_COLUMN_RE = re.compile(r"\bcolumn (\d+)")
# The entries a scenario must give (besides a map or bounds, and sites).
_REQUIRED = (
    ("robot radius", "'robot radius: R' (metres)"),
    ("start", "'start: X Y' (where the robot starts)"),
    ("mission", "'mission:' and the tasks"),
)
# A mission's warnings (located) and the sites it avoids; see compile_checked.
_CheckedMission = tuple[list[str], list[str]]


def compile_scenario(tree: ScenarioTree, base_dir: str, errors: ErrorLog) -> Scenario | None:
    """The scenario of a file's statements, with its maps loaded (their
    paths relative to ``base_dir``); None when it cannot be built. Every
    error found is recorded in ``errors`` (after those of the parser)."""
    try:
        return _compile(tree, base_dir, errors)
    except ScenarioError as e:
        errors.record(e)
    except _Incomplete:
        pass
    return None


class _Incomplete(Exception):
    """The scenario cannot be built; the reasons are in the error log."""


def _compile(tree: ScenarioTree, base_dir: str, errors: ErrorLog) -> Scenario:
    """The checks across lines. Every error it can find is recorded; it
    raises (after recording) when the scenario cannot be built."""
    missing = _check_required(tree, errors)
    _check_avoided_sites(tree, errors)
    mission = _check_mission(tree, errors)
    if errors.errors or missing or mission is None:
        raise _Incomplete  # the errors are recorded
    return _build(tree, base_dir, mission)


def _check_required(tree: ScenarioTree, errors: ErrorLog) -> bool:
    """Records what is missing; returns whether a required value is (also
    one whose line had an error, which the parser has recorded)."""
    where = tree.path or "<scenario>"
    missing = False
    for entry, what in _REQUIRED:
        if entry not in tree.values:
            missing = True
            if entry not in tree.seen:  # else its line's error is reported
                errors.record(ScenarioError.at(where, f"missing {what}", entry))
    if "map" not in tree.values and "bounds" not in tree.values:
        missing = True
        if "map" not in tree.seen and "bounds" not in tree.seen:
            errors.record(
                ScenarioError.at(
                    where, "missing 'map: FILE.yaml' or 'bounds: XMIN YMIN XMAX YMAX'", "map"
                )
            )
    if not tree.sites and not tree.bad_site:
        errors.record(ScenarioError.at(where, "no sites: add lines 'site NAME: X Y'", "site"))
    return missing


def _check_avoided_sites(tree: ScenarioTree, errors: ErrorLog) -> None:
    for name, loc in tree.avoid:
        if name not in tree.site_lines and not tree.bad_site:
            errors.record(
                ScenarioError.at(
                    loc,
                    f"unknown site '{name}' in avoid{_suggest(name, tree.site_lines)}",
                    "avoid",
                )
            )


def _check_mission(tree: ScenarioTree, errors: ErrorLog) -> _CheckedMission | None:
    """The mission compiled against the sites (see :func:`compile_checked`);
    None when it has errors (recorded) or cannot be checked (no mission, no
    sites, or a site line with an error)."""
    if not (tree.mission_text and tree.sites and not tree.bad_site):
        return None
    source = _MissionSource(
        tree.mission_text,
        [s.name for s in tree.sites],
        [n for n, _ in tree.avoid if n in tree.site_lines],
        tree.task_lines,
        {"mission": tree.values["mission"]},
    )
    try:
        return compile_checked(source)
    except ScenarioError as e:
        errors.record(e)
        return None


def _build(tree: ScenarioTree, base_dir: str, mission: _CheckedMission) -> Scenario:
    occ_map, map_path = _load(tree, base_dir, "map")
    keepout, keepout_path = _load(tree, base_dir, "keepout")
    if "bounds" in tree.values:
        bounds = tree.values["bounds"]
    else:
        assert occ_map is not None  # a map or bounds is given (checked before)
        bounds = occ_map.bounds
    xmin, ymin, xmax, ymax = (float(b) for b in bounds)

    values = tree.values
    (start, start_heading) = values["start"]
    warnings, avoid = mission
    scenario = Scenario(
        path=tree.path,
        robot_radius=values["robot radius"],
        start=start,
        start_heading=start_heading,
        sites=tree.sites,
        mission=tree.mission_text,
        bounds=(xmin, ymin, xmax, ymax),
        name=values["name"][0] if "name" in values else None,
        map_path=map_path,
        map=occ_map,
        keepout_path=keepout_path,
        keepout=keepout,
        boxes=tree.boxes,
        polygons=tree.polygons,
        avoid=avoid,
        keepout_radius=values.get("keepout radius", DEFAULT_KEEPOUT_RADIUS),
        planner=tree.planner,
        task_lines=tree.task_lines,
        locations=_locations(tree),
        frame_id=values["frame"][0] if "frame" in values else DEFAULT_FRAME,
        map_name=values["map name"][0] if "map name" in values else None,
    )
    scenario.warnings = warnings
    return scenario


def _locations(tree: ScenarioTree) -> dict:
    """Where each entry, site, avoided site and planner setting is given
    (:attr:`Scenario.locations`)."""
    locations = dict(tree.seen)
    locations["mission"] = tree.values["mission"]
    for name, loc in tree.site_lines.items():
        locations[f"site {name}"] = loc
    for name, loc in tree.avoid:
        locations[f"avoid {name}"] = loc
    for word, loc in tree.planner_seen.items():
        locations[f"[planner] {word}"] = loc
    return locations


def _load(tree: ScenarioTree, base_dir: str, entry: str) -> tuple[OccupancyMap | None, str | None]:
    """The map file an entry ('map' or 'keepout') names, and its path; (None,
    None) when the entry is not given."""
    if entry not in tree.values:
        return None, None
    value, loc = tree.values[entry]
    full = os.path.join(base_dir, value)
    if not os.path.exists(full):
        what = "map" if entry == "map" else "keepout mask"
        raise ScenarioError.at(loc, f"{what} file not found: {value} (looked for {full})", entry)
    if os.path.isdir(full):
        raise ScenarioError.at(loc, f"{value} is a directory, not a map YAML file", entry)
    try:
        return load_map(full), full
    except MapError as e:
        raise ScenarioError(
            f"{e} (the {entry} named at {loc})", entry, e.reason, e.path, e.line, e.column
        ) from None


def _suggest(name: str, names) -> str:
    """The mission compiler's "did you mean" (case, transpositions, edit distance)."""
    from .._core import closest_name

    guess = closest_name(name, list(names))
    return f"; did you mean '{guess}'?" if guess else ""


# -- the mission --------------------------------------------------------------


class _MissionSource:
    """What checking the mission needs of a scenario (also before the whole
    scenario can be built, so its errors are reported with the others)."""

    mission_location = Scenario.mission_location

    def __init__(self, mission, site_names, avoid, task_lines, locations) -> None:
        self.mission = mission
        self.site_names = site_names
        self.avoid = avoid
        self.task_lines = task_lines
        self.locations = locations


def compile_checked(scenario) -> _CheckedMission:
    """Compiles the scenario's mission with the core and returns its
    warnings (located) and the avoided sites (the ``avoid`` lines', then the
    mission's ``G !a``); raises ScenarioError at the mission's line and
    column for an error, or for a task that can never be true (at the
    avoided site it names, if any)."""
    from ..errors import MissionSyntaxError
    from ..mission import compile_mission

    try:
        mission = compile_mission(scenario.mission, scenario.site_names, scenario.avoid)
    except MissionSyntaxError as e:
        first = _located(scenario, e.reason, e.column)
        others = _errors_in_other_pieces(scenario, e.column)
        if others:
            raise ScenarioErrors([first, *others]) from None
        raise first from None
    except InputError as e:
        raise ScenarioError.at(scenario.locations.get("mission"), e.reason, "mission") from None
    avoid = list(mission.avoid)
    bad = mission.first_unsatisfiable_task
    if bad is not None:
        raise _never_done(scenario, mission, bad, avoid)
    return [str(_located(scenario, w, None)) for w in mission.warnings], avoid


def _never_done(scenario, mission, bad: int, avoid: list[str]) -> ScenarioError:
    """The error for task ``bad``, which can never be true: at the first
    avoided site it needs, else at the task."""
    task = mission.tasks[bad]
    needs = [a for a in task.atoms if a in avoid]
    why = (
        f"it needs the avoided site{'s' if len(needs) > 1 else ''} {', '.join(needs)}"
        if needs
        else "no choice of visits makes it true"
    )
    column = task.atom_columns[task.atoms.index(needs[0])] if needs else task.column
    loc = scenario.mission_location(column) if column else scenario.locations.get("mission")
    return ScenarioError.at(
        loc, f"task {bad + 1} ({task.text}) can never be done: {why}", "mission"
    )


def _errors_in_other_pieces(scenario, column: int | None) -> list[ScenarioError]:
    """The compiler stops at its first error; to report more, each of the
    mission's other pieces (a task, or tasks, complete on its lines) is
    compiled alone, and its syntax and name errors are kept."""
    from ..errors import MissionSyntaxError
    from ..mission import compile_mission

    text = scenario.mission
    starts = [
        p.offset
        for p in scenario.task_lines
        if p.offset == 0 or text[p.offset - 3 : p.offset] == " ; "
    ]
    if len(starts) < 2 or column is None:
        return []
    ends = [s - 3 for s in starts[1:]] + [len(text)]
    out = []
    for begin, end in zip(starts, ends):
        if begin <= column - 1 < end + 3:  # the first error's piece (or its ';')
            continue
        try:
            compile_mission(text[begin:end], scenario.site_names, scenario.avoid)
        except MissionSyntaxError as e:
            if "the mission has no task" in e.reason:
                continue  # a piece of only 'G !a' is fine in the whole mission
            reason = _COLUMN_RE.sub(_shift_columns(begin), e.reason)
            out.append(_located(scenario, reason, None))
        except InputError:
            continue
    return out


def _shift_columns(by: int) -> Callable[[re.Match[str]], str]:
    """A re.sub replacement: 'column N' of a piece of the mission becomes
    the column in the whole mission (the piece starts at ``by``)."""

    def shift(m: re.Match[str]) -> str:
        return f"column {int(m.group(1)) + by}"

    return shift


def _located(scenario: Scenario, reason: str, column: int | None) -> ScenarioError:
    m = re.match(r"column (\d+): ", reason)
    if m:
        column = int(m.group(1)) if column is None else column
        reason = reason[m.end() :]
    loc = scenario.mission_location(column) if column else scenario.locations.get("mission")

    def relocate(mm: re.Match) -> str:
        other = scenario.mission_location(int(mm.group(1)))
        if other is None:
            return mm.group(0)
        if loc is not None and other.line == loc.line:
            return f"column {other.column}"
        return f"line {other.line} column {other.column}"

    return ScenarioError.at(loc, _COLUMN_RE.sub(relocate, reason), "mission")
