"""Occupancy-grid maps in the ROS map_server format, and Nav2 keepout masks.

A map is a YAML file beside an image (PGM or PNG)::

    image: office.pgm          # relative to the YAML file
    resolution: 0.05           # metres per pixel
    origin: [0.0, 0.0, 0.0]    # pose of the lower-left pixel: x, y, yaw (yaw must be 0)
    negate: 0                  # 1: white is occupied
    occupied_thresh: 0.65
    free_thresh: 0.25
    mode: trinary              # or scale, raw

Each pixel gets an occupancy as map_server computes it: ``p = (255 - v) /
255`` (``v / 255`` with ``negate``), averaged over the colour channels; a
pixel is *occupied* when ``p > occupied_thresh``, *free* when ``p <
free_thresh`` and *unknown* otherwise (a fully transparent pixel is unknown
too). In ``raw`` mode the pixel value is the occupancy in percent (``p = v /
100``; values above 100 are unknown), compared with the same thresholds.
``scale`` classifies exactly like ``trinary``: the in-between values it
would keep are not traversable either. The robot may drive only on free
cells: unknown cells are obstacles.

A keepout mask (Nav2's KeepoutFilter) is the same format; its occupied
(black) cells mark where the robot's centre must not go, its free and
unknown cells impose nothing.

Image row 0 is the top of the map; the arrays here have row 0 at the
*bottom* (row i covers y in [oy + i * res, oy + (i + 1) * res)), which is what
:class:`missionplan._core.Workspace` expects.

Errors are :class:`MapError` (an :class:`~missionplan.InputError`) whose
message starts with ``FILE:LINE:COLUMN:`` where the YAML says where.
"""

from __future__ import annotations

import hashlib
import math
import os
import re
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .errors import FileError

__all__ = ["FREE", "OCCUPIED", "UNKNOWN", "MapError", "OccupancyMap", "load_keepout", "load_map"]

FREE = 0
OCCUPIED = 100
UNKNOWN = -1

_MODES = ("trinary", "scale", "raw")
_KNOWN_KEYS = (
    "image",
    "resolution",
    "origin",
    "negate",
    "occupied_thresh",
    "free_thresh",
    "mode",
)
DEFAULT_OCCUPIED_THRESH = 0.65
DEFAULT_FREE_THRESH = 0.25


class MapError(FileError):
    """A missing or malformed map file; ``line`` and ``column`` (1-based) say
    where in ``path`` when known."""

    @classmethod
    def at(
        cls,
        path: str,
        reason: str,
        line: int | None = None,
        column: int | None = None,
        field: str = "",
    ) -> MapError:
        where = path
        if line is not None:
            where += f":{line}"
            if column is not None:
                where += f":{column}"
        text = f"{field}: {reason}" if field else reason
        return cls(f"{where}: {text}", field, reason, path, line, column)


@dataclass(frozen=True, eq=False)
class OccupancyMap:
    """A classified grid, row 0 at the bottom.

    ``cells`` holds ``FREE`` (0), ``OCCUPIED`` (100) or ``UNKNOWN`` (-1) per
    cell (int8, shape (rows, cols)). ``content_hash`` is the SHA-256 of the
    YAML text and the image bytes: the same map under another name has the
    same hash.
    """

    cells: np.ndarray
    resolution: float
    origin: tuple[float, float]
    yaml_path: str | None = None
    image_path: str | None = None
    mode: str = "trinary"
    negate: bool = False
    occupied_thresh: float = DEFAULT_OCCUPIED_THRESH
    free_thresh: float = DEFAULT_FREE_THRESH
    content_hash: str = field(default="", repr=False)

    @property
    def shape(self) -> tuple[int, int]:
        return (int(self.cells.shape[0]), int(self.cells.shape[1]))

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) in metres."""
        rows, cols = self.shape
        ox, oy = self.origin
        return (ox, oy, ox + cols * self.resolution, oy + rows * self.resolution)

    @property
    def free(self) -> np.ndarray:
        return self.cells == FREE

    @property
    def occupied(self) -> np.ndarray:
        return self.cells == OCCUPIED

    @property
    def unknown(self) -> np.ndarray:
        return self.cells == UNKNOWN

    @property
    def blocked(self) -> np.ndarray:
        """uint8, 1 where the robot may not drive (occupied or unknown): the
        array for ``Workspace.add_occupancy_grid``."""
        return (self.cells != FREE).astype(np.uint8)

    @property
    def marked(self) -> np.ndarray:
        """uint8, 1 on occupied cells only: the array for
        ``Workspace.add_keepout_grid`` when this map is a keepout mask."""
        return (self.cells == OCCUPIED).astype(np.uint8)

    def cell_of(self, x: float, y: float) -> tuple[int, int] | None:
        """(row, col) of the cell holding (x, y), or None off the map."""
        ox, oy = self.origin
        col = math.floor((x - ox) / self.resolution)
        row = math.floor((y - oy) / self.resolution)
        rows, cols = self.shape
        if 0 <= row < rows and 0 <= col < cols:
            return (row, col)
        return None

    def value_at(self, x: float, y: float) -> int | None:
        """FREE, OCCUPIED or UNKNOWN at (x, y), or None off the map."""
        rc = self.cell_of(x, y)
        return None if rc is None else int(self.cells[rc])


def classify(
    pixels: np.ndarray,
    *,
    mode: str = "trinary",
    negate: bool = False,
    occupied_thresh: float = DEFAULT_OCCUPIED_THRESH,
    free_thresh: float = DEFAULT_FREE_THRESH,
    alpha: np.ndarray | None = None,
) -> np.ndarray:
    """map_server's classification of grey values (2-D uint8, any row order)
    into FREE / OCCUPIED / UNKNOWN (int8, same shape)."""
    # The rule applied to the 256 grey values once, then looked up: one byte
    # per pixel instead of two float64 copies of the image.
    v = np.arange(256, dtype=np.float64)
    if mode == "raw":
        p = v / 100.0
        unknown = v > 100
    else:
        p = v / 255.0 if negate else (255.0 - v) / 255.0
        unknown = np.zeros(v.shape, dtype=bool)
    lut = np.full(v.shape, UNKNOWN, dtype=np.int8)
    lut[p < free_thresh] = FREE
    lut[p > occupied_thresh] = OCCUPIED
    lut[unknown] = UNKNOWN
    out = lut[np.asarray(pixels, dtype=np.uint8)]
    if alpha is not None and mode != "raw":
        out[alpha == 0] = UNKNOWN
    return out


def load_map(yaml_path: str | os.PathLike[str]) -> OccupancyMap:
    """Reads a map_server map (YAML + image). Raises :class:`MapError`."""
    path = os.fspath(yaml_path)
    text, raw = _read_yaml_text(path)
    data, marks = _parse_yaml(path, text)
    info = _fields(path, data, marks)
    image_path = os.path.join(os.path.dirname(path), info["image"])
    pixels, alpha, image_bytes = _read_image(path, image_path, marks.get("image"))
    cells = classify(
        pixels,
        mode=info["mode"],
        negate=info["negate"],
        occupied_thresh=info["occupied_thresh"],
        free_thresh=info["free_thresh"],
        alpha=alpha,
    )
    digest = hashlib.sha256()
    digest.update(raw)
    digest.update(b"\0")
    digest.update(image_bytes)
    return OccupancyMap(
        cells=np.ascontiguousarray(np.flipud(cells)),
        resolution=info["resolution"],
        origin=info["origin"],
        yaml_path=path,
        image_path=image_path,
        mode=info["mode"],
        negate=info["negate"],
        occupied_thresh=info["occupied_thresh"],
        free_thresh=info["free_thresh"],
        content_hash=digest.hexdigest(),
    )


def load_keepout(yaml_path: str | os.PathLike[str]) -> OccupancyMap:
    """Reads a Nav2 keepout mask (the same format); use ``.marked``."""
    return load_map(yaml_path)


# -- reading ------------------------------------------------------------------


# The largest map YAML file read (a map_server YAML is a few lines; the image
# beside it has its own bounds).
MAX_YAML_BYTES = 2**20


def _read_yaml_text(path: str) -> tuple[str, bytes]:
    if os.path.isdir(path):
        raise MapError.at(path, "is a directory, not a map YAML file")
    try:
        with open(path, "rb") as f:
            raw = f.read(MAX_YAML_BYTES + 1)
    except FileNotFoundError:
        raise MapError.at(path, "map file not found") from None
    except OSError as e:
        raise MapError.at(path, f"cannot read the map file: {e.strerror or e}") from None
    if len(raw) > MAX_YAML_BYTES:
        raise MapError.at(path, f"larger than {MAX_YAML_BYTES // 2**20} MiB: not a map YAML file")
    try:
        return raw.decode("utf-8"), raw
    except UnicodeDecodeError as e:
        raise MapError.at(path, f"not a text (UTF-8) YAML file (byte {e.start})") from None


def _yaml_loader() -> type:
    """PyYAML's SafeLoader, also reading numbers as YAML 1.2 (and ROS's
    yaml-cpp) write them: ``5e-2``, ``1E3``, ``0e0`` (YAML 1.1 wants a dot and
    a signed exponent, so PyYAML reads those as strings)."""
    import yaml

    class Loader(yaml.SafeLoader):
        pass

    Loader.add_implicit_resolver(
        "tag:yaml.org,2002:float",
        re.compile(r"^[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?$"),
        list("-+0123456789."),
    )
    return Loader


def _parse_yaml(path: str, text: str) -> tuple[Any, dict[str, tuple[int, int]]]:
    import yaml

    loader = _yaml_loader()
    try:
        node = yaml.compose(text, Loader=loader)
        data = yaml.load(text, Loader=loader)  # a SafeLoader
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        reason = f"malformed YAML: {e.problem or e.context}"
        if mark is not None:
            raise MapError.at(path, reason, mark.line + 1, mark.column + 1) from None
        raise MapError.at(path, reason) from None
    except yaml.YAMLError as e:
        raise MapError.at(path, f"malformed YAML: {e}") from None
    if not isinstance(data, dict) or not isinstance(node, yaml.MappingNode):
        raise MapError.at(
            path, "expected a map_server YAML mapping (image, resolution, origin, ...)"
        )
    marks: dict[str, tuple[int, int]] = {}
    for key_node, value_node in node.value:
        if isinstance(key_node.value, str):
            marks[key_node.value] = (
                value_node.start_mark.line + 1,
                value_node.start_mark.column + 1,
            )
            marks["key:" + key_node.value] = (
                key_node.start_mark.line + 1,
                key_node.start_mark.column + 1,
            )
    return data, marks


def _fields(path: str, data: dict, marks: dict[str, tuple[int, int]]) -> dict[str, Any]:
    def fail(key: str, reason: str) -> MapError:
        line, col = marks.get(key, (None, None))
        return MapError.at(path, reason, line, col, field=key)

    for key in data:
        if key not in _KNOWN_KEYS:
            line, col = marks.get("key:" + str(key), (None, None))
            raise MapError.at(
                path,
                f"unknown key {key!r} (a map_server map has {', '.join(_KNOWN_KEYS)})",
                line,
                col,
            )
    for key in ("image", "resolution", "origin"):
        if key not in data:
            raise MapError.at(path, f"missing required key {key!r}")

    image = data["image"]
    if not isinstance(image, str) or not image.strip():
        raise fail("image", "expected the image file name")
    try:
        image.encode("utf-8")
    except UnicodeEncodeError:
        raise fail("image", f"not a usable file name: {image!r}") from None
    if "\0" in image:
        raise fail("image", f"not a usable file name (a NUL character): {image!r}")

    def number(key: str, default: float | None = None) -> float:
        value = data.get(key, default)
        if (
            isinstance(value, bool)
            or not isinstance(value, int | float)
            or not math.isfinite(value)
        ):
            raise fail(key, f"expected a number, got {value!r}")
        return float(value)

    resolution = number("resolution")
    if resolution <= 0:
        raise fail("resolution", f"must be > 0 metres per pixel (got {resolution:g})")

    origin = data["origin"]
    if not isinstance(origin, list) or len(origin) not in (2, 3):
        raise fail("origin", f"expected [x, y, yaw], got {origin!r}")
    for v in origin:
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
            raise fail("origin", f"expected [x, y, yaw] numbers, got {origin!r}")
    if len(origin) == 3 and origin[2] != 0:
        raise fail("origin", f"a rotated map (yaw {origin[2]:g}) is not supported; yaw must be 0")

    negate = data.get("negate", 0)
    if negate not in (0, 1) or isinstance(negate, float):
        raise fail("negate", f"expected 0 or 1, got {negate!r}")

    occ = number("occupied_thresh", DEFAULT_OCCUPIED_THRESH)
    free = number("free_thresh", DEFAULT_FREE_THRESH)
    if not 0.0 <= occ <= 1.0:
        raise fail("occupied_thresh", f"must be between 0 and 1 (got {occ:g})")
    if not 0.0 <= free <= 1.0:
        raise fail("free_thresh", f"must be between 0 and 1 (got {free:g})")
    if free > occ:
        raise fail("free_thresh", f"must be <= occupied_thresh ({free:g} > {occ:g})")

    mode = data.get("mode", "trinary")
    if mode not in _MODES:
        raise fail("mode", f"expected one of {', '.join(_MODES)}, got {mode!r}")

    return {
        "image": image,
        "resolution": resolution,
        "origin": (float(origin[0]), float(origin[1])),
        "negate": bool(negate),
        "occupied_thresh": occ,
        "free_thresh": free,
        "mode": mode,
    }


def _read_image(
    yaml_path: str, image_path: str, mark: tuple[int, int] | None
) -> tuple[np.ndarray, np.ndarray | None, bytes]:
    line, col = mark if mark else (None, None)
    try:
        with open(image_path, "rb") as f:
            data = f.read()
    except FileNotFoundError:
        raise MapError.at(
            yaml_path, f"image file not found: {image_path}", line, col, field="image"
        ) from None
    except OSError as e:
        raise MapError.at(
            yaml_path, f"cannot read the image {image_path}: {e.strerror or e}", line, col, "image"
        ) from None
    import io
    import warnings

    from PIL import Image, UnidentifiedImageError

    from . import _core

    max_pixels = _core.limits["map_pixels"]
    try:
        with warnings.catch_warnings():
            # Our own limit (below) is lower than Pillow's bomb check.
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            im_cm = Image.open(io.BytesIO(data))
        with im_cm as im:
            # The header's size, before anything is decoded.
            width, height = im.size
            if width * height > max_pixels:
                raise MapError.at(
                    image_path,
                    f"the image is {width} x {height} = {width * height} pixels; the limit is "
                    f"{max_pixels} (map_pixels, docs/limits.md)",
                )
            im.load()
            bands = im.getbands()
            alpha = None
            if "A" in bands:
                alpha = np.asarray(im.getchannel("A"))
            if im.mode in ("I;16", "I;16B", "I;16L", "I", "F"):
                raise MapError.at(
                    image_path, f"unsupported image mode {im.mode} (expected 8-bit grey or colour)"
                )
            if im.mode in ("L", "LA", "P", "PA", "1"):
                grey = np.asarray(im.convert("L"), dtype=np.uint8)
            else:
                # The rounded mean of the three channels, in integers: a
                # third's fraction is never one half, so (sum + 1) // 3 is
                # exactly rint(mean) with a quarter of the float's memory.
                rgb = np.asarray(im.convert("RGB"))
                total = rgb.sum(axis=2, dtype=np.uint16)
                del rgb
                total += 1
                total //= 3
                grey = total.astype(np.uint8)
    except UnidentifiedImageError:
        raise MapError.at(
            image_path, "not an image Pillow can read (PGM or PNG expected)"
        ) from None
    except Image.DecompressionBombError:
        raise MapError.at(
            image_path, f"the image has more than {max_pixels} pixels (map_pixels, docs/limits.md)"
        ) from None
    except MapError:
        raise
    except (OSError, ValueError) as e:
        raise MapError.at(image_path, f"cannot decode the image: {e}") from None
    if grey.ndim != 2 or grey.size == 0:
        raise MapError.at(image_path, "the image is empty")
    return grey, alpha, data
