"""The scenario language's parser (the syntax is in docs/scenarios.md).

Every error is a :class:`ScenarioError` at ``FILE:LINE:COLUMN``. The mission
text is compiled by the core (there is no second formula parser here); its
errors' columns are mapped back to the file's lines and columns.
"""

from __future__ import annotations

import difflib
import math
import os
import re

from .. import _core
from ..errors import InputError
from ..maps import MapError, OccupancyMap, load_map
from .errors import Location, ScenarioError, ScenarioErrors
from .lexer import NAME_RE, Line, Token, split_lines, tokenize
from .model import (
    DEFAULT_FRAME,
    DEFAULT_KEEPOUT_RADIUS,
    Box,
    PlannerSettings,
    Polygon,
    Scenario,
    Site,
    TaskLine,
)

__all__ = ["MAX_ERRORS", "load_scenario", "parse_scenario"]

# A file is read to the end and every error found is reported, up to this many.
MAX_ERRORS = 20

ENTRIES = (
    "name",
    "map",
    "map name",
    "frame",
    "keepout",
    "bounds",
    "box",
    "polygon",
    "robot radius",
    "start",
    "site",
    "avoid",
    "keepout radius",
    "mission",
)
_ONCE = (
    "name",
    "map",
    "map name",
    "frame",
    "keepout",
    "bounds",
    "robot radius",
    "start",
    "keepout radius",
    "mission",
)
# What may follow a site's point, in any order, each once.
SITE_OPTIONS = ("heading", "dwell", "action")
# A ROS frame id: no spaces, no leading '/' (tf2 rejects it).
_FRAME_RE = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_./-]*")
PLANNER_ENTRIES = (
    "milestones",
    "neighbors",
    "sampler",
    "seed",
    "expansion",
    "attach",
    "shortcut",
)
_SAMPLERS = ("uniform", "bridge", "gaussian", "obstacle")
_YES = ("yes", "on", "true")
_NO = ("no", "off", "false")
# A mission line ending in one of these goes on to the next line.
_CONTINUES = (
    "&",
    "|",
    "&&",
    "||",
    "and",
    "or",
    "then",
    ";",
    ",",
    "!",
    "~",
    "not",
    "¬",
    "∧",
    "∨",
    "<>",
    "◇",
    "->",
    "=>",
    "<->",
    "<=>",
    "implies",
    "iff",
    "[]",
)
_COLUMN_RE = re.compile(r"\bcolumn (\d+)")
# The mission language has no ':', so a line "ENTRY ...:" is never a task.
_ENTRY_LINE_RE = re.compile(
    r"(?i)(name|map|frame|keepout|bounds|box|polygon|robot|start|site|avoid|mission)\b[^:]*:"
)


def load_scenario(path: str | os.PathLike[str]) -> Scenario:
    """Reads and checks a scenario file; the map path in it is relative to
    the file. Raises :class:`ScenarioError` (also for a file that cannot be
    read)."""
    name = os.fspath(path)
    if os.path.isdir(name):
        raise ScenarioError.at(name, "is a directory, not a scenario file")
    try:
        with open(name, encoding="utf-8") as f:
            text = f.read()
    except FileNotFoundError:
        raise ScenarioError.at(name, "scenario file not found") from None
    except UnicodeDecodeError as e:
        raise ScenarioError.at(name, f"not a UTF-8 text file (byte {e.start})") from None
    except OSError as e:
        raise ScenarioError.at(name, f"cannot read the file: {e.strerror or e}") from None
    if text.lstrip().startswith("{"):
        what = (
            "a problem file (missionplan.problem/1)"
            if "missionplan.problem/" in text[:4096]
            else "a JSON file"
        )
        raise ScenarioError.at(
            name,
            f"this is {what}, not a scenario: solve it with 'missionplan solve {name}' "
            "(plan reads scenario files: sites on a map and a mission, see docs/scenarios.md)",
        )
    return parse_scenario(text, name, base_dir=os.path.dirname(name))


def parse_scenario(
    text: str,
    path: str | None = None,
    *,
    base_dir: str | None = None,
) -> Scenario:
    """Parses scenario text and loads the maps it names. ``path`` names it in
    errors; map paths are relative to ``base_dir`` (default: the current
    directory)."""
    return _Parser(text, path, base_dir or "").parse()


class _Values:
    """Reads a line's value tokens left to right."""

    def __init__(self, line: Line, tokens: list[Token], end_column: int, entry: str) -> None:
        self.line = line
        self.tokens = tokens
        self.i = 0
        self.end_column = end_column
        self.entry = entry

    def peek(self) -> Token | None:
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def column(self) -> int:
        t = self.peek()
        return t.column if t else self.end_column

    def error(self, reason: str, column: int | None = None) -> ScenarioError:
        return self.line.error(self.column() if column is None else column, reason, self.entry)

    def found(self) -> str:
        t = self.peek()
        return f"'{t.text}'" if t else "the end of the line"

    def number(self, what: str) -> float:
        t = self.peek()
        if t is None or t.kind != "number":
            raise self.error(f"expected a number ({what}), found {self.found()}")
        self.i += 1
        value = float(t.text)
        if not math.isfinite(value):
            raise self.error(f"{what} is too large: {t.text}", t.column)
        return value

    def integer(self, what: str, minimum: int, maximum: int | None = None) -> int:
        t = self.peek()
        value = self.number(what)
        if not value.is_integer():
            raise self.error(f"expected a whole number ({what}), found '{t.text}'", t.column)
        if value < minimum:
            raise self.error(f"{what} must be at least {minimum}, found {t.text}", t.column)
        if maximum is not None and value > maximum:
            raise self.error(
                f"{what} must be at most {maximum} (docs/limits.md), found {t.text}", t.column
            )
        if value > 2**31 - 1:
            raise self.error(f"{what} is too large: {t.text}", t.column)
        return int(value)

    def positive(self, what: str, allow_zero: bool = False) -> float:
        t = self.peek()
        value = self.number(what)
        if value < 0 or (value == 0 and not allow_zero):
            bound = ">= 0" if allow_zero else "> 0"
            raise self.error(f"{what} must be {bound}, found {t.text}", t.column)
        return value

    def accept(self, kind: str) -> bool:
        t = self.peek()
        if t is not None and t.kind == kind:
            self.i += 1
            return True
        return False

    def accept_word(self, word: str) -> bool:
        t = self.peek()
        if t is not None and t.kind == "name" and t.text.lower() == word:
            self.i += 1
            return True
        return False

    def point(self, what: str) -> tuple[float, float]:
        """``X Y``, ``X, Y`` or ``(X, Y)``."""
        paren = self.accept("(")
        x = self.number(f"{what} x")
        self.accept(",")
        y = self.number(f"{what} y")
        if paren and not self.accept(")"):
            raise self.error(f"expected ')' to close the point, found {self.found()}")
        return (x, y)

    def heading(self) -> float | None:
        """An optional ``heading DEGREES``, in radians."""
        if not self.accept_word("heading"):
            return None
        return math.radians(self.number("heading in degrees"))

    def name(self, what: str) -> Token:
        t = self.peek()
        if t is None or t.kind != "name":
            raise self.error(f"expected {what}, found {self.found()}")
        self.i += 1
        return t

    def end(self) -> None:
        t = self.peek()
        if t is not None:
            raise self.error(f"unexpected '{t.text}' after the {self.entry} value")


class _Parser:
    def __init__(self, text: str, path: str | None, base_dir: str) -> None:
        self.path = path
        self.base_dir = base_dir
        self.lines = split_lines(text, path)
        self.seen: dict[str, Location] = {}
        self.sites: list[Site] = []
        self.site_lines: dict[str, Location] = {}
        self.boxes: list[Box] = []
        self.polygons: list[Polygon] = []
        self.avoid: list[tuple[str, Location]] = []
        self.values: dict[str, object] = {}
        self.planner = PlannerSettings()
        self.planner_seen: dict[str, Location] = {}
        self.task_lines: list[TaskLine] = []
        self.mission_text = ""
        self.errors: list[ScenarioError] = []
        self.more = 0  # errors found beyond MAX_ERRORS
        self.bad_site = False  # a site line had an error (so the mission is not checked)

    # -- the file ---------------------------------------------------------------

    def parse(self) -> Scenario:
        i = 0
        in_planner = False
        skipping = False  # the lines of a section whose header is wrong
        while i < len(self.lines):  # to the end: errors beyond the limit are counted
            line = self.lines[i]
            if skipping and not line.text.startswith("["):
                i += 1
                continue
            skipping = False
            try:
                if line.text.startswith("["):
                    skipping = True
                    in_planner = self._section(line)
                    skipping = False
                    i += 1
                    continue
                if in_planner:
                    self._planner_entry(line)
                    i += 1
                    continue
                entry, rest_col = self._entry(line)
                if entry == "mission":
                    i = self._mission(i, rest_col)
                    continue
                self._value(entry, line, rest_col)
            except ScenarioError as e:
                self._record(e)
                if self.lines[i].text.lower().startswith("site"):
                    self.bad_site = True
                i = self._skip_indented(i)
                continue
            i += 1
        scenario = None
        try:
            scenario = self._finish()
        except ScenarioError as e:
            self._record(e)
        except _Incomplete:
            pass
        if self.errors:
            self.errors.sort(key=lambda x: (x.line is not None, x.line or 0, x.column or 0))
            if len(self.errors) == 1 and not self.more:
                raise self.errors[0]
            raise ScenarioErrors(self.errors, self.more)
        assert scenario is not None
        return scenario

    def _full(self) -> bool:
        return len(self.errors) >= MAX_ERRORS

    def _record(self, e: ScenarioError) -> None:
        if isinstance(e, ScenarioErrors):
            for x in e.errors:
                self._record(x)
            self.more += e.more
            return
        if self._full():
            self.more += 1
        else:
            self.errors.append(e)

    def _skip_indented(self, i: int) -> int:
        """After an error on line i: the next line that is not indented under it."""
        head = self.lines[i]
        j = i + 1
        while j < len(self.lines) and self.lines[j].indent > head.indent:
            j += 1
        return j

    def _section(self, line: Line) -> bool:
        m = re.fullmatch(r"\[\s*([A-Za-z_]+)\s*\]", line.text)
        if not m:
            raise line.error(
                None, f"expected a section header such as [planner], found '{line.text}'"
            )
        if m.group(1).lower() != "planner":
            raise line.error(
                line.indent + 1 + m.start(1),
                f"unknown section [{m.group(1)}]; the only section is [planner]",
            )
        if "[planner]" in self.seen:
            first = self.seen["[planner]"]
            raise line.error(None, f"duplicate [planner] section (first at line {first.line})")
        self.seen["[planner]"] = line.location()
        return True

    def _entry(self, line: Line) -> tuple[str, int]:
        """The entry a line starts with, and the column where its value
        starts (after the optional ':')."""
        text = line.text
        col0 = line.indent + 1
        m = NAME_RE.match(text)
        if not m:
            raise line.error(None, f"expected an entry such as 'site NAME: X Y', found '{text}'")
        word = m.group(0).lower()
        end = m.end()
        second = NAME_RE.match(text[end:].lstrip())
        second_word = second.group(0).lower() if second else ""
        second_end = len(text) - len(text[end:].lstrip()) + (second.end() if second else 0)
        if word in ("robot", "keepout") and second_word == "radius":
            entry, end = f"{word} radius", second_end
        elif word == "map" and second_word == "name" and _word_ends(text, second_end):
            entry, end = "map name", second_end
        elif word == "robot":
            raise line.error(col0 + end, "expected 'robot radius: R'", "robot radius")
        elif word == "site":
            entry = "site"
        elif word in ENTRIES:
            entry = word
        else:
            guess = difflib.get_close_matches(word, ENTRIES, n=1, cutoff=0.6)
            hint = f"; did you mean '{guess[0]}'?" if guess else f" (entries: {', '.join(ENTRIES)})"
            raise line.error(col0, f"unknown entry '{m.group(0)}'{hint}")
        if entry in _ONCE:
            if entry in self.seen:
                first = self.seen[entry]
                raise line.error(
                    col0, f"duplicate '{entry}' (first given at line {first.line})", entry
                )
            self.seen[entry] = line.location()
        rest = end
        while rest < len(text) and text[rest].isspace():
            rest += 1
        if entry != "site" and rest < len(text) and text[rest] == ":":
            rest += 1
        return entry, col0 + rest

    def _value(self, entry: str, line: Line, col: int) -> None:
        rest = line.text[col - line.indent - 1 :]
        if entry in ("name", "map", "keepout", "map name", "frame"):
            value = rest.strip()
            if not value:
                raise line.error(col, f"expected {_WHAT[entry]} after '{entry}:'", entry)
            start = col + len(rest) - len(rest.lstrip())
            if entry == "frame" and not _FRAME_RE.fullmatch(value):
                raise line.error(
                    start,
                    f"frame must be one ROS frame id such as 'map' (letters, digits, '_', '.', "
                    f"'-', '/'; no spaces, not starting with '/'), found '{value}'",
                    entry,
                )
            self.values[entry] = (value, line.location(start))
            return
        v = _Values(line, tokenize(rest, col), line.indent + len(line.text) + 1, entry)
        first = v.column()
        if entry == "robot radius":
            self.values[entry] = v.positive("robot radius in metres")
        elif entry == "keepout radius":
            self.values[entry] = v.positive("keep-out radius in metres", allow_zero=True)
        elif entry == "start":
            self.values[entry] = (v.point("start"), v.heading())
        elif entry == "bounds":
            b = (v.number("xmin"), v.number("ymin"), v.number("xmax"), v.number("ymax"))
            if not (b[0] < b[2] and b[1] < b[3]):
                raise v.error(
                    "bounds must be XMIN YMIN XMAX YMAX with XMIN < XMAX and YMIN < YMAX", first
                )
            self.values[entry] = b
        elif entry == "box":
            b = (v.number("xmin"), v.number("ymin"), v.number("xmax"), v.number("ymax"))
            if not (b[0] < b[2] and b[1] < b[3]):
                raise v.error(
                    "a box is XMIN YMIN XMAX YMAX with XMIN < XMAX and YMIN < YMAX", first
                )
            self.boxes.append(Box(*b, location=line.location()))
        elif entry == "polygon":
            pts = [v.point("polygon vertex")]
            while v.accept(","):
                pts.append(v.point("polygon vertex"))
            if len(pts) < 3:
                raise v.error(
                    f"a polygon needs at least 3 points 'X Y, X Y, X Y', found {len(pts)}", first
                )
            self.polygons.append(Polygon(tuple(pts), location=line.location()))
        elif entry == "site":
            self._site(line, v)
            return
        elif entry == "avoid":
            self._avoid(v)
            return
        v.end()

    def _site(self, line: Line, v: _Values) -> None:
        t = v.peek()
        if t is None or t.kind != "name":
            raise v.error(
                "expected a site name (letters, digits and '_', not starting with a digit), "
                f"found {v.found()}"
            )
        v.i += 1
        if len(self.sites) >= _core.limits["sites"]:
            raise line.error(
                t.column,
                f"too many sites: a scenario may have at most {_core.limits['sites']} "
                "(docs/limits.md)",
                "site",
            )
        if t.text in self.site_lines:
            first = self.site_lines[t.text]
            raise line.error(
                t.column, f"duplicate site '{t.text}' (first defined at line {first.line})", "site"
            )
        v.entry = f"site {t.text}"
        v.accept(":")
        point = v.point(f"site {t.text}")
        options: dict[str, object] = {}
        while (opt := v.peek()) is not None:
            word = opt.text.lower() if opt.kind == "name" else ""
            if word not in SITE_OPTIONS:
                raise v.error(
                    f"unexpected '{opt.text}' after the point of site {t.text} (expected "
                    f"'heading DEG', 'dwell SECONDS' or 'action NAME')"
                )
            if word in options:
                raise v.error(f"duplicate '{word}' for site {t.text}")
            if word == "heading":
                options[word] = v.heading()
                continue
            v.i += 1
            v.accept(":")
            if word == "dwell":
                options[word] = v.positive("dwell in seconds", allow_zero=True)
            else:
                name = v.peek()
                if name is None or name.kind not in ("name", "word", "number"):
                    raise v.error(
                        f"expected an action name after 'action' (such as photograph), "
                        f"found {v.found()}"
                    )
                v.i += 1
                options[word] = name.text
        loc = line.location(t.column)
        self.site_lines[t.text] = loc
        heading, action = options.get("heading"), options.get("action")
        dwell = float(options.get("dwell", 0.0))
        self.sites.append(Site(t.text, point[0], point[1], heading, loc, dwell, action))

    def _avoid(self, v: _Values) -> None:
        first = True
        while v.peek() is not None or first:
            t = v.name("a site name to avoid")
            if t.text not in (n for n, _ in self.avoid):
                self.avoid.append((t.text, v.line.location(t.column)))
            first = False
            if not v.accept(",") and v.peek() is not None and v.peek().kind != "name":
                raise v.error(f"expected ',' or another site name, found {v.found()}")

    # -- the mission ------------------------------------------------------------

    def _mission(self, i: int, col: int) -> int:
        """Reads the mission from its line (text after 'mission:') and the
        lines indented under it; returns the index of the next line."""
        head = self.lines[i]
        self.values["mission"] = head.location()
        pieces: list[list[tuple[str, Location]]] = []
        current: list[tuple[str, Location]] = []
        first = head.text[col - head.indent - 1 :]
        body = [(first.strip(), head.location(col + len(first) - len(first.lstrip())))]
        j = i + 1
        while j < len(self.lines) and self.lines[j].indent > head.indent:
            line = self.lines[j]
            if line.text.startswith("[") or _ENTRY_LINE_RE.match(line.text):
                break  # an indented entry ('  avoid: L'): the mission has ended
            body.append((line.text, line.location()))
            j += 1
        for text, loc in body:
            if not text:
                continue
            current.append((text, loc))
            joined = " ".join(t for t, _ in current)
            if joined.count("(") > joined.count(")") or _ends_open(joined):
                continue
            pieces.append(current)
            current = []
        if current:
            pieces.append(current)
        if not pieces:
            raise head.error(
                col,
                "expected the mission after 'mission:' (on the same line or indented below it)",
                "mission",
            )
        text = ""
        for k, piece in enumerate(pieces):
            if k:
                text += " ; "
            for m, (chunk, loc) in enumerate(piece):
                if m:
                    text += " "
                self.task_lines.append(TaskLine(chunk, len(text), loc))
                text += chunk
        self.mission_text = text
        return j

    # -- [planner] --------------------------------------------------------------

    def _planner_entry(self, line: Line) -> None:
        m = NAME_RE.match(line.text)
        col0 = line.indent + 1
        word = m.group(0).lower() if m else ""
        if word == "k":
            word = "neighbors"
        if word not in PLANNER_ENTRIES:
            found = m.group(0) if m else line.text.split()[0]
            guess = difflib.get_close_matches(word, PLANNER_ENTRIES, n=1, cutoff=0.6)
            hint = (
                f"; did you mean '{guess[0]}'?"
                if guess
                else f" (planner settings: {', '.join(PLANNER_ENTRIES)})"
            )
            if word in ENTRIES or word in ("robot", "keepout"):
                hint = "; scenario entries go before the [planner] section"
            raise line.error(col0, f"unknown planner setting '{found}'{hint}")
        if word in self.planner_seen:
            first = self.planner_seen[word]
            raise line.error(col0, f"duplicate '{word}' (first given at line {first.line})", word)
        self.planner_seen[word] = line.location()
        rest = m.end()
        while rest < len(line.text) and line.text[rest].isspace():
            rest += 1
        if rest < len(line.text) and line.text[rest] == ":":
            rest += 1
        col = col0 + rest
        v = _Values(line, tokenize(line.text[rest:], col), line.indent + len(line.text) + 1, word)
        p = self.planner
        lim = _core.limits
        if word == "milestones":
            p.milestones = v.integer("milestones", 1, lim["milestones"])
        elif word == "neighbors":
            p.neighbors = v.integer("neighbors (k)", 1, lim["k_neighbors"])
        elif word == "seed":
            p.seed = v.integer("seed", 0)
        elif word == "expansion":
            p.expansion = v.integer("expansion milestones", 0, lim["milestones"])
        elif word == "attach":
            p.attach = v.integer("attach (k)", 1, lim["k_neighbors"])
        elif word == "shortcut":
            t = v.peek()
            value = t.text.lower() if t else ""
            if value not in _YES + _NO:
                raise v.error(f"expected yes or no, found {v.found()}")
            v.i += 1
            p.shortcut = value in _YES
        elif word == "sampler":
            self._sampler(v)
        v.end()

    def _sampler(self, v: _Values) -> None:
        weights = {}
        while True:
            t = v.name("a sampler (uniform, bridge, gaussian, obstacle)")
            kind = t.text.lower()
            if kind not in _SAMPLERS:
                raise v.error(
                    f"unknown sampler '{t.text}' (samplers: {', '.join(_SAMPLERS)})", t.column
                )
            weights[kind] = v.positive(f"{kind} weight", allow_zero=True)
            if not v.accept(","):
                if v.peek() is None:
                    break
                if v.peek().kind != "name":
                    raise v.error(f"expected ',' and another sampler, found {v.found()}")
        if sum(weights.values()) <= 0:
            raise v.error("at least one sampler weight must be positive", v.tokens[0].column)
        for kind in _SAMPLERS:
            setattr(self.planner, kind, weights.get(kind, 0.0))

    # -- checks across lines ----------------------------------------------------

    def _finish(self) -> Scenario:
        """The checks across lines. Every error it can find is recorded; it
        raises (after recording) when the scenario cannot be built."""
        where = self.path or "<scenario>"
        missing = False
        for entry, what in (
            ("robot radius", "'robot radius: R' (metres)"),
            ("start", "'start: X Y' (where the robot starts)"),
            ("mission", "'mission:' and the tasks"),
        ):
            if entry not in self.values:
                missing = True
                if entry not in self.seen:  # else its line's error is reported
                    self._record(ScenarioError.at(where, f"missing {what}", entry))
        if "map" not in self.values and "bounds" not in self.values:
            missing = True
            if "map" not in self.seen and "bounds" not in self.seen:
                self._record(
                    ScenarioError.at(
                        where, "missing 'map: FILE.yaml' or 'bounds: XMIN YMIN XMAX YMAX'", "map"
                    )
                )
        if not self.sites and not self.bad_site:
            self._record(ScenarioError.at(where, "no sites: add lines 'site NAME: X Y'", "site"))

        for name, loc in self.avoid:
            if name not in self.site_lines and not self.bad_site:
                self._record(
                    ScenarioError.at(
                        loc,
                        f"unknown site '{name}' in avoid{_suggest(name, self.site_lines)}",
                        "avoid",
                    )
                )
        mission = None
        if self.mission_text and self.sites and not self.bad_site:
            source = _MissionSource(
                self.mission_text,
                [s.name for s in self.sites],
                [n for n, _ in self.avoid if n in self.site_lines],
                self.task_lines,
                {"mission": self.values["mission"]},
            )
            try:
                mission = compile_checked(source)
            except ScenarioError as e:
                self._record(e)
        if self.errors or missing or mission is None:
            raise _Incomplete  # the errors are recorded

        occ_map, map_path = self._load("map")
        keepout, keepout_path = self._load("keepout")
        if "bounds" in self.values:
            bounds = self.values["bounds"]
        else:
            bounds = occ_map.bounds

        (start, start_heading) = self.values["start"]
        warnings, avoid = mission
        scenario = Scenario(
            path=self.path,
            robot_radius=self.values["robot radius"],
            start=start,
            start_heading=start_heading,
            sites=self.sites,
            mission=self.mission_text,
            bounds=tuple(float(b) for b in bounds),
            name=self.values["name"][0] if "name" in self.values else None,
            map_path=map_path,
            map=occ_map,
            keepout_path=keepout_path,
            keepout=keepout,
            boxes=self.boxes,
            polygons=self.polygons,
            avoid=avoid,
            keepout_radius=self.values.get("keepout radius", DEFAULT_KEEPOUT_RADIUS),
            planner=self.planner,
            task_lines=self.task_lines,
            locations=dict(self.seen),
            frame_id=self.values["frame"][0] if "frame" in self.values else DEFAULT_FRAME,
            map_name=self.values["map name"][0] if "map name" in self.values else None,
        )
        scenario.locations["mission"] = self.values["mission"]
        for name, loc in self.site_lines.items():
            scenario.locations[f"site {name}"] = loc
        for name, loc in self.avoid:
            scenario.locations[f"avoid {name}"] = loc
        for word, loc in self.planner_seen.items():
            scenario.locations[f"[planner] {word}"] = loc
        scenario.warnings = warnings
        return scenario

    def _load(self, entry: str) -> tuple[OccupancyMap | None, str | None]:
        if entry not in self.values:
            return None, None
        value, loc = self.values[entry]
        full = os.path.join(self.base_dir, value)
        if not os.path.exists(full):
            what = "map" if entry == "map" else "keepout mask"
            raise ScenarioError.at(
                loc, f"{what} file not found: {value} (looked for {full})", entry
            )
        if os.path.isdir(full):
            raise ScenarioError.at(loc, f"{value} is a directory, not a map YAML file", entry)
        try:
            return load_map(full), full
        except MapError as e:
            raise ScenarioError(
                f"{e} (the {entry} named at {loc})", entry, e.reason, e.path, e.line, e.column
            ) from None


_WHAT = {
    "name": "a title",
    "map": "the map's YAML file",
    "keepout": "the keepout mask's YAML file",
    "map name": "the map's name (VDA 5050 mapId)",
    "frame": "a frame id such as map",
}


def _word_ends(text: str, end: int) -> bool:
    """The word ending at ``end`` is whole: the line ends, or a space or ':'
    follows (so ``map: name.yaml`` stays a map file)."""
    return end >= len(text) or text[end].isspace() or text[end] == ":"


def _ends_open(text: str) -> bool:
    last = text.split()[-1] if text.split() else ""
    return last in _CONTINUES or last.endswith(("&", "|", ",", "(", ";", "->", "=>"))


def _suggest(name: str, names) -> str:
    """The mission compiler's "did you mean" (case, transpositions, edit distance)."""
    from .._core import closest_name

    guess = closest_name(name, list(names))
    return f"; did you mean '{guess}'?" if guess else ""


class _Incomplete(Exception):
    """The scenario cannot be built; the reasons are in the parser's errors."""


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


def compile_checked(scenario) -> tuple[list[str], list[str]]:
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
        task = mission.tasks[bad]
        needs = [a for a in task.atoms if a in avoid]
        why = (
            f"it needs the avoided site{'s' if len(needs) > 1 else ''} {', '.join(needs)}"
            if needs
            else "no choice of visits makes it true"
        )
        column = task.atom_columns[task.atoms.index(needs[0])] if needs else task.column
        loc = scenario.mission_location(column) if column else scenario.locations.get("mission")
        raise ScenarioError.at(
            loc, f"task {bad + 1} ({task.text}) can never be done: {why}", "mission"
        )
    return [str(_located(scenario, w, None)) for w in mission.warnings], avoid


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
            reason = _COLUMN_RE.sub(lambda m, b=begin: f"column {int(m.group(1)) + b}", e.reason)
            out.append(_located(scenario, reason, None))
        except InputError:
            continue
    return out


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
