"""``missionplan export SCENARIO [--format F] [-o FILE]``: the scenario's
problem file (``problem``, the default: sites, computed costs, mission), or
its plan for a robot stack: ``nav2`` (FollowWaypoints goal or RViz panel
waypoints), ``vda5050`` (an order message), ``geojson`` (a Nav2 Route Server
graph with the route) or ``rosbag2`` (an MCAP bag). See docs/export.md."""

from __future__ import annotations

import argparse

from ..errors import InputError
from ..export import FORMATS, NAV2_LAYOUTS, export, export_text
from ..export.files import check_writable, write_text
from ..export.vda5050 import DEFAULT_VERSION, VERSIONS
from .common import EXIT_OK, add_config_flags, add_solver_flags
from .outputs import Output, check_outputs, write_stdout
from .plan import add_roadmap_flags, make_planner, solve_planner

# Option names of the Python exports -> the flags that set them.
_FLAGS = {
    "output": "--output",
    "format": "--format",
    "layout": "--layout",
    "vda_version": "--vda-version",
    "manufacturer": "--manufacturer",
    "serial_number": "--serial-number",
    "order_id": "--order-id",
    "timestamp": "--timestamp",
}


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "export",
        help="write a scenario's problem file, or its plan for Nav2, VDA 5050, ROS 2 bags",
        description="Build (or reuse) the scenario's roadmap and compute the travel costs; "
        "--format problem (the default) writes the missionplan.problem/1 file (`missionplan "
        "solve` on it gives the same plan as `missionplan plan` on the scenario with the same "
        "flags). The other formats solve the mission (with the same flags as `missionplan plan`) "
        "and write the plan: nav2 (a FollowWaypoints goal, or with --layout rviz the RViz "
        "panel's waypoint file), vda5050 (an order message), geojson (the roadmap as a Nav2 "
        "Route Server graph, with the route) or rosbag2 (an MCAP bag of map, route, sites and "
        "markers). Files are written whole or not at all. See docs/export.md.",
    )
    p.add_argument("scenario", metavar="SCENARIO", help="scenario file (see docs/scenarios.md)")
    p.add_argument(
        "--format",
        "-f",
        choices=FORMATS,
        default="problem",
        help="what to write (default: problem)",
    )
    p.add_argument(
        "-o",
        "--output",
        metavar="FILE",
        default="-",
        help="where to write it (default: stdout; rosbag2 needs a file: run.mcap, or "
        "a folder name for a rosbag2 folder)",
    )
    p.add_argument(
        "--layout",
        choices=NAV2_LAYOUTS,
        default="goal",
        help="nav2: a FollowWaypoints goal (default) or the RViz panel's waypoints",
    )
    p.add_argument(
        "--vda-version",
        choices=VERSIONS,
        default=DEFAULT_VERSION,
        help=f"vda5050: the standard's version (default {DEFAULT_VERSION})",
    )
    p.add_argument(
        "--manufacturer", default="missionplan", help="vda5050: the robot's manufacturer"
    )
    p.add_argument("--serial-number", default="robot1", help="vda5050: the robot's serial number")
    p.add_argument(
        "--order-id", help="vda5050: the order's id (default: from the scenario and the route)"
    )
    p.add_argument("--timestamp", help="vda5050: the header's time, ISO 8601 (default: now)")
    add_roadmap_flags(p)
    add_solver_flags(p)
    add_config_flags(p)
    p.set_defaults(run=run)


def _options(args: argparse.Namespace) -> dict[str, object]:
    if args.format == "nav2":
        return {"layout": args.layout}
    if args.format == "vda5050":
        return {
            "vda_version": args.vda_version,
            "manufacturer": args.manufacturer,
            "serial_number": args.serial_number,
            "order_id": args.order_id,
            "timestamp": args.timestamp,
        }
    return {}


def run(args: argparse.Namespace) -> int:
    try:
        return _run(args)
    except InputError as e:
        if e.field in _FLAGS and not e.path:
            raise e.with_field(_FLAGS[e.field]) from None
        raise


def _run(args: argparse.Namespace) -> int:
    to_stdout = args.output == "-"
    # What can fail without planning fails first.
    if args.format == "rosbag2":
        from ..export.rosbag import require_rosbags

        if to_stdout:
            raise InputError.of(
                "--output", "a rosbag2 export is binary: give a file name (-o run.mcap)"
            )
        require_rosbags()
    if not to_stdout:
        check_writable(args.output, "--output")
    # Never an input file of the command (the scenario, its map), checked
    # again once the scenario names them.
    outputs = [Output("--output", args.output, stdout_ok=True)]
    check_outputs(outputs, [args.scenario])
    if args.format == "problem":
        problem = make_planner(args, outputs).problem
        if to_stdout:
            write_stdout(problem.to_json() + "\n")
        else:
            write_text(args.output, problem.to_json() + "\n", "--output")
        return EXIT_OK
    planner = make_planner(args, outputs)
    if args.format == "vda5050" and not planner.scenario.map_id:
        raise InputError.of(
            "map name",
            "a VDA 5050 order needs a mapId and this scenario has no map file or 'map name:' "
            "entry: add 'map name: NAME'",
            planner.scenario.path,
        )
    planned = solve_planner(planner, args)
    options = _options(args)
    if to_stdout:
        write_stdout(export_text(planned, args.format, **options))
    else:
        export(planned, args.format, args.output, **options)
    return EXIT_OK
