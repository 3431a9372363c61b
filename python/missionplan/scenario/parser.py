"""The scenario language's parser: a scenario file's lines (from the lexer)
to a :class:`ScenarioTree` of its statements (the syntax is in
docs/scenarios.md).

Each line is checked on its own here: its entry, its values, duplicates and
the limits. The checks across lines (what is missing, the mission against
the sites, the maps) are the compiler's (:mod:`.compiler`). Every error is a
:class:`ScenarioError` at ``FILE:LINE:COLUMN``, recorded in an
:class:`ErrorLog` so that a file is read to the end.
"""

from __future__ import annotations

import difflib
import math
import re
from dataclasses import dataclass, field
from typing import Any

from .. import _core
from .errors import MAX_ERRORS, ErrorLog, Location, ScenarioError
from .lexer import NAME_RE, Line, Token, split_lines, tokenize
from .model import Box, PlannerSettings, Polygon, Site, TaskLine

__all__ = ["ENTRY_LINE_RE", "MAX_ERRORS", "ScenarioTree", "parse_tree"]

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
# Entries whose value is the rest of the line, as text.
_TEXT_ENTRIES = ("name", "map", "keepout", "map name", "frame")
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
# The mission language has no ':', so a line "ENTRY ...:" is never a task.
ENTRY_LINE_RE = re.compile(
    r"(?i)(name|map|frame|keepout|bounds|box|polygon|robot|start|site|avoid|mission)\b[^:]*:"
)


@dataclass
class ScenarioTree:
    """A scenario file's statements, each line checked on its own.

    ``values`` holds the entries given once (by entry name; each of its own
    type: a float for ``robot radius``, ``(point, heading)`` for ``start``,
    ``(text, location)`` for the text entries, the mission line's location
    for ``mission``). ``seen`` is where each of those entries (and the
    ``[planner]`` section) was given, also when its value had an error.
    The mission's lines are joined into ``mission_text``, and ``task_lines``
    map its columns back to the file. ``bad_site`` says that a site line had
    an error (so the mission is not checked against the sites).
    """

    path: str | None
    values: dict[str, Any] = field(default_factory=dict)
    seen: dict[str, Location] = field(default_factory=dict)
    sites: list[Site] = field(default_factory=list)
    site_lines: dict[str, Location] = field(default_factory=dict)
    boxes: list[Box] = field(default_factory=list)
    polygons: list[Polygon] = field(default_factory=list)
    avoid: list[tuple[str, Location]] = field(default_factory=list)
    planner: PlannerSettings = field(default_factory=PlannerSettings)
    planner_seen: dict[str, Location] = field(default_factory=dict)
    mission_text: str = ""
    task_lines: list[TaskLine] = field(default_factory=list)
    bad_site: bool = False


def parse_tree(text: str, path: str | None, errors: ErrorLog) -> ScenarioTree:
    """The statements of scenario text (``path`` names it in errors). Every
    line is read: its errors are recorded in ``errors`` and the line (with
    the lines indented under it) is left out of the tree."""
    return _Parser(text, path, errors).parse()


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
        value = self.number(what)  # raises when there is no token
        assert t is not None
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
        value = self.number(what)  # raises when there is no token
        assert t is not None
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
    def __init__(self, text: str, path: str | None, errors: ErrorLog) -> None:
        self.lines = split_lines(text, path)
        self.errors = errors
        self.tree = ScenarioTree(path)

    # -- the file ---------------------------------------------------------------

    def parse(self) -> ScenarioTree:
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
                self.errors.record(e)
                if self.lines[i].text.lower().startswith("site"):
                    self.tree.bad_site = True
                i = self._skip_indented(i)
                continue
            i += 1
        return self.tree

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
        seen = self.tree.seen
        if "[planner]" in seen:
            first = seen["[planner]"]
            raise line.error(None, f"duplicate [planner] section (first at line {first.line})")
        seen["[planner]"] = line.location()
        return True

    def _entry(self, line: Line) -> tuple[str, int]:
        """The entry a line starts with, and the column where its value
        starts (after the optional ':')."""
        text = line.text
        col0 = line.indent + 1
        entry, end = _entry_name(line)
        seen = self.tree.seen
        if entry in _ONCE:
            if entry in seen:
                first = seen[entry]
                raise line.error(
                    col0, f"duplicate '{entry}' (first given at line {first.line})", entry
                )
            seen[entry] = line.location()
        rest = end
        while rest < len(text) and text[rest].isspace():
            rest += 1
        if entry != "site" and rest < len(text) and text[rest] == ":":
            rest += 1
        return entry, col0 + rest

    # -- one line's value -------------------------------------------------------

    def _value(self, entry: str, line: Line, col: int) -> None:
        rest = line.text[col - line.indent - 1 :]
        tree = self.tree
        if entry in _TEXT_ENTRIES:
            tree.values[entry] = _text_value(entry, line, col, rest)
            return
        v = _Values(line, tokenize(rest, col), line.indent + len(line.text) + 1, entry)
        if entry == "site":
            self._site(line, v)
            return
        if entry == "avoid":
            self._avoid(v)
            return
        if entry == "robot radius":
            tree.values[entry] = v.positive("robot radius in metres")
        elif entry == "keepout radius":
            tree.values[entry] = v.positive("keep-out radius in metres", allow_zero=True)
        elif entry == "start":
            tree.values[entry] = (v.point("start"), v.heading())
        elif entry == "bounds":
            tree.values[entry] = _rectangle(
                v, "bounds must be XMIN YMIN XMAX YMAX with XMIN < XMAX and YMIN < YMAX"
            )
        elif entry == "box":
            b = _rectangle(v, "a box is XMIN YMIN XMAX YMAX with XMIN < XMAX and YMIN < YMAX")
            tree.boxes.append(Box(*b, location=line.location()))
        elif entry == "polygon":
            tree.polygons.append(Polygon(_polygon_points(v), location=line.location()))
        v.end()

    def _site(self, line: Line, v: _Values) -> None:
        t = self._new_site_name(line, v)
        v.entry = f"site {t.text}"
        v.accept(":")
        point = v.point(f"site {t.text}")
        options = _site_options(v, t.text)
        loc = line.location(t.column)
        self.tree.site_lines[t.text] = loc
        heading, action = options.get("heading"), options.get("action")
        dwell = float(options.get("dwell", 0.0))
        self.tree.sites.append(Site(t.text, point[0], point[1], heading, loc, dwell, action))

    def _new_site_name(self, line: Line, v: _Values) -> Token:
        """The site's name: a name, not given before, within the limit."""
        t = v.peek()
        if t is None or t.kind != "name":
            raise v.error(
                "expected a site name (letters, digits and '_', not starting with a digit), "
                f"found {v.found()}"
            )
        v.i += 1
        if len(self.tree.sites) >= _core.limits["sites"]:
            raise line.error(
                t.column,
                f"too many sites: a scenario may have at most {_core.limits['sites']} "
                "(docs/limits.md)",
                "site",
            )
        if t.text in self.tree.site_lines:
            first = self.tree.site_lines[t.text]
            raise line.error(
                t.column, f"duplicate site '{t.text}' (first defined at line {first.line})", "site"
            )
        return t

    def _avoid(self, v: _Values) -> None:
        avoid = self.tree.avoid
        first = True
        while v.peek() is not None or first:
            t = v.name("a site name to avoid")
            if t.text not in (n for n, _ in avoid):
                avoid.append((t.text, v.line.location(t.column)))
            first = False
            nxt = v.peek()
            if not v.accept(",") and nxt is not None and nxt.kind != "name":
                raise v.error(f"expected ',' or another site name, found {v.found()}")

    # -- the mission ------------------------------------------------------------

    def _mission(self, i: int, col: int) -> int:
        """Reads the mission from its line (text after 'mission:') and the
        lines indented under it; returns the index of the next line."""
        head = self.lines[i]
        self.tree.values["mission"] = head.location()
        body, j = self._mission_body(i, col)
        pieces = _tasks_by_lines(body)
        if not pieces:
            raise head.error(
                col,
                "expected the mission after 'mission:' (on the same line or indented below it)",
                "mission",
            )
        self.tree.mission_text, self.tree.task_lines = _join_tasks(pieces)
        return j

    def _mission_body(self, i: int, col: int) -> tuple[list[tuple[str, Location]], int]:
        """The mission's text on its line (possibly empty) and each line
        indented under it, up to an indented entry; and the index of the
        line after them."""
        head = self.lines[i]
        first = head.text[col - head.indent - 1 :]
        body = [(first.strip(), head.location(col + len(first) - len(first.lstrip())))]
        j = i + 1
        while j < len(self.lines) and self.lines[j].indent > head.indent:
            line = self.lines[j]
            if line.text.startswith("[") or ENTRY_LINE_RE.match(line.text):
                break  # an indented entry ('  avoid: L'): the mission has ended
            body.append((line.text, line.location()))
            j += 1
        return body, j

    # -- [planner] --------------------------------------------------------------

    def _planner_entry(self, line: Line) -> None:
        word, rest = self._planner_setting(line)
        col = line.indent + 1 + rest
        v = _Values(line, tokenize(line.text[rest:], col), line.indent + len(line.text) + 1, word)
        p = self.tree.planner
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
            p.shortcut = _yes_or_no(v)
        elif word == "sampler":
            self._sampler(v)
        v.end()

    def _planner_setting(self, line: Line) -> tuple[str, int]:
        """The planner setting a line gives (known, not given before), and
        where its value starts in ``line.text`` (after the optional ':')."""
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
        seen = self.tree.planner_seen
        if word in seen:
            first = seen[word]
            raise line.error(col0, f"duplicate '{word}' (first given at line {first.line})", word)
        seen[word] = line.location()
        assert m is not None  # no name: an unknown setting, raised above
        rest = m.end()
        while rest < len(line.text) and line.text[rest].isspace():
            rest += 1
        if rest < len(line.text) and line.text[rest] == ":":
            rest += 1
        return word, rest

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
                nxt = v.peek()
                if nxt is None:
                    break
                if nxt.kind != "name":
                    raise v.error(f"expected ',' and another sampler, found {v.found()}")
        if sum(weights.values()) <= 0:
            raise v.error("at least one sampler weight must be positive", v.tokens[0].column)
        for kind in _SAMPLERS:
            setattr(self.tree.planner, kind, weights.get(kind, 0.0))


def _entry_name(line: Line) -> tuple[str, int]:
    """The entry a line starts with (one word or two: 'robot radius'), and
    where the entry's name ends in ``line.text``."""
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
        return f"{word} radius", second_end
    if word == "map" and second_word == "name" and _word_ends(text, second_end):
        return "map name", second_end
    if word == "robot":
        raise line.error(col0 + end, "expected 'robot radius: R'", "robot radius")
    if word in ENTRIES:
        return word, end
    guess = difflib.get_close_matches(word, ENTRIES, n=1, cutoff=0.6)
    hint = f"; did you mean '{guess[0]}'?" if guess else f" (entries: {', '.join(ENTRIES)})"
    raise line.error(col0, f"unknown entry '{m.group(0)}'{hint}")


_WHAT = {
    "name": "a title",
    "map": "the map's YAML file",
    "keepout": "the keepout mask's YAML file",
    "map name": "the map's name (VDA 5050 mapId)",
    "frame": "a frame id such as map",
}


def _text_value(entry: str, line: Line, col: int, rest: str) -> tuple[str, Location]:
    """A text entry's value (the rest of the line, ``rest``, from column
    ``col``) and where it starts."""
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
    return value, line.location(start)


def _rectangle(v: _Values, wrong_order: str) -> tuple[float, float, float, float]:
    """``XMIN YMIN XMAX YMAX``, with the minima below the maxima (else the
    error ``wrong_order`` at the first number)."""
    first = v.column()
    b = (v.number("xmin"), v.number("ymin"), v.number("xmax"), v.number("ymax"))
    if not (b[0] < b[2] and b[1] < b[3]):
        raise v.error(wrong_order, first)
    return b


def _polygon_points(v: _Values) -> tuple[tuple[float, float], ...]:
    """At least three points separated by ','."""
    first = v.column()
    pts = [v.point("polygon vertex")]
    while v.accept(","):
        pts.append(v.point("polygon vertex"))
    if len(pts) < 3:
        raise v.error(f"a polygon needs at least 3 points 'X Y, X Y, X Y', found {len(pts)}", first)
    return tuple(pts)


def _site_options(v: _Values, site: str) -> dict[str, Any]:
    """What follows a site's point: 'heading DEG', 'dwell SECONDS' and
    'action NAME', in any order, each at most once."""
    options: dict[str, Any] = {}
    while (opt := v.peek()) is not None:
        word = opt.text.lower() if opt.kind == "name" else ""
        if word not in SITE_OPTIONS:
            raise v.error(
                f"unexpected '{opt.text}' after the point of site {site} (expected "
                f"'heading DEG', 'dwell SECONDS' or 'action NAME')"
            )
        if word in options:
            raise v.error(f"duplicate '{word}' for site {site}")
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
    return options


def _yes_or_no(v: _Values) -> bool:
    t = v.peek()
    value = t.text.lower() if t else ""
    if value not in _YES + _NO:
        raise v.error(f"expected yes or no, found {v.found()}")
    v.i += 1
    return value in _YES


def _tasks_by_lines(body: list[tuple[str, Location]]) -> list[list[tuple[str, Location]]]:
    """The mission's lines grouped into pieces, each a task (or tasks)
    complete on its lines: a line with an open '(' or ending in an
    operator goes on to the next."""
    pieces: list[list[tuple[str, Location]]] = []
    current: list[tuple[str, Location]] = []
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
    return pieces


def _join_tasks(pieces: list[list[tuple[str, Location]]]) -> tuple[str, list[TaskLine]]:
    """The mission text as the core compiles it (pieces joined with
    ``" ; "``, a piece's lines with a space) and where each line's text is
    in it."""
    text = ""
    task_lines: list[TaskLine] = []
    for k, piece in enumerate(pieces):
        if k:
            text += " ; "
        for m, (chunk, loc) in enumerate(piece):
            if m:
                text += " "
            task_lines.append(TaskLine(chunk, len(text), loc))
            text += chunk
    return text, task_lines


def _word_ends(text: str, end: int) -> bool:
    """The word ending at ``end`` is whole: the line ends, or a space or ':'
    follows (so ``map: name.yaml`` stays a map file)."""
    return end >= len(text) or text[end].isspace() or text[end] == ":"


def _ends_open(text: str) -> bool:
    last = text.split()[-1] if text.split() else ""
    return last in _CONTINUES or last.endswith(("&", "|", ",", "(", ";", "->", "=>"))
