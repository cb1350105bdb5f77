"""The paper's legibility reward, Eq. 1-2, computed in the observer's image plane.

    r = -a1 d_goal + a2 g(d_distract, b1) - a3 e_rot + a4 g(z, b2)
    g(x, y) = -1 if x <= y else 0

d_goal and d_distract are distances in the viewpoint's 2D projection (so from the top the
height does not count, and from the side the depth does not), e_rot is the angle between the
gripper orientation and a reference orientation, z is the end-effector height above the
table. Pure NumPy.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from legible_il.task.viewpoint import Viewpoint

__all__ = [
    "DOWN_ORIENTATION",
    "RewardConfig",
    "RewardTerms",
    "g",
    "legibility_reward",
    "rotation_error",
    "success",
]

DOWN_ORIENTATION = np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]])
"""Flange pointing straight down, as at the xArm6 home pose: the default reference."""


@dataclass(frozen=True)
class RewardConfig:
    """Weights and thresholds of Eq. 1.

    The defaults keep the terms on comparable scales for SAC at 30 Hz: the reach term is at
    most about -0.5 a step at the start, the distractor and height penalties -1 a step while
    violated (so entering the distractor region costs more than the progress it buys), and the
    orientation term -0.1 per radian, a gentle pull towards the reference.
    """

    alpha1: float = 1.0
    """Weight of the projected distance to the goal, per metre."""
    alpha2: float = 1.0
    """Weight of the penalty for being inside the distractor region."""
    alpha3: float = 0.1
    """Weight of the gripper orientation error, per radian."""
    alpha4: float = 1.0
    """Weight of the penalty for being at or below beta2 above the table."""
    beta1: float = 0.08
    """Radius of the distractor region in the image plane, m."""
    beta2: float = 0.03
    """Least end-effector height above the table, m (below the 0.05 m reach point)."""


@dataclass(frozen=True)
class RewardTerms:
    """The reward and its parts (each as it enters the sum, weights applied)."""

    reward: float
    goal: float
    distractor: float
    rotation: float
    height: float
    d_goal: float
    """Projected distance to the goal, m."""
    d_distract: float
    """Projected distance to the distractor, m."""
    e_rot: float
    """Orientation error, rad."""


def g(x: float, y: float) -> float:
    """Eq. 2: -1 if x <= y, otherwise 0."""
    return -1.0 if x <= y else 0.0


def rotation_error(rotation: ArrayLike, reference: ArrayLike = DOWN_ORIENTATION) -> float:
    """Geodesic angle between two rotation matrices, radians in [0, pi]."""
    r = np.asarray(rotation, dtype=float).reshape(3, 3)
    ref = np.asarray(reference, dtype=float).reshape(3, 3)
    cos = (float(np.trace(ref.T @ r)) - 1.0) / 2.0
    return math.acos(min(1.0, max(-1.0, cos)))


def legibility_reward(
    ee_pos: ArrayLike,
    ee_rot: ArrayLike,
    goal: ArrayLike,
    distractor: ArrayLike,
    viewpoint: Viewpoint,
    cfg: RewardConfig | None = None,
    reference: ArrayLike = DOWN_ORIENTATION,
    table_height: float = 0.0,
) -> RewardTerms:
    """Eq. 1 for one state."""
    cfg = cfg or RewardConfig()
    p = np.asarray(ee_pos, dtype=float)
    ee2d = viewpoint.project(p)
    d_goal = float(np.linalg.norm(ee2d - viewpoint.project(goal)))
    d_distract = float(np.linalg.norm(ee2d - viewpoint.project(distractor)))
    e_rot = rotation_error(ee_rot, reference)
    z = float(p[2]) - table_height
    parts = (
        -cfg.alpha1 * d_goal,
        cfg.alpha2 * g(d_distract, cfg.beta1),
        -cfg.alpha3 * e_rot,
        cfg.alpha4 * g(z, cfg.beta2),
    )
    return RewardTerms(float(sum(parts)), *parts, d_goal=d_goal, d_distract=d_distract, e_rot=e_rot)


def success(ee_pos: ArrayLike, goal: ArrayLike, radius: float = 0.03) -> bool:
    """Whether the end effector is within ``radius`` of the goal, in 3D."""
    diff = np.asarray(ee_pos, dtype=float) - np.asarray(goal, dtype=float)
    return bool(np.linalg.norm(diff) <= radius)
