"""Getting unstuck: a stall detector and recovery behaviours in the spirit of
Nav2's behaviour tree (wait, back up, spin, take another route).

A **stall** is ``stall_time`` seconds without ``stall_progress`` metres of
progress along the guide (the remaining length of the current leg, measured
from the robot's nearest guide point). On a stall the navigator tries the
next behaviour of ``recoveries`` in turn:

``wait``
    stand still for ``recovery_wait`` seconds (people in a doorway move on);
``backup``
    drive backwards at ``backup_speed`` for ``backup_distance`` metres, only
    while the space behind is clear of walls, keep-outs and people (checked
    exactly each step);
``spin``
    turn in place towards the most open direction of a full-circle scan,
    then drive up to 0.5 m that way with the usual speed law;
``reroute``
    ask the roadmap for another path to the site, with a disc of
    ``reroute_radius`` around the blocked point ahead kept out (a passage
    blocked by people or a robot).

Progress resets the sequence. When every behaviour has been tried without
progress, the navigator reports the stall as exhausted; the simulation then
plans the rest of the mission without the current site (the blocked-site
replanning) and, if the rest cannot be done without it, starts the
behaviours again: the run fails as stuck only at its time limit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

__all__ = ["Recovery", "RecoveryEvent", "StallDetector"]


@dataclass
class RecoveryEvent:
    """One recovery: ``behaviour`` started at ``time`` at (x, y);
    ``succeeded`` whether progress resumed before the next stall."""

    time: float
    behaviour: str
    x: float
    y: float
    succeeded: bool = False


class StallDetector:
    """No ``progress`` metres of progress for ``timeout`` seconds."""

    def __init__(self, timeout: float, progress: float) -> None:
        self.timeout = timeout
        self.progress = progress
        self.reset(0.0, math.inf)

    def reset(self, t: float, remaining: float) -> None:
        self.since = t
        self.best = remaining

    def rebase(self, remaining: float) -> None:
        """A new guide (same goal): measure from its length, keep the clock."""
        self.best = remaining

    def update(self, t: float, remaining: float) -> tuple[bool, bool]:
        """(progressed, stalled) for this step."""
        if remaining <= self.best - self.progress or math.isinf(self.best):
            self.reset(t, remaining)
            return True, False
        return False, t - self.since >= self.timeout


@dataclass
class Recovery:
    """The state of the behaviour sequence: which behaviour runs (``active``,
    None when driving normally), where the next one in ``order`` is
    (``index``), and what was tried (``events``)."""

    order: tuple[str, ...]
    active: str | None = None
    index: int = 0
    started: float = 0.0
    origin: tuple[float, float] = (0.0, 0.0)
    heading: float | None = None
    driven: float = 0.0
    events: list[RecoveryEvent] = field(default_factory=list)
    stalls: int = 0
    exhausted_count: int = 0

    def start(self, t: float, x: float, y: float) -> str | None:
        """The next behaviour, started now; None when all were tried."""
        self.stalls += 1
        if self.index >= len(self.order):
            return None
        self.active = self.order[self.index]
        self.index += 1
        self.started = t
        self.origin = (x, y)
        self.heading = None
        self.driven = 0.0
        self.events.append(RecoveryEvent(t, self.active, x, y))
        return self.active

    def finish(self) -> None:
        self.active = None

    def progressed(self) -> None:
        """Progress along the guide: the last behaviour worked; start over."""
        if self.index and self.events and not self.events[-1].succeeded:
            self.events[-1].succeeded = True
        self.index = 0
        self.active = None

    def restart(self) -> None:
        """All tried (and replanning could not help): go round again."""
        self.exhausted_count += 1
        self.index = 0
        self.active = None
