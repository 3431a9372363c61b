"""Output files of the commands: checked before any work, written whole.

:func:`check_outputs` runs before the command starts its work, so that a bad
output path costs nothing and nothing is half done: each path must have a
known extension where the format follows from it (``--plot``,
``--animate``), must not be a directory, must not be one of the command's
input files, must not be given twice, and its directory must exist and be
writable. :func:`write_text` and :func:`replace_atomically` write to a
temporary file next to the target and rename it into place, so a reader
never sees half a file and a failed write leaves the old file as it was; a
write that fails (a full disk, ``/dev/full``) is an :class:`OutputError`
(exit status 2).
"""

from __future__ import annotations

import contextlib
import os
import stat
import sys
import tempfile
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

from ..errors import InputError

__all__ = [
    "ANIMATION_EXTENSIONS",
    "PLOT_EXTENSIONS",
    "Output",
    "OutputError",
    "check_outputs",
    "replace_atomically",
    "write_stdout",
    "write_text",
]

# What matplotlib writes for the plan and trajectory pictures, and Pillow
# for the animation (docs/scenarios.md, docs/simulation.md).
PLOT_EXTENSIONS = (".png", ".svg", ".pdf")
ANIMATION_EXTENSIONS = (".gif",)


class OutputError(InputError):
    """An output path that cannot be used, or a write that failed."""


@dataclass(frozen=True)
class Output:
    """One output file: the flag that names it, the path (None: not asked
    for; ``"-"`` with ``stdout_ok``: standard output) and, when the format
    follows from the name, the extensions allowed."""

    flag: str
    path: str | os.PathLike[str] | None
    extensions: Sequence[str] | None = None
    stdout_ok: bool = False


def _is_special(path: str) -> bool:
    """A character device or pipe (``/dev/null``, ``/dev/stdout``): written in
    place, never replaced."""
    try:
        mode = os.stat(path).st_mode
    except OSError:
        return False
    return stat.S_ISCHR(mode) or stat.S_ISFIFO(mode)


def _same_file(a: str, b: str) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:
        return os.path.realpath(a) == os.path.realpath(b)


def check_outputs(
    outputs: Sequence[Output], inputs: Sequence[str | os.PathLike[str] | None] = ()
) -> None:
    """Raises OutputError for the first output path that cannot be used
    (see the module's docstring)."""
    seen: list[tuple[str, str]] = []
    ins = [os.fspath(p) for p in inputs if p is not None]
    for out in outputs:
        if out.path is None:
            continue
        path = os.fspath(out.path)
        if out.stdout_ok and path == "-":
            continue
        if not path.strip():
            raise OutputError.of(out.flag, "the file name is empty")
        if os.path.isdir(path) or path.endswith(os.sep):
            raise OutputError.of(out.flag, f"{path} is a directory; give a file name")
        if out.extensions is not None and not _is_special(path):
            ext = os.path.splitext(path)[1].lower()
            if ext not in out.extensions:
                known = ", ".join(out.extensions)
                got = f"'{ext}'" if ext else "no extension"
                raise OutputError.of(
                    out.flag, f"{path}: unknown picture format ({got}; use {known})"
                )
        for name in ins:
            if _same_file(path, name):
                raise OutputError.of(
                    out.flag, f"{path} is an input file of this command; it would be overwritten"
                )
        for flag, other in seen:
            if _same_file(path, other) and not _is_special(path):
                raise OutputError.of(out.flag, f"{path} is also the output of {flag}")
        if os.path.exists(path):
            if not _is_special(path) and not os.path.isfile(path):
                raise OutputError.of(out.flag, f"{path} is not a regular file")
            if not os.access(path, os.W_OK):
                raise OutputError.of(out.flag, f"{path} is not writable")
        if not _is_special(path):
            parent = os.path.dirname(os.path.abspath(path))
            # Worded as export/files.py's check_writable.
            if not os.path.isdir(parent):
                raise OutputError.of(
                    out.flag, f"cannot write {path}: the folder {parent} does not exist"
                )
            if not os.access(parent, os.W_OK | os.X_OK):
                raise OutputError.of(
                    out.flag, f"cannot write {path}: the folder {parent} is not writable"
                )
        seen.append((out.flag, path))


@contextlib.contextmanager
def replace_atomically(path: str | os.PathLike[str], flag: str = "") -> Iterator[str]:
    """``with replace_atomically("plan.png") as tmp: fig.savefig(tmp)``: the
    body writes ``tmp`` (in the same directory, with the same extension), which
    then replaces ``path``; on any error ``path`` is left as it was. A device
    (``/dev/null``) is written directly."""
    target = os.fspath(path)
    where = flag or target
    if _is_special(target):
        try:
            yield target
        except OSError as e:
            raise OutputError.of(where, f"cannot write {target}: {e.strerror or e}") from None
        return
    directory = os.path.dirname(os.path.abspath(target))
    base, ext = os.path.splitext(os.path.basename(target))
    try:
        fd, tmp = tempfile.mkstemp(dir=directory, prefix=f".{base}.", suffix=f".tmp{ext}")
        os.close(fd)
    except OSError as e:
        raise OutputError.of(where, f"cannot write {target}: {e.strerror or e}") from None
    try:
        yield tmp
        from ..export.files import file_mode

        os.chmod(tmp, file_mode())  # mkstemp's files are private; the target should not be
        os.replace(tmp, target)
    except OSError as e:
        raise OutputError.of(where, f"cannot write {target}: {e.strerror or e}") from None
    finally:
        with contextlib.suppress(OSError):
            if os.path.exists(tmp):
                os.unlink(tmp)


def write_text(path: str | os.PathLike[str], text: str, flag: str = "") -> None:
    """Writes ``text`` (UTF-8) to ``path`` through :func:`replace_atomically`,
    flushed to the disk before the rename."""
    with replace_atomically(path, flag) as tmp, open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
        f.flush()
        if not _is_special(tmp):
            os.fsync(f.fileno())


def write_stdout(text: str) -> None:
    """Writes ``text`` to standard output and flushes it; a failed write
    (``> /dev/full``) is an OutputError, a reader that went away
    (``| head``) a BrokenPipeError as before."""
    try:
        sys.stdout.write(text)
        sys.stdout.flush()
    except BrokenPipeError:
        raise
    except OSError as e:
        # What is left in the buffer would fail again at exit: drop it.
        with contextlib.suppress(OSError, ValueError):
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.stdout.fileno())
            os.close(devnull)
        raise OutputError.of("stdout", f"cannot write the output: {e.strerror or e}") from None
