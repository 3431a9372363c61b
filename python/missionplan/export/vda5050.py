"""VDA 5050 order messages (versions 2.1.0 and 3.0.0): one order per plan.

Nodes are the start, the points of every leg's path and the sites, in the
order the robot passes them; edges join consecutive nodes. Sequence ids are
shared by nodes and edges as the standard defines them: nodes 0, 2, 4, ...,
the edge between nodes 2k and 2k + 2 has 2k + 1. Every node and edge is
released (the whole order is the base; there is no horizon).

``nodePosition`` has x, y, theta (the pose's yaw: a site's heading, else the
direction of arrival; along a path, the direction of travel) and ``mapId``
(the scenario's ``map name:``, else the map file's name). The work at a site
is the node's actions: the scenario's ``action`` as an action of that type,
then, for a dwell, a ``wait`` action with parameter ``duration`` (seconds).
Both are HARD (nothing else runs, the robot stands). ``wait`` and the site
actions are not among the standard's predefined actions: the robot's
factsheet must declare them.

Version differences: 2.1.0 edges name ``startNodeId`` and ``endNodeId``
and descriptions are ``nodeDescription``/``edgeDescription``/
``actionDescription``; 3.0.0 edges have no node ids (consecutive nodes in
sequence) and the descriptions are ``...Descriptor``.
"""

from __future__ import annotations

import datetime as dt
import hashlib
import json
from typing import Any

import numpy as np

from ..errors import InputError

__all__ = ["VERSIONS", "order"]

VERSIONS = ("2.1.0", "3.0.0")
DEFAULT_VERSION = "2.1.0"
# The keyword options of :func:`order` besides the version.
OPTIONS = ("manufacturer", "serial_number", "order_id", "header_id", "order_update_id", "timestamp")
# Path points closer than this to the previous node are not nodes of their own.
_SAME_PLACE = 1e-6


def order(
    planned: Any,
    version: str = DEFAULT_VERSION,
    *,
    manufacturer: str = "missionplan",
    serial_number: str = "robot1",
    order_id: str | None = None,
    header_id: int = 0,
    order_update_id: int = 0,
    timestamp: str | dt.datetime | None = None,
) -> dict[str, Any]:
    """The order message (a dict; ``json.dumps`` it). ``timestamp`` defaults
    to now (UTC); ``order_id`` to ``<scenario>-<hash of the route>``, the
    same for the same plan."""
    if version not in VERSIONS:
        raise InputError.of(
            "vda_version", f"unknown VDA 5050 version {version!r} (known: {', '.join(VERSIONS)})"
        )
    sc = planned.scenario
    if not planned.valid:
        raise InputError.of(
            "mission", "no valid plan was found, so there is nothing to export", sc.path
        )
    map_id = planned.map_name
    if not map_id:
        raise InputError.of(
            "map name",
            "a VDA 5050 order needs a mapId and this scenario has no map file or 'map name:' "
            "entry: add 'map name: NAME'",
            sc.path,
        )
    for field, value in (("manufacturer", manufacturer), ("serial_number", serial_number)):
        if not value:
            raise InputError.of(field, "must not be empty")
    v3 = version.startswith("3.")
    desc = "Descriptor" if v3 else "Description"
    nodes: list[dict[str, Any]] = []
    edges: list[dict[str, Any]] = []

    def add_node(
        node_id: str, x: float, y: float, yaw: float, text: str, actions: list[dict[str, Any]]
    ) -> None:
        seq = 2 * len(nodes)
        if nodes:
            prev = nodes[-1]
            px, py = prev["nodePosition"]["x"], prev["nodePosition"]["y"]
            edge: dict[str, Any] = {
                "edgeId": f"{prev['nodeId']}__{node_id}",
                "sequenceId": seq - 1,
                "released": True,
            }
            if not v3:
                edge["startNodeId"], edge["endNodeId"] = prev["nodeId"], node_id
            edge["length"] = float(np.hypot(x - px, y - py))
            edge["actions"] = []
            edges.append(edge)
        nodes.append(
            {
                "nodeId": node_id,
                "sequenceId": seq,
                f"node{desc}": text,
                "released": True,
                "nodePosition": {
                    "x": float(x),
                    "y": float(y),
                    "theta": float(yaw),
                    "mapId": map_id,
                },
                "actions": actions,
            }
        )

    start = planned.start_pose
    add_node("start", start.x, start.y, start.yaw, "the start", [])
    for leg, (visit, poses) in enumerate(zip(planned.visits, planned.leg_poses, strict=True)):
        last = np.array([nodes[-1]["nodePosition"]["x"], nodes[-1]["nodePosition"]["y"]])
        k = 0
        for x, y, yaw in poses[:-1]:
            if np.hypot(x - last[0], y - last[1]) <= _SAME_PLACE:
                continue
            k += 1
            add_node(
                f"leg{leg + 1}_p{k}", x, y, yaw, f"path point {k} on the way to {visit.site}", []
            )
            last = np.array([x, y])
        actions = []
        if visit.action:
            actions.append(
                {
                    "actionType": visit.action,
                    "actionId": f"visit{visit.order}_{visit.action}",
                    f"action{desc}": f"{visit.action} at site {visit.site}",
                    "blockingType": "HARD",
                }
            )
        if visit.dwell > 0:
            actions.append(
                {
                    "actionType": "wait",
                    "actionId": f"visit{visit.order}_wait",
                    f"action{desc}": f"stay {visit.dwell:g} s at site {visit.site}",
                    "blockingType": "HARD",
                    "actionParameters": [{"key": "duration", "value": float(visit.dwell)}],
                }
            )
        p = visit.pose
        add_node(visit.site, p.x, p.y, p.yaw, f"site {visit.site} (visit {visit.order})", actions)
    route = json.dumps([[n["nodeId"], n["nodePosition"]] for n in nodes], sort_keys=True)
    if order_id is None:
        stem = (sc.path or "scenario").replace("\\", "/").rsplit("/", 1)[-1].rsplit(".", 1)[0]
        order_id = f"{stem}-{hashlib.sha256(route.encode()).hexdigest()[:12]}"
    return {
        "headerId": int(header_id),
        "timestamp": _timestamp(timestamp),
        "version": version,
        "manufacturer": manufacturer,
        "serialNumber": serial_number,
        "orderId": order_id,
        "orderUpdateId": int(order_update_id),
        "nodes": nodes,
        "edges": edges,
    }


def _timestamp(t: str | dt.datetime | None) -> str:
    """ISO 8601 in UTC with milliseconds, ``YYYY-MM-DDTHH:mm:ss.fffZ``."""
    if t is None:
        t = dt.datetime.now(dt.UTC)
    elif isinstance(t, str):
        try:
            t = dt.datetime.fromisoformat(t)
        except ValueError:
            raise InputError.of(
                "timestamp", f"expected an ISO 8601 time such as 2026-01-31T08:00:00Z (got {t!r})"
            ) from None
    if t.tzinfo is None:
        t = t.replace(tzinfo=dt.UTC)
    t = t.astimezone(dt.UTC)
    return t.strftime("%Y-%m-%dT%H:%M:%S.") + f"{t.microsecond // 1000:03d}Z"
