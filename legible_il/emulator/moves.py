"""A position-mode joint move as the emulated controller runs it: a trapezoidal speed profile
(accelerate, cruise, decelerate; triangular when it never reaches the speed), every joint
in step, so that all arrive together."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

__all__ = ["JointMove"]


@dataclass
class JointMove:
    """A queued position-mode joint move: a trapezoidal speed profile, joints in step."""

    start: NDArray[np.float64]
    goal: NDArray[np.float64]
    speed: float
    acc: float
    t: float = 0.0
    _d: float = field(init=False)
    _t_acc: float = field(init=False)
    _t_total: float = field(init=False)

    def __post_init__(self) -> None:
        self._d = float(np.abs(self.goal - self.start).max())
        v, a = self.speed, self.acc
        if self._d < 1e-9:
            self._t_acc = self._t_total = 0.0
        elif v * v / a > self._d:  # triangular: never reaches the speed
            self._t_acc = math.sqrt(self._d / a)
            self._t_total = 2 * self._t_acc
        else:
            self._t_acc = v / a
            self._t_total = self._d / v + self._t_acc

    def advance(self, dt: float) -> tuple[NDArray[np.float64], bool]:
        """``dt`` seconds on: the commanded joints then, and whether the move is done."""
        self.t = min(self.t + dt, self._t_total)
        if self._t_total == 0.0:
            return self.goal.copy(), True
        a, ta, tt, t = self.acc, self._t_acc, self._t_total, self.t
        v = a * ta
        if t < ta:
            s = 0.5 * a * t * t
        elif t < tt - ta:
            s = 0.5 * a * ta * ta + v * (t - ta)
        else:
            s = self._d - 0.5 * a * (tt - t) ** 2
        frac = min(1.0, s / self._d)
        return self.start + frac * (self.goal - self.start), self.t >= tt
