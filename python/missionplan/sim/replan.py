"""Planning the rest of a mission again, mid-run, without a blocked site.

*The rest of the mission* after the robot has visited ``t(1..m)`` comes from
the core (``Mission.rest_after``, cpp/mission/MissionRest.h): by the spec's
satisfaction rule the tasks completed so far are dropped; the current task
(the first not completed) keeps the atoms seen since the previous task was
completed, each replaced by *true* in the task's formula and the constants
folded away (atoms are monotone, so this is exact: the task is true on
``seen + later visits`` iff the rewritten task is true on the later visits);
the later tasks are unchanged. The rest, a mission text (``;``-separated,
fully parenthesised), is compiled by the core as a new
:class:`~missionplan.Problem`, with the blocked sites added to ``avoid`` and
the start costs measured from the robot's current position.

Satisfying the rest after ``t(1..m)`` is the same as the whole visit sequence
satisfying the original mission, which the simulation checks at the end
with :func:`missionplan.verify` against the original problem.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import InputError
from ..planning import finite_costs
from ..problem import Problem
from ..solve import solve
from .navigator import Leg

__all__ = ["ReplanOutcome", "Replanner", "rest_of_mission"]


@dataclass
class RestOfMission:
    """``text`` the remaining mission (None when the mission is complete);
    ``completed`` the number of tasks already done; ``seen`` the atoms of
    the current task already visited; ``impossible`` True when the current
    task can no longer be made true (a negated atom already seen)."""

    text: str | None
    completed: int
    seen: list[str] = field(default_factory=list)
    impossible: bool = False


def rest_of_mission(problem: Problem, visits: list[str]) -> RestOfMission:
    """What is left of ``problem``'s mission after the robot visited
    ``visits`` (in order): the core's :meth:`Mission.rest_after`."""
    rest = problem.mission.rest_after(visits)
    if rest.done:
        return RestOfMission(None, rest.current)
    seen = sorted(rest.seen)
    if rest.impossible:
        return RestOfMission(None, rest.current, seen, impossible=True)
    return RestOfMission(rest.text, rest.current, seen)


@dataclass
class ReplanOutcome:
    """A new plan for the rest (``legs``, ``plan``, ``cost``) or, when the
    rest cannot be done, ``legs`` None and ``reason``."""

    blocked: str
    time: float
    mission: str | None
    legs: list[Leg] | None
    plan: list[str] = field(default_factory=list)
    cost: float | None = None
    reason: str = ""

    def describe(self) -> str:
        if self.legs is None:
            return f"t={self.time:.1f} s: {self.blocked} blocked; {self.reason}"
        return (
            f"t={self.time:.1f} s: {self.blocked} blocked; the rest ({self.mission}) planned "
            f"again without it: {' '.join(self.plan) or '(nothing left)'}"
            + (f", cost {self.cost:.2f}" if self.cost is not None else "")
        )


class Replanner:
    """Plans the rest of a scenario's mission from the robot's position,
    with the core's cost computation and solver, on the planner's roadmap."""

    def __init__(
        self,
        planner: Any,
        problem: Problem,
        *,
        solver: str = "auto",
        seed: int = 1,
        **solve_kwargs: Any,
    ) -> None:
        self.planner = planner
        self.problem = problem
        self.solver = solver
        self.seed = seed
        self.solve_kwargs = solve_kwargs

    def _costs_from(self, positions: list[tuple[float, float]]) -> Any:
        last: InputError | None = None
        for pos in positions:
            try:
                return self.planner.costs_from(pos)
            except InputError as e:
                last = e
        raise last or InputError.of("position", "no position to plan from")

    def replan(
        self,
        t: float,
        positions: list[tuple[float, float]],
        visits: list[str],
        excluded: list[str],
        blocked: str,
    ) -> ReplanOutcome:
        """The rest of the mission after ``visits``, without the ``excluded``
        sites, from the first of ``positions`` the core accepts."""
        rest = rest_of_mission(self.problem, visits)
        if rest.impossible:
            return ReplanOutcome(
                blocked, t, None, None, reason="the current task can no longer be made true"
            )
        if rest.text is None:
            return ReplanOutcome(blocked, t, None, [], reason="nothing left to do")
        try:
            c = self._costs_from(positions)
        except InputError as e:
            return ReplanOutcome(blocked, t, rest.text, None, reason=f"cannot plan from here: {e}")
        start_costs, costs = finite_costs(c.start_costs, c.costs)
        avoid = list(dict.fromkeys(list(self.problem.avoid) + list(excluded)))
        names = self.problem.sites
        try:
            problem = Problem(names, start_costs, costs, rest.text, avoid)
        except InputError as e:
            return ReplanOutcome(
                blocked,
                t,
                rest.text,
                None,
                reason=f"the rest cannot be done without {blocked}: {e.reason}",
            )
        bad = problem.mission.first_unsatisfiable_task
        if bad is not None:
            task = problem.mission.task(bad).text
            return ReplanOutcome(
                blocked,
                t,
                rest.text,
                None,
                reason=f"the rest cannot be done without {', '.join(excluded)}: "
                f"task {task!r} cannot be made true",
            )
        try:
            result = solve(problem, solver=self.solver, seed=self.seed, **self.solve_kwargs)
        except InputError as e:
            return ReplanOutcome(
                blocked,
                t,
                rest.text,
                None,
                reason=f"the rest cannot be done without {blocked}: {e.reason}",
            )
        if not result.valid:
            return ReplanOutcome(
                blocked,
                t,
                rest.text,
                None,
                reason=f"the rest cannot be done without {blocked}: no valid plan found",
            )
        legs = []
        prev = None
        for i in result.plan_indices:
            path = c.start_paths[i] if prev is None else c.paths[prev][i]
            legs.append(Leg(names[i], np.asarray(path, dtype=float)))
            prev = i
        return ReplanOutcome(blocked, t, rest.text, legs, list(result.plan), result.cost)
