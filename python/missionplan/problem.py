"""The matrix-level mission problem (``missionplan.problem/1``).

The problem JSON is read, checked and written by the core
(cpp/problem/ProblemIO.h, bound as ``_core.problem_from_dict``,
``_core.problem_from_json_text`` and ``_core.Problem.to_dict``), so every
front end says the same about the same file; this module keeps the
metadata and the Python API around it.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from . import _core
from .errors import InputError

SCHEMA = "missionplan.problem/1"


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
        fields: dict[str, Any] = {"schema": SCHEMA, "sites": sites}
        for key, value in (
            ("start_costs", start_costs),
            ("costs", costs),
            ("start", start),
            ("coordinates", coordinates),
            ("mission", mission),
        ):
            if value is not None:
                fields[key] = value
        fields["avoid"] = avoid
        core, _ = _core.problem_from_dict(fields)
        self._init(core, dict(metadata or {}))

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
        core, metadata = _core.problem_from_dict(data)
        return cls._from_core(core, metadata)

    @classmethod
    def from_json(cls, path: str | os.PathLike[str]) -> Problem:
        """Reads a problem file. Errors are InputError whose message starts
        with the path: ``"PATH: line L, column C: reason"`` for JSON syntax,
        ``"PATH: costs[2][1]: reason"`` for a bad field. A missing or
        unreadable file raises OSError."""
        name = os.fspath(path)
        with open(name, "rb") as f:
            text = f.read()
        try:
            core, metadata = _core.problem_from_json_text(text, name)
        except InputError as e:
            raise e.with_path(name) from None
        return cls._from_core(core, metadata)

    def to_dict(self) -> dict[str, Any]:
        """The problem in the spec's format (keys in the spec's order), with
        its metadata keys after them."""
        d = self._core.to_dict()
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
