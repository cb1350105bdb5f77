"""The scripted legible demonstrator: a LeRobot ``Teleoperator`` that produces the joint position
targets a careful human at the panel would, for a given scene and observer viewpoint.

It plans a legible flange path (:mod:`legible_il.demonstrator.planner`) and follows it with the same
IK as the browser panel (:mod:`legible_il.demonstrator.ik`), one target per control period.

legible-il's generator tells it each scene (:meth:`ScriptedDemonstrator.start`). Under LeRobot's
own recording loop (``lerobot-record``) nobody does: it then follows the scenes of the
simulated xArm6 beside it, which places them itself (``--robot.auto_scene=true``), planning
anew from the arm's joints whenever that robot starts a scene.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from lerobot.teleoperators.config import TeleoperatorConfig
from lerobot.teleoperators.teleoperator import Teleoperator
from lerobot.utils.errors import DeviceAlreadyConnectedError, DeviceNotConnectedError
from numpy.typing import ArrayLike

from legible_il.arm.limits import XARM6_LIMITS
from legible_il.arm.xarm6 import JOINT_NAMES
from legible_il.demonstrator.ik import IKConfig, IKFollower
from legible_il.demonstrator.planner import LegiblePath, PlannerConfig, plan_legible_path
from legible_il.robots.sim import auto_scene_robot
from legible_il.task.sampling import Scene
from legible_il.task.viewpoint import Viewpoint

__all__ = ["BASELINES", "ScriptedDemonstrator", "ScriptedDemonstratorConfig", "baseline_config"]

TELEOP_TYPE = "legible_il_scripted"


@TeleoperatorConfig.register_subclass(TELEOP_TYPE)
@dataclass(kw_only=True)
class ScriptedDemonstratorConfig(TeleoperatorConfig):
    """The scripted legible demonstrator."""

    control_hz: float = 30.0
    """Rate at which :meth:`ScriptedDemonstrator.get_action` is called."""
    planner: PlannerConfig = field(default_factory=PlannerConfig)
    """Legible path search and its constraints."""
    ik: IKConfig = field(default_factory=IKConfig)
    """IK weights and limits."""


BASELINES = ("straight", "straight-fast")
"""The controls every comparison has: a minimum-jerk straight reach at the demonstrator's
pace (``straight``) and the same path at the arm's top flange speed (``straight-fast``)."""


def baseline_config(name: str, control_hz: float = 30.0) -> ScriptedDemonstratorConfig:
    """The demonstrator made into the straight-line control ``name`` (one of
    :data:`BASELINES`): its planner with the bump amplitude fixed at 0 plays the straight
    start-to-goal line with the same minimum-jerk timing; ``straight-fast`` peaks at the
    speed the simulation lets a position servo's target move (the arm's 1 m/s times the
    servo margin), its IK at the joints' own limit."""
    straight = PlannerConfig(amplitudes=(0.0,), skews=(1.0,))
    if name == "straight":
        return ScriptedDemonstratorConfig(control_hz=control_hz, planner=straight)
    if name == "straight-fast":
        limits = XARM6_LIMITS
        return ScriptedDemonstratorConfig(
            control_hz=control_hz,
            planner=replace(
                straight, max_speed=limits.tool_speed * limits.margin, min_duration=0.1
            ),
            ik=IKConfig(max_joint_speed=min(limits.joint_speed) * limits.margin),
        )
    raise ValueError(f"baseline {name!r}: use one of {', '.join(BASELINES)}")


class ScriptedDemonstrator(Teleoperator):
    """Call :meth:`start` with a scene at the start of each episode, then :meth:`get_action`
    once per control period; :attr:`done` turns True once the path (and its hold at the goal)
    has been played."""

    config_class = ScriptedDemonstratorConfig
    name = TELEOP_TYPE

    def __init__(self, config: ScriptedDemonstratorConfig) -> None:
        super().__init__(config)
        self.config = config
        self._ik: IKFollower | None = None
        self.path: LegiblePath | None = None
        self._index = 0
        self._following: int | None = None  # the followed robot's scene starts

    @property
    def action_features(self) -> dict[str, type]:
        return {f"{j}.pos": float for j in JOINT_NAMES}

    @property
    def feedback_features(self) -> dict[str, type]:
        return {}

    @property
    def is_connected(self) -> bool:
        return self._ik is not None

    @property
    def is_calibrated(self) -> bool:
        return True

    def calibrate(self) -> None:
        """Nothing to calibrate."""

    def configure(self) -> None:
        """Nothing to configure."""

    def connect(self, calibrate: bool = True) -> None:
        if self._ik is not None:
            raise DeviceAlreadyConnectedError(f"{self} is already connected")
        self._ik = IKFollower(self.config.ik)  # compiles its own copy of the scene

    def disconnect(self) -> None:
        if self._ik is None:
            raise DeviceNotConnectedError(f"{self} is not connected")
        self._ik = None

    def start(
        self, scene: Scene, qpos: ArrayLike, observers: Sequence[Viewpoint] | None = None
    ) -> LegiblePath:
        """Plan the legible reach for ``scene`` from the arm's joints ``qpos``: for the scene's
        viewpoint, or for ``observers`` watching together (their mean legibility, or their
        minimum with ``PlannerConfig(combine="min")``)."""
        if self._ik is None:
            raise DeviceNotConnectedError(f"{self} is not connected; call connect() first")
        self._ik.reset(qpos)
        self.path = plan_legible_path(
            self._ik.ee_pos,
            scene.goal,
            scene.distractor,
            list(observers) if observers else scene.viewpoint,
            self.config.control_hz,
            self.config.planner,
        )
        self._index = 1  # sample 0 is where the flange already is
        return self.path

    @property
    def done(self) -> bool:
        return self.path is not None and self._index >= len(self.path.positions)

    def _follow(self) -> None:
        """Plan for the auto-scene robot's current scene when it has started a new one."""
        robot = auto_scene_robot()
        _, scene = robot.scene
        if scene is None:
            raise RuntimeError(
                "the simulated xArm6 has placed no scene yet: read an observation first"
            )
        if robot.scene_starts != self._following:
            self.start(scene, robot.sim.qpos)
            self._following = robot.scene_starts

    def get_action(self) -> dict[str, Any]:
        if self._ik is None:
            raise DeviceNotConnectedError(f"{self} is not connected; call connect() first")
        if self.path is None or self._following is not None:
            self._follow()
        assert self.path is not None
        target = self.path.positions[min(self._index, len(self.path.positions) - 1)]
        self._index += 1
        q = self._ik.step(target, 1.0 / self.config.control_hz)
        return {f"{j}.pos": float(v) for j, v in zip(JOINT_NAMES, np.asarray(q), strict=True)}

    def send_feedback(self, feedback: dict[str, Any]) -> None:
        """The demonstrator takes no feedback (it follows its own IK state)."""
