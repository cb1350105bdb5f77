"""Run a policy on the simulated xArm6: one episode per scene, the end-effector path out."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from legible_il.datasets.schema import EpisodeInfo, Source, as_point, observation_values
from legible_il.policies.mlp import LegibleMLPPolicy
from legible_il.robots.sim import XArm6Sim
from legible_il.robots.xarm6 import JOINT_LIMITS, JOINT_NAMES
from legible_il.task.reward import success
from legible_il.task.sampling import Scene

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


def rollout(
    policy: LegibleMLPPolicy,
    robot: XArm6Sim,
    scene: Scene,
    max_seconds: float = 8.0,
    stop_at_goal: bool = True,
) -> Rollout:
    """Reset the arm to home in ``scene`` and let ``policy`` drive it (told ``scene.viewpoint``)."""
    robot.reset()
    robot.set_scene(scene.goal, scene.distractor)
    policy.reset()
    info = EpisodeInfo(
        scene.viewpoint, as_point(scene.goal), as_point(scene.distractor), Source.POLICY
    )
    radius = robot.sim.cfg.task.success_radius
    device = next(policy.parameters()).device
    path = [robot.sim.ee_pos]
    reached: int | None = None
    for step in range(round(max_seconds * robot.config.control_hz)):
        values = observation_values(robot.get_observation(), info)
        batch = {k: torch.from_numpy(v).unsqueeze(0).to(device) for k, v in values.items()}
        q = policy.select_action(batch)[0].cpu().numpy().astype(float)
        q = np.clip(q, JOINT_LIMITS[:, 0], JOINT_LIMITS[:, 1])
        robot.send_action({f"{j}.pos": float(v) for j, v in zip(JOINT_NAMES, q, strict=True)})
        path.append(robot.sim.ee_pos)
        if reached is None and success(path[-1], scene.goal, radius):
            reached = step + 1
            if stop_at_goal:
                break
    return Rollout(ee_path=np.array(path), success=reached is not None, steps_to_goal=reached)
