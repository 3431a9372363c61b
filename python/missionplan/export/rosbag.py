"""ROS 2 bags (MCAP storage) of a plan and of a simulated run, written with
``rosbags`` (pure Python, no ROS installation; extra ``missionplan[ros]``).

A plan's bag holds, all at time 0 and in the scenario's frame:

- ``/map`` nav_msgs/msg/OccupancyGrid: the map (0 free, 100 occupied, -1
  unknown), or the inline obstacles drawn into a grid when there is no map;
  ``/keepout_filter_mask`` the keepout mask when there is one;
- ``/plan`` nav_msgs/msg/Path: the route, every leg's poses in order;
- ``/sites`` geometry_msgs/msg/PoseArray: every site of the scenario, facing
  its heading (else the way the plan arrives there, else 0);
- ``/markers`` visualization_msgs/msg/MarkerArray: site labels (namespace
  ``site_labels``), avoided sites (``avoided``) and their keep-out discs
  (``keepout``).

A run's bag adds, at simulated time: ``/robot_pose``
geometry_msgs/msg/PoseStamped and ``/tf`` (frame -> ``base_link``) at every
step, ``/agents`` (people and other robots as cylinders, namespaces
``people`` and ``robots``) at every step, ``/visits`` (a marker at each site
as the robot reaches it), ``/plan`` again at each replan, and at the end
``/trajectory`` nav_msgs/msg/Path (where the robot went).

A path ending in ``.mcap`` gets one MCAP file (what Foxglove opens and
``ros2 bag play`` plays on Humble and later); any other path a rosbag2
folder (``metadata.yaml`` version 9, for Jazzy and later, and the MCAP
file). The bag embeds the message
definitions of ROS 2 Jazzy, which for these types are Humble's too (but for
one constant of Marker that Humble lacks).
"""

from __future__ import annotations

import math
import os
import shutil
import tempfile
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import InputError
from ..poses import arrival_yaw, leg_poses, normalize_angle, quaternion_from_yaw
from .files import check_writable, file_mode

__all__ = ["ExportUnavailable", "read_bag", "require_rosbags", "write_plan_bag", "write_run_bag"]

INSTALL = "pip install 'missionplan[ros]'"
# Marker types and actions (visualization_msgs/msg/Marker).
CYLINDER, TEXT = 3, 9
# The grid for a scenario without a map: at most this many cells a side.
_MAX_CELLS = 1000


class ExportUnavailable(InputError):
    """An optional dependency of an export is missing."""


def require_rosbags() -> None:
    try:
        import rosbags.rosbag2
        import rosbags.typesys  # noqa: F401
    except ImportError:
        raise ExportUnavailable.of(
            "--format rosbag2", f"writing ROS 2 bags needs the rosbags package: {INSTALL}"
        ) from None


def _typestore():
    from rosbags.typesys import Stores, get_typestore

    return get_typestore(Stores.ROS2_JAZZY)


class _Messages:
    """Builds messages from keyword values, every field not given at its
    zero value (so the same code fills Humble's and Jazzy's Marker)."""

    def __init__(self, typestore: Any) -> None:
        self.ts = typestore

    def make(self, typename: str, **values: Any) -> Any:
        fields = self.ts.fielddefs[typename][1]
        args = {}
        for name, (kind, spec) in fields:
            args[name] = values.pop(name) if name in values else self._zero(kind, spec)
        if values:
            raise TypeError(f"{typename} has no field(s) {sorted(values)}")
        return self.ts.types[typename](**args)

    def _zero(self, kind: int, spec: Any) -> Any:
        if kind == 1:  # base type
            t = spec[0]
            return "" if t == "string" else False if t == "bool" else 0.0 if "float" in t else 0
        if kind == 2:  # a message
            return self.make(spec)
        sub, length = spec
        if sub[0] == 1 and sub[1][0] != "string":
            dtype = np.bool_ if sub[1][0] == "bool" else np.dtype(_NUMPY[sub[1][0]])
            return np.zeros(length if kind == 3 else 0, dtype=dtype)
        return [self._zero(*sub) for _ in range(length if kind == 3 else 0)]

    # -- common messages ---------------------------------------------------------

    def header(self, frame: str, t_ns: int = 0) -> Any:
        return self.make("std_msgs/msg/Header", stamp=self.time(t_ns), frame_id=frame)

    def time(self, t_ns: int) -> Any:
        return self.make(
            "builtin_interfaces/msg/Time", sec=int(t_ns // 10**9), nanosec=int(t_ns % 10**9)
        )

    def pose(self, x: float, y: float, yaw: float) -> Any:
        qx, qy, qz, qw = quaternion_from_yaw(yaw)
        return self.make(
            "geometry_msgs/msg/Pose",
            position=self.make("geometry_msgs/msg/Point", x=float(x), y=float(y), z=0.0),
            orientation=self.make("geometry_msgs/msg/Quaternion", x=qx, y=qy, z=qz, w=qw),
        )

    def path(self, frame: str, poses: np.ndarray, t_ns: int = 0) -> Any:
        h = self.header(frame, t_ns)
        stamped = [
            self.make("geometry_msgs/msg/PoseStamped", header=h, pose=self.pose(*p)) for p in poses
        ]
        return self.make("nav_msgs/msg/Path", header=h, poses=stamped)

    def marker(
        self,
        frame: str,
        ns: str,
        mid: int,
        kind: int,
        x: float,
        y: float,
        scale: tuple[float, float, float],
        rgba: tuple[float, float, float, float],
        text: str = "",
        t_ns: int = 0,
        z: float = 0.0,
    ) -> Any:
        p = self.pose(x, y, 0.0)
        p.position.z = float(z)
        return self.make(
            "visualization_msgs/msg/Marker",
            header=self.header(frame, t_ns),
            ns=ns,
            id=int(mid),
            type=kind,
            action=0,
            pose=p,
            scale=self.make("geometry_msgs/msg/Vector3", x=scale[0], y=scale[1], z=scale[2]),
            color=self.make("std_msgs/msg/ColorRGBA", r=rgba[0], g=rgba[1], b=rgba[2], a=rgba[3]),
            text=text,
        )

    def markers(self, items: list[Any]) -> Any:
        return self.make("visualization_msgs/msg/MarkerArray", markers=items)

    def grid(
        self, frame: str, cells: np.ndarray, resolution: float, origin: tuple[float, float]
    ) -> Any:
        rows, cols = cells.shape
        info = self.make(
            "nav_msgs/msg/MapMetaData",
            resolution=float(resolution),
            width=int(cols),
            height=int(rows),
            origin=self.pose(origin[0], origin[1], 0.0),
        )
        data = np.ascontiguousarray(cells, dtype=np.int8).reshape(-1)
        return self.make(
            "nav_msgs/msg/OccupancyGrid", header=self.header(frame), info=info, data=data
        )


_NUMPY = {
    "int8": "int8",
    "uint8": "uint8",
    "byte": "uint8",
    "char": "uint8",
    "int16": "int16",
    "uint16": "uint16",
    "int32": "int32",
    "uint32": "uint32",
    "int64": "int64",
    "uint64": "uint64",
    "float32": "float32",
    "float64": "float64",
}

# -- what the bags hold --------------------------------------------------------------


def scenario_grid(sc: Any) -> tuple[np.ndarray, float, tuple[float, float]]:
    """(cells, resolution, origin) of the map, or of the inline obstacles
    drawn into a grid (boxes and polygons occupied, the rest free)."""
    if sc.map is not None:
        m = sc.map
        cells = np.array(m.cells, dtype=np.int8)
        res, origin = float(m.resolution), (float(m.origin[0]), float(m.origin[1]))
    else:
        xmin, ymin, xmax, ymax = (float(b) for b in sc.bounds)
        res = max(0.05, max(xmax - xmin, ymax - ymin) / _MAX_CELLS)
        cols, rows = max(1, math.ceil((xmax - xmin) / res)), max(1, math.ceil((ymax - ymin) / res))
        cells = np.zeros((rows, cols), dtype=np.int8)
        origin = (xmin, ymin)
    # Inline obstacles, also on top of a map.
    if sc.boxes or sc.polygons:
        rows, cols = cells.shape
        cx = origin[0] + (np.arange(cols) + 0.5) * res
        cy = origin[1] + (np.arange(rows) + 0.5) * res
        X, Y = np.meshgrid(cx, cy)
        for b in sc.boxes:
            cells[(b.xmin <= X) & (b.xmax >= X) & (b.ymin <= Y) & (b.ymax >= Y)] = 100
        for poly in sc.polygons:
            cells[_inside(np.asarray(poly.points, dtype=float), X, Y)] = 100
    return cells, res, origin


def _inside(poly: np.ndarray, X: np.ndarray, Y: np.ndarray) -> np.ndarray:
    """Even-odd test of the points (X, Y) against a polygon (V, 2)."""
    inside = np.zeros(X.shape, dtype=bool)
    for (x1, y1), (x2, y2) in zip(poly, np.roll(poly, -1, axis=0), strict=True):
        crosses = (y1 > Y) != (y2 > Y)
        with np.errstate(divide="ignore", invalid="ignore"):
            xs = x1 + (Y - y1) * (x2 - x1) / (y2 - y1)
        inside ^= crosses & (xs > X)
    return inside


def _site_yaws(sc: Any, visits: Iterable[Any]) -> dict[str, float]:
    yaws = {v.site: v.pose.yaw for v in visits}
    return {
        s.name: normalize_angle(s.heading) if s.heading is not None else yaws.get(s.name, 0.0)
        for s in sc.sites
    }


def _static_messages(m: _Messages, sc: Any, frame: str, visits: list[Any]):
    """(topic, type, message) of the map, sites and markers."""
    cells, res, origin = scenario_grid(sc)
    yield "/map", "nav_msgs/msg/OccupancyGrid", m.grid(frame, cells, res, origin)
    if sc.keepout is not None:
        k = sc.keepout
        yield (
            "/keepout_filter_mask",
            "nav_msgs/msg/OccupancyGrid",
            m.grid(frame, np.array(k.cells, dtype=np.int8), k.resolution, tuple(k.origin)),
        )
    yaws = _site_yaws(sc, visits)
    poses = [m.pose(s.x, s.y, yaws[s.name]) for s in sc.sites]
    yield (
        "/sites",
        "geometry_msgs/msg/PoseArray",
        m.make("geometry_msgs/msg/PoseArray", header=m.header(frame), poses=poses),
    )
    items = []
    for i, s in enumerate(sc.sites):
        avoided = s.name in sc.avoid
        label = s.name + (f" ({s.action})" if s.action else "") + (" (avoid)" if avoided else "")
        items.append(
            m.marker(
                frame,
                "site_labels",
                i,
                TEXT,
                s.x,
                s.y,
                (0.0, 0.0, 0.5),
                (1.0, 1.0, 1.0, 1.0),
                label,
                z=0.6,
            )
        )
    for i, name in enumerate(sc.avoid):
        s = sc.site(name)
        items.append(
            m.marker(
                frame, "avoided", i, CYLINDER, s.x, s.y, (0.4, 0.4, 0.4), (0.9, 0.1, 0.1, 1.0), name
            )
        )
        d = 2.0 * sc.keepout_radius
        items.append(
            m.marker(
                frame, "keepout", i, CYLINDER, s.x, s.y, (d, d, 0.05), (0.9, 0.1, 0.1, 0.3), name
            )
        )
    yield "/markers", "visualization_msgs/msg/MarkerArray", m.markers(items)


def _route(poses: list[np.ndarray]) -> np.ndarray:
    """The legs' poses end to end, without a leg's first point when it
    repeats the previous leg's last."""
    parts = [p for p in poses if len(p)]
    if not parts:
        return np.zeros((0, 3))
    out = [parts[0]]
    for p in parts[1:]:
        out.append(p[1:] if np.allclose(p[0, :2], out[-1][-1, :2]) else p)
    return np.concatenate(out)


# -- writing ---------------------------------------------------------------------------


class _Bag:
    """Writes topics through a rosbags writer; see :func:`_open_bag`."""

    LATCHED = ("/map", "/keepout_filter_mask", "/sites", "/markers")

    def __init__(self, writer: Any, typestore: Any) -> None:
        self.writer = writer
        self.ts = typestore
        self.msgs = _Messages(typestore)
        self.connections: dict[str, Any] = {}

    def write(self, topic: str, typename: str, msg: Any, t_ns: int = 0) -> None:
        conn = self.connections.get(topic)
        if conn is None:
            conn = self.writer.add_connection(
                topic, typename, typestore=self.ts, offered_qos_profiles=_qos(topic in self.LATCHED)
            )
            self.connections[topic] = conn
        self.writer.write(conn, int(t_ns), self.ts.serialize_cdr(msg, typename))


@contextmanager
def _open_bag(path: str | os.PathLike[str], field: str) -> Iterator[_Bag]:
    """A bag written into a temporary folder beside ``path`` and moved onto
    it (the bag's folder, or its one .mcap file) only when complete."""
    require_rosbags()
    from rosbags.rosbag2 import StoragePlugin, Writer

    ts = _typestore()
    target = check_writable(path, field)
    single = target.suffix.lower() == ".mcap"
    if not single and target.exists():
        raise InputError.of(
            field,
            f"cannot write {target}: it exists already (a rosbag2 folder is never overwritten)",
        )
    parent = target.parent if str(target.parent) else Path(".")
    try:
        staging = Path(tempfile.mkdtemp(dir=parent, prefix=f".{target.name}.", suffix=".tmp"))
    except OSError as e:
        raise InputError.of(field, f"cannot write {target}: {e.strerror or e}") from None
    try:
        folder = staging / (target.stem if single else target.name)
        writer = Writer(folder, version=9, storage_plugin=StoragePlugin.MCAP)
        writer.open()
        try:
            yield _Bag(writer, ts)
            writer.close()
        finally:
            writer.abort()  # after a failure; nothing left to do after close()
        try:
            if single:
                (mcap,) = folder.glob("*.mcap")
                os.chmod(mcap, file_mode())
                os.replace(mcap, target)
            else:
                os.rename(folder, target)
        except OSError as e:
            raise InputError.of(field, f"cannot write {target}: {e.strerror or e}") from None
    finally:
        shutil.rmtree(staging, ignore_errors=True)


def _qos(latched: bool) -> list[Any]:
    from rosbags.interfaces import (
        Qos,
        QosDurability,
        QosHistory,
        QosLiveliness,
        QosReliability,
        QosTime,
    )

    zero = QosTime(0, 0)
    return [
        Qos(
            QosHistory.KEEP_LAST,
            1 if latched else 10,
            QosReliability.RELIABLE,
            QosDurability.TRANSIENT_LOCAL if latched else QosDurability.VOLATILE,
            zero,
            zero,
            QosLiveliness.AUTOMATIC,
            zero,
            False,
        )
    ]


def write_plan_bag(planned: Any, path: str | os.PathLike[str], field: str = "output") -> None:
    """The plan's bag at ``path`` (see the module's text)."""
    sc = planned.scenario
    if not planned.valid:
        raise InputError.of(
            "mission", "no valid plan was found, so there is nothing to export", sc.path
        )
    check_writable(path, field)
    frame = planned.frame_id
    with _open_bag(path, field) as bag:
        for topic, typename, msg in _static_messages(bag.msgs, sc, frame, planned.visits):
            bag.write(topic, typename, msg)
        bag.write("/plan", "nav_msgs/msg/Path", bag.msgs.path(frame, _route(planned.leg_poses)))


def write_run_bag(result: Any, path: str | os.PathLike[str], field: str = "--bag") -> None:
    """A simulated run's bag (a :class:`~missionplan.sim.SimResult`): the
    plan's topics at time 0, then the robot, the people and robots, the
    visits and the replans at simulated time."""
    sc = result.scenario
    check_writable(path, field)
    frame = getattr(sc, "frame_id", "map")
    traj = np.asarray(result.trajectory, dtype=float)
    agents = np.asarray(result.agents, dtype=float)
    labels = list(result.agent_labels)
    radii = np.asarray(result.agent_radii, dtype=float)
    visits = list(result.metrics.visits)
    with _open_bag(path, field) as bag:
        m = bag.msgs
        for topic, typename, msg in _static_messages(m, sc, frame, []):
            bag.write(topic, typename, msg)
        for t, legs in result.guides:
            # The same poses as a plan's (missionplan.poses): the site's
            # heading, else the direction of arrival; the yaw carries over.
            poses = []
            yaw = 0.0
            for leg in legs:
                leg_path = np.asarray(leg.path, dtype=float)
                heading = sc.site(leg.name).heading if leg.name in sc.site_names else None
                yaw = arrival_yaw(leg_path, yaw) if heading is None else normalize_angle(heading)
                poses.append(leg_poses(leg_path, yaw))
            bag.write("/plan", "nav_msgs/msg/Path", m.path(frame, _route(poses), _ns(t)), _ns(t))
        pending = sorted(visits, key=lambda v: v[1])
        order = 0
        for k, (t, x, y, theta, _v, _w) in enumerate(traj):
            tn = _ns(t)
            h = m.header(frame, tn)
            bag.write(
                "/robot_pose",
                "geometry_msgs/msg/PoseStamped",
                m.make("geometry_msgs/msg/PoseStamped", header=h, pose=m.pose(x, y, theta)),
                tn,
            )
            q = m.pose(x, y, theta)
            tf = m.make(
                "geometry_msgs/msg/TransformStamped",
                header=h,
                child_frame_id="base_link",
                transform=m.make(
                    "geometry_msgs/msg/Transform",
                    translation=m.make("geometry_msgs/msg/Vector3", x=float(x), y=float(y), z=0.0),
                    rotation=q.orientation,
                ),
            )
            bag.write(
                "/tf",
                "tf2_msgs/msg/TFMessage",
                m.make("tf2_msgs/msg/TFMessage", transforms=[tf]),
                tn,
            )
            if len(labels):
                items = []
                for i, label in enumerate(labels):
                    ax, ay = agents[k, i]
                    d = 2.0 * float(radii[i])
                    robot = label.startswith("robot")
                    rgba = (0.2, 0.4, 0.9, 0.9) if robot else (1.0, 0.6, 0.1, 0.9)
                    items.append(
                        m.marker(
                            frame,
                            "robots" if robot else "people",
                            i,
                            CYLINDER,
                            ax,
                            ay,
                            (d, d, 1.0 if robot else 1.7),
                            rgba,
                            label,
                            tn,
                        )
                    )
                bag.write("/agents", "visualization_msgs/msg/MarkerArray", m.markers(items), tn)
            while pending and pending[0][1] <= t + 1e-9:
                name, tv = pending.pop(0)
                order += 1
                s = sc.site(name)
                items = [
                    m.marker(
                        frame,
                        "visits",
                        2 * order,
                        CYLINDER,
                        s.x,
                        s.y,
                        (0.5, 0.5, 0.1),
                        (0.1, 0.8, 0.2, 0.8),
                        name,
                        tn,
                    ),
                    m.marker(
                        frame,
                        "visits",
                        2 * order + 1,
                        TEXT,
                        s.x,
                        s.y,
                        (0.0, 0.0, 0.4),
                        (0.1, 0.8, 0.2, 1.0),
                        f"{order}. {name} at {tv:.1f} s",
                        tn,
                        z=1.0,
                    ),
                ]
                bag.write("/visits", "visualization_msgs/msg/MarkerArray", m.markers(items), tn)
        end = _ns(traj[-1, 0]) if len(traj) else 0
        bag.write(
            "/trajectory",
            "nav_msgs/msg/Path",
            m.path(frame, traj[:, 1:4] if len(traj) else np.zeros((0, 3)), end),
            end,
        )


def _ns(t: float) -> int:
    return round(float(t) * 1e9)


# -- reading ---------------------------------------------------------------------------


def read_bag(path: str | os.PathLike[str]) -> dict[str, list[tuple[int, str, Any]]]:
    """topic -> [(time in ns, type name, message), ...] of a bag this module
    wrote: an .mcap file or a rosbag2 folder. Types come from the bag's own
    message definitions."""
    require_rosbags()
    from rosbags.highlevel import AnyReader
    from rosbags.rosbag2.storage_mcap import McapReader
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    p = Path(path)
    out: dict[str, list[tuple[int, str, Any]]] = {}
    if p.is_dir():
        with AnyReader([p]) as reader:
            for conn, t, raw in reader.messages():
                out.setdefault(conn.topic, []).append(
                    (t, conn.msgtype, reader.deserialize(raw, conn.msgtype))
                )
        return out
    mcap = McapReader(p)
    mcap.open()
    try:
        ts = get_typestore(Stores.EMPTY)
        for conn in mcap.connections:
            ts.register(_types(conn.msgtype, conn.msgdef.data, get_types_from_msg))
        for conn, t, raw in mcap.messages(mcap.connections):
            out.setdefault(conn.topic, []).append(
                (t, conn.msgtype, ts.deserialize_cdr(raw, conn.msgtype))
            )
    finally:
        mcap.close()
    return out


def _types(msgtype: str, msgdef: str, parse: Any) -> dict[str, Any]:
    """The types of an MCAP ``ros2msg`` schema: the message, then each
    ``MSG: name`` block after a line of '='."""
    types: dict[str, Any] = {}
    blocks = msgdef.split("=" * 80 + "\n")
    types.update(parse(blocks[0], msgtype))
    for block in blocks[1:]:
        head, _, body = block.partition("\n")
        if head.startswith("MSG: "):
            types.update(parse(body, head[5:].strip()))
    return types
