"""The robot: a unicycle (non-holonomic disc) with speed and acceleration
limits, advanced at a fixed time step."""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["Robot"]


def wrap_angle(a: float) -> float:
    """The angle in [-pi, pi)."""
    return (a + math.pi) % (2 * math.pi) - math.pi


@dataclass
class Robot:
    """State ``x, y, theta`` (pose), ``v`` (m/s, forward only) and ``w``
    (rad/s); limits from the configuration. :meth:`step` applies a command
    (v, w) after clipping it to the speed limits and to what the
    accelerations allow within one step."""

    x: float
    y: float
    theta: float
    radius: float
    max_speed: float
    max_angular_speed: float
    max_accel: float
    max_angular_accel: float
    v: float = 0.0
    w: float = 0.0
    max_reverse: float = 0.0  # the fastest it may back up (m/s, >= 0)
    max_decel: float | None = None  # the hardest it can brake (m/s^2; None: max_accel)

    def step(self, v_cmd: float, w_cmd: float, dt: float) -> float:
        """Advances by ``dt`` and returns the distance driven."""
        v_cmd = min(max(v_cmd, -self.max_reverse), self.max_speed)
        w_cmd = min(max(w_cmd, -self.max_angular_speed), self.max_angular_speed)
        up = self.max_accel * dt
        down = (self.max_decel or self.max_accel) * dt  # braking: towards zero speed
        if v_cmd >= self.v:
            self.v = min(v_cmd, self.v + (down if self.v < 0 else up))
        else:
            self.v = max(v_cmd, self.v - (down if self.v > 0 else up))
        dw = self.max_angular_accel * dt
        self.w = min(max(w_cmd, self.w - dw), self.w + dw)
        # Exact integration of a constant (v, w) arc over the step.
        th = self.theta
        if abs(self.w) > 1e-9:
            th1 = th + self.w * dt
            r = self.v / self.w
            self.x += r * (math.sin(th1) - math.sin(th))
            self.y -= r * (math.cos(th1) - math.cos(th))
        else:
            th1 = th
            self.x += self.v * dt * math.cos(th)
            self.y += self.v * dt * math.sin(th)
        self.theta = wrap_angle(th1)
        return abs(self.v) * dt

    def stopping_distance(self) -> float:
        return self.v * self.v / (2 * (self.max_decel or self.max_accel))

    @property
    def position(self) -> tuple[float, float]:
        return (self.x, self.y)
