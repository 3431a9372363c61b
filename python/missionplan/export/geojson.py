"""The roadmap as a Nav2 Route Server graph (GeoJSON), with the plan's route,
and a reader for such graphs.

The layout is the one ``nav2_route``'s GeoJSON loader reads: a
``FeatureCollection`` whose ``Point`` features are nodes (``properties.id``,
``properties.frame``, coordinates ``[x, y]`` in metres, to 0.1 mm) and whose
``MultiLineString`` (or ``LineString``) features are directed edges
(``properties.id``, ``startid``, ``endid``, ``cost``). A roadmap edge is
drivable both ways, so it becomes two edges. Edges that enter a keep-out
region (the keepout mask, or the disc around an avoided site) are left out.
The nodes at the start and the sites carry ``metadata`` with their name (and
heading, dwell and action when the scenario gives them).

The loader takes *every* ``LineString`` feature for an edge, so the plan's
route (a ``LineString`` through the legs' points) sits in a feature of type
``GeometryCollection``, which the loader skips and GIS tools still draw.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import InputError

__all__ = ["RouteGraph", "read_route_graph", "route_graph"]

_DIGITS = 4
# The CRS line of navigation2's own graphs (the coordinates are map metres).
_CRS = {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::3857"}}


def route_graph(planned: Any, workspace: Any) -> dict[str, Any]:
    """The GeoJSON document (a dict). ``workspace`` is the scenario's
    :class:`~missionplan._core.Workspace` (for the keep-out regions)."""
    sc = planned.scenario
    if not planned.valid:
        raise InputError.of(
            "mission", "no valid plan was found, so there is nothing to export", sc.path
        )
    rm = planned.roadmap
    vertices = np.asarray(rm.vertices, dtype=float).reshape(-1, 2)
    edges = np.asarray(rm.edges, dtype=np.int64).reshape(-1, 2)
    lengths = np.asarray(rm.edge_lengths, dtype=float)
    discs = [(*sc.site(a).point, sc.keepout_radius) for a in sc.avoid]
    if len(edges):
        blocked = np.asarray(
            workspace.segments_enter_keepout(vertices[edges[:, 0]], vertices[edges[:, 1]], discs)
        )
        edges, lengths = edges[~blocked], lengths[~blocked]
    frame = planned.frame_id
    named = _named_vertices(sc, vertices)
    # To 0.1 mm: the file stays small, and Nav2 gets what its maps resolve.
    vertices = np.round(vertices, _DIGITS)
    lengths = np.round(lengths, _DIGITS)
    features: list[dict[str, Any]] = []
    for i, (x, y) in enumerate(vertices):
        props: dict[str, Any] = {"id": i, "frame": frame}
        if i in named:
            props["metadata"] = named[i]
        features.append(_feature(props, {"type": "Point", "coordinates": [float(x), float(y)]}))
    next_id = len(vertices)
    for (a, b), length in zip(edges.tolist(), lengths.tolist(), strict=True):
        for s, e in ((a, b), (b, a)):
            props = {"id": next_id, "startid": s, "endid": e, "cost": float(length)}
            coords = [[[float(c) for c in vertices[s]], [float(c) for c in vertices[e]]]]
            features.append(_feature(props, {"type": "MultiLineString", "coordinates": coords}))
            next_id += 1
    route: list[list[float]] = [[round(float(c), _DIGITS) for c in sc.start]]
    for leg in planned.legs:
        for x, y in np.asarray(leg, dtype=float).reshape(-1, 2):
            p = [round(float(x), _DIGITS), round(float(y), _DIGITS)]
            if p != route[-1]:
                route.append(p)
    features.append(
        _feature(
            {"name": "route", "frame": frame, "plan": planned.plan, "cost": planned.cost},
            {
                "type": "GeometryCollection",
                "geometries": [{"type": "LineString", "coordinates": route}],
            },
        )
    )
    name = os.path.splitext(os.path.basename(sc.path or "scenario"))[0]
    return {"type": "FeatureCollection", "name": f"{name}_graph", "crs": _CRS, "features": features}


def _feature(props: dict[str, Any], geometry: dict[str, Any]) -> dict[str, Any]:
    return {"type": "Feature", "properties": props, "geometry": geometry}


def _named_vertices(sc: Any, vertices: np.ndarray) -> dict[int, dict[str, Any]]:
    """Roadmap vertex -> metadata of the start or site at its place (the
    roadmap holds them as vertices)."""
    out: dict[int, dict[str, Any]] = {}
    points = [("start", sc.start, sc.start_heading, 0.0, None)]
    points += [(s.name, s.point, s.heading, s.dwell, s.action) for s in sc.sites]
    for name, (x, y), heading, dwell, action in points:
        d = np.hypot(vertices[:, 0] - x, vertices[:, 1] - y) if len(vertices) else np.array([])
        if not d.size or d.min() > 1e-9:
            continue
        meta = out.setdefault(int(d.argmin()), {})
        # Two names at one place (a dock at the start): "start,DOCK".
        meta["name"] = f"{meta['name']},{name}" if "name" in meta else name
        if heading is not None:
            meta["heading"] = float(heading)
        if dwell:
            meta["dwell"] = float(dwell)
        if action:
            meta["action"] = action
    return out


# -- reading -----------------------------------------------------------------------


@dataclass
class RouteGraph:
    """A Route Server graph as its loader sees it: ``nodes`` id -> (x, y,
    frame, metadata); ``edges`` id -> (startid, endid, cost or None,
    metadata, operations); ``other`` the features it skips."""

    nodes: dict[int, tuple[float, float, str, dict[str, Any]]] = field(default_factory=dict)
    edges: dict[int, tuple[int, int, float | None, dict[str, Any], dict[str, Any]]] = field(
        default_factory=dict
    )
    other: list[dict[str, Any]] = field(default_factory=list)

    def successors(self, node: int) -> list[int]:
        return [e for (s, e, *_rest) in self.edges.values() if s == node]

    def route(self) -> list[tuple[float, float]] | None:
        """The LineString of a feature named ``route`` among the skipped
        ones (missionplan's exports), or None."""
        for f in self.other:
            if (f.get("properties") or {}).get("name") == "route":
                g = f["geometry"]
                lines = [g] if g.get("type") == "LineString" else g.get("geometries", [])
                for line in lines:
                    if line.get("type") == "LineString":
                        return [(float(x), float(y)) for x, y, *_ in line["coordinates"]]
        return None


def read_route_graph(path: str | os.PathLike[str]) -> RouteGraph:
    """Reads a Route Server GeoJSON graph with the rules of nav2_route's
    loader: ``Point`` features are nodes, ``MultiLineString`` and
    ``LineString`` features edges whose ``startid`` and ``endid`` must be
    node ids; other features are skipped. Raises :class:`InputError` naming
    the file and the feature for what the loader would reject."""
    where = str(path)
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except json.JSONDecodeError as e:
        raise InputError.of("", f"not JSON: {e.msg} at line {e.lineno}", where) from None
    features = doc.get("features") if isinstance(doc, dict) else None
    if doc.get("type") != "FeatureCollection" or not isinstance(features, list):
        raise InputError.of("features", "expected a FeatureCollection with features", where)
    g = RouteGraph()
    edges = []
    for i, f in enumerate(features):
        kind = ((f or {}).get("geometry") or {}).get("type")
        if kind == "Point":
            props = f.get("properties") or {}
            nid = _uint(props.get("id"), f"features[{i}].properties.id", where)
            coords = f["geometry"].get("coordinates") or []
            if len(coords) < 2 or not all(isinstance(c, int | float) for c in coords[:2]):
                raise InputError.of(f"features[{i}].geometry.coordinates", "expected [x, y]", where)
            g.nodes[nid] = (
                float(coords[0]),
                float(coords[1]),
                str(props.get("frame", "")),
                props.get("metadata") or {},
            )
        elif kind in ("MultiLineString", "LineString"):
            edges.append((i, f))
        else:
            g.other.append(f)
    if not g.nodes or not edges:
        raise InputError.of("features", "the graph has no nodes or no edges", where)
    for i, f in edges:
        props = f.get("properties") or {}
        ids = [
            _uint(props.get(k), f"features[{i}].properties.{k}", where)
            for k in ("id", "startid", "endid")
        ]
        for k, nid in zip(("startid", "endid"), ids[1:], strict=True):
            if nid not in g.nodes:
                raise InputError.of(f"features[{i}].properties.{k}", f"no node has id {nid}", where)
        cost = props.get("cost")
        if cost is not None and not (isinstance(cost, int | float) and math.isfinite(cost)):
            raise InputError.of(f"features[{i}].properties.cost", "expected a number", where)
        g.edges[ids[0]] = (
            ids[1],
            ids[2],
            None if cost is None else float(cost),
            props.get("metadata") or {},
            props.get("operations") or {},
        )
    return g


def _uint(v: Any, field_name: str, where: str) -> int:
    if isinstance(v, bool) or not isinstance(v, int) or v < 0:
        raise InputError.of(field_name, f"expected an unsigned integer id (got {v!r})", where)
    return v
