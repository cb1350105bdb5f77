"""``LegibleReach``: the Gymnasium environment of the paper's task, for RL and evaluation.

Observation (float32, 24, laid out in :data:`legible_il.task.observation.LAYOUT`): joint
positions (6), joint velocities (6), end-effector position (3), goal (3), distractor (3),
viewpoint encoding (3, the unit direction to the observer).
Action: normalised joint torques in [-1, 1] (scaled by the xArm6's effort limits, the paper's
action space) or absolute joint position targets in radians. Either way the arm moves within
its limits (:mod:`legible_il.arm.limits`): a torque meets the motor's torque-speed curve,
so a held full torque drives a joint at 180 deg/s at most, and a position target is
approached no faster than 180 deg/s per joint and 1 m/s at the flange. Reward: Eq. 1 in the
episode's viewpoint projection. Terminated on success, truncated at the time limit. ``rgb_array``
renders from the observer's camera.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from legible_il.arm.xarm6 import EFFORT_LIMITS, HOME_QPOS, JOINT_LIMITS, Actuation
from legible_il.task.observation import LAYOUT, OBS_SIZE
from legible_il.task.reward import RewardConfig, legibility_reward, success
from legible_il.task.sampling import Scene, TaskConfig, sample_scene
from legible_il.task.simulation import Simulation, SimulationConfig
from legible_il.task.viewpoint import Viewpoint
from legible_il.task.viewregion import RANDOM, ViewRegion, is_random

__all__ = ["ENV_ID", "OBS_SIZE", "LegibleReachEnv", "register_envs"]

ENV_ID = "legible_il/LegibleReach-v0"


class LegibleReachEnv(gym.Env[NDArray[np.float32], NDArray[np.float32]]):
    """Reach the goal legibly for the observer at the episode's viewpoint."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}  # noqa: RUF012 (Gymnasium's)

    def __init__(
        self,
        actuation: str = "torque",
        viewpoints: Sequence[str | Viewpoint] = ("top", "side"),
        view_region: ViewRegion | str | None = None,
        task: TaskConfig | None = None,
        reward: RewardConfig | None = None,
        control_hz: float = 30.0,
        episode_seconds: float = 6.0,
        render_mode: str | None = None,
        width: int = 320,
        height: int = 240,
    ) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode {render_mode!r}: use one of {self.metadata['render_modes']}"
            )
        if not viewpoints:
            raise ValueError("viewpoints must name at least one viewpoint")
        self.actuation = Actuation(actuation)
        self.viewpoints: list[Viewpoint | str] = [
            v if isinstance(v, Viewpoint) else RANDOM if is_random(v) else Viewpoint.parse(v)
            for v in viewpoints
        ]
        self.view_region = (
            ViewRegion.parse(view_region) if isinstance(view_region, str) else view_region
        ) or ViewRegion()
        self.task = task or TaskConfig()
        self.reward_cfg = reward or RewardConfig()
        self.render_mode = render_mode
        self.width, self.height = width, height
        self.max_steps = max(1, round(episode_seconds * control_hz))
        self.metadata = {**self.metadata, "render_fps": control_hz}
        self.sim = Simulation.build(
            SimulationConfig(actuation=self.actuation, control_hz=control_hz, task=self.task)
        )
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (OBS_SIZE,), np.float32)
        if self.actuation is Actuation.TORQUE:
            self.action_space = gym.spaces.Box(-1.0, 1.0, (6,), np.float32)
        else:
            self.action_space = gym.spaces.Box(
                JOINT_LIMITS[:, 0].astype(np.float32), JOINT_LIMITS[:, 1].astype(np.float32)
            )
        self.scene: Scene | None = None
        self._steps = 0

    def _obs(self) -> NDArray[np.float32]:
        assert self.scene is not None
        sim = self.sim
        obs = np.empty(OBS_SIZE, np.float32)
        parts = {
            "joint_pos": sim.qpos,
            "joint_vel": sim.qvel,
            "ee_pos": sim.ee_pos,
            "goal": self.scene.goal,
            "distractor": self.scene.distractor,
            "viewpoint": self.scene.viewpoint.encoding(),
        }
        for name, where in LAYOUT.items():
            obs[where] = parts[name]
        return obs

    def _info(self) -> dict[str, Any]:
        assert self.scene is not None
        return {
            "goal": self.scene.goal.copy(),
            "distractor": self.scene.distractor.copy(),
            "viewpoint": str(self.scene.viewpoint),
            "ee_pos": self.sim.ee_pos,
            "is_success": success(self.sim.ee_pos, self.scene.goal, self.task.success_radius),
        }

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[NDArray[np.float32], dict[str, Any]]:
        """Options: ``scene`` (a :class:`Scene`) or ``viewpoint`` (name or Viewpoint)."""
        super().reset(seed=seed)
        options = options or {}
        if "scene" in options:
            self.scene = options["scene"]
        else:
            vp = options.get("viewpoint")
            if vp is None:
                vp = self.viewpoints[int(self.np_random.integers(len(self.viewpoints)))]
            if isinstance(vp, str) and is_random(vp):
                vp = self.view_region.sample(self.np_random)
            elif isinstance(vp, str):
                vp = Viewpoint.parse(vp)
            self.scene = sample_scene(self.task, vp, self.np_random)
        assert self.scene is not None
        self.sim.reset(HOME_QPOS, self.scene.goal, self.scene.distractor)
        self._steps = 0
        return self._obs(), self._info()

    def step(
        self, action: NDArray[np.float32]
    ) -> tuple[NDArray[np.float32], float, bool, bool, dict[str, Any]]:
        if self.scene is None:
            raise RuntimeError("call reset() before step()")
        a = np.asarray(action, dtype=float).reshape(6)
        if self.actuation is Actuation.TORQUE:
            command = np.clip(a, -1.0, 1.0) * EFFORT_LIMITS
        else:
            command = np.clip(a, JOINT_LIMITS[:, 0], JOINT_LIMITS[:, 1])
        self.sim.step(command)
        self._steps += 1
        terms = legibility_reward(
            self.sim.ee_pos,
            self.sim.ee_rot,
            self.scene.goal,
            self.scene.distractor,
            self.scene.viewpoint,
            self.reward_cfg,
        )
        info = self._info()
        info["reward_terms"] = terms
        terminated = bool(info["is_success"])
        truncated = not terminated and self._steps >= self.max_steps
        return self._obs(), terms.reward, terminated, truncated, info

    def render(self) -> NDArray[np.uint8] | None:  # type: ignore[override]
        if self.render_mode != "rgb_array" or self.scene is None:
            return None
        return self.sim.render(self.scene.viewpoint, self.width, self.height)

    def close(self) -> None:
        self.sim.close()


def register_envs() -> None:
    """Register ``legible_il/LegibleReach-v0`` with Gymnasium (idempotent).

    Explicit rather than on import, so that importing legible-il changes no global registry.
    """
    if ENV_ID not in gym.registry:
        gym.register(id=ENV_ID, entry_point="legible_il.task.env:LegibleReachEnv")
