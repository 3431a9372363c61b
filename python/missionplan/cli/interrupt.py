"""Ctrl-C in the commands that search (``solve``, ``plan``): the same rule
as ``missionplan-cli`` (cpp/cli/Interrupt.cpp).

The first SIGINT raises KeyboardInterrupt, which the core turns into a clean
stop: the command prints the best plan so far (``"interrupted": true``) and
exits with :data:`~missionplan.cli.common.EXIT_INTERRUPTED` (130). A second
SIGINT within a second of the first is ignored, so that the first's output
is printed (``timeout -s INT`` and some terminals send two); a later one
quits at once with status 130.
"""

from __future__ import annotations

import os
import signal
import sys
import threading
import time
from types import FrameType
from typing import Any

from .common import EXIT_INTERRUPTED

#: Seconds after the first SIGINT during which another one is ignored.
GRACE_S = 1.0


class InterruptGuard:
    """``with InterruptGuard() as guard: ...``; ``guard.fired`` says whether
    Ctrl-C was pressed. Does nothing outside the main thread."""

    def __init__(self) -> None:
        self.first: float | None = None
        self._old: Any = None  # the handler before ours
        self._active = False

    @property
    def fired(self) -> bool:
        return self.first is not None

    def _handler(self, signum: int, frame: FrameType | None) -> None:
        now = time.monotonic()
        if self.first is None:
            self.first = now
            raise KeyboardInterrupt
        if now - self.first < GRACE_S:
            return
        try:
            sys.stderr.write("\n")
            sys.stderr.flush()
        finally:
            os._exit(EXIT_INTERRUPTED)

    def __enter__(self) -> InterruptGuard:
        if threading.current_thread() is threading.main_thread():
            self._old = signal.signal(signal.SIGINT, self._handler)
            self._active = True
        return self

    def __exit__(self, *exc: object) -> None:
        if not self._active:
            return
        self._active = False
        if self.fired:
            # The command is ending with status 130: a second Ctrl-C now must
            # not kill the exit (the interpreter resets Python-level handlers
            # to the default action while it finalizes; an ignored signal
            # stays ignored).
            signal.signal(signal.SIGINT, signal.SIG_IGN)
        else:
            signal.signal(signal.SIGINT, self._old)
