"""The reward SAC optimises: Eq. 1 from the environment, plus optional shaping terms; and the
torque scale of its actions."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from legible_il.legibility.metrics import DEFAULT_BETA, DEFAULT_OBSERVER, goal_posterior
from legible_il.rl.config import ShapingConfig

__all__ = ["PRECISION_SCALE", "ScaledTorque", "ShapedReward"]

PRECISION_SCALE = 0.02
"""Length scale of the precision term, m."""


class ScaledTorque(gym.ActionWrapper[NDArray[np.float32], NDArray[np.float32], Any]):
    """Action 1.0 commands ``scale`` times the effort limits (the env clips to [-1, 1] first)."""

    def __init__(self, env: gym.Env, scale: float) -> None:
        super().__init__(env)
        self.scale = scale

    def action(self, action: NDArray[np.float32]) -> NDArray[np.float32]:
        return np.clip(action, -1.0, 1.0) * np.float32(self.scale)


class ShapedReward(gym.Wrapper[NDArray[np.float32], NDArray[np.float32], Any, Any]):
    """Adds :class:`ShapingConfig`'s terms to the environment's Eq. 1 reward.

    ``info["reward_terms"]`` keeps Eq. 1's parts; ``info["shaping"]`` holds the added ones.
    With every weight zero the reward passes through unchanged.
    """

    def __init__(
        self,
        env: gym.Env,
        shaping: ShapingConfig,
        control_hz: float = 30.0,
        gamma: float = 0.99,
    ) -> None:
        super().__init__(env)
        self.shaping = shaping
        self.control_hz = control_hz
        self.gamma = gamma
        """The learner's discount, for potential-based shaping."""
        self.distractor_weight = shaping.distractor
        """The weight Eq. 1's distractor term is paid at now: ``shaping.distractor``, or
        less while a curriculum ramps it up (:class:`~legible_il.rl.curriculum.DistractorRamp`)."""
        self._ee: NDArray[np.float64] | None = None
        self._d3 = 0.0
        self._start: NDArray[np.float64] | None = None
        self._objects: NDArray[np.float64] | None = None
        self._d0 = 0.0
        self._closest = 0.0
        self._moved = 0.0
        self._sure = False

    def reset(self, **kwargs: Any) -> tuple[NDArray[np.float32], dict[str, Any]]:
        obs, info = self.env.reset(**kwargs)
        self._ee = np.asarray(info["ee_pos"], dtype=float)
        self._d3 = float(np.linalg.norm(self._ee - info["goal"]))
        self._start = self._ee.copy()
        self._objects = np.stack([info["goal"], info["distractor"]]).astype(float)
        self._d0 = self._closest = max(self._d3, 1e-6)
        self._moved, self._sure = 0.0, False
        return obs, info

    def _goal_belief(self, ee: NDArray[np.float64]) -> NDArray[np.float64]:
        """The observer's posterior (goal, distractor) from the start and ``ee``, in the
        episode's viewpoint."""
        assert self._start is not None and self._objects is not None
        base: Any = self.env.unwrapped  # LegibleReach: its scene holds the episode's view
        view = base.scene.viewpoint
        post = goal_posterior(np.stack([self._start, ee]), self._objects, view, beta=DEFAULT_BETA)
        return post[-1]

    def _sure_term(self, ee: NDArray[np.float64], d3: float) -> float:
        """The sure term of one step: paid once, when the observer first becomes sure."""
        if self._sure:
            return 0.0
        post = self._goal_belief(ee)
        top = int(np.argmax(post))
        if post[top] < DEFAULT_OBSERVER.threshold or post[top] <= post[1 - top]:
            return 0.0
        self._sure = True  # sure of one object: the observer has answered
        if top != 0:
            return 0.0
        return self.shaping.sure * d3 / max(self._moved + d3, 1e-9)

    def _belief(self, ee: NDArray[np.float64], d3: float, arrived: bool) -> float:
        """The belief term of one step: the observer's posterior for the goal now, times the
        share of the way newly covered (all that is left, on arrival)."""
        assert self._start is not None and self._objects is not None
        closest = 0.0 if arrived else min(self._closest, d3)
        gained = (self._closest - closest) / self._d0
        self._closest = closest
        if gained <= 0.0:
            return 0.0
        return self.shaping.belief * float(self._goal_belief(ee)[0]) * gained

    def _terms(self, d3: float) -> tuple[float, float]:
        """(reach3d, precision) penalties at 3D goal distance ``d3``."""
        s = self.shaping
        return -s.reach3d * d3, -s.precision * (1.0 - float(np.exp(-d3 / PRECISION_SCALE)))

    def step(
        self, action: NDArray[np.float32]
    ) -> tuple[NDArray[np.float32], float, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = self.env.step(action)
        s = self.shaping
        extra = {
            "reach3d": 0.0,
            "success_bonus": 0.0,
            "action_cost": 0.0,
            "precision": 0.0,
            "speed_cost": 0.0,
            "belief": 0.0,
            "sure": 0.0,
            "distractor": 0.0,
        }
        ee = np.asarray(info["ee_pos"], dtype=float)
        d3 = float(np.linalg.norm(ee - info["goal"]))
        if s.speed_cost and self._ee is not None:
            speed = float(np.linalg.norm(ee - self._ee)) * self.control_hz
            extra["speed_cost"] = -s.speed_cost * max(0.0, speed - s.speed_limit)
        if s.belief:
            extra["belief"] = self._belief(ee, d3, bool(info["is_success"]))
        if self._ee is not None:
            self._moved += float(np.linalg.norm(ee - self._ee))
        if s.sure:
            extra["sure"] = self._sure_term(ee, d3)
        if self.distractor_weight != 1.0:  # Eq. 1's term re-weighted: what it gave, scaled
            w = self.distractor_weight
            extra["distractor"] = (w - 1.0) * float(info["reward_terms"].distractor)
        self._ee = ee
        reach, precision = self._terms(d3)
        if s.potential:
            before = self._terms(self._d3)
            after = (0.0, 0.0) if terminated else (reach, precision)
            reach = self.gamma * after[0] - before[0]
            precision = self.gamma * after[1] - before[1]
        self._d3 = d3
        if s.reach3d:
            extra["reach3d"] = reach
        if s.precision:
            extra["precision"] = precision
        if s.success_bonus and info["is_success"]:
            extra["success_bonus"] = s.success_bonus
        if s.action_cost:
            a = np.clip(np.asarray(action, dtype=float), -1.0, 1.0)
            extra["action_cost"] = -s.action_cost * float(np.mean(a**2))
        info["shaping"] = extra
        return obs, float(reward) + sum(extra.values()), terminated, truncated, info
