"""The safety filter on adversarial targets: joint limits, speed, workspace box, table."""

import math

import numpy as np
import pytest
from xarm.x3.code import APIState

from legible_il.arm.xarm6 import JOINT_LIMITS
from legible_il.robots.safety import (
    Fault,
    FaultKind,
    SafetyConfig,
    SafetyFilter,
    api_code_meaning,
    error_meaning,
    warning_meaning,
)

DT = 0.01


@pytest.fixture(scope="module")
def safety() -> SafetyFilter:
    return SafetyFilter(SafetyConfig())


def follow(safety: SafetyFilter, wanted, start, steps: int) -> np.ndarray:
    q = np.asarray(start, dtype=float)
    out = [q]
    for _ in range(steps):
        q, _ = safety.limit(wanted, q, DT)
        out.append(q)
    return np.array(out)


def test_targets_stay_inside_the_joint_limits_with_margin(safety):
    wanted = JOINT_LIMITS[:, 1] + 5.0  # far beyond every upper limit
    path = follow(safety, wanted, np.zeros(6), 2000)
    margin = SafetyConfig().joint_margin
    assert (path <= JOINT_LIMITS[:, 1] - margin + 1e-12).all()
    _, note = safety.limit(wanted, np.zeros(6), DT)
    assert note is not None and "joint limits" in note


def test_every_step_respects_the_joint_speed(safety):
    path = follow(safety, [2.0, -0.5, -1.0, 1.0, 0.5, 3.0], np.zeros(6), 300)
    speed = np.abs(np.diff(path, axis=0)).max() / DT
    assert speed <= SafetyConfig().max_joint_speed + 1e-9
    assert speed > 0.9 * SafetyConfig().max_joint_speed  # it does move, at the cap


def test_flange_never_goes_below_the_table(safety):
    # Joint 2 forward and joint 3 down drive the flange into the table.
    wanted = np.array([0.0, 0.9, -0.2, 0.0, 0.0, 0.0])
    path = follow(safety, wanted, np.zeros(6), 600)
    z = np.array([safety.ee_pos(q)[2] for q in path])
    floor = SafetyConfig().box_min[2]
    assert z.min() >= floor - 1e-4
    assert z[-1] < floor + 0.01  # it went as far as allowed: to the boundary
    assert np.abs(path[-1] - path[-2]).max() < 1e-3  # and stays there
    _, note = safety.limit(wanted, path[-1], DT)
    assert note is not None and "workspace boundary" in note


def test_workspace_box_holds_the_flange_in_front(safety):
    wanted = np.array([math.pi, 0.0, 0.0, 0.0, 0.0, 0.0])  # swing behind the base (x < 0)
    path = follow(safety, wanted, np.zeros(6), 700)
    x = np.array([safety.ee_pos(q)[0] for q in path])
    assert x.min() >= SafetyConfig().box_min[0] - 1e-4
    assert path[-1][0] < math.pi / 2 + 0.05


def test_outside_the_box_only_moves_back_in_are_allowed(safety):
    low = np.array([0.0, 0.6, -0.2, 0.0, 0.0, 0.0])  # flange 7 mm above the table
    bad, why = safety.violation(low)
    assert bad > 0 and why and "flange z" in why
    q, note = safety.limit(low + np.array([0, 0.1, 0, 0, 0, 0]), low, DT)  # deeper: refused
    assert np.array_equal(q, low) and note and "holding" in note
    q, _ = safety.limit(np.zeros(6), low, DT)  # back towards home: allowed
    assert not np.array_equal(q, low) and safety.violation(q)[0] < bad


def test_nan_target_holds(safety):
    q, note = safety.limit([math.nan] * 6, np.zeros(6), DT)
    assert np.array_equal(q, np.zeros(6)) and note and "finite" in note


def test_codes_carry_the_sdks_meaning():
    assert "Collision" in error_meaning(31)
    assert "cache is full" in warning_meaning(11)
    assert error_meaning(999) == "Other Errors"
    assert api_code_meaning(APIState.OUT_OF_RANGE) == "out of range"
    assert str(Fault(FaultKind.ERROR, 22, error_meaning(22))).startswith(
        "controller error 22: Self-Collision Error"
    )


def test_config_refuses_a_speed_above_the_arms():
    with pytest.raises(ValueError, match="180"):
        SafetyFilter(SafetyConfig(max_joint_speed=4.0))
