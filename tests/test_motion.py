"""Peak speeds of a recording against the arm's limits."""

from __future__ import annotations

import math

import numpy as np

from legible_il.legibility.motion import motion_stats

DT = 1 / 30


def _line(speed: float, n: int = 30) -> np.ndarray:
    return np.array([[0.2 + speed * DT * k, 0.0, 0.1] for k in range(n)])


def test_peaks_are_read_from_the_samples() -> None:
    q = np.zeros((30, 6))
    q[:, 2] = np.arange(30) * math.radians(90) * DT  # joint 3 at 90 deg/s
    stats = motion_stats(_line(0.5), q, DT)
    assert math.isclose(stats.peak_tool_speed, 0.5, rel_tol=1e-9)
    assert math.isclose(stats.peak_joint_speed, 90.0, rel_tol=1e-9)
    assert not stats.over_limit


def test_faster_than_the_arm_is_flagged() -> None:
    assert motion_stats(_line(1.5), None, DT).over_limit  # 1.5 m/s at the flange
    assert math.isnan(motion_stats(_line(0.1), None, DT).peak_joint_speed)
    q = np.zeros((30, 6))
    q[:, 0] = np.arange(30) * math.radians(250) * DT  # joint 1 at 250 deg/s
    assert motion_stats(_line(0.1), q, DT).over_limit
    # Within what 30 Hz samples of the 500 Hz physics add (2%): not flagged.
    assert not motion_stats(_line(1.02), None, DT).over_limit
