"""Differential inverse kinematics for the xArm6 flange with mink.

Shared by every producer of joint position targets from end-effector targets (the scripted
demonstrator and the browser panel's gizmo), so they move the arm the same way: a frame task
on the ``ee`` site (position, and the flange kept pointing down), a light posture task towards
home, the joint limits, and a joint speed cap.
"""

from __future__ import annotations

from dataclasses import dataclass

import mink
import mujoco
import numpy as np
from numpy.typing import ArrayLike, NDArray

from legible_il.arm.xarm6 import EE_SITE, HOME_QPOS, JOINT_LIMITS
from legible_il.task.reward import DOWN_ORIENTATION
from legible_il.task.scene import build_scene

__all__ = ["IKConfig", "IKFollower"]


@dataclass(frozen=True)
class IKConfig:
    """Weights and limits of the IK."""

    position_cost: float = 1.0
    """Weight of the flange position error."""
    orientation_cost: float = 0.3
    """Weight of the flange orientation error (towards pointing straight down)."""
    posture_cost: float = 1e-3
    """Weight of the pull towards the home pose (resolves the redundancy smoothly)."""
    max_joint_speed: float = 1.5
    """Joint speed cap, rad/s (the xArm allows 3.14)."""
    iterations: int = 3
    """IK iterations per control period."""
    min_height: float = 0.035
    """Targets are lifted to at least this flange height above the table, m."""


class IKFollower:
    """Turns flange targets into joint position targets, one control period at a time."""

    def __init__(self, cfg: IKConfig | None = None, model: mujoco.MjModel | None = None) -> None:
        self.cfg = cfg or IKConfig()
        self.model = model if model is not None else build_scene()
        self.configuration = mink.Configuration(self.model)
        self.ee_task = mink.FrameTask(
            frame_name=EE_SITE,
            frame_type="site",
            position_cost=self.cfg.position_cost,
            orientation_cost=self.cfg.orientation_cost,
            lm_damping=1e-3,
        )
        self.posture_task = mink.PostureTask(self.model, cost=self.cfg.posture_cost)
        self.limits = [
            mink.ConfigurationLimit(self.model),
            mink.VelocityLimit(
                self.model, {f"joint{i}": self.cfg.max_joint_speed for i in range(1, 7)}
            ),
        ]
        self.reset()

    def reset(self, qpos: ArrayLike = HOME_QPOS) -> None:
        """Start from ``qpos`` (the arm's measured joints)."""
        q = np.asarray(qpos, dtype=float)
        self.configuration.update(q)
        self.posture_task.set_target(HOME_QPOS)

    @property
    def qpos(self) -> NDArray[np.float64]:
        return self.configuration.q[:6].copy()

    @property
    def ee_pos(self) -> NDArray[np.float64]:
        return self.configuration.get_transform_frame_to_world(EE_SITE, "site").translation()

    def step(self, target: ArrayLike, dt: float) -> NDArray[np.float64]:
        """Joint position targets that move the flange towards ``target`` within ``dt`` s."""
        p = np.array(target, dtype=float)
        p[2] = max(p[2], self.cfg.min_height)
        rotation = mink.SO3.from_matrix(DOWN_ORIENTATION)
        self.ee_task.set_target(mink.SE3.from_rotation_and_translation(rotation, p))
        tasks = [self.ee_task, self.posture_task]
        sub_dt = dt / self.cfg.iterations
        for _ in range(self.cfg.iterations):
            vel = mink.solve_ik(
                self.configuration, tasks, sub_dt, solver="daqp", limits=self.limits
            )
            self.configuration.integrate_inplace(vel, sub_dt)
        return np.clip(self.qpos, JOINT_LIMITS[:, 0], JOINT_LIMITS[:, 1])
