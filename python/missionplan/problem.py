"""The matrix-level mission problem (``missionplan.problem/1``)."""

from __future__ import annotations

import difflib
import json
import math
import os
import re
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from . import _core, _json
from .errors import InputError

SCHEMA = "missionplan.problem/1"
_KNOWN_KEYS = (
    "schema",
    "sites",
    "start_costs",
    "costs",
    "start",
    "coordinates",
    "mission",
    "avoid",
    "name",
    "description",
    "comment",
)
_METADATA_KEYS = ("name", "description", "comment")


class Problem:
    """Sites, travel costs from the start and between sites, and a mission.

    Give the costs either as ``start_costs`` (``c(S, a)`` per site) and
    ``costs`` (``costs[i][j] = c(sites[i], sites[j])``, any n x n array-like),
    or as ``start=(x, y)`` and ``coordinates`` (one point per site), meaning
    Euclidean costs. The mission is compiled by the core; a bad field raises
    :class:`~missionplan.InputError` naming it (``"costs[2][1]"``,
    ``"mission"``, ...).

    >>> p = Problem(sites=["A", "B"], start_costs=[1, 2], costs=[[0, 1], [1, 0]],
    ...             mission="<>A ; <>B")
    """

    def __init__(
        self,
        sites: Sequence[str],
        start_costs: Any = None,
        costs: Any = None,
        mission: str | None = None,
        avoid: Sequence[str] = (),
        *,
        start: Any = None,
        coordinates: Any = None,
        metadata: Mapping[str, Any] | None = None,
    ) -> None:
        fields: dict[str, Any] = {"sites": _plain(sites)}
        for key, value in (
            ("start_costs", start_costs),
            ("costs", costs),
            ("start", start),
            ("coordinates", coordinates),
            ("mission", mission),
        ):
            if value is not None:
                fields[key] = _plain(value)
        fields["avoid"] = _plain(avoid)
        self._init(_build(fields), dict(metadata or {}))

    def _init(self, core: _core.Problem, metadata: dict[str, Any]) -> None:
        self._core = core
        self._metadata = metadata
        self._mission = core.mission
        costs = core.costs
        costs.flags.writeable = False
        start_costs = core.start_costs
        start_costs.flags.writeable = False
        self._costs = costs
        self._start_costs = start_costs

    @classmethod
    def _from_core(cls, core: _core.Problem, metadata: dict[str, Any] | None = None) -> Problem:
        self = cls.__new__(cls)
        self._init(core, dict(metadata or {}))
        return self

    # -- reading and writing -------------------------------------------------

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Problem:
        """From a parsed ``missionplan.problem/1`` document. Metadata keys
        ("name", "description", "comment", "x-...") are kept; any other
        unknown key is rejected, naming it."""
        if not isinstance(data, Mapping):
            raise InputError.of(
                "",
                "expected a JSON object (a missionplan.problem/1 document), got "
                + _type_name(data),
            )
        _check_schema(data)
        _check_keys(data)
        metadata = {k: v for k, v in data.items() if k in _METADATA_KEYS or k.startswith("x-")}
        return cls._from_core(_build(data), metadata)

    @classmethod
    def from_json(cls, path: str | os.PathLike[str]) -> Problem:
        """Reads a problem file. Errors are InputError whose message starts
        with the path: ``"PATH: line L, column C: reason"`` for JSON syntax,
        ``"PATH: costs[2][1]: reason"`` for a bad field. A missing or
        unreadable file raises OSError."""
        name = os.fspath(path)
        _not_a_scenario(name)
        data = _json.read(name)
        try:
            return cls.from_dict(data)
        except InputError as e:
            raise e.with_path(name) from None

    def to_dict(self) -> dict[str, Any]:
        """The problem in the spec's format (keys in the spec's order), with
        its metadata keys after them."""
        d: dict[str, Any] = {"schema": SCHEMA, "sites": self.sites}
        if self.start is not None:
            d["start"] = list(self.start)
            d["coordinates"] = [list(p) for p in self.coordinates]
        else:
            d["start_costs"] = self._start_costs.tolist()
            d["costs"] = self._costs.tolist()
        d["mission"] = self.mission_text
        d["avoid"] = self.avoid
        d.update(self._metadata)
        return d

    def to_json(self, indent: int | None = 2) -> str:
        return json.dumps(self.to_dict(), indent=indent, ensure_ascii=False)

    def write(self, path: str | os.PathLike[str]) -> None:
        """Writes the problem as a ``missionplan.problem/1`` file."""
        with open(path, "w", encoding="utf-8") as f:
            f.write(self.to_json() + "\n")

    # -- properties ----------------------------------------------------------

    @property
    def sites(self) -> list[str]:
        return list(self._core.sites)

    @property
    def num_sites(self) -> int:
        return self._core.num_sites

    @property
    def costs(self) -> np.ndarray:
        """``costs[i, j] = c(sites[i], sites[j])`` (read-only n x n array)."""
        return self._costs

    @property
    def start_costs(self) -> np.ndarray:
        """``start_costs[i] = c(S, sites[i])`` (read-only array)."""
        return self._start_costs

    @property
    def mission(self) -> _core.Mission:
        """The compiled mission (tasks, their atoms and formula trees, warnings)."""
        return self._mission

    @property
    def mission_text(self) -> str:
        return self._core.mission_text

    @property
    def avoid(self) -> list[str]:
        return list(self._core.avoid)

    @property
    def start(self) -> tuple[float, float] | None:
        """``(x, y)`` when the problem was given by coordinates, else None."""
        s = self._core.start
        return None if s is None else (float(s[0]), float(s[1]))

    @property
    def coordinates(self) -> list[tuple[float, float]]:
        """The sites' points when given by coordinates, else ``[]``."""
        return [(float(x), float(y)) for x, y in self._core.coordinates]

    @property
    def warnings(self) -> list[str]:
        """Warnings from compiling the mission."""
        return list(self._mission.warnings)

    @property
    def metadata(self) -> dict[str, Any]:
        """ "name", "description", "comment" and "x-..." keys from the file."""
        return dict(self._metadata)

    @property
    def core(self) -> _core.Problem:
        """The underlying core object (for missionplan._core functions)."""
        return self._core

    # -- plans ----------------------------------------------------------------

    def site_index(self, name: str) -> int | None:
        return self._core.site_index(name)

    def plan_indices(self, plan: Sequence[str | int]) -> list[int]:
        """Site indices of a plan given by names or indices."""
        return self._core.plan_indices(plan)

    def leg_costs(self, plan: Sequence[str | int]) -> list[float]:
        """The cost of each leg of driving S, plan[0], plan[1], ..."""
        return self._core.leg_costs(plan)

    def plan_cost(self, plan: Sequence[str | int]) -> float:
        """The cost of driving S, plan[0], plan[1], ... (not trimmed)."""
        return self._core.plan_cost(plan)

    def __repr__(self) -> str:
        return f"Problem(num_sites={self.num_sites}, mission={self.mission_text!r})"

    def __reduce__(self):
        return (Problem.from_dict, (self.to_dict(),))


# -- validation ---------------------------------------------------------------


def _type_name(v: Any) -> str:
    # The names the C++ reader uses (nlohmann::json::type_name).
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "boolean"
    if isinstance(v, (int, float)):
        return "number"
    if isinstance(v, str):
        return "string"
    if isinstance(v, (list, tuple)):
        return "array"
    if isinstance(v, Mapping):
        return "object"
    return type(v).__name__


def _wrong_type(field: str, expected: str, got: Any) -> InputError:
    return InputError.of(field, f"expected {expected}, got {_type_name(got)}")


def _plain(value: Any) -> Any:
    """numpy arrays and scalars as plain Python lists and numbers."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _number(v: Any, field: str, what: str) -> float:
    if not _is_number(v):
        raise _wrong_type(field, "a number", v)
    try:
        d = float(v)
    except OverflowError:
        d = math.inf
    if not math.isfinite(d):
        raise InputError.of(field, f"{what} must be finite")
    return d


def _cost(v: Any, field: str) -> float:
    d = _number(v, field, "cost")
    if d < 0:
        raise InputError.of(field, f"cost must be >= 0 (got {d:g})")
    return d


def _array(v: Any, field: str, expected: str) -> list[Any]:
    if not isinstance(v, (list, tuple)):
        raise _wrong_type(field, expected, v)
    return list(v)


def _text(s: str, field: str) -> str:
    """JSON allows escapes of lone UTF-16 surrogates (\\ud800), which are not
    text: reject them here, as the C++ reader does, instead of failing later."""
    try:
        s.encode("utf-8")
    except UnicodeEncodeError as e:
        raise InputError.of(
            field,
            f"invalid text: a lone surrogate \\u{ord(s[e.start]):04x} at character {e.start + 1}",
        ) from None
    return s


def _names(v: Any, field: str) -> list[str]:
    out = []
    for i, name in enumerate(_array(v, field, "an array of site names")):
        if not isinstance(name, str):
            raise _wrong_type(f"{field}[{i}]", "a site name (string)", name)
        out.append(_text(name, f"{field}[{i}]"))
    return out


def _point(v: Any, field: str) -> tuple[float, float]:
    if not isinstance(v, (list, tuple)):
        raise _wrong_type(field, "a point [x, y]", v)
    if len(v) != 2:
        raise InputError.of(field, f"expected a point [x, y] (2 numbers), got {len(v)} entries")
    return (
        _number(v[0], f"{field}[0]", "coordinate"),
        _number(v[1], f"{field}[1]", "coordinate"),
    )


def _check_schema(data: Mapping[str, Any]) -> None:
    if "schema" not in data:
        raise InputError.of("schema", f'missing (expected "{SCHEMA}")')
    s = data["schema"]
    if not isinstance(s, str):
        raise _wrong_type("schema", f'the string "{SCHEMA}"', s)
    if s != SCHEMA:
        raise InputError.of("schema", f'unsupported schema "{s}" (expected "{SCHEMA}")')


def _check_keys(data: Mapping[str, Any]) -> None:
    for key in data:
        if not isinstance(key, str):
            raise InputError.of(str(key), "keys must be strings")
        if key.startswith("x-") or key in _KNOWN_KEYS:
            continue
        reason = "unknown key"
        close = difflib.get_close_matches(key, _KNOWN_KEYS, n=1, cutoff=0.75)
        if close:
            reason += f' (did you mean "{close[0]}"?)'
        reason += '; metadata keys must be "name", "description", "comment" or start with "x-"'
        raise InputError.of(key, reason)


def _build(d: Mapping[str, Any]) -> _core.Problem:
    """Validates the fields (types here; values also in the core) and builds
    the core problem, which compiles the mission."""
    if "sites" not in d:
        raise InputError.of("sites", "missing (an array of site names)")
    sites = _names(d["sites"], "sites")
    n = len(sites)
    if n > _core.limits["sites"]:  # before any n x n work (the core checks it too)
        raise InputError.of("sites", f"too many sites ({n}; the limit is {_core.limits['sites']})")
    matrix = "start_costs" in d or "costs" in d
    coords = "start" in d or "coordinates" in d
    either = 'give either "start_costs" and "costs", or "start" and "coordinates"'
    if matrix and coords:
        a = "start_costs" if "start_costs" in d else "costs"
        b = "start" if "start" in d else "coordinates"
        raise InputError.of(b, f'cannot be combined with "{a}": {either}')
    if not matrix and not coords:
        raise InputError.of("costs", f"missing: {either}")
    avoid = _names(d["avoid"], "avoid") if "avoid" in d else []

    def mission() -> str:
        if "mission" not in d:
            raise InputError.of("mission", "missing (a mission formula string)")
        m = d["mission"]
        if not isinstance(m, str):
            raise _wrong_type("mission", "a mission formula (string)", m)
        return _text(m, "mission")

    if coords:
        if "start" not in d:
            raise InputError.of("start", 'missing ("coordinates" needs "start": [x, y])')
        if "coordinates" not in d:
            raise InputError.of(
                "coordinates", 'missing ("start" needs "coordinates": [[x, y], ...])'
            )
        start = _point(d["start"], "start")
        points = _array(d["coordinates"], "coordinates", "an array of points [x, y]")
        if len(points) != n:
            raise InputError.of(
                "coordinates", f"expected {n} points (one per site), got {len(points)}"
            )
        pts = [_point(p, f"coordinates[{i}]") for i, p in enumerate(points)]
        return _core.Problem.from_coordinates(sites, start, pts, mission(), avoid)

    if "start_costs" not in d:
        raise InputError.of("start_costs", 'missing ("costs" needs "start_costs", one per site)')
    if "costs" not in d:
        raise InputError.of("costs", 'missing ("start_costs" needs "costs", an n x n matrix)')
    sc = _array(d["start_costs"], "start_costs", "an array of numbers (one per site)")
    if len(sc) != n:
        raise InputError.of("start_costs", f"expected {n} entries (one per site), got {len(sc)}")
    start_costs = [_cost(v, f"start_costs[{i}]") for i, v in enumerate(sc)]
    rows = _array(d["costs"], "costs", "an array of rows (an n x n matrix)")
    if len(rows) != n:
        raise InputError.of("costs", f"expected {n} rows (one per site), got {len(rows)}")
    costs = np.empty((n, n), dtype=np.float64)
    for i, row in enumerate(rows):
        r = _array(row, f"costs[{i}]", f"a row of {n} numbers")
        if len(r) != n:
            raise InputError.of(f"costs[{i}]", f"expected {n} entries, got {len(r)}")
        costs[i] = _cost_row(r, i)
    return _core.Problem.from_matrix(
        sites, np.asarray(start_costs, dtype=np.float64), costs, mission(), avoid
    )


_PLAIN_NUMBERS = {int, float}


def _cost_row(r: list[Any], i: int) -> np.ndarray | list[float]:
    """Row i of the cost matrix as floats. The common case (plain finite
    numbers >= 0) is checked a row at a time (a 5,000-site matrix has 25
    million entries); anything else goes entry by entry for the message."""
    if set(map(type, r)) <= _PLAIN_NUMBERS:
        try:
            a = np.asarray(r, dtype=np.float64)
        except OverflowError:
            a = None
        if a is not None and np.isfinite(a).all() and (a >= 0).all():
            return a
    return [_cost(v, f"costs[{i}][{j}]") for j, v in enumerate(r)]


_SCENARIO_LINE = re.compile(r"(?im)^[ \t]*(mission|site)[ \t:]")


def _not_a_scenario(name: str) -> None:
    """A scenario given where a problem JSON belongs (the C++ reader's rule and
    words): not JSON (no '{' first) and named *.mission or with a 'mission' or
    'site' line. Unreadable files are left to the JSON reader."""
    try:
        with open(name, "rb") as f:
            text = f.read().decode("utf-8", errors="replace")
    except OSError:
        return
    if text.lstrip().startswith(("{", "[")):
        return
    if os.path.splitext(name)[1] == ".mission" or _SCENARIO_LINE.search(text):
        reason = (
            "this is a scenario file (sites on a map and a mission), not a problem JSON: plan it "
            f"with 'missionplan plan {name}' (solve reads missionplan.problem/1 JSON files; "
            f"'missionplan export {name}' writes one from the scenario)"
        )
        raise InputError(f"{name}: {reason}", "", reason, name)
