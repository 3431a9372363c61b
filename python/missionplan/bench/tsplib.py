"""TSPLIB and GTSPLIB instances, and the same instances as missions.

Reading follows TSPLIB 95 (and GTSPLIB's ``GTSP_SET_SECTION``); distances are
TSPLIB's integer functions: EUC_2D (nint of the Euclidean distance), CEIL_2D,
ATT (pseudo-Euclidean), GEO (PI = 3.141592, truncated), and EXPLICIT matrices
in FULL_MATRIX and every triangular format (UPPER/LOWER, ROW/COL, with or
without the diagonal). ``DISPLAY_DATA_SECTION`` is read but never used for
distances.

As missions:

- :func:`tsp_problem`: one site per city ``c2 ... cn``, city 1 as the start,
  and a last task returning to ``home``, a site placed on the start
  (``c(S, home) = 0``): ``c2 & c3 & ... & cn ; home``. A valid plan's cost is
  the length of a closed tour through every city.
- :func:`gtsp_problems`: one ``|``-group per cluster, starting at a node s of
  the smallest cluster and returning to ``home``, its copy:
  ``(n3 | n20 | n35) & (n19 | n40) & ... ; home``. One problem per node of
  that cluster; the instance's optimum is the best over them.

A mission plan is a walk: it may revisit a site or pass through more nodes
than it must. Where the matrix breaks the triangle inequality (rounding, or an
EXPLICIT matrix that is not metric) the mission's optimum can therefore be
*below* the instance's optimal tour; :func:`tour_cost_of_plan` recovers the
tour a plan visits.
"""

from __future__ import annotations

import csv
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..problem import Problem

__all__ = [
    "Instance",
    "benchmarks_dir",
    "distance_matrix",
    "gtsp_problems",
    "gtsp_start_cluster",
    "known_optima",
    "read",
    "read_tour",
    "tour_cost_of_plan",
    "tour_length",
    "tsp_problem",
]

_SECTIONS = {
    "NODE_COORD_SECTION",
    "EDGE_WEIGHT_SECTION",
    "DISPLAY_DATA_SECTION",
    "GTSP_SET_SECTION",
    "TOUR_SECTION",
    "FIXED_EDGES_SECTION",
    "DEPOT_SECTION",
    "DEMAND_SECTION",
}


@dataclass
class Instance:
    """A TSPLIB / GTSPLIB file as read (nodes are 0-based here; TSPLIB's node
    i is index i - 1)."""

    name: str
    type: str
    dimension: int
    edge_weight_type: str
    edge_weight_format: str = ""
    comment: str = ""
    coords: np.ndarray | None = None  # n x 2, NODE_COORD_SECTION
    weights: list[float] = field(default_factory=list, repr=False)  # EDGE_WEIGHT_SECTION
    sets: list[list[int]] | None = None  # GTSP clusters, 0-based node ids
    tour: list[int] | None = None  # TOUR_SECTION, 0-based
    _matrix: np.ndarray | None = field(default=None, repr=False)

    @property
    def matrix(self) -> np.ndarray:
        """The n x n integer distance matrix (row = from, column = to)."""
        if self._matrix is None:
            self._matrix = distance_matrix(self)
        return self._matrix

    @property
    def symmetric(self) -> bool:
        return not self.type.startswith("A")


def benchmarks_dir() -> Path | None:
    """The shared benchmark instances: ``$MISSIONPLAN_BENCHMARKS``, else
    ``../shared/benchmarks`` next to the repository; None when absent."""
    env = os.environ.get("MISSIONPLAN_BENCHMARKS")
    candidates = [Path(env)] if env else []
    here = Path(__file__).resolve()
    candidates += [p.parent / "shared" / "benchmarks" for p in here.parents]
    for c in candidates:
        if (c / "optima.csv").is_file():
            return c
    return None


def _header(line: str) -> tuple[str, str]:
    if ":" in line:
        key, _, value = line.partition(":")
    else:  # "TYPE  AGTSP" (35ftv170) has no colon
        key, _, value = line.strip().partition(" ")
    return key.strip().upper(), value.strip()


_READ: dict[str, Instance] = {}


def read_cached(path: str) -> Instance:
    """:func:`read`, once per path in a process (a sweep's jobs share
    instances)."""
    if path not in _READ:
        _READ[path] = read(path)
    return _READ[path]


def read(path: str | os.PathLike[str]) -> Instance:
    """Reads a .tsp, .gtsp, .sop or .tour file."""
    head: dict[str, str] = {}
    sections: dict[str, list[str]] = {}
    current: list[str] | None = None
    with open(path, encoding="latin-1") as f:
        for line in f:
            s = line.strip()
            if not s:
                continue
            if s[0].isalpha():
                word = s.split()[0].rstrip(":").upper()
                if word == "EOF":
                    break
                if word in _SECTIONS:
                    current = sections.setdefault(word, [])
                    continue
                current = None
                key, value = _header(s)
                if key == "COMMENT" and key in head:
                    head[key] += "\n" + value
                else:
                    head[key] = value
                continue
            if current is None:
                raise ValueError(f"{path}: numbers outside a section: {s[:40]!r}")
            current.extend(s.split())
    n = int(head.get("DIMENSION", "0"))
    inst = Instance(
        name=head.get("NAME", Path(path).stem),
        type=head.get("TYPE", "").split()[0].upper() if head.get("TYPE") else "",
        dimension=n,
        edge_weight_type=head.get("EDGE_WEIGHT_TYPE", "").upper(),
        edge_weight_format=head.get("EDGE_WEIGHT_FORMAT", "").upper(),
        comment=head.get("COMMENT", ""),
    )
    if "NODE_COORD_SECTION" in sections:
        tok = sections["NODE_COORD_SECTION"]
        width = 4 if head.get("NODE_COORD_TYPE", "").upper() == "THREED_COORDS" else 3
        rows = np.array(tok, dtype=float).reshape(-1, width)
        coords = np.empty((n, 2))
        coords[rows[:, 0].astype(int) - 1] = rows[:, 1:3]
        inst.coords = coords
    if "EDGE_WEIGHT_SECTION" in sections:
        inst.weights = [float(t) for t in sections["EDGE_WEIGHT_SECTION"]]
    if "GTSP_SET_SECTION" in sections:
        inst.sets = _records(sections["GTSP_SET_SECTION"])
        want = int(head.get("GTSP_SETS", len(inst.sets)))
        if len(inst.sets) != want:
            raise ValueError(f"{path}: GTSP_SETS is {want} but {len(inst.sets)} sets were read")
    if "TOUR_SECTION" in sections:
        tour = []
        for t in sections["TOUR_SECTION"]:
            if int(t) == -1:
                break
            tour.append(int(t) - 1)
        inst.tour = tour
    return inst


def _records(tokens: list[str]) -> list[list[int]]:
    """GTSP_SET_SECTION: "<id> <node> ... -1" records, read by tokens."""
    sets: list[list[int]] = []
    i = 0
    while i < len(tokens):
        i += 1  # the set id
        members = []
        while int(tokens[i]) != -1:
            members.append(int(tokens[i]) - 1)
            i += 1
        i += 1
        sets.append(members)
    return sets


def read_tour(path: str | os.PathLike[str]) -> list[int]:
    """The 0-based node sequence of a TOUR file."""
    tour = read(path).tour
    if tour is None:
        raise ValueError(f"{path}: no TOUR_SECTION")
    return tour


def _explicit(inst: Instance) -> np.ndarray:
    n = inst.dimension
    w = inst.weights
    fmt = inst.edge_weight_format or "FULL_MATRIX"
    if fmt == "FULL_MATRIX":
        if len(w) == n * n + 1:  # SOP files repeat the dimension first
            w = w[1:]
        if len(w) != n * n:
            raise ValueError(f"{inst.name}: FULL_MATRIX needs {n * n} weights, got {len(w)}")
        return np.array(w).reshape(n, n)
    # Triangles: the (i, j) order in which each format lists its entries.
    rows = fmt.endswith("_ROW")
    upper = fmt.startswith("UPPER")
    diag = "_DIAG_" in fmt
    if fmt not in {
        f"{a}_{d}{b}" for a in ("UPPER", "LOWER") for d in ("", "DIAG_") for b in ("ROW", "COL")
    }:
        raise ValueError(f"{inst.name}: unsupported EDGE_WEIGHT_FORMAT {fmt}")
    # A column-wise upper triangle is a row-wise lower one, and vice versa.
    if not rows:
        upper = not upper
    pairs: list[Any] = []
    for i in range(n):
        js = range(i if diag else i + 1, n) if upper else range(i + 1 if diag else i)
        pairs.extend((i, j) for j in js)
    if len(w) != len(pairs):
        raise ValueError(f"{inst.name}: {fmt} needs {len(pairs)} weights, got {len(w)}")
    m = np.zeros((n, n))
    idx = np.array(pairs)
    m[idx[:, 0], idx[:, 1]] = w
    m[idx[:, 1], idx[:, 0]] = w
    return m


def distance_matrix(inst: Instance) -> np.ndarray:
    """TSPLIB's integer distances for the instance's EDGE_WEIGHT_TYPE, with a
    zero diagonal."""
    kind = inst.edge_weight_type
    if kind == "EXPLICIT":
        m = _explicit(inst)
    else:
        if inst.coords is None:
            raise ValueError(f"{inst.name}: {kind} needs a NODE_COORD_SECTION")
        x, y = inst.coords[:, 0], inst.coords[:, 1]
        if kind == "GEO":
            m = _geo(x, y)
        else:
            dx = x[:, None] - x[None, :]
            dy = y[:, None] - y[None, :]
            sq = dx * dx + dy * dy
            if kind == "EUC_2D":
                m = np.floor(np.sqrt(sq) + 0.5)
            elif kind == "CEIL_2D":
                m = np.ceil(np.sqrt(sq))
            elif kind == "ATT":
                r = np.sqrt(sq / 10.0)
                t = np.floor(r + 0.5)
                m = np.where(t < r, t + 1, t)
            else:
                raise ValueError(f"{inst.name}: unsupported EDGE_WEIGHT_TYPE {kind}")
    m = m.astype(np.int64)
    np.fill_diagonal(m, 0)
    return m


def _geo(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    pi = 3.141592
    rrr = 6378.388

    def rad(v: np.ndarray) -> np.ndarray:
        deg = np.trunc(v)
        return pi * (deg + 5.0 * (v - deg) / 3.0) / 180.0

    lat, lon = rad(x), rad(y)
    q1 = np.cos(lon[:, None] - lon[None, :])
    q2 = np.cos(lat[:, None] - lat[None, :])
    q3 = np.cos(lat[:, None] + lat[None, :])
    arg = np.clip(0.5 * ((1.0 + q1) * q2 - (1.0 - q1) * q3), -1.0, 1.0)
    return np.trunc(rrr * np.arccos(arg) + 1.0)


def tour_length(inst: Instance, tour: list[int]) -> int:
    """The length of the closed tour (0-based nodes) with TSPLIB distances."""
    m = inst.matrix
    return int(sum(m[tour[k], tour[(k + 1) % len(tour)]] for k in range(len(tour))))


# -- as missions ---------------------------------------------------------------


def _problem(
    inst: Instance, start: int, nodes: list[int], mission: str, description: str
) -> Problem:
    """Sites ``nodes`` (0-based) and ``home`` on node ``start``."""
    m = inst.matrix
    order = nodes + [start]
    costs = m[np.ix_(order, order)].astype(float)
    np.fill_diagonal(costs, 0.0)
    start_costs = m[start, order].astype(float)
    start_costs[-1] = 0.0
    return Problem(
        sites=[f"{_prefix(inst)}{v + 1}" for v in nodes] + ["home"],
        start_costs=start_costs,
        costs=costs,
        mission=mission,
        metadata={"name": inst.name, "description": description},
    )


def _prefix(inst: Instance) -> str:
    return "n" if inst.sets is not None else "c"


def tsp_problem(inst: Instance) -> Problem:
    """The TSP instance as a mission: ``c2 & ... & cn ; home`` from city 1."""
    nodes = list(range(1, inst.dimension))
    mission = " & ".join(f"c{v + 1}" for v in nodes) + " ; home"
    return _problem(
        inst,
        0,
        nodes,
        mission,
        f"TSPLIB {inst.name} as a mission: visit every city from city 1, then return "
        "to home (a site on city 1)",
    )


def gtsp_start_cluster(inst: Instance) -> int:
    """The index of the smallest cluster (the first of the smallest)."""
    sets = inst.sets
    assert sets is not None
    return min(range(len(sets)), key=lambda k: len(sets[k]))


def gtsp_problems(inst: Instance) -> list[tuple[int, Problem]]:
    """(start node, problem) for every node of the smallest cluster; the
    instance's optimum is the least optimum over them."""
    if inst.sets is None:
        raise ValueError(f"{inst.name}: not a GTSP instance (no GTSP_SET_SECTION)")
    first = gtsp_start_cluster(inst)
    others = [sorted(s) for k, s in enumerate(inst.sets) if k != first]
    nodes = [v for s in others for v in s]

    def group(s: list[int]) -> str:
        names = [f"n{v + 1}" for v in s]
        return names[0] if len(names) == 1 else "(" + " | ".join(names) + ")"

    mission = " & ".join(group(s) for s in others) + " ; home"
    out = []
    for start in sorted(inst.sets[first]):
        out.append(
            (
                start,
                _problem(
                    inst,
                    start,
                    nodes,
                    mission,
                    f"GTSPLIB {inst.name} as a mission: one node of every cluster from node "
                    f"{start + 1} (cluster {first + 1}), then return to home (a site on node {start + 1})",
                ),
            )
        )
    return out


def tour_cost_of_plan(inst: Instance, start: int, plan: list[str]) -> int:
    """The closed tour a mission plan visits: from ``start``, the first visit
    of each node in plan order, back to ``start``. Its length is >= the plan's
    cost only where shortcuts break the triangle inequality."""
    seen: list[int] = []
    for name in plan:
        v = start if name == "home" else int(name[1:]) - 1
        if v != start and v not in seen:
            seen.append(v)
    return tour_length(inst, [start] + seen)


def known_optima(root: Path | None = None) -> dict[str, dict[str, str]]:
    """optima.csv rows by instance name (keys: family, file, value, status, ...)."""
    root = root or benchmarks_dir()
    if root is None:
        raise FileNotFoundError(
            "the shared benchmarks (optima.csv) were not found; set MISSIONPLAN_BENCHMARKS"
        )
    with open(root / "optima.csv", newline="") as f:
        return {row["instance"]: row for row in csv.DictReader(f)}
