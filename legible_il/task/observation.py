"""LegibleReach's observation layout (:data:`LAYOUT`, defined here once) and what the SAC
actor and critics see: the Gymnasium observation, optionally followed by the goal's and the
distractor's offsets from the end effector.

The raw observation gives the end effector, the goal and the distractor as absolute positions
in metres, so a network must subtract two inputs of about 0.5 to find a miss of 2 cm.
``offsets`` hands it the differences, in decimetres, where the last centimetres are 0.1 each.
The same function feeds the training environment (NumPy) and the exported ``legible_sac``
policy (torch), so the policy sees in evaluation what it saw in training.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

__all__ = [
    "DISTRACTOR",
    "EE",
    "GOAL",
    "LAYOUT",
    "OBS_SIZE",
    "OFFSETS_SCALE",
    "OFFSETS_SIZE",
    "VIEWPOINT",
    "BlindViewpoint",
    "OffsetObservation",
    "offsets",
]

LAYOUT: dict[str, slice] = {
    "joint_pos": slice(0, 6),
    "joint_vel": slice(6, 12),
    "ee_pos": slice(12, 15),
    "goal": slice(15, 18),
    "distractor": slice(18, 21),
    "viewpoint": slice(21, 24),
}
"""LegibleReach's observation, defined here once: joint positions (rad) and velocities
(rad/s), the flange, the goal and the distractor (m, world frame) and the viewpoint's
encoding (the unit direction towards the observer), in this order; the environment, the
LeRobot plugin and the SAC policy all read it from here."""
OBS_SIZE = 24
"""Values in LegibleReach's observation."""
EE, GOAL, DISTRACTOR = LAYOUT["ee_pos"], LAYOUT["goal"], LAYOUT["distractor"]
"""Where the end effector, the goal and the distractor sit in LegibleReach's observation."""
VIEWPOINT = LAYOUT["viewpoint"]
"""Where the viewpoint's encoding sits in LegibleReach's observation."""
OFFSETS_SCALE = 10.0
"""The offsets' unit: decimetres (1 cm is 0.1)."""
OFFSETS_SIZE = 6


def offsets(obs: Any) -> list[Any]:
    """[goal - end effector, distractor - end effector], each (..., 3) in decimetres, of a
    NumPy array or a torch tensor of observations (..., 24): concatenate them after it."""
    ee = obs[..., EE]
    return [(obs[..., GOAL] - ee) * OFFSETS_SCALE, (obs[..., DISTRACTOR] - ee) * OFFSETS_SCALE]


class OffsetObservation(gym.ObservationWrapper[NDArray[np.float32], Any, NDArray[np.float32]]):
    """LegibleReach's observation (24) followed by :func:`offsets` (6): 30 values."""

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        size = int(np.prod(env.observation_space.shape or (0,))) + OFFSETS_SIZE
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (size,), np.float32)

    def observation(self, observation: NDArray[np.float32]) -> NDArray[np.float32]:
        return np.concatenate([observation, *offsets(observation)], -1).astype(np.float32)


class BlindViewpoint(gym.ObservationWrapper[NDArray[np.float32], Any, NDArray[np.float32]]):
    """LegibleReach's observation with the viewpoint's encoding replaced by zeros: a policy
    that cannot know where the observer stands. Its actor's weights on those inputs never
    change what it does, so the export zeroes them and the policy runs unwrapped anywhere."""

    def observation(self, observation: NDArray[np.float32]) -> NDArray[np.float32]:
        out = np.array(observation, dtype=np.float32)
        out[..., VIEWPOINT] = 0.0
        return out
