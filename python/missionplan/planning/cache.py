"""The on-disk roadmap cache: one file per roadmap, keyed by everything that
shapes it (see :func:`missionplan.planning.planner.roadmap_key`), checked on
every read."""

from __future__ import annotations

import hashlib
import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

from .. import _core
from ..errors import InputError

__all__ = ["CACHE_EDGE_SAMPLES", "CACHE_FORMAT", "RoadmapCache", "default_cache_dir"]

# Bump when the meaning of a cached roadmap changes (the key also holds the
# core's version).
CACHE_FORMAT = 2
# First line of a cache file: this word, the key the roadmap was built for,
# the SHA-256 of the rest of the file (the core's roadmap text).
_CACHE_MAGIC = b"missionplan.roadmap-cache/2"
# Edges of a cached roadmap whose motion is checked against the workspace on
# load, 0 = all (every vertex and every edge length is always checked). All
# 17,187 edges of the office example take about 15 ms, a tenth of a build.
CACHE_EDGE_SAMPLES = 0


def default_cache_dir() -> Path:
    """``$MISSIONPLAN_CACHE_DIR``, else ``$XDG_CACHE_HOME/missionplan``, else
    ``~/.cache/missionplan``."""
    explicit = os.environ.get("MISSIONPLAN_CACHE_DIR")
    if explicit:
        return Path(explicit)
    xdg = os.environ.get("XDG_CACHE_HOME")
    base = Path(xdg) if xdg else Path.home() / ".cache"
    return base / "missionplan"


class RoadmapCache:
    """Roadmaps on disk, one ``<key>.roadmap`` file each: a header line with
    the key the roadmap was built for and the SHA-256 of the rest, then the
    core's exact text format. ``builds`` and ``hits`` count what :meth:`get`
    did, so a test can tell a rebuild from a reuse without timing.

    A file that fails any check (unreadable, another key, a checksum that
    does not match, a roadmap the core cannot parse, or one that does not
    fit the workspace: see :meth:`get`) is rebuilt and replaced, and the
    reason is added to ``notices`` (the command lines print them as
    warnings). A cache directory that cannot be written only costs the
    reuse. Concurrent writers are safe: each writes a temporary file and
    renames it into place."""

    def __init__(
        self, directory: str | os.PathLike[str] | None = None, enabled: bool = True
    ) -> None:
        if directory is not None and not os.fspath(directory):
            raise InputError.of("cache_dir", "is empty (give a directory, or no cache)")
        self.directory = Path(directory) if directory is not None else default_cache_dir()
        self.enabled = enabled
        self.builds = 0
        self.hits = 0
        self.notices: list[str] = []

    def path(self, key: str) -> Path:
        return self.directory / f"{key}.roadmap"

    def get(
        self,
        key: str,
        build: Callable[[], Any],
        check: Callable[[Any], str] | None = None,
    ) -> tuple[Any, bool]:
        """(roadmap, from_cache). ``check(roadmap)`` returns "" when a roadmap
        read from the cache fits what it will be used for, else the reason."""
        if self.enabled:
            p = self.path(key)
            if p.is_file():
                roadmap, reason = self._load(p, key)
                if roadmap is not None and check is not None:
                    reason = check(roadmap)
                    if reason:
                        reason = f"does not fit the map: {reason}"
                        roadmap = None
                if roadmap is not None:
                    self.hits += 1
                    return roadmap, True
                self.notices.append(f"roadmap cache {p}: {reason}; rebuilding it")
        roadmap = build()
        self.builds += 1
        if self.enabled:
            self._store(key, roadmap)
        return roadmap, False

    @staticmethod
    def _load(path: Path, key: str) -> tuple[Any, str]:
        """(roadmap, "") or (None, why the file cannot be used)."""
        try:
            data = path.read_bytes()
        except OSError as e:
            return None, f"cannot be read ({e.strerror or e})"
        header, newline, body = data.partition(b"\n")
        fields = header.split(b" ")
        if not newline or len(fields) != 3 or fields[0] != _CACHE_MAGIC:
            return None, "is not a roadmap cache file of this version"
        if fields[1] != key.encode():
            return None, "was built for another scenario (its key differs)"
        if fields[2] != hashlib.sha256(body).hexdigest().encode():
            return None, "is corrupt (its checksum does not match)"
        try:
            return _core.Roadmap.from_bytes(body), ""
        except (InputError, ValueError) as e:
            return None, f"cannot be parsed ({e})"

    def _store(self, key: str, roadmap: Any) -> None:
        try:
            self.directory.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=self.directory, suffix=".tmp")
            try:
                body = roadmap.to_bytes()
                header = b" ".join(
                    [_CACHE_MAGIC, key.encode(), hashlib.sha256(body).hexdigest().encode()]
                )
                with os.fdopen(fd, "wb") as f:
                    f.write(header + b"\n" + body)
                    f.flush()
                    os.fsync(f.fileno())
                os.replace(tmp, self.path(key))
            finally:
                if os.path.exists(tmp):
                    os.unlink(tmp)
        except (OSError, InputError):
            pass  # a read-only cache: plan anyway
