"""How fast an episode moved, against the arm's limits (:mod:`legible_il.arm.limits`).

A legibility number is only a result if a real xArm6 could have made the motion: ``eval``
reports each condition's peak flange and joint speeds beside its scores and flags every
episode that went faster than the arm can (by more than what reading a speed from 30 Hz
samples adds, :data:`~legible_il.arm.limits.SAMPLED_TOLERANCE`). Speeds are read from the
recorded samples: flange positions and joint positions ``dt`` apart. Pure NumPy.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from legible_il.arm.limits import SAMPLED_TOLERANCE, XARM6_LIMITS, ArmLimits

__all__ = ["MotionStats", "motion_stats"]


@dataclass(frozen=True)
class MotionStats:
    """One episode's peak speeds."""

    peak_tool_speed: float
    """Fastest flange speed between two samples, m/s."""
    peak_joint_speed: float
    """Fastest joint speed between two samples, any joint, deg/s."""
    over_limit: bool
    """Whether either went faster than the arm can."""


def motion_stats(
    ee_path: ArrayLike, qpos: ArrayLike | None, dt: float, limits: ArmLimits = XARM6_LIMITS
) -> MotionStats:
    """Peak speeds of a recording: flange path (T, 3) and joints (T, 6) or None, ``dt`` s
    apart."""
    p = np.asarray(ee_path, dtype=np.float64)
    tool = float(np.linalg.norm(np.diff(p, axis=0), axis=1).max(initial=0.0)) / dt
    over = tool > limits.tool_speed * SAMPLED_TOLERANCE
    joint = math.nan
    q = None if qpos is None else np.asarray(qpos, dtype=np.float64)
    if q is not None and len(q) >= 2:
        speeds = np.abs(np.diff(q[:, :6], axis=0)) / dt
        joint = math.degrees(float(speeds.max()))
        over = over or bool((speeds > limits.joint_speed_array * SAMPLED_TOLERANCE).any())
    return MotionStats(peak_tool_speed=tool, peak_joint_speed=joint, over_limit=bool(over))
