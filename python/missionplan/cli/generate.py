"""``missionplan generate --sites N --seed S [--shape SHAPE] [-o problem.json]``:
write a random, satisfiable mission problem (random Euclidean sites)."""

from __future__ import annotations

import argparse

from ..errors import InputError
from .common import EXIT_OK
from .outputs import Output, check_outputs, write_stdout, write_text


def add_parser(sub: argparse._SubParsersAction) -> None:
    from ..bench.generator import SHAPES

    p = sub.add_parser(
        "generate",
        help="write a random mission problem",
        description="Write a random missionplan.problem/1 file: N sites placed uniformly on a "
        "square, and a mission that reads like errands (tour: visit all, then the dock; "
        "and-of-ors: one conjunction of either-groups; errand: a sequence of small AND / OR "
        "tasks; mixed: errands with atleast, negations, avoided sites and a return to the "
        "dock). The same flags always give the same file; every mission is satisfiable.",
    )
    p.add_argument("--sites", type=int, required=True, metavar="N", help="number of sites")
    p.add_argument("--seed", type=int, default=1, help="random seed (default: 1)")
    p.add_argument(
        "--shape", choices=SHAPES, default="errand", help="mission shape (default: errand)"
    )
    p.add_argument(
        "--side",
        type=float,
        default=100.0,
        metavar="L",
        help="sites lie on an L x L square (default: 100)",
    )
    p.add_argument(
        "--map",
        metavar="MAP.yaml",
        help="write a scenario file (docs/scenarios.md) with the start and the sites at random "
        "free places of this ROS map instead of a problem file",
    )
    p.add_argument(
        "--robot-radius",
        type=float,
        default=0.3,
        metavar="R",
        help="with --map: the robot's radius in metres (default: 0.3)",
    )
    p.add_argument("-o", "--output", metavar="FILE", help="output file (default: stdout)")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from .. import _core
    from ..bench.generator import random_problem

    if args.sites < 1:
        raise InputError.of("--sites", f"must be >= 1 (got {args.sites})")
    max_sites = _core.limits["sites"]
    if args.sites > max_sites:
        raise InputError.of("--sites", f"must be at most {max_sites} (got {args.sites})")
    if args.seed < 0:
        raise InputError.of("--seed", f"must be >= 0 (got {args.seed})")
    if not args.side > 0:
        raise InputError.of("--side", f"must be > 0 (got {args.side})")
    check_outputs([Output("-o", args.output)], [args.map])
    if args.map:
        return _scenario(args)
    try:
        problem = random_problem(args.sites, args.seed, args.shape, args.side)
    except ValueError as e:
        raise _as_flag_error(e) from None
    if args.output:
        write_text(args.output, problem.to_json() + "\n", "-o")
    else:
        write_stdout(problem.to_json() + "\n")
    return EXIT_OK


def _scenario(args: argparse.Namespace) -> int:
    import os

    from ..bench.mapgen import scenario_text

    if not args.robot_radius > 0:
        raise InputError.of("--robot-radius", f"must be > 0 (got {args.robot_radius})")
    ref = args.map
    if args.output:  # the scenario names its map relative to itself
        ref = os.path.relpath(
            os.path.abspath(args.map), os.path.dirname(os.path.abspath(args.output))
        )
    try:
        text = scenario_text(
            args.map, args.sites, args.seed, args.shape, args.robot_radius, map_ref=ref
        )
    except ValueError as e:
        raise _as_flag_error(e) from None
    if args.output:
        write_text(args.output, text, "-o")
    else:
        write_stdout(text)
    return EXIT_OK


def _as_flag_error(e: ValueError) -> InputError:
    """The generator's error under the flag that caused it: its own fields
    (``num_sites``, ``seed``, ``shape``) are flags; the problem's fields are
    not (``coordinates[0]`` means the side was too large, anything else names
    what was generated from ``--sites``)."""
    field = getattr(e, "field", "")
    reason = getattr(e, "reason", None)
    if not field:
        field, _, reason = str(e).partition(": ")
    flag = field.replace("num_", "")
    if flag in ("sites", "seed", "shape", "side", "robot_radius", "map"):
        return InputError.of("--" + flag.replace("_", "-"), reason or str(e))
    if field.startswith(("coordinates", "start")):
        return InputError.of("--side", f"the generated {field} is invalid: {reason}")
    return InputError.of("--sites", f"cannot generate this problem ({field}: {reason})")
