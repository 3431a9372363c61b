"""What a solve returns (``missionplan.result/1``)."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from typing import Any

from . import _core

SCHEMA = "missionplan.result/1"  # the core writes it (cpp/solve/ResultIO.h)

_SOLVER_NAMES = {
    "ga": "genetic algorithm",
    "exact": "Dijkstra over product states",
    "ucs": "uniform-cost search (the paper's baseline)",
}


@dataclass(frozen=True)
class HistoryEntry:
    """One generation of the convergence history (GA), or one report of an
    exact solver. ``best_cost`` is ``math.inf`` until a valid plan is found."""

    generation: int
    best_cost: float
    best_tasks_completed: int
    valid_count: int
    elapsed: float
    evaluations: int

    @classmethod
    def _from_core(cls, p: _core.Progress) -> HistoryEntry:
        return cls(
            p.generation,
            p.best_cost,
            p.best_tasks_completed,
            p.valid_count,
            p.elapsed,
            p.evaluations,
        )


@dataclass(frozen=True)
class Result:
    """A solver's answer.

    ``plan`` is the trimmed plan (site names, up to where the last task is
    done); ``cost`` is its cost, or ``None`` when no valid plan was found.
    ``optimal`` is True only when a solver proved it, ``proved_infeasible``
    only when a solver proved no valid plan exists. ``selected_by`` is
    ``"auto"`` when ``solver="auto"`` chose ``solver``, else ``None``.
    """

    plan: list[str]
    plan_indices: list[int]
    cost: float | None
    valid: bool
    optimal: bool
    proved_infeasible: bool
    tasks_completed: int
    num_tasks: int
    solver: str
    seed: int
    time_s: float
    evaluations: int
    states: int
    generations: int
    interrupted: bool
    stop_reason: str
    leg_costs: list[float] = field(repr=False)
    history: list[HistoryEntry] = field(default_factory=list, repr=False)
    selected_by: str | None = None
    #: Seconds from the start to the first valid plan the solver held (the
    #: GA's is usually in its first population); None without a valid plan.
    first_valid_s: float | None = None

    @classmethod
    def _from_core(
        cls, r: _core.SolverResult, problem: Any, selected_by: str | None = None
    ) -> Result:
        plan_indices = list(r.plan)
        sites = problem.sites
        valid = bool(r.valid) and math.isfinite(r.cost)
        return cls(
            plan=[sites[i] for i in plan_indices],
            plan_indices=plan_indices,
            cost=float(r.cost) if valid else None,
            valid=valid,
            optimal=bool(r.optimal),
            proved_infeasible=bool(r.proved_infeasible) and not valid,
            tasks_completed=int(r.tasks_completed),
            num_tasks=problem.mission.num_tasks,
            solver=r.solver,
            seed=int(r.seed),
            time_s=float(r.time_s),
            evaluations=int(r.evaluations),
            states=int(r.states),
            generations=int(r.generations),
            interrupted=bool(r.interrupted),
            stop_reason=r.stop_reason,
            leg_costs=problem.leg_costs(plan_indices),
            history=[HistoryEntry._from_core(p) for p in r.history],
            selected_by=selected_by,
            first_valid_s=float(r.first_valid_s) if valid and r.first_valid_s >= 0 else None,
        )

    def is_feasible(self) -> bool:
        """Whether the plan satisfies the mission."""
        return self.valid

    def to_dict(self) -> dict[str, Any]:
        """The result JSON as a dict: the spec's keys in the spec's order, then
        the extensions, exactly as ``missionplan-cli`` writes them (the core's
        writer, cpp/solve/ResultIO.h)."""
        return _core.result_to_dict(self)

    def to_json(self, indent: int | None = 2) -> str:
        return json.dumps(self.to_dict(), indent=indent, ensure_ascii=False)

    def summary(self) -> str:
        """A readable multi-line report: the plan with each leg's cost and the
        total, the solver, the time, and whether the plan is proved optimal."""
        lines: list[str] = []
        if self.valid:
            visits = len(self.plan)
            lines.append(
                f"Plan: {visits} visit{'s' if visits != 1 else ''}, total cost {_num(self.cost)}"
            )
        else:
            lines.append(
                f"No valid plan found: the best plan completes {self.tasks_completed} "
                f"of {self.num_tasks} task{'s' if self.num_tasks != 1 else ''}."
            )
        if self.plan:
            width = max(len(s) for s in self.plan)
            num_w = len(str(len(self.plan)))
            legs = [_num(c) for c in self.leg_costs]
            leg_w = max(len(c) for c in legs)
            for i, (site, leg) in enumerate(zip(self.plan, legs), start=1):
                origin = "  (from the start)" if i == 1 else ""
                lines.append(f"  {i:>{num_w}}. {site:<{width}}  {leg:>{leg_w}}{origin}")
            total = _num(sum(self.leg_costs))
            label = "total" if self.valid else "so far"
            pad = num_w + 2 + width + 2
            lines.append(f"  {label:<{pad}}{total:>{leg_w}}")
        elif self.valid:
            lines.append("  (nothing to visit: the mission holds at the start)")
        details = [f"{self.solver} ({_SOLVER_NAMES.get(self.solver, self.solver)})"]
        if self.solver == "ga":
            details += [f"seed {self.seed}", f"{self.generations} generations"]
            details.append(f"{self.evaluations} evaluations")
        else:
            details.append(f"{self.evaluations} states expanded, {self.states} stored")
        if self.selected_by:
            details.append(f"chosen by {self.selected_by}")
        details.append(f"{self.time_s:.3f} s")
        lines.append("Solver: " + ", ".join(details))
        if self.valid:
            lines.append("Optimal: yes (proved)" if self.optimal else "Optimal: not proved")
        elif self.proved_infeasible:
            lines.append("Infeasible: proved that no valid plan exists")
        if self.stop_reason:
            lines.append(f"Stopped: {self.stop_reason}")
        if self.interrupted:
            lines.append("Interrupted: this is the best plan found so far.")
        return "\n".join(lines)

    def __str__(self) -> str:
        return self.summary()


def _num(x: float | None) -> str:
    if x is None:
        return "none"
    return f"{x:.6g}" if not float(x).is_integer() or abs(x) >= 1e15 else f"{int(x)}"
