"""Editing a scenario file's text in place, one entry at a time, so that what
the page saves keeps everything it did not touch: comments, blank lines, the
order of entries, the ``[planner]`` section. Each edit rewrites only the
line of the entry it changes (keeping that line's indentation and its
trailing ``# comment``), or adds one line, or removes one.

Lines are found with the scenario lexer's own line splitting
(:func:`~missionplan.scenario.lexer.split_lines`), so this works on text that
does not parse yet (a mission being typed): it locates lines, it does not
check anything; :func:`~missionplan.scenario.parse_scenario` does.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from ..errors import InputError
from ..scenario.lexer import NAME_RE, NUMBER_RE, Line, split_lines

__all__ = [
    "MissionBlock",
    "add_box",
    "delete_box",
    "delete_site",
    "mission_block",
    "preview",
    "set_avoid",
    "set_mission",
    "set_site",
    "set_start",
]

# The indentation of the mission's task lines when the page writes them.
TASK_INDENT = "    "
_SITE_RE = re.compile(r"(?i)site\s+([A-Za-z_][A-Za-z0-9_]*)\s*:?")
_START_RE = re.compile(r"(?i)start\b\s*:?")
_AVOID_RE = re.compile(r"(?i)avoid\b\s*:?")
_BOX_RE = re.compile(r"(?i)box\b\s*:?")
_MISSION_RE = re.compile(r"(?i)mission\b\s*:?")
_HEADING_RE = re.compile(r"(?i)\bheading\s+[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?")
_N = NUMBER_RE.pattern
_POINT_RE = re.compile(rf"\s*\(?\s*({_N})\s*,?\s*({_N})\s*\)?")


def num(v: float) -> str:
    """A coordinate as the page writes it: millimetres, no trailing zeros."""
    s = f"{float(v):.3f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def _deg(radians: float) -> str:
    s = f"{math.degrees(radians) % 360.0:.1f}".rstrip("0").rstrip(".")
    return "0" if s in ("360", "-0") else s


def _check_name(name: str) -> None:
    if not NAME_RE.fullmatch(name or ""):
        raise InputError.of(
            "name",
            f"{name!r} is not a site name (letters, digits and '_', not starting with a digit)",
        )


def _finite(field: str, v: object) -> float:
    try:
        f = float(v)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise InputError.of(field, f"expected a number, got {v!r}") from None
    if not math.isfinite(f):
        raise InputError.of(field, f"expected a finite number, got {v!r}")
    return f


class _Text:
    """The file as raw lines (newline kept as the file had it) plus the
    lexer's view of them (comment-free, non-blank, 1-based numbers)."""

    def __init__(self, text: str) -> None:
        self.raw = text.splitlines(keepends=True)
        if self.raw and not self.raw[-1].endswith(("\n", "\r")):
            self.raw[-1] += "\n"
        self.newline = "\r\n" if self.raw and self.raw[0].endswith("\r\n") else "\n"
        self.lines = split_lines(text, None)
        # Entries end where the [planner] section starts.
        self.planner = next((ln for ln in self.lines if ln.text.startswith("[")), None)

    def entries(self) -> list[Line]:
        end = self.planner.number if self.planner else math.inf
        return [ln for ln in self.lines if ln.number < end]

    def find(self, regex: re.Pattern[str], group: str | None = None) -> list[Line]:
        out = []
        for ln in self.entries():
            m = regex.match(ln.text)
            if m and (group is None or m.group(1) == group):
                out.append(ln)
        return out

    def comment(self, ln: Line) -> str:
        raw = self.raw[ln.number - 1].rstrip("\r\n")
        return (" " + raw[raw.index("#") :]) if "#" in raw else ""

    def replace(self, ln: Line, code: str) -> None:
        self.raw[ln.number - 1] = " " * ln.indent + code + self.comment(ln) + self.newline

    def insert_after(self, number: int, code: str) -> None:
        """Insert a line after line ``number`` (0 = at the top)."""
        self.raw.insert(number, code + self.newline)

    def append_entry(self, code: str, after: list[Line]) -> None:
        """A new entry after the last of ``after``, else before the
        ``[planner]`` section, else at the end."""
        if after:
            self.insert_after(after[-1].number, code)
        elif self.planner is not None:
            self.insert_after(self.planner.number - 1, code)
        else:
            self.raw.append(code + self.newline)

    def delete(self, ln: Line) -> None:
        del self.raw[ln.number - 1]

    def text(self) -> str:
        return "".join(self.raw)


def _point_and_rest(text: str, start: int) -> tuple[str, str] | None:
    """The ``X Y`` at ``start`` of a line's text and what follows it."""
    m = _POINT_RE.match(text, start)
    if not m:
        return None
    return m.group(0), text[m.end() :]


def _with_heading(rest: str, heading: float | bool | None) -> str:
    """The options after a point with the heading set (radians), removed
    (None), or kept (True)."""
    if heading is True:
        rest = rest.strip()
        return (" " + rest) if rest else ""
    rest = _HEADING_RE.sub("", rest)
    rest = re.sub(r"\s+", " ", rest).strip()
    if heading is not None:
        rest = f"heading {_deg(float(heading))}" + (f" {rest}" if rest else "")
    return (" " + rest) if rest else ""


def set_site(
    text: str,
    name: str,
    x: float,
    y: float,
    heading: float | bool | None = True,
    new_name: str | None = None,
) -> str:
    """The text with site ``name`` at (x, y) (a new ``site`` line after the
    others when there is none), renamed to ``new_name`` if given; ``heading``
    in radians, None to remove it, True to keep what the line has. A rename
    also renames the site in ``avoid`` lines (the mission is the editor's:
    the page shows its errors)."""
    _check_name(name)
    x, y = _finite("x", x), _finite("y", y)
    if heading not in (True, None):
        heading = _finite("heading", heading)
    target = new_name or name
    _check_name(target)
    t = _Text(text)
    if new_name and new_name != name and t.find(_SITE_RE, new_name):
        raise InputError.of("name", f"there is already a site {new_name}")
    found = t.find(_SITE_RE, name)
    head = f"site {target}: {num(x)} {num(y)}"
    if not found:
        if new_name and new_name != name:
            raise InputError.of("name", f"no site {name} to rename")
        t.append_entry(
            head + _with_heading("", heading if heading is not True else None), t.find(_SITE_RE)
        )
        return t.text()
    ln = found[0]
    m = _SITE_RE.match(ln.text)
    assert m is not None
    pr = _point_and_rest(ln.text, m.end())
    rest = pr[1] if pr else ""
    t.replace(ln, head + _with_heading(rest, heading))
    out = t.text()
    if new_name and new_name != name:
        out = _rename_in_avoid(out, name, new_name)
    return out


def delete_site(text: str, name: str) -> str:
    """The text without site ``name``'s line, and without it in ``avoid``."""
    _check_name(name)
    t = _Text(text)
    found = t.find(_SITE_RE, name)
    if not found:
        raise InputError.of("name", f"no site {name} in the scenario")
    t.delete(found[0])
    avoided = _avoid_names(t)
    if name in avoided:
        return set_avoid(t.text(), [n for n in avoided if n != name])
    return t.text()


def set_start(text: str, x: float, y: float, heading: float | bool | None = True) -> str:
    """The text with the start at (x, y); ``heading`` as for :func:`set_site`."""
    x, y = _finite("x", x), _finite("y", y)
    if heading not in (True, None):
        heading = _finite("heading", heading)
    t = _Text(text)
    found = t.find(_START_RE)
    head = f"start: {num(x)} {num(y)}"
    if not found:
        after = t.find(re.compile(r"(?i)(robot|map|bounds|name)\b"))
        t.append_entry(head + _with_heading("", None if heading is True else heading), after)
        return t.text()
    ln = found[0]
    m = _START_RE.match(ln.text)
    assert m is not None
    pr = _point_and_rest(ln.text, m.end())
    t.replace(ln, head + _with_heading(pr[1] if pr else "", heading))
    return t.text()


def _avoid_names(t: _Text) -> list[str]:
    names: list[str] = []
    for ln in t.find(_AVOID_RE):
        m = _AVOID_RE.match(ln.text)
        assert m is not None
        for n in NAME_RE.findall(ln.text[m.end() :]):
            if n not in names:
                names.append(n)
    return names


def avoided(text: str) -> list[str]:
    """The names on the ``avoid`` lines (not the mission's ``G !a``)."""
    return _avoid_names(_Text(text))


def set_avoid(text: str, names: list[str]) -> str:
    """The text with one ``avoid`` line naming ``names`` (where the first
    ``avoid`` line was, else after the mission); no line when empty. Other
    ``avoid`` lines are removed (with their comments)."""
    for n in names:
        _check_name(n)
    t = _Text(text)
    lines = t.find(_AVOID_RE)
    code = "avoid: " + ", ".join(dict.fromkeys(names))
    if lines:
        first = lines[0]
        for ln in reversed(lines[1:]):
            t.delete(ln)
        if names:
            t.replace(first, code)
        else:
            t.delete(first)
        return t.text()
    if not names:
        return text
    block = mission_block(text)
    if block is not None:
        t.insert_after(block.last_line, code)
    else:
        t.append_entry(code, t.find(_SITE_RE))
    return t.text()


def _rename_in_avoid(text: str, old: str, new: str) -> str:
    names = avoided(text)
    if old not in names:
        return text
    return set_avoid(text, [new if n == old else n for n in names])


def add_box(text: str, xmin: float, ymin: float, xmax: float, ymax: float) -> str:
    """The text with a new ``box:`` obstacle line (after the other boxes,
    else after the sites)."""
    v = [_finite(f, x) for f, x in (("xmin", xmin), ("ymin", ymin), ("xmax", xmax), ("ymax", ymax))]
    x0, x1 = sorted((v[0], v[2]))
    y0, y1 = sorted((v[1], v[3]))
    if x1 - x0 <= 0 or y1 - y0 <= 0:
        raise InputError.of(
            "box", "a box needs a width and a height (drag from one corner to the other)"
        )
    t = _Text(text)
    t.append_entry(
        f"box: {num(x0)} {num(y0)} {num(x1)} {num(y1)}", t.find(_BOX_RE) or t.find(_SITE_RE)
    )
    return t.text()


def delete_box(text: str, index: int) -> str:
    """The text without its ``index``-th (0-based) ``box:`` line."""
    t = _Text(text)
    boxes = t.find(_BOX_RE)
    if not isinstance(index, int) or not 0 <= index < len(boxes):
        raise InputError.of("index", f"no box {index} (the scenario has {len(boxes)})")
    t.delete(boxes[index])
    return t.text()


@dataclass(frozen=True)
class MissionBlock:
    """Where the mission is in the file: its ``mission:`` line
    (``head_line``), and the editor's text (``lines``). Editor line i is
    file line ``first_line + i`` with ``dedent`` leading characters removed;
    when ``inline`` the mission is on the ``mission:`` line itself, from
    1-based column ``inline_column``."""

    head_line: int
    first_line: int
    last_line: int
    lines: list[str]
    dedent: int
    inline: bool
    inline_column: int = 0

    def editor_position(self, line: int, column: int) -> tuple[int, int] | None:
        """A file line and 1-based column -> the editor's (line, ch), 0-based;
        None outside the mission."""
        if self.inline and line == self.head_line:
            return 0, max(column - self.inline_column, 0)
        if self.inline or not self.first_line <= line <= self.last_line:
            return None
        return line - self.first_line, max(column - 1 - self.dedent, 0)


def mission_block(text: str) -> MissionBlock | None:
    """The mission's place and text, as the parser reads it: the
    ``mission:`` line and the lines indented under it up to the next entry."""
    t = _Text(text)
    heads = t.find(_MISSION_RE)
    if not heads:
        return None
    head = heads[0]
    m = _MISSION_RE.match(head.text)
    assert m is not None
    inline_text = head.text[m.end() :].strip()
    body: list[Line] = []
    for ln in t.lines:
        if ln.number <= head.number:
            continue
        if ln.indent <= head.indent or ln.text.startswith("["):
            break
        from ..scenario.parser import ENTRY_LINE_RE

        if ENTRY_LINE_RE.match(ln.text):
            break
        body.append(ln)
    if inline_text and not body:
        col = head.indent + m.end() + 1
        col += len(head.text[m.end() :]) - len(head.text[m.end() :].lstrip())
        return MissionBlock(head.number, head.number, head.number, [inline_text], 0, True, col)
    if not body:
        return MissionBlock(head.number, head.number + 1, head.number, [], len(TASK_INDENT), False)
    first, last = body[0].number, body[-1].number
    raw = [t.raw[i - 1].rstrip("\r\n") for i in range(first, last + 1)]
    dedent = min(len(r) - len(r.lstrip()) for r in raw if r.strip())
    lines = [r[dedent:] if r.strip() else "" for r in raw]
    if inline_text:
        lines = [inline_text, *lines]  # shown, and written back, as one block
    return MissionBlock(head.number, first, last, lines, dedent, False)


def set_mission(text: str, lines: list[str]) -> tuple[str, MissionBlock]:
    """The text with the mission's lines replaced by ``lines`` (one task a
    line, as in the editor), indented under ``mission:``; a ``mission:``
    line is added (after the sites and the start) when there is none.
    Returns the new text and the new block (for placing errors)."""
    if not isinstance(lines, list) or not all(isinstance(x, str) for x in lines):
        raise InputError.of("mission", "expected the mission as a list of lines")
    lines = [x.replace("\r", "").replace("\n", " ") for x in lines]
    while lines and not lines[-1].strip():
        lines = lines[:-1]
    t = _Text(text)
    block = mission_block(text)
    if block is None:
        anchor = t.find(_SITE_RE) or t.find(_START_RE)
        t.append_entry("mission:", anchor)
        text = t.text()
        t = _Text(text)
        block = mission_block(text)
        assert block is not None
    head = next(ln for ln in t.lines if ln.number == block.head_line)
    m = _MISSION_RE.match(head.text)
    assert m is not None
    indent = " " * head.indent
    code = head.text[: m.end()].rstrip()
    if not code.endswith(":"):
        code += ":"
    comment = t.comment(head)
    if block.inline and len([x for x in lines if x.strip()]) == 1 and len(lines) == 1:
        new = [indent + code + " " + lines[0].strip() + comment + t.newline]
    else:
        new = [indent + code + comment + t.newline]
        keep = not block.inline and block.dedent > head.indent
        pad = " " * block.dedent if keep else indent + TASK_INDENT
        new += [(pad + x if x.strip() else "") + t.newline for x in lines]
    end = block.head_line if block.inline else block.last_line
    t.raw[block.head_line - 1 : end] = new
    out = t.text()
    nb = mission_block(out)
    assert nb is not None
    return out, nb


def rename_in_mission(text: str, old: str, new: str) -> str:
    """The text with the site name ``old`` written ``new`` wherever it
    stands as a whole word in the mission's lines (not in their comments).
    The caller checks that the mission still means the same
    (:func:`missionplan.web.scenario_view.rename_site`)."""
    _check_name(old)
    _check_name(new)
    block = mission_block(text)
    if block is None:
        return text
    t = _Text(text)
    word = re.compile(rf"(?<![A-Za-z0-9_]){re.escape(old)}(?![A-Za-z0-9_])")
    first = block.head_line
    last = block.last_line if not block.inline else block.head_line
    for number in range(first, last + 1):
        raw = t.raw[number - 1]
        body, hash_, comment = raw.partition("#")
        if number == block.head_line and not block.inline:
            continue
        if number == block.head_line:
            m = _MISSION_RE.match(body.lstrip())
            cut = len(body) - len(body.lstrip()) + (m.end() if m else 0)
            body = body[:cut] + word.sub(new, body[cut:])
        else:
            body = word.sub(new, body)
        t.raw[number - 1] = body + hash_ + comment
    return t.text()


def preview(text: str) -> dict[str, object]:
    """Where the start and the sites are, read leniently for drawing while
    the file does not parse (its errors are shown beside): the start's and
    each site line's point, or nothing for a line whose point is unreadable."""
    t = _Text(text)
    sites = []
    for ln in t.find(_SITE_RE):
        m = _SITE_RE.match(ln.text)
        assert m is not None
        pr = _point_and_rest(ln.text, m.end())
        if pr:
            pm = _POINT_RE.match(ln.text, m.end())
            assert pm is not None
            sites.append(
                {
                    "name": m.group(1),
                    "x": float(pm.group(1)),
                    "y": float(pm.group(2)),
                    "line": ln.number,
                }
            )
    start = None
    for ln in t.find(_START_RE):
        m = _START_RE.match(ln.text)
        assert m is not None
        pm = _POINT_RE.match(ln.text, m.end())
        if pm:
            start = {"x": float(pm.group(1)), "y": float(pm.group(2)), "line": ln.number}
        break
    return {"sites": sites, "start": start, "avoid": _avoid_names(t)}
