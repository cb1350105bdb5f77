"""The legible-reach task as a LeRobot environment: ``lerobot-eval --env.type=legible_il_reach``.

LeRobot's evaluator renames a Gymnasium observation dict by convention: ``agent_pos`` becomes
``observation.state``, ``environment_state`` becomes ``observation.environment_state`` and
any other key ``k`` becomes ``observation.k``. :class:`LeRobotObservation` splits
:class:`~legible_il.task.env.LegibleReachEnv`'s flat observation into exactly the features a
legible-il dataset records (:mod:`legible_il.datasets.schema`), so a policy trained on one runs
in the other unchanged: ``agent_pos`` (12: joint positions, velocities), ``ee_pos``, ``goal``,
``distractor``, ``viewpoint`` and ``environment_state`` (9: goal, distractor, viewpoint).
Actions are in the robot's units: joint position targets in rad (``actuation=position``, what
the datasets record) or joint torques in N m (``torque``, what ``legible_sac`` outputs).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import gymnasium as gym
import numpy as np
from lerobot.configs import FeatureType, PolicyFeature
from lerobot.envs.configs import EnvConfig
from numpy.typing import NDArray

from legible_il.arm.xarm6 import EFFORT_LIMITS, Actuation
from legible_il.datasets.schema import task_string
from legible_il.task.env import ENV_ID, register_envs
from legible_il.task.observation import LAYOUT

__all__ = ["OBSERVATION_SLICES", "LeRobotObservation", "LegibleReachEnvConfig"]

OBSERVATION_SLICES = {
    "agent_pos": slice(LAYOUT["joint_pos"].start, LAYOUT["joint_vel"].stop),
    "ee_pos": LAYOUT["ee_pos"],
    "goal": LAYOUT["goal"],
    "distractor": LAYOUT["distractor"],
    "viewpoint": LAYOUT["viewpoint"],
    "environment_state": slice(LAYOUT["goal"].start, LAYOUT["viewpoint"].stop),
}
"""Each key of the LeRobot observation, as a slice of LegibleReachEnv's flat observation."""

_POLICY_KEYS = {
    "agent_pos": "observation.state",
    "environment_state": "observation.environment_state",
    "ee_pos": "observation.ee_pos",
    "goal": "observation.goal",
    "distractor": "observation.distractor",
    "viewpoint": "observation.viewpoint",
}


class LeRobotObservation(gym.Wrapper):
    """LegibleReachEnv with LeRobot's observation dict and actions in physical units."""

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        self.observation_space = gym.spaces.Dict(
            {
                k: gym.spaces.Box(-np.inf, np.inf, (s.stop - s.start,), np.float32)
                for k, s in OBSERVATION_SLICES.items()
            }
        )
        # LeRobot's video writer takes an integer frame rate.
        self.metadata = {**env.metadata, "render_fps": round(env.metadata["render_fps"])}
        self._torque = self.env.get_wrapper_attr("actuation") is Actuation.TORQUE
        if self._torque:
            self.action_space = gym.spaces.Box(
                -EFFORT_LIMITS.astype(np.float32), EFFORT_LIMITS.astype(np.float32)
            )

    @staticmethod
    def split(flat: NDArray[np.float32]) -> dict[str, NDArray[np.float32]]:
        return {k: np.asarray(flat[s], dtype=np.float32) for k, s in OBSERVATION_SLICES.items()}

    @property
    def task_description(self) -> str:
        """The episode's task, as legible-il datasets store it (it names the viewpoint)."""
        scene = self.env.get_wrapper_attr("scene")
        return "" if scene is None else task_string(scene.viewpoint)

    @property
    def task(self) -> str:
        return self.task_description

    def reset(self, **kwargs: Any) -> tuple[dict[str, NDArray[np.float32]], dict[str, Any]]:
        options = dict(kwargs.pop("options", None) or {})
        # LeRobot marks a new rollout with its own option; the environment ignores it.
        options = {k: v for k, v in options.items() if k in ("scene", "viewpoint")}
        obs, info = self.env.reset(options=options, **kwargs)
        return self.split(obs), info

    def step(self, action: Any) -> tuple[dict[str, NDArray[np.float32]], float, bool, bool, Any]:
        a = np.asarray(action, dtype=np.float32).reshape(6)
        if self._torque:
            a = a / EFFORT_LIMITS.astype(np.float32)  # the environment takes normalised torques
        obs, reward, terminated, truncated, info = self.env.step(a)
        return self.split(obs), float(reward), terminated, truncated, info


@dataclass
class LegibleReachEnvConfig(EnvConfig):
    """The legible-reach task: reach the goal legibly for the episode's observer."""

    task: str | None = "LegibleReach-v0"
    fps: int = 30
    """Control rate, Hz (legible-il's datasets are recorded at 30)."""
    episode_length: int = 240
    """Steps before truncation (8 s at 30 Hz, legible-il eval's time limit)."""
    viewpoints: list[str] = field(default_factory=lambda: ["top", "side"])
    """Observer viewpoints each episode draws from: 'top', 'side' or 'AZ,EL'."""
    actuation: str = "position"
    """``position`` (joint targets, rad: BC, ACT, Diffusion) or ``torque`` (N m: legible_sac)."""
    render_mode: str = "rgb_array"
    observation_width: int = 320
    """Width of the rendered observer view (lerobot-eval's videos), pixels."""
    observation_height: int = 240
    features: dict[str, PolicyFeature] = field(
        default_factory=lambda: {
            **{
                k: PolicyFeature(
                    type=FeatureType.ENV if k == "environment_state" else FeatureType.STATE,
                    shape=(s.stop - s.start,),
                )
                for k, s in OBSERVATION_SLICES.items()
            },
            "action": PolicyFeature(type=FeatureType.ACTION, shape=(6,)),
        }
    )
    features_map: dict[str, str] = field(
        default_factory=lambda: {**_POLICY_KEYS, "action": "action"}
    )

    def __post_init__(self) -> None:
        if self.actuation not in {a.value for a in Actuation}:
            raise ValueError(f"actuation {self.actuation!r}: use 'position' or 'torque'")

    @property
    def gym_id(self) -> str:
        return ENV_ID

    @property
    def gym_kwargs(self) -> dict[str, Any]:
        return {
            "actuation": self.actuation,
            "viewpoints": tuple(self.viewpoints),
            "control_hz": float(self.fps),
            "episode_seconds": self.episode_length / self.fps,
            "render_mode": self.render_mode,
            "width": self.observation_width,
            "height": self.observation_height,
            "max_episode_steps": self.episode_length,
        }

    def make_one(self) -> gym.Env:
        """One environment, as each of LeRobot's vectorised copies is made."""
        register_envs()
        env = gym.make(self.gym_id, disable_env_checker=self.disable_env_checker, **self.gym_kwargs)
        return LeRobotObservation(env)

    def create_envs(
        self, n_envs: int, use_async_envs: bool = False
    ) -> dict[str, dict[int, gym.vector.VectorEnv]]:
        from gymnasium.vector import AutoresetMode

        fns = [self.make_one for _ in range(n_envs)]
        if use_async_envs and n_envs > 1:
            vec: gym.vector.VectorEnv = gym.vector.AsyncVectorEnv(
                fns, autoreset_mode=AutoresetMode.SAME_STEP, context="forkserver"
            )
        else:
            vec = gym.vector.SyncVectorEnv(fns, autoreset_mode=AutoresetMode.SAME_STEP)
        return {self.type: {0: vec}}
