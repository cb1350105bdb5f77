"""Run a policy on an xArm6 (simulated or real): one episode per scene, the end-effector path
out. The loop uses only the LeRobot robot interface (observation in, action out), so the same
code drives :class:`~legible_il.robots.sim.XArm6Sim` and
:class:`~legible_il.robots.real.XArm6Real`."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch
from lerobot.robots.robot import Robot

from legible_il.datasets.schema import EpisodeInfo, Source, as_point, observation_values
from legible_il.policies.mlp import LegibleMLPPolicy
from legible_il.robots.xarm6 import JOINT_LIMITS, JOINT_NAMES
from legible_il.task.reward import success
from legible_il.task.sampling import Scene, TaskConfig

__all__ = ["Rollout", "load_policy", "rollout"]


@dataclass(frozen=True)
class Rollout:
    """What one episode did."""

    ee_path: np.ndarray
    """(T, 3) flange positions, one per control step, the start included."""
    success: bool
    """Reached the goal (3 cm) at any step."""
    steps_to_goal: int | None
    """Control steps until the goal was first reached."""


def load_policy(path: str, device: str = "cpu") -> LegibleMLPPolicy:
    """A saved policy (the folder holding config.json and model.safetensors)."""
    policy = LegibleMLPPolicy.from_pretrained(path)
    return policy.to(device).eval()


def _ee(obs: dict[str, Any]) -> np.ndarray:
    return np.array([obs["ee.x"], obs["ee.y"], obs["ee.z"]])


def rollout(
    policy: LegibleMLPPolicy,
    robot: Robot,
    scene: Scene,
    max_seconds: float = 8.0,
    stop_at_goal: bool = True,
    on_step: Callable[[dict[str, Any], dict[str, Any]], None] | None = None,
) -> Rollout:
    """Reset the arm to home in ``scene`` and let ``policy`` drive it (told ``scene.viewpoint``).

    The robot needs ``reset()``, ``set_scene(goal, distractor)`` and ``config.control_hz``
    besides LeRobot's interface. ``on_step(obs, action)`` sees each observation and the action
    sent on it (a recorder's frame)."""
    robot.reset()  # pyright: ignore[reportAttributeAccessIssue]
    robot.set_scene(scene.goal, scene.distractor)  # pyright: ignore[reportAttributeAccessIssue]
    policy.reset()
    info = EpisodeInfo(
        scene.viewpoint, as_point(scene.goal), as_point(scene.distractor), Source.POLICY
    )
    radius = TaskConfig().success_radius
    device = next(policy.parameters()).device
    obs = robot.get_observation()
    path = [_ee(obs)]
    reached: int | None = None
    control_hz = float(robot.config.control_hz)  # pyright: ignore[reportAttributeAccessIssue]
    for step in range(round(max_seconds * control_hz)):
        values = observation_values(obs, info)
        batch = {k: torch.from_numpy(v).unsqueeze(0).to(device) for k, v in values.items()}
        q = policy.select_action(batch)[0].cpu().numpy().astype(float)
        q = np.clip(q, JOINT_LIMITS[:, 0], JOINT_LIMITS[:, 1])
        sent = robot.send_action(
            {f"{j}.pos": float(v) for j, v in zip(JOINT_NAMES, q, strict=True)}
        )
        if on_step is not None:
            on_step(obs, sent)
        obs = robot.get_observation()
        path.append(_ee(obs))
        if reached is None and success(path[-1], scene.goal, radius):
            reached = step + 1
            if stop_at_goal:
                break
    return Rollout(ee_path=np.array(path), success=reached is not None, steps_to_goal=reached)
