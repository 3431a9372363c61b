"""``missionplan verify PROBLEM.json SITE...``: check a plan against a
problem's mission."""

from __future__ import annotations

import argparse
import json

from .._core import closest_name
from ..errors import InputError
from ..verify import verify
from .common import EXIT_OK, load_problem
from .outputs import write_stdout


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "verify",
        help="check a plan against a problem's mission",
        description="Check a plan (site names in the order visited) against the mission of a "
        "missionplan.problem/1 file: validity, cost and where each task is done.",
    )
    p.add_argument("problem", metavar="PROBLEM.json", help="problem file (missionplan.problem/1)")
    p.add_argument("sites", metavar="SITE", nargs="+", help="the plan: site names in order")
    p.add_argument(
        "--json",
        action="store_true",
        help="print the verification JSON (valid, cost, tasks_completed, completion, plan)",
    )
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    problem = load_problem(args.problem)
    for i, name in enumerate(args.sites):
        if problem.site_index(name) is None:
            guess = closest_name(name, problem.sites)
            hint = f"; did you mean '{guess}'?" if guess else ""
            raise InputError.of(
                f"SITE {i + 1}",
                f"unknown site '{name}' (not in {args.problem}'s \"sites\"){hint}",
            )
    v = verify(problem, args.sites)
    plan = list(args.sites[: v.length]) if v.valid else list(args.sites)
    if args.json:
        out = {
            "valid": v.valid,
            "cost": v.cost,
            "tasks_completed": v.tasks_completed,
            "completion": list(v.completion),
            "plan": plan,
        }
        write_stdout(json.dumps(out, indent=2, ensure_ascii=False) + "\n")
        return EXIT_OK
    lines = []
    if v.valid:
        lines.append(f"Valid: yes, cost {v.cost:g}")
        if v.length < len(args.sites):
            lines.append(f"Trimmed plan (after the last task is done): {' '.join(plan)}")
    else:
        k = problem.mission.num_tasks
        lines.append(f"Valid: no ({v.tasks_completed} of {k} tasks completed)")
        if v.visited_avoided:
            lines.append("An avoided site is visited before the mission is done.")
    for task, pos in zip(problem.mission.tasks, v.completion):
        if pos is None:
            where = "not done"
        elif pos == 0:
            where = "done before any visit"
        else:
            where = f"done at visit {pos} ({args.sites[(pos - 1) % len(args.sites)]})"
        lines.append(f"  task {task.index + 1} ({task.text}): {where}")
    write_stdout("\n".join(lines) + "\n")
    return EXIT_OK
