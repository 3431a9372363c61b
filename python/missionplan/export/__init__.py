"""Exports of a plan for robot stacks: Nav2 (FollowWaypoints goal, RViz panel
waypoints), VDA 5050 orders, Nav2 Route Server graphs (GeoJSON), ROS 2 bags
(MCAP), and the missionplan.problem/1 file. See docs/export.md.

>>> planned = mp.plan_scenario("examples/depot.mission")        # doctest: +SKIP
>>> planned.export("nav2", "plan.yaml")                          # doctest: +SKIP
>>> planned.export("vda5050", "order.json", vda_version="3.0.0") # doctest: +SKIP

Every file is written to a temporary file beside the target and renamed onto
it when complete, so a failed export leaves no partial file behind.
"""

from __future__ import annotations

import json
import os
from typing import Any

from ..errors import InputError
from .files import write_text

__all__ = ["FORMATS", "export", "export_text"]

FORMATS = ("problem", "nav2", "vda5050", "geojson", "rosbag2")
# Formats that are text (the others are written to a file only).
_TEXT = ("problem", "nav2", "vda5050", "geojson")
NAV2_LAYOUTS = ("goal", "rviz")


def _check_format(format: str) -> None:
    if format not in FORMATS:
        raise InputError.of(
            "format", f"unknown export format {format!r} (known: {', '.join(FORMATS)})"
        )


def export_text(planned: Any, format: str, **options: Any) -> str:
    """The export as text (every format but ``rosbag2``). ``options``:
    ``layout`` for nav2 (``goal`` or ``rviz``); ``vda_version``,
    ``manufacturer``, ``serial_number``, ``order_id``, ``timestamp`` for
    vda5050."""
    _check_format(format)
    if format == "rosbag2":
        raise InputError.of("output", "a rosbag2 export is binary: give a file name (run.mcap)")
    if format == "problem":
        _no_options(format, options)
        return planned.problem.to_json() + "\n"
    if format == "nav2":
        from . import nav2

        layout = options.pop("layout", "goal")
        _no_options(format, options)
        if layout not in NAV2_LAYOUTS:
            raise InputError.of(
                "layout", f"unknown nav2 layout {layout!r} (known: {', '.join(NAV2_LAYOUTS)})"
            )
        return nav2.goal_yaml(planned) if layout == "goal" else nav2.rviz_yaml(planned)
    if format == "vda5050":
        from . import vda5050

        version = options.pop("vda_version", vda5050.DEFAULT_VERSION)
        unknown = set(options) - set(vda5050.OPTIONS)
        if unknown:
            _no_options(format, {k: options[k] for k in unknown})
        return json.dumps(vda5050.order(planned, version, **options), indent=2) + "\n"
    _no_options(format, options)
    return geojson_text(planned.to_geojson())


def geojson_text(doc: dict[str, Any]) -> str:
    """A FeatureCollection with one feature a line (as compact as JSON and
    still readable line by line)."""
    head = {k: v for k, v in doc.items() if k != "features"}
    lines = [json.dumps(f, separators=(",", ":"), ensure_ascii=False) for f in doc["features"]]
    text = json.dumps(head, ensure_ascii=False)[:-1] + ', "features": [\n'
    return text + ",\n".join(lines) + "\n]}\n"


def export(planned: Any, format: str, path: str | os.PathLike[str], **options: Any) -> None:
    """Writes the export to ``path`` (atomically; ``options`` as for
    :func:`export_text`)."""
    _check_format(format)
    if format == "rosbag2":
        from .rosbag import write_plan_bag

        _no_options(format, options)
        write_plan_bag(planned, path)
        return
    if format != "problem" and not planned.valid:
        raise InputError.of(
            "mission",
            "no valid plan was found, so there is nothing to export",
            planned.scenario.path,
        )
    write_text(path, export_text(planned, format, **options))


def _no_options(format: str, options: dict[str, Any]) -> None:
    if options:
        raise InputError.of(min(options), f"not an option of the {format} export")
