"""The simulated xArm6 as a LeRobot ``Robot``.

Feature names follow LeRobot's flat convention (``joint1.pos``, ...). The simulated scene's
goal and distractor are set with :meth:`XArm6Sim.set_scene`; like the real arm, the robot's
own observation holds only what the robot senses (joints, end effector, cameras).

Under LeRobot's own recording loop (``lerobot-record``) nobody calls ``set_scene``: with
``auto_scene`` the robot places its own scenes, one per LeRobot episode, and reports each in
its observation (see :class:`XArm6SimConfig`). LeRobot 0.6 gives a robot no episode hooks;
what it does give is its announcement of each episode, ``log_say("Recording episode N")``
(logged whether or not it speaks), just before that episode's control loop starts. The robot
listens for it on the root logger. A pause in the loop is no sign: LeRobot saves an episode
without a camera in 0.05 s, and a loaded host stalls as long mid-episode.
"""

from __future__ import annotations

import logging
import re
import weakref
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from lerobot.robots.config import RobotConfig
from lerobot.robots.robot import Robot
from lerobot.utils.errors import DeviceAlreadyConnectedError, DeviceNotConnectedError
from numpy.typing import ArrayLike

from legible_il.arm.xarm6 import HOME_QPOS, JOINT_NAMES, Actuation
from legible_il.task.sampling import Scene, TaskConfig, episode_plan, sample_scene
from legible_il.task.simulation import Simulation, SimulationConfig
from legible_il.task.viewpoint import Viewpoint

__all__ = ["SCENE_FEATURES", "SimCameraConfig", "XArm6Sim", "XArm6SimConfig", "auto_scene_robot"]

ROBOT_TYPE = "legible_il_xarm6_sim"
SCENE_FEATURES = [
    *(f"goal.{a}" for a in "xyz"),
    *(f"distractor.{a}" for a in "xyz"),
    *(f"to_observer.{a}" for a in "xyz"),
    "viewpoint.azimuth_deg",
    "viewpoint.elevation_deg",
]
"""What an ``auto_scene`` robot adds to its observation: the goal's and the distractor's
reach points (m), the viewpoint encoding (the unit direction to the observer) and the
viewpoint's angles (degrees; the direction alone loses the azimuth of the top view)."""
SCENE_CAMERA = "scene"
"""A camera ``viewpoint`` that follows the scene's observer."""

_ANNOUNCEMENT = re.compile(r"Recording episode (\d+)")
"""What LeRobot's recording loop logs (``lerobot.utils.utils.log_say``) before each episode,
N its index in the dataset (so a resumed recording goes on from the scenes it has)."""

# The connected auto_scene robots, for a scripted demonstrator that follows their scenes.
_AUTO_SCENE: weakref.WeakSet[XArm6Sim] = weakref.WeakSet()


@dataclass
class SimCameraConfig:
    """A camera rendered from an observer viewpoint."""

    viewpoint: str = "side"
    """``top``, ``side``, ``AZ,EL``, or ``scene``: the current scene's observer (with
    ``auto_scene``)."""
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
    """Observer cameras by name; each adds an (height, width, 3) image to the observation
    (``observer`` becomes LeRobot's ``observation.images.observer``, legible-il's video)."""
    auto_scene: bool = False
    """Place its own scenes, for LeRobot's recording loop: for episode k, scene k of
    ``seed`` (the scenes ``legible-il generate --seed`` records), the arm back home, at the
    first observation after LeRobot announces the episode (a re-recorded episode starts its
    scene again). The observation then reports the scene (:data:`SCENE_FEATURES`).
    legible-il's own commands leave it off and place scenes with ``set_scene``; a loop of
    one's own calls :meth:`XArm6Sim.start_scene`."""
    viewpoints: list[str] = field(default_factory=lambda: ["top", "side"])
    """Observers of the automatic scenes, round robin: each 'top', 'side' or 'AZ,EL'."""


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
        self._cameras = {
            k: (None if c.viewpoint == SCENE_CAMERA else Viewpoint.parse(c.viewpoint), c)
            for k, c in config.cameras.items()
        }
        if not config.auto_scene and any(v is None for v, _ in self._cameras.values()):
            raise ValueError(
                f"a camera with viewpoint {SCENE_CAMERA!r} needs auto_scene=True (the robot "
                "knows the observer only of the scenes it places)"
            )
        self._viewpoints = [Viewpoint.parse(v) for v in config.viewpoints]
        if config.auto_scene and not self._viewpoints:
            raise ValueError("auto_scene needs at least one of viewpoints ('top', 'side', 'AZ,EL')")
        self._scene: Scene | None = None
        self._scene_index = -1
        self._scene_starts = 0
        self._announced: int | None = None
        self._listener = _Announcements(self)

    @property
    def cameras(self) -> dict[str, SimCameraConfig]:
        """The rendered cameras by name (LeRobot's record loop sizes its image writer by them)."""
        return dict(self.config.cameras)

    # -- features ----------------------------------------------------------------------

    @property
    def observation_features(self) -> dict[str, Any]:
        feats: dict[str, Any] = {f"{j}.pos": float for j in JOINT_NAMES}
        feats |= {f"{j}.vel": float for j in JOINT_NAMES}
        feats |= {"ee.x": float, "ee.y": float, "ee.z": float}
        if self.config.auto_scene:
            feats |= dict.fromkeys(SCENE_FEATURES, float)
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
        if self.config.auto_scene:
            _AUTO_SCENE.add(self)
            logging.getLogger().addHandler(self._listener)

    def disconnect(self) -> None:
        if self._sim is None:
            raise DeviceNotConnectedError(f"{self} is not connected")
        _AUTO_SCENE.discard(self)
        logging.getLogger().removeHandler(self._listener)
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

    @property
    def scene(self) -> tuple[int, Scene | None]:
        """The automatic scene: its index (-1 before the first) and the scene."""
        return self._scene_index, self._scene

    @property
    def scene_starts(self) -> int:
        """How many automatic scenes have started (a re-recorded episode starts its scene
        again under the same index): a follower plans anew when it changes."""
        return self._scene_starts

    def start_scene(self, index: int | None = None) -> Scene:
        """Start automatic scene ``index`` (the next one by default), the arm back home; what
        LeRobot's announcement of episode ``index`` does (``auto_scene`` only)."""
        if not self.config.auto_scene:
            raise RuntimeError(f"{self} places no scenes of its own: give it auto_scene=True")
        self._scene_index = self._scene_index + 1 if index is None else index
        viewpoint, seed = episode_plan(self.config.seed or 0, self._scene_index, self._viewpoints)
        self._scene = sample_scene(self.sim.cfg.task, viewpoint, seed)
        self._scene_starts += 1
        self.sim.reset(HOME_QPOS, self._scene.goal, self._scene.distractor)
        return self._scene

    # -- I/O ---------------------------------------------------------------------------

    def get_observation(self) -> dict[str, Any]:
        sim = self.sim
        if self.config.auto_scene:
            announced, self._announced = self._announced, None
            if announced is not None:
                self.start_scene(announced)
            elif self._scene is None:
                self.start_scene()
        q, dq, ee = sim.qpos, sim.qvel, sim.ee_pos
        obs: dict[str, Any] = {f"{j}.pos": float(q[i]) for i, j in enumerate(JOINT_NAMES)}
        obs |= {f"{j}.vel": float(dq[i]) for i, j in enumerate(JOINT_NAMES)}
        obs |= {"ee.x": float(ee[0]), "ee.y": float(ee[1]), "ee.z": float(ee[2])}
        scene = self._scene
        if self.config.auto_scene and scene is not None:
            values = [
                *scene.goal,
                *scene.distractor,
                *scene.viewpoint.encoding(),
                scene.viewpoint.azimuth,
                scene.viewpoint.elevation,
            ]
            obs |= {k: float(v) for k, v in zip(SCENE_FEATURES, values, strict=True)}
        for key, (viewpoint, cam) in self._cameras.items():
            view = viewpoint or (scene.viewpoint if scene is not None else Viewpoint.side())
            obs[key] = sim.render(view, cam.width, cam.height)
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


class _Announcements(logging.Handler):
    """Hears LeRobot announce an episode; the robot starts its scene at the next observation
    (in its own thread, not in whichever one logged)."""

    def __init__(self, robot: XArm6Sim) -> None:
        super().__init__(logging.INFO)
        self._robot = weakref.ref(robot)

    def emit(self, record: logging.LogRecord) -> None:
        robot = self._robot()
        if robot is None or record.funcName != "log_say":
            return
        found = _ANNOUNCEMENT.fullmatch(record.getMessage())
        if found:
            robot._announced = int(found.group(1))


def auto_scene_robot() -> XArm6Sim:
    """The one connected simulated xArm6 that places its own scenes (``auto_scene``), whose
    scenes a scripted demonstrator under LeRobot's recording loop follows."""
    robots = list(_AUTO_SCENE)
    if len(robots) != 1:
        raise RuntimeError(
            f"{len(robots)} connected simulated xArm6 robots place their own scenes; the "
            "scripted demonstrator follows exactly one: give lerobot-record "
            f"--robot.type={ROBOT_TYPE} --robot.auto_scene=true, or call start(scene, qpos)"
        )
    return robots[0]
