"""The xArm6's speed limits, measured in the simulation: no command moves the arm faster."""

from __future__ import annotations

import math

import numpy as np
import pytest

from legible_il.arm.limits import SAMPLED_TOLERANCE, XARM6_LIMITS, ArmLimits
from legible_il.arm.xarm6 import EFFORT_LIMITS, JOINT_LIMITS, MAX_JOINT_SPEED, Actuation
from legible_il.robots.safety import SafetyConfig
from legible_il.task.simulation import Simulation, SimulationConfig

SAMPLING = SAMPLED_TOLERANCE


def _peaks(sim: Simulation, commands: list[np.ndarray]) -> tuple[float, float]:
    """Peak flange speed (m/s, from 30 Hz samples) and joint speed (rad/s, from the state)."""
    tool = joint = 0.0
    prev = sim.ee_pos
    for c in commands:
        sim.step(c)
        tool = max(tool, float(np.linalg.norm(sim.ee_pos - prev)) / sim.control_dt)
        joint = max(joint, float(np.abs(sim.qvel).max()))
        prev = sim.ee_pos
    return tool, joint


def test_the_limits_are_ufactorys() -> None:
    assert XARM6_LIMITS.joint_speed == (math.pi,) * 6  # 180 deg/s
    assert XARM6_LIMITS.tool_speed == 1.0
    assert math.pi == MAX_JOINT_SPEED


def test_held_full_torques_move_no_joint_or_tool_faster_than_the_arm() -> None:
    """Without the limits, these commands reach 1,600 deg/s and several m/s within 20 steps."""
    sim = Simulation.build(SimulationConfig(actuation=Actuation.TORQUE))
    rng = np.random.default_rng(0)
    signs = [np.eye(6)[i] * s for i in range(6) for s in (1, -1)]
    signs += [rng.choice([-1.0, 1.0], 6) for _ in range(12)]
    tool = joint = 0.0
    for sign in signs:
        for start in (np.zeros(6), np.array([0, 0.6, -0.9, 0, 0.3, 0])):
            sim.reset(start)
            t, j = _peaks(sim, [sign * EFFORT_LIMITS] * 20)
            tool, joint = max(tool, t), max(joint, j)
    assert joint <= math.pi + 1e-6
    assert tool <= XARM6_LIMITS.tool_speed * SAMPLING + 1e-6
    assert tool > 0.9 and joint > 0.95 * math.pi  # the commands do ask for more than the arm


def test_a_far_position_target_is_reached_at_the_arms_speed() -> None:
    sim = Simulation.build(SimulationConfig())
    far = np.clip(np.array([2.5, 1.0, -2.0, 2.0, 1.5, 2.5]), JOINT_LIMITS[:, 0], JOINT_LIMITS[:, 1])
    tool, joint = _peaks(sim, [far] * 90)
    assert joint <= math.pi + 1e-6
    assert tool <= XARM6_LIMITS.tool_speed * SAMPLING + 1e-6
    assert joint > 0.5 * math.pi  # it did move fast, as far as it was allowed
    assert np.abs(sim.qpos - far).max() < 0.05  # and got there within 3 s


def test_limit_step_keeps_the_direction_and_scales_to_the_tightest_limit() -> None:
    limits = ArmLimits()
    jac = np.zeros((3, 6))
    jac[0, 0] = 0.5  # 0.5 m of flange per rad of joint 1
    q = limits.limit_step(np.zeros(6), np.array([1.0, 0.5, 0, 0, 0, 0]), 0.1, jac)
    # joint 1 may move 0.95 * pi * 0.1 = 0.298 rad; the flange 0.095 m -> 0.19 rad: tighter
    assert q[0] == pytest.approx(0.19)
    assert q[1] == pytest.approx(0.095)
    small = limits.limit_step(np.zeros(6), np.full(6, 0.01), 0.1, jac)
    assert np.allclose(small, 0.01)  # within the limits: unchanged


def test_the_real_arm_safety_layer_never_allows_more_than_the_simulation() -> None:
    """A policy that obeys the simulation is within what the real arm is ever sent; the
    safety layer's own cap is lower by default (30 deg/s), never higher than the arm's."""
    with pytest.raises(ValueError, match="180"):
        SafetyConfig(max_joint_speed=math.pi * 1.01).validate()
    SafetyConfig(max_joint_speed=min(XARM6_LIMITS.joint_speed)).validate()
    assert SafetyConfig().max_joint_speed <= min(XARM6_LIMITS.joint_speed)
