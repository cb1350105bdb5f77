"""A torque policy on the real xArm6: its motion simulated, then streamed as joint targets.

legible-il drives the real arm in servo mode (joint position targets), and an RL policy
outputs torques. So the policy first runs in the simulated xArm6 (the same scene, the same
limits), and the joint path it made there is streamed to the arm, re-timed so that no joint
is asked to move faster than the arm's safety limit allows (with a margin): the safety layer
then has nothing to clip, and :attr:`Streamed.limited` counts the stream periods it changed
anyway. The path is the policy's; only its pace is the arm's.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from legible_il.arm.xarm6 import JOINT_NAMES
from legible_il.policies.rollout import rollout
from legible_il.robots.sim import XArm6Sim, XArm6SimConfig
from legible_il.task.reward import success
from legible_il.task.sampling import TaskConfig

__all__ = ["STREAM_MARGIN", "Streamed", "retime", "simulate_joints", "stream_policy"]

STREAM_MARGIN = 0.9
"""Fraction of the safety layer's joint speed limit the re-timed path may use."""
SETTLE_S = 0.5
"""Seconds the last target is held after the path, for the arm to settle on it."""


@dataclass(frozen=True)
class Streamed:
    """One torque-policy run streamed to an arm."""

    success: bool
    """The arm's flange came within the success radius of the goal."""
    steps_to_goal: int | None
    """Streamed control steps until it first did."""
    simulated_s: float
    """How long the policy's motion took in the simulation."""
    streamed_s: float
    """How long the streamed path took (its re-timed length, the settling hold excluded)."""
    slowdown: float
    """streamed_s over simulated_s: 1 when the simulated pace is within the arm's limit."""
    limited: int
    """Stream periods whose target the safety layer changed while the path was streamed."""
    limited_late: int
    """Those of them that followed a late stream period (a loaded host held the stream up:
    the step it would have taken was capped to one period's); the rest were asked for."""
    sim_success: bool
    """The policy reached the goal in the simulation."""


def simulate_joints(
    policy: Any, scene: Any, max_seconds: float, seed: int = 0
) -> tuple[NDArray[np.float64], bool, float]:
    """The joint positions (T, 6) of ``policy`` run on ``scene`` in the simulated xArm6
    (torque actuation, the arm's limits), one per control step from home, whether it reached
    the goal, and the control period, s."""
    sim = XArm6Sim(XArm6SimConfig(seed=seed, actuation="torque"))
    sim.connect()
    joints: list[NDArray[np.float64]] = []
    try:
        result = rollout(
            policy, sim, scene, max_seconds, on_step=lambda obs, _a: joints.append(_q(obs))
        )
        joints.append(_q(sim.get_observation()))
        dt = 1.0 / float(sim.config.control_hz)
    finally:
        sim.disconnect()
    return np.array(joints), result.success, dt


def retime(
    joints: ArrayLike, dt: float, max_speed: float, margin: float = STREAM_MARGIN
) -> tuple[NDArray[np.float64], float]:
    """``joints`` (T, 6) sampled every ``dt`` s, slowed down uniformly (never sped up) so that
    no joint moves faster than ``margin * max_speed`` rad/s between two samples, and
    re-sampled every ``dt`` s; and the slowdown factor."""
    q = np.asarray(joints, dtype=float)
    if len(q) < 2:
        return q.copy(), 1.0
    peak = float(np.abs(np.diff(q, axis=0)).max()) / dt
    slowdown = max(1.0, peak / (margin * max_speed))
    t = np.arange(len(q)) * dt * slowdown
    at = np.arange(0.0, t[-1] + 1e-9, dt)
    if at[-1] < t[-1]:
        at = np.append(at, t[-1])
    return np.stack([np.interp(at, t, q[:, k]) for k in range(q.shape[1])], axis=1), slowdown


def stream_policy(
    policy: Any,
    robot: Any,
    scene: Any,
    max_speed: float,
    max_seconds: float = 8.0,
    seed: int = 0,
    on_step: Callable[[dict[str, Any], dict[str, Any]], None] | None = None,
) -> Streamed:
    """Run the torque ``policy`` on ``scene`` in simulation, then stream its joint path to
    ``robot`` (a position-actuated arm, home first) re-timed to ``max_speed`` rad/s.
    ``on_step(obs, action)`` sees each streamed step (a recorder's frame)."""
    joints, sim_success, dt = simulate_joints(policy, scene, max_seconds, seed)
    targets, slowdown = retime(joints, dt, max_speed)
    hold = np.repeat(targets[-1:], round(SETTLE_S / dt), axis=0)
    robot.reset()
    robot.set_scene(scene.goal, scene.distractor)
    before = int(getattr(robot, "limited_periods", 0))
    before_late = int(getattr(robot, "late_limited_periods", 0))
    radius = TaskConfig().success_radius
    reached: int | None = None
    obs = robot.get_observation()
    keys = list(robot.action_features)
    for step, q in enumerate(np.concatenate([targets, hold])):
        sent = robot.send_action(dict(zip(keys, q.tolist(), strict=True)))
        if on_step is not None:
            on_step(obs, sent)
        obs = robot.get_observation()
        ee = np.array([obs["ee.x"], obs["ee.y"], obs["ee.z"]])
        if reached is None and success(ee, scene.goal, radius):
            reached = step + 1
    limited = int(getattr(robot, "limited_periods", 0)) - before
    limited_late = int(getattr(robot, "late_limited_periods", 0)) - before_late
    return Streamed(
        success=reached is not None,
        steps_to_goal=reached,
        simulated_s=(len(joints) - 1) * dt,
        streamed_s=(len(targets) - 1) * dt,
        slowdown=slowdown,
        limited=limited,
        limited_late=limited_late,
        sim_success=sim_success,
    )


def _q(obs: dict[str, Any]) -> NDArray[np.float64]:
    return np.array([float(obs[f"{j}.pos"]) for j in JOINT_NAMES])
