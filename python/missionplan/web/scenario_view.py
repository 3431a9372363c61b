"""What the page shows of a scenario's text: the parser's errors (located, and
placed in the mission editor when they are in the mission), its warnings,
the map, the sites and the start with the same position checks as
``missionplan plan`` (:func:`missionplan.planning.point_problem`), and the
mission's tasks as the core compiled them."""

from __future__ import annotations

import io
import math
import os
import re
import threading
from collections import OrderedDict
from typing import Any

from ..config import Config, load_config
from ..errors import InputError
from ..maps import FREE, OCCUPIED, OccupancyMap, load_map
from ..mission import Formula, compile_mission, fold_formula
from ..planning import RoadmapCache, ScenarioPlanner, build_workspace, point_problem
from ..scenario import Scenario, ScenarioError, parse_scenario
from . import edit
from .files import relative, resolve

__all__ = ["check_text", "load_scenario_text", "map_png", "reach"]

_lock = threading.Lock()
_ws_lock = threading.Lock()
_maps: OrderedDict[tuple[str, float], OccupancyMap] = OrderedDict()
_workspaces: OrderedDict[tuple, Any] = OrderedDict()
_CACHED = 4


def _remember(cache: OrderedDict, key: Any, make) -> Any:
    with _lock:
        if key in cache:
            cache.move_to_end(key)
            return cache[key]
    value = make()
    with _lock:
        cache[key] = value
        while len(cache) > _CACHED:
            cache.popitem(last=False)
    return value


def cached_map(full: str) -> OccupancyMap:
    return _remember(_maps, (full, os.path.getmtime(full)), lambda: load_map(full))


def load_scenario_text(text: str, name: str, root: str) -> Scenario:
    """Parses ``text`` as the scenario file ``name`` (relative to ``root``,
    which map paths are relative to as well: the scenario's folder), with
    the settings file beside it (``missionplan.toml``: ``[robot] radius``
    and ``[planner]``) laid over it, as ``missionplan plan`` does."""
    if not isinstance(text, str):
        raise InputError.of("text", "expected the scenario's text")
    base = os.path.dirname(resolve(root, name, "path"))
    _check_map_paths(text, name, base, root)
    sc = parse_scenario(text, name, base_dir=base)
    return settings_for(name, root).apply_to_scenario(sc)


# The settings file of each served folder: serve's --config FILE (for every
# scenario in it) or --no-config; by default missionplan.toml beside the
# scenario, as missionplan plan reads it (set by create_app).
_CONFIG_CHOICE: dict[str, tuple[str | None, bool]] = {}


def use_config(root: str, path: str | None = None, discover: bool = True) -> None:
    """The settings file the folder ``root`` uses: ``path`` for every
    scenario (``--config``), else the one beside each scenario unless
    ``discover`` is False (``--no-config``)."""
    _CONFIG_CHOICE[os.path.realpath(root)] = (path, discover)


def settings_for(name: str, root: str) -> Config:
    """The settings file ``missionplan plan`` would read for the scenario
    file ``name`` (with serve's ``--config`` / ``--no-config``):
    ``missionplan.toml`` beside it, or none."""
    path, discover = _CONFIG_CHOICE.get(os.path.realpath(root), (None, True))
    return load_config(path, resolve(root, name, "path"), discover=discover)


def settings_view(config: Config, root: str) -> dict[str, Any] | None:
    """What the page shows of the settings file and prefills from it."""
    if not config.path:
        return None
    sim = config.simulation
    return {
        "path": relative(root, config.path),
        "solver": {
            k: config.solver[k]
            for k in ("solver", "seed", "time_limit", "generations")
            if k in config.solver
        },
        "people": sim.get("people"),
        "sim_seed": sim.get("seed"),
        "robot_radius": config.robot.get("radius"),
        "planner": sorted(config.planner),
    }


_MAP_LINE_RE = re.compile(r"(?i)(map|keepout)\s*:?\s*(?!name\b)(\S.*)")


def _check_map_paths(text: str, name: str, base: str, root: str) -> None:
    """The ``map:`` and ``keepout:`` files must be inside the served folder
    (the page reads nothing else): a ScenarioError at the line otherwise,
    before the parser opens them."""
    from ..scenario.lexer import split_lines

    for ln in split_lines(text, name):
        m = _MAP_LINE_RE.fullmatch(ln.text)
        if not m or ln.text.lower().startswith("map name"):
            continue
        value = m.group(2).strip()
        full = os.path.realpath(os.path.join(base, value))
        real_root = os.path.realpath(root)
        if os.path.commonpath([real_root, full]) != real_root:
            raise ScenarioError.at(
                ln.location(ln.indent + 1 + m.start(2)),
                f"{value} is outside the served folder ({real_root}): the page reads maps only "
                "from there (serve a folder that holds both)",
                m.group(1).lower(),
            )


def _workspace(sc: Scenario):
    key = (
        sc.map_path,
        os.path.getmtime(sc.map_path) if sc.map_path else 0,
        sc.keepout_path,
        os.path.getmtime(sc.keepout_path) if sc.keepout_path else 0,
        tuple(sc.bounds),
        sc.robot_radius,
        tuple((b.xmin, b.ymin, b.xmax, b.ymax) for b in sc.boxes),
        tuple(p.points for p in sc.polygons),
    )
    return _remember(_workspaces, key, lambda: build_workspace(sc))


def _error(e: InputError, block: edit.MissionBlock | None, name: str) -> dict[str, Any]:
    line, column = getattr(e, "line", None), getattr(e, "column", None)
    d: dict[str, Any] = {
        "message": str(e),
        "reason": e.reason,
        "field": e.field,
        "line": line,
        "column": column,
    }
    if block is not None and line is not None and e.path == name and e.field == "mission":
        pos = block.editor_position(line, column or 1)
        if pos is not None:
            d["editor"] = {"line": pos[0], "ch": pos[1]}
    return d


_LOCATED_RE = re.compile(r"(?s)(.*?):(\d+):(\d+): (.*)")


def _warning(text: str, block: edit.MissionBlock | None, name: str) -> dict[str, Any]:
    """A located warning (``FILE:LINE:COLUMN: reason``), placed in the
    editor when it is in the mission."""
    d: dict[str, Any] = {"message": text, "reason": text}
    m = _LOCATED_RE.fullmatch(text)
    if m and m.group(1) == name:
        line, column = int(m.group(2)), int(m.group(3))
        d.update(reason=m.group(4), line=line, column=column)
        pos = block.editor_position(line, column) if block is not None else None
        if pos is not None:
            d["editor"] = {"line": pos[0], "ch": pos[1]}
    return d


def _map_info(root: str, full: str | None, kind: str) -> dict[str, Any] | None:
    if not full:
        return None
    m = cached_map(full)
    rel = relative(root, full)
    return {"path": rel, "kind": kind, "bounds": list(m.bounds), "resolution": m.resolution}


def _lenient_map(text: str, name: str, root: str) -> dict[str, Any] | None:
    """The map named on a ``map:`` line, for drawing while the file has
    errors (None when it cannot be read)."""
    m = re.search(r"(?im)^\s*map\s*:\s*([^#\r\n]+?)\s*(?:#.*)?$", text)
    if not m:
        return None
    try:
        base = os.path.dirname(resolve(root, name, "path"))
        full = os.path.realpath(os.path.join(base, m.group(1)))
        resolve(root, relative(root, full))
        if not os.path.isfile(full):
            return None
        return _map_info(root, full, "map")
    except (InputError, OSError, ValueError):
        return None


def render_tasks(sc: Scenario) -> list[dict[str, Any]]:
    """The core's tasks: its text of each, the same in words (read off the
    core's compiled program), the sites it names, and whether it is done
    with nothing visited."""
    mission = compile_mission(sc.mission, sc.site_names, sc.avoid)
    return [
        {
            "index": t.index + 1,
            "text": t.text,
            "words": in_words(t.formula) or t.text,
            "atoms": list(t.atoms),
            "done_at_once": bool(t.true_on_empty),
        }
        for t in mission.tasks
    ]


_Words = tuple[str, int] | None  # text, binding (1 or, 2 and, 3 not/atleast, 4 site)


def in_words(formula: Formula) -> str | None:
    """A task's compiled formula (sites, ``!``, ``&``, ``|``,
    ``atleast(k, ...)``) in words: ``at least 2 of A1, A2, A3 and (R1 or R2)
    and not L``; None for a formula with anything else (a constant)."""

    def wrap(item: tuple[str, int], need: int) -> str:
        return item[0] if item[1] >= need else f"({item[0]})"

    def combine(node: Formula, kids: list[_Words]) -> _Words:
        ok = [k for k in kids if k is not None]
        if len(ok) < len(kids):
            return None
        if node.kind == "atom" and node.site is not None:
            return (node.site, 4)
        if node.kind == "not":
            return (f"not {wrap(ok[0], 3)}", 3)
        if node.kind in ("and", "or"):
            need, word = (2, " and ") if node.kind == "and" else (1, " or ")
            return (word.join(wrap(k, need) for k in ok), need)
        if node.kind == "atleast":
            return (f"at least {node.k} of {', '.join(wrap(k, 3) for k in ok)}", 3)
        return None

    words = fold_formula(formula, combine)
    return None if words is None else words[0]


def check_text(text: str, name: str, root: str) -> dict[str, Any]:
    """Everything the page draws and lists for the scenario text."""
    block = edit.mission_block(text)
    out: dict[str, Any] = {
        "text": text,
        "path": name,
        "preview": edit.preview(text),
        "mission": None
        if block is None
        else {"lines": block.lines, "head_line": block.head_line, "first_line": block.first_line},
        "errors": [],
        "warnings": [],
        "settings": None,
        "scenario": None,
        "points": {},
        "map": None,
        "keepout": None,
    }
    try:
        out["settings"] = settings_view(settings_for(name, root), root)
        sc = load_scenario_text(text, name, root)
    except InputError as e:  # the scenario's errors, or the settings file's
        errors = getattr(e, "errors", [e])
        out["errors"] = [_error(x, block, name) for x in errors]
        more = getattr(e, "more", 0)
        if more:
            out["errors"].append({"message": f"... and {more} more errors (fix these first)"})
        out["map"] = _lenient_map(text, name, root)
        return out
    out["warnings"] = [_warning(w, block, name) for w in sc.warnings]
    out["map"] = _map_info(root, sc.map_path, "map")
    out["keepout"] = _map_info(root, sc.keepout_path, "keepout")
    try:
        ws = _workspace(sc)
    except ScenarioError as e:
        out["errors"] = [_error(e, block, name)]
        return out
    with _ws_lock:  # one shared workspace: its queries are not made from two threads at once
        points = {"start": point_problem(sc, ws, "the start", "start", sc.start)}
        for s in sc.sites:
            field = f"site {s.name}"
            points[field] = point_problem(sc, ws, field, field, s.point)
    out["points"] = {k: v for k, v in points.items() if v}
    out["scenario"] = describe(sc)
    out["scenario"]["tasks"] = render_tasks(sc)
    return out


def _deg(h: float | None) -> float | None:
    return None if h is None else math.degrees(h)


def describe(sc: Scenario) -> dict[str, Any]:
    """The scenario as JSON for the page (headings in degrees)."""
    return {
        "name": sc.name,
        "bounds": list(sc.bounds),
        "robot_radius": sc.robot_radius,
        "start": {"x": sc.start[0], "y": sc.start[1], "heading": _deg(sc.start_heading)},
        "sites": [
            {
                "name": s.name,
                "x": s.x,
                "y": s.y,
                "heading": _deg(s.heading),
                "avoided": s.name in sc.avoid,
                "dwell": s.dwell,
                "action": s.action,
                "line": s.location.line if s.location else None,
            }
            for s in sc.sites
        ],
        "avoid": list(sc.avoid),
        "keepout_radius": sc.keepout_radius,
        "boxes": [[b.xmin, b.ymin, b.xmax, b.ymax] for b in sc.boxes],
        "polygons": [[list(p) for p in poly.points] for poly in sc.polygons],
        "mission": sc.mission,
    }


def rename_site(text: str, name: str, root: str, old: str, new: str, x, y, heading) -> str:
    """Renames site ``old`` (and moves it, as :func:`edit.set_site`), and
    renames it in the mission too when the result compiles to the same
    tasks with the new name (checked with the core's compiled programs);
    otherwise the mission is left as it was and its error shows."""
    renamed = edit.set_site(text, old, x, y, heading, new)
    try:
        before = load_scenario_text(text, name, root)
    except (ScenarioError, InputError):
        return renamed
    candidate = edit.rename_in_mission(renamed, old, new)
    try:
        after = load_scenario_text(candidate, name, root)
    except (ScenarioError, InputError):
        return renamed

    def programs(sc: Scenario, swap: bool) -> list[str]:
        # The core's trees as text (fully parenthesised, so equal texts are
        # equal programs), with the old site's atoms renamed.
        atom = re.compile(rf"<>{re.escape(old)}(?![A-Za-z0-9_])")
        tasks = compile_mission(sc.mission, sc.site_names, sc.avoid).tasks
        return [atom.sub(f"<>{new}", t.formula.text) if swap else t.formula.text for t in tasks]

    if programs(before, True) == programs(after, False) and [
        new if a == old else a for a in before.avoid
    ] == list(after.avoid):
        return candidate
    return renamed


def reach(text: str, name: str, root: str) -> dict[str, Any]:
    """Whether every site is reachable from the start, decided as ``plan``
    decides it (the roadmap, then the grid search for a site it misses);
    the error's words are plan's. The roadmap is not stored in the disk
    cache (points being dragged would fill it)."""
    sc = load_scenario_text(text, name, root)
    planner = ScenarioPlanner(sc, cache=RoadmapCache(enabled=False))
    try:
        _ = planner.costs
    except ScenarioError as e:
        return {"reachable": False, "field": e.field, "message": str(e), "reason": e.reason}
    return {"reachable": True}


def map_png(full: str, kind: str) -> bytes:
    """The occupancy grid as a PNG (free white, occupied black, unknown
    grey; a keepout mask's marked cells red and the rest transparent), image
    row 0 at the top as in the map file."""
    import numpy as np
    from PIL import Image

    m = cached_map(full)
    cells = m.cells[::-1]

    if kind == "keepout":
        rgba = np.zeros((*cells.shape, 4), dtype=np.uint8)
        rgba[cells == OCCUPIED] = (220, 40, 40, 110)
        img = Image.fromarray(rgba, "RGBA")
    else:
        grey = np.full(cells.shape, 205, dtype=np.uint8)
        grey[cells == FREE] = 254
        grey[cells == OCCUPIED] = 30
        img = Image.fromarray(grey, "L")
    buf = io.BytesIO()
    img.save(buf, "PNG")
    return buf.getvalue()
