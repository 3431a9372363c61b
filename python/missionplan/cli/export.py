"""``missionplan export SCENARIO -o problem.json``: the scenario as a
``missionplan.problem/1`` file with the computed travel costs, so any solver
(``missionplan solve``, ``missionplan-cli``) can run it."""

from __future__ import annotations

import argparse

from .common import EXIT_OK
from .outputs import Output, check_outputs, write_stdout, write_text
from .plan import add_roadmap_flags, make_planner


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "export",
        help="write a scenario's problem file (sites, computed costs, mission)",
        description="Build (or reuse) the scenario's roadmap, compute the travel costs and write "
        "the missionplan.problem/1 file. `missionplan solve` on it gives the same plan as "
        "`missionplan plan` on the scenario with the same flags.",
    )
    p.add_argument("scenario", metavar="SCENARIO", help="scenario file (see docs/scenarios.md)")
    p.add_argument("-o", "--output", metavar="FILE", default="-",
                   help="where to write the problem (default: stdout)")  # fmt: skip
    add_roadmap_flags(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    outputs = [Output("-o", args.output, stdout_ok=True)]
    check_outputs(outputs, [args.scenario])
    problem = make_planner(args, outputs).problem
    if args.output == "-":
        write_stdout(problem.to_json() + "\n")
    else:
        write_text(args.output, problem.to_json() + "\n", "-o")
    return EXIT_OK
