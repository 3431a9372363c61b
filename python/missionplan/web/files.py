"""The files the page may read and write: only inside the served folder (the
scenario's), never outside it (no ``..``, no absolute paths, no symbolic
link that leads out), and only up to a size limit."""

from __future__ import annotations

import os
import tempfile

from ..errors import InputError

__all__ = ["MAX_FILE_BYTES", "list_files", "read_text", "resolve", "write_text"]

MAX_FILE_BYTES = 2 * 2**20  # a scenario or a map YAML the page reads or writes
MAX_LISTED = 500
_SKIP_DIRS = {".git", ".venv", "build", "node_modules", "__pycache__"}


def resolve(root: str, rel: object, field: str = "path") -> str:
    """The real path of ``rel`` inside ``root``; InputError (naming
    ``field``) for anything that would leave it."""
    if not isinstance(rel, str) or not rel.strip():
        raise InputError.of(field, "expected a file name relative to the served folder")
    if "\x00" in rel or os.path.isabs(rel) or rel.startswith(("\\", "~")):
        raise InputError.of(field, f"{rel!r} is not a path inside the served folder")
    parts = rel.replace("\\", "/").split("/")
    if ".." in parts:
        raise InputError.of(field, f"{rel!r} leaves the served folder ('..' is not allowed)")
    real_root = os.path.realpath(root)
    full = os.path.realpath(os.path.join(real_root, rel))
    if os.path.commonpath([real_root, full]) != real_root:
        raise InputError.of(field, f"{rel!r} leads outside the served folder")
    return full


def relative(root: str, full: str) -> str:
    return os.path.relpath(os.path.realpath(full), os.path.realpath(root)).replace(os.sep, "/")


def read_text(root: str, rel: object, field: str = "path") -> str:
    full = resolve(root, rel, field)
    if not os.path.isfile(full):
        raise InputError.of(field, f"{rel}: no such file in the served folder")
    if os.path.getsize(full) > MAX_FILE_BYTES:
        raise InputError.of(field, f"{rel}: larger than {MAX_FILE_BYTES // 2**20} MiB")
    try:
        with open(full, encoding="utf-8") as f:
            return f.read()
    except UnicodeDecodeError as e:
        raise InputError.of(field, f"{rel}: not a UTF-8 text file (byte {e.start})") from None


def write_text(root: str, rel: object, text: str, suffix: str = ".mission") -> str:
    """Writes ``text`` to ``rel`` (which must end in ``suffix``) atomically;
    returns the path written, relative to the root."""
    if isinstance(rel, str) and not rel.endswith(suffix):
        raise InputError.of("path", f"{rel!r}: a scenario file's name must end in {suffix}")
    full = resolve(root, rel)
    folder = os.path.dirname(full)
    if not os.path.isdir(folder):
        raise InputError.of("path", f"{rel}: the folder {relative(root, folder)} does not exist")
    if os.path.isdir(full):
        raise InputError.of("path", f"{rel} is a folder")
    data = text.encode("utf-8")
    if len(data) > MAX_FILE_BYTES:
        raise InputError.of("text", f"larger than {MAX_FILE_BYTES // 2**20} MiB")
    fd, tmp = tempfile.mkstemp(dir=folder, suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, full)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return relative(root, full)


def list_files(root: str) -> dict[str, list[str]]:
    """Scenario files (``*.mission``) and map YAML files under the root, at
    most three folders deep."""
    real_root = os.path.realpath(root)
    scenarios: list[str] = []
    maps: list[str] = []
    base_depth = real_root.rstrip(os.sep).count(os.sep)
    for folder, dirs, names in os.walk(real_root):
        dirs[:] = sorted(d for d in dirs if d not in _SKIP_DIRS and not d.startswith("."))
        if folder.count(os.sep) - base_depth >= 3:
            dirs[:] = []
        for n in sorted(names):
            rel = relative(real_root, os.path.join(folder, n))
            if n.endswith(".mission"):
                scenarios.append(rel)
            elif n.endswith((".yaml", ".yml")):
                maps.append(rel)
        if len(scenarios) + len(maps) > MAX_LISTED:
            break
    return {"scenarios": scenarios[:MAX_LISTED], "maps": maps[:MAX_LISTED]}
