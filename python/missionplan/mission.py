"""The mission language, compiled by the core (never by a second parser in
Python): ``compile_mission(text, sites, avoid=())`` gives a :class:`Mission`
of :class:`Task` objects (text, atoms, warnings, and the compiled program as
a :class:`Formula` tree, ``task.formula``); ``mission.rest_after(visits)``
says what is left of it after a prefix of visits (:class:`MissionRest`).
:func:`fold_formula` walks a formula bottom-up."""

from __future__ import annotations

from collections.abc import Callable
from typing import TypeVar

from ._core import Formula, Mission, MissionRest, Task, compile_mission

__all__ = ["Formula", "Mission", "MissionRest", "Task", "compile_mission", "fold_formula"]

T = TypeVar("T")


def fold_formula(formula: Formula, combine: Callable[[Formula, list[T]], T]) -> T:
    """``combine(node, results of its operands)`` for every node of
    ``formula``, operands first; returns the root's result. Without
    recursion: a long chain ``a & b & c & ...`` nests as deep as it is long."""
    results: list[T] = []
    work: list[tuple[Formula, int]] = [(formula, -1)]
    while work:
        node, n = work.pop()
        if n < 0:
            ops = node.operands
            work.append((node, len(ops)))
            work.extend((op, -1) for op in reversed(ops))
        else:
            args = results[len(results) - n :]
            del results[len(results) - n :]
            results.append(combine(node, args))
    return results[0]
