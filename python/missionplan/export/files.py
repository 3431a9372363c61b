"""Writing an export without leaving a partial file behind: everything goes
to a temporary file beside the target, which is renamed onto it only once
complete (a bag's folder works the same way, in ``rosbag``). A failure removes the temporary and leaves any earlier
file at the target untouched."""

from __future__ import annotations

import os
import stat
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from ..errors import InputError

__all__ = ["atomic_file", "check_writable", "file_mode", "write_text"]


def check_writable(path: str | os.PathLike[str], field: str = "output") -> Path:
    """The output path, after checking that it can be created: its folder
    exists and is a folder, and the path itself is not a folder. Raises
    :class:`~missionplan.InputError` naming ``field`` otherwise."""
    p = Path(path)
    folder = p.parent if str(p.parent) else Path(".")
    if not folder.exists():
        raise InputError.of(field, f"cannot write {p}: the folder {folder} does not exist")
    if not folder.is_dir():
        raise InputError.of(field, f"cannot write {p}: {folder} is not a folder")
    if p.is_dir():
        raise InputError.of(field, f"cannot write {p}: it is a folder")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise InputError.of(field, f"cannot write {p}: the folder {folder} is not writable")
    return p


def _os_error(p: Path, e: OSError, field: str) -> InputError:
    return InputError.of(field, f"cannot write {p}: {e.strerror or e}")


@contextmanager
def atomic_file(path: str | os.PathLike[str], field: str = "output") -> Iterator[Path]:
    """``with atomic_file(path) as tmp:`` write ``tmp``; on success it
    replaces ``path``, on any error it is removed. A device or pipe
    (``/dev/null``, ``/dev/full``) is written directly: renaming onto it
    would replace the device node itself."""
    p = check_writable(path, field)
    try:
        special = stat.S_ISCHR(os.stat(p).st_mode) or stat.S_ISFIFO(os.stat(p).st_mode)
    except OSError:
        special = False
    if special:
        try:
            yield p
        except OSError as e:
            raise _os_error(p, e, field) from None
        return
    try:
        fd, tmp = tempfile.mkstemp(
            dir=p.parent if str(p.parent) else ".", prefix=f".{p.name}.", suffix=".tmp"
        )
        os.close(fd)
    except OSError as e:
        raise _os_error(p, e, field) from None
    try:
        yield Path(tmp)
        os.chmod(tmp, file_mode())
        os.replace(tmp, p)
    except OSError as e:
        raise _os_error(p, e, field) from None
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def write_text(path: str | os.PathLike[str], text: str, field: str = "output") -> None:
    with atomic_file(path, field) as tmp:
        tmp.write_text(text, encoding="utf-8")


def file_mode() -> int:
    """The mode a new file gets under the current umask (mkstemp's files
    are private)."""
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask
