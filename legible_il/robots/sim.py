"""The simulated xArm6 as a LeRobot ``Robot``.

Feature names follow LeRobot's flat convention (``joint1.pos``, ...). The simulated scene's
goal and distractor are set with :meth:`XArm6Sim.set_scene`; like the real arm, the robot's
own observation holds only what the robot senses (joints, end effector, cameras).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from lerobot.robots.config import RobotConfig
from lerobot.robots.robot import Robot
from lerobot.utils.errors import DeviceAlreadyConnectedError, DeviceNotConnectedError
from numpy.typing import ArrayLike

from legible_il.robots.simulation import Simulation, SimulationConfig
from legible_il.robots.xarm6 import HOME_QPOS, JOINT_NAMES, Actuation
from legible_il.task.sampling import Scene, TaskConfig, sample_scene
from legible_il.task.viewpoint import Viewpoint

__all__ = ["SimCameraConfig", "XArm6Sim", "XArm6SimConfig"]

ROBOT_TYPE = "legible_il_xarm6_sim"


@dataclass
class SimCameraConfig:
    """A camera rendered from an observer viewpoint."""

    viewpoint: str = "side"
    """``top``, ``side`` or ``AZ,EL``."""
    width: int = 320
    height: int = 240
    fps: int = 30
    """Frame rate LeRobot records it at (a frame is rendered at every observation)."""


@RobotConfig.register_subclass(ROBOT_TYPE)
@dataclass(kw_only=True)
class XArm6SimConfig(RobotConfig):
    """The simulated xArm6 in the legible-reach scene."""

    actuation: str = "position"
    """``position`` (joint position targets, the teleop and BC action) or ``torque``."""
    control_hz: float = 30.0
    """Rate of ``send_action``: each call advances the 500 Hz physics by 1/control_hz s."""
    seed: int | None = 0
    """Seed of :meth:`XArm6Sim.sample_scene`; the simulation itself has no randomness."""
    cameras: dict[str, SimCameraConfig] = field(default_factory=dict)
    """Observer cameras by name; each adds an (height, width, 3) image to the observation."""


class XArm6Sim(Robot):
    """A simulated xArm6; ``connect()`` compiles the scene, ``disconnect()`` frees it."""

    config_class = XArm6SimConfig
    name = ROBOT_TYPE

    def __init__(self, config: XArm6SimConfig) -> None:
        super().__init__(config)
        self.config = config
        self.actuation = Actuation(config.actuation)
        self._sim: Simulation | None = None
        self._rng = np.random.default_rng(config.seed)
        self._cameras = {k: (Viewpoint.parse(c.viewpoint), c) for k, c in config.cameras.items()}

    # -- features ----------------------------------------------------------------------

    @property
    def observation_features(self) -> dict[str, Any]:
        feats: dict[str, Any] = {f"{j}.pos": float for j in JOINT_NAMES}
        feats |= {f"{j}.vel": float for j in JOINT_NAMES}
        feats |= {"ee.x": float, "ee.y": float, "ee.z": float}
        feats |= {k: (c.height, c.width, 3) for k, (_, c) in self._cameras.items()}
        return feats

    @property
    def action_features(self) -> dict[str, type]:
        suffix = "pos" if self.actuation is Actuation.POSITION else "effort"
        return {f"{j}.{suffix}": float for j in JOINT_NAMES}

    # -- lifecycle ---------------------------------------------------------------------

    @property
    def is_connected(self) -> bool:
        return self._sim is not None

    @property
    def is_calibrated(self) -> bool:
        return True

    def calibrate(self) -> None:
        """Nothing to calibrate in simulation."""

    def configure(self) -> None:
        """Nothing to configure in simulation."""

    def connect(self, calibrate: bool = True) -> None:
        if self._sim is not None:
            raise DeviceAlreadyConnectedError(f"{self} is already connected")
        self._sim = Simulation.build(
            SimulationConfig(actuation=self.actuation, control_hz=self.config.control_hz)
        )

    def disconnect(self) -> None:
        if self._sim is None:
            raise DeviceNotConnectedError(f"{self} is not connected")
        self._sim.close()
        self._sim = None

    @property
    def sim(self) -> Simulation:
        """The running simulation (for scene setup, rendering and tests)."""
        if self._sim is None:
            raise DeviceNotConnectedError(f"{self} is not connected; call connect() first")
        return self._sim

    # -- scene -------------------------------------------------------------------------

    def sample_scene(self, viewpoint: Viewpoint, task: TaskConfig | None = None) -> Scene:
        """Draw a scene from this robot's seeded generator (it does not apply it)."""
        return sample_scene(task or self.sim.cfg.task, viewpoint, self._rng)

    def set_scene(self, goal: ArrayLike, distractor: ArrayLike) -> None:
        """Place the goal and distractor objects."""
        self.sim.set_objects(goal, distractor)

    def reset(self, qpos: ArrayLike = HOME_QPOS) -> None:
        """Back to ``qpos`` at rest, time 0 (simulation only)."""
        self.sim.reset(qpos)

    # -- I/O ---------------------------------------------------------------------------

    def get_observation(self) -> dict[str, Any]:
        sim = self.sim
        q, dq, ee = sim.qpos, sim.qvel, sim.ee_pos
        obs: dict[str, Any] = {f"{j}.pos": float(q[i]) for i, j in enumerate(JOINT_NAMES)}
        obs |= {f"{j}.vel": float(dq[i]) for i, j in enumerate(JOINT_NAMES)}
        obs |= {"ee.x": float(ee[0]), "ee.y": float(ee[1]), "ee.z": float(ee[2])}
        for key, (viewpoint, cam) in self._cameras.items():
            obs[key] = sim.render(viewpoint, cam.width, cam.height)
        return obs

    def send_action(self, action: dict[str, Any]) -> dict[str, Any]:
        """Apply joint targets (or torques) for one control period; raises ValueError, naming
        the joint and its range, for a missing, non-finite or out-of-range value."""
        sim = self.sim
        keys = list(self.action_features)
        missing = [k for k in keys if k not in action]
        if missing:
            raise ValueError(f"action lacks {missing}; expected keys {keys}")
        applied = sim.step([float(action[k]) for k in keys])
        return {k: float(v) for k, v in zip(keys, applied, strict=True)}
