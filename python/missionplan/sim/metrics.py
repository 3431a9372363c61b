"""What happened in a run: :class:`Metrics` (success, collisions and with
what, clearances, time, distance against the plan's cost, replans)."""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from typing import Any

__all__ = ["Collision", "KeepoutEntry", "Metrics"]


@dataclass
class Collision:
    """One contact episode: from ``time`` while the robot's disc overlapped
    ``other`` ("wall" or an agent's label such as "person 3");
    ``robot_speed`` at the start; ``robot_closing`` and ``other_closing``
    how fast each was moving towards the other (m/s). ``robot_at_fault``:
    the robot was moving towards the other (closing at more than 2 cm/s) and
    closing at least as fast as the other (a wall never moves); otherwise the
    other ran into the robot."""

    time: float
    other: str
    x: float
    y: float
    robot_speed: float
    robot_closing: float = 0.0
    other_closing: float = 0.0

    @property
    def robot_at_fault(self) -> bool:
        return (
            abs(self.robot_speed) > 0.02
            and self.robot_closing > 0.02
            and self.robot_closing >= self.other_closing
        )


@dataclass
class KeepoutEntry:
    """The robot's centre inside a keep-out (``region``: which) from
    ``time`` for ``duration`` seconds, first at (x, y); ``depth`` the
    deepest it went (metres inside the edge)."""

    time: float
    region: str
    x: float
    y: float
    depth: float = 0.0
    duration: float = 0.0


@dataclass
class Metrics:
    """``success``: every leg driven and (for a scenario) the visit sequence
    satisfies the original mission by :func:`missionplan.verify`
    (``verified``). ``time`` simulated seconds; ``wall_time`` seconds it
    took; ``distance`` metres driven; ``plan_cost`` the first plan's cost
    (the length of its legs); ``guide_length`` the length of the legs the
    robot was given (differs after a replan). ``min_clearance_walls`` and
    ``min_clearance_agents``: the smallest gap between the robot's disc and a
    wall / a person or robot over the run (negative = overlap)."""

    success: bool
    stop_reason: str
    time: float
    wall_time: float
    steps: int
    distance: float
    plan: list[str]
    plan_cost: float
    guide_length: float
    visits: list[tuple[str, float]]
    verified: bool | None
    collisions: list[Collision] = field(default_factory=list)
    min_clearance_walls: float = math.inf
    min_clearance_agents: float = math.inf
    replans: list[str] = field(default_factory=list)
    people: int = 0
    robots: int = 0
    seed: int = 1
    people_model: str = "social-force"
    time_empty: float | None = None
    intrusions: int = 0
    intrusion_time: float = 0.0
    personal_space: float = 0.5
    stalls: int = 0
    recoveries: list[dict[str, Any]] = field(default_factory=list)
    keepout_entries: list[KeepoutEntry] = field(default_factory=list)

    @property
    def time_ratio(self) -> float:
        """Time to complete over the same run's time with nobody about
        (NaN when that was not measured or either run failed)."""
        if not self.success or not self.time_empty:
            return math.nan
        return self.time / self.time_empty

    @property
    def collisions_robot_moving_towards(self) -> list[Collision]:
        """Collisions while the robot drove towards the other (> 0.05 m/s),
        whoever was faster."""
        return [c for c in self.collisions if c.other != "wall" and c.robot_closing > 0.05]

    @property
    def min_clearance(self) -> float:
        return min(self.min_clearance_walls, self.min_clearance_agents)

    @property
    def speedup(self) -> float:
        """Simulated time over wall time."""
        return self.time / self.wall_time if self.wall_time > 0 else math.inf

    @property
    def distance_ratio(self) -> float:
        return self.distance / self.plan_cost if self.plan_cost > 0 else math.nan

    @property
    def collisions_by_robot(self) -> list[Collision]:
        """The collisions the robot drove into (see :attr:`Collision.robot_at_fault`)."""
        return [c for c in self.collisions if c.robot_at_fault]

    def summary(self) -> str:
        def clear(x: float) -> str:
            return "none within range" if math.isinf(x) else f"{x:.3f} m"

        lines = [
            f"Result: {'success' if self.success else 'FAILED'} ({self.stop_reason})",
            f"Visits: {' '.join(f'{n}@{t:.1f}s' for n, t in self.visits) or '(none)'}",
        ]
        if self.verified is not None:
            lines.append(
                "Mission: "
                + ("satisfied" if self.verified else "NOT satisfied")
                + " by the visits (checked by missionplan.verify against the original mission)"
            )
        lines += [
            (
                f"Time: {self.time:.1f} s simulated in {self.wall_time:.2f} s "
                f"({self.speedup:.0f}x real time, {self.steps} steps)"
            ),
            f"Distance: {self.distance:.2f} m driven; plan cost {self.plan_cost:.2f} m "
            f"(ratio {self.distance_ratio:.3f})"
            + (f"; guide after replanning {self.guide_length:.2f} m" if self.replans else ""),
            (
                f"Clearance: walls {clear(self.min_clearance_walls)}, people and robots "
                f"{clear(self.min_clearance_agents)} (minimum gap to the robot's disc)"
            ),
        ]
        if self.collisions:
            own = len(self.collisions_by_robot)
            lines.append(
                f"Collisions: {len(self.collisions)} ({own} driven into by the robot, "
                f"{len(self.collisions) - own} where the other ran into the robot)"
            )
            for c in self.collisions[:10]:
                who = "robot's fault" if c.robot_at_fault else "ran into the robot"
                lines.append(
                    f"  t={c.time:.1f} s with {c.other} at ({c.x:.2f}, {c.y:.2f}): robot at "
                    f"{c.robot_speed:.2f} m/s, closing {c.robot_closing:.2f} vs "
                    f"{c.other_closing:.2f} m/s ({who})"
                )
            if len(self.collisions) > 10:
                lines.append(f"  ... {len(self.collisions) - 10} more")
        else:
            lines.append("Collisions: none")
        lines.append(
            f"Personal space ({self.personal_space:g} m): {self.intrusions} intrusions, "
            f"{self.intrusion_time:.1f} s in all"
        )
        if self.time_empty:
            ratio = self.time_ratio
            lines.append(
                f"Time with nobody about: {self.time_empty:.1f} s"
                + (f" (ratio {ratio:.2f})" if math.isfinite(ratio) else "")
            )
        used = ", ".join(
            f"{r['behaviour']} at t={r['time']:.1f} s"
            + ("" if r["succeeded"] else " (no progress)")
            for r in self.recoveries[:8]
        )
        lines.append(
            f"Stalls: {self.stalls}; recoveries: {len(self.recoveries)}"
            + (f" ({used}{', ...' if len(self.recoveries) > 8 else ''})" if used else "")
        )
        if self.keepout_entries:
            lines.append(f"Keep-out entries: {len(self.keepout_entries)}")
            for e in self.keepout_entries[:10]:
                lines.append(
                    f"  t={e.time:.1f} s into {e.region} at ({e.x:.2f}, {e.y:.2f}): "
                    f"{e.depth:.3f} m deep, for {e.duration:.1f} s"
                )
        else:
            lines.append("Keep-out entries: none")
        lines.append(f"Replans: {len(self.replans)}")
        lines += [f"  {r}" for r in self.replans]
        lines.append(
            f"World: {self.people} people ({self.people_model}), {self.robots} other robots, "
            f"seed {self.seed}"
        )
        return "\n".join(lines)

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        for c, row in zip(self.collisions, d["collisions"], strict=True):
            row["robot_at_fault"] = c.robot_at_fault
        d["min_clearance"] = self.min_clearance
        d["speedup"] = self.speedup
        d["distance_ratio"] = self.distance_ratio
        d["time_ratio"] = self.time_ratio
        d["collisions_robot_at_fault"] = len(self.collisions_by_robot)
        d["collisions_other_at_fault"] = len(self.collisions) - len(self.collisions_by_robot)
        for k, v in list(d.items()):
            if isinstance(v, float) and not math.isfinite(v):
                d[k] = None
        return d

    def to_json(self, indent: int | None = 2) -> str:
        return json.dumps(self.to_dict(), indent=indent)
