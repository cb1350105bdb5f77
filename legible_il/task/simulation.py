"""The simulated legible-reach scene, stepped at a control rate: the core that the LeRobot
robot (:mod:`legible_il.robots.sim`) and the Gymnasium environment (:mod:`legible_il.task.env`)
both drive, so the two can never disagree about the physics.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np
from numpy.typing import ArrayLike, NDArray

from legible_il.arm.limits import XARM6_LIMITS, ArmLimits
from legible_il.arm.xarm6 import (
    EE_SITE,
    EFFORT_LIMITS,
    HOME_QPOS,
    JOINT_LIMITS,
    JOINT_NAMES,
    Actuation,
    ServoGains,
)
from legible_il.task.sampling import TaskConfig
from legible_il.task.scene import (
    OBSERVER_CAMERA,
    PHYSICS_TIMESTEP,
    SceneConfig,
    build_scene,
    place_objects,
    point_observer_camera,
)
from legible_il.task.viewpoint import Viewpoint

__all__ = ["Simulation", "SimulationConfig", "check_joint_targets"]

_LIMIT_TOLERANCE = 1e-6
_LEVER = 1.0
"""An upper bound on the distance from any joint axis of the xArm6 to its flange, m (its
reach is about 0.7 m)."""


@dataclass(frozen=True)
class SimulationConfig:
    """What the simulation is and how fast it is stepped."""

    actuation: Actuation = Actuation.POSITION
    """Joint position servos or joint torque motors."""
    control_hz: float = 30.0
    """Control rate: one :meth:`Simulation.step` advances the physics (500 Hz) by 1/control_hz."""
    task: TaskConfig = field(default_factory=TaskConfig)
    """Object geometry and regions."""
    scene: SceneConfig = field(default_factory=SceneConfig)
    """Looks and the observer camera."""
    gains: ServoGains = field(default_factory=ServoGains)
    """Position servo gains."""
    limits: ArmLimits = XARM6_LIMITS
    """How fast the arm may move: position targets are rate-limited to them, torques meet
    the motors' torque-speed curve, and the drives' speed supervision holds both."""

    def validate(self) -> None:
        if not (0 < self.control_hz <= 1 / PHYSICS_TIMESTEP):
            raise ValueError(
                f"control_hz = {self.control_hz}: it must lie in (0, {1 / PHYSICS_TIMESTEP:g}] Hz "
                "(the physics runs at 500 Hz)"
            )


def check_joint_targets(values: ArrayLike, actuation: Actuation) -> NDArray[np.float64]:
    """Validate a command for the six joints; raise ValueError naming the joint and its range."""
    q = np.asarray(values, dtype=float).reshape(-1)
    if q.shape != (6,):
        raise ValueError(f"expected 6 joint values ({', '.join(JOINT_NAMES)}), got {q.shape[0]}")
    if actuation is Actuation.POSITION:
        lo, hi, unit, what = JOINT_LIMITS[:, 0], JOINT_LIMITS[:, 1], "rad", "position target"
    else:
        lo, hi, unit, what = -EFFORT_LIMITS, EFFORT_LIMITS, "N m", "torque"
    ok = np.isfinite(q) & (q >= lo - _LIMIT_TOLERANCE) & (q <= hi + _LIMIT_TOLERANCE)
    if not ok.all():  # name the first bad joint
        i = int(np.argmin(ok))
        name = JOINT_NAMES[i]
        if not np.isfinite(q[i]):
            raise ValueError(f"{name} {what} is {q[i]}: it must be a finite number")
        raise ValueError(
            f"{name} {what} {q[i]:.4f} {unit} is outside the xArm6's range "
            f"[{lo[i]:.4f}, {hi[i]:.4f}] {unit}"
        )
    return np.clip(q, lo, hi)


class Simulation:
    """A compiled scene and its state; build one with :meth:`build`."""

    def __init__(self, model: mujoco.MjModel, cfg: SimulationConfig) -> None:
        self.model = model
        self.data = mujoco.MjData(model)
        self.cfg = cfg
        self.control_dt = 1.0 / cfg.control_hz
        self._tick = 0
        self._ee = model.site(EE_SITE).id
        self._jacp = np.zeros((3, model.nv))
        self._joint_speed = cfg.limits.joint_speed_array
        self._slowest = float(self._joint_speed.min())
        self._tool_speed = cfg.limits.tool_speed
        self._renderers: dict[tuple[int, int], mujoco.Renderer] = {}
        self._camera_view: Viewpoint | None = None
        self._objects: tuple[NDArray, NDArray] | None = None
        self.reset()

    @classmethod
    def build(cls, cfg: SimulationConfig | None = None) -> Simulation:
        """Compile the scene (reads the xArm6 meshes) and return a simulation at home."""
        cfg = cfg or SimulationConfig()
        cfg.validate()
        return cls(build_scene(cfg.task, cfg.scene, cfg.actuation, cfg.gains), cfg)

    # -- state -------------------------------------------------------------------------

    def reset(
        self,
        qpos: ArrayLike = HOME_QPOS,
        goal: ArrayLike | None = None,
        distractor: ArrayLike | None = None,
    ) -> None:
        """Back to time 0 at ``qpos`` at rest, optionally with new object positions."""
        q = check_joint_targets(qpos, Actuation.POSITION)
        mujoco.mj_resetData(self.model, self.data)
        self.data.qpos[:] = q
        if self.cfg.actuation is Actuation.POSITION:
            self.data.ctrl[:] = q
        if goal is not None and distractor is not None:
            place_objects(self.model, self.data, goal, distractor)
        elif self._objects is not None:
            place_objects(self.model, self.data, *self._objects)
        self._tick = 0
        mujoco.mj_forward(self.model, self.data)

    def set_objects(self, goal: ArrayLike, distractor: ArrayLike) -> None:
        """Move the goal and distractor reach points (kept across resets)."""
        self._objects = (np.asarray(goal, dtype=float), np.asarray(distractor, dtype=float))
        place_objects(self.model, self.data, *self._objects)
        mujoco.mj_forward(self.model, self.data)

    @property
    def goal(self) -> NDArray[np.float64]:
        return self.data.mocap_pos[self.model.body("goal").mocapid[0]].copy()

    @property
    def distractor(self) -> NDArray[np.float64]:
        return self.data.mocap_pos[self.model.body("distractor").mocapid[0]].copy()

    @property
    def time(self) -> float:
        return float(self.data.time)

    @property
    def qpos(self) -> NDArray[np.float64]:
        return self.data.qpos[:6].copy()

    @property
    def qvel(self) -> NDArray[np.float64]:
        return self.data.qvel[:6].copy()

    @property
    def ee_pos(self) -> NDArray[np.float64]:
        return self.data.site_xpos[self._ee].copy()

    @property
    def ee_rot(self) -> NDArray[np.float64]:
        return self.data.site_xmat[self._ee].reshape(3, 3).copy()

    # -- stepping ----------------------------------------------------------------------

    def step(self, command: ArrayLike) -> NDArray[np.float64]:
        """Apply a validated command (position targets or torques) for one control period.

        Time advances to the next multiple of the control period, so a rate that does not
        divide 500 Hz (30 Hz: 16 or 17 physics steps) still keeps exact time on average.
        A position target is approached at no more than the arm's speed limits
        (:meth:`ArmLimits.limit_step`), moving linearly over the period like a servo's
        interpolated setpoint; after every physics step the drives' speed supervision
        (:meth:`_supervise`) holds each joint and the flange to their limits.
        Returns the command as applied (for position actuation, the rate-limited target).
        """
        ctrl = check_joint_targets(command, self.cfg.actuation)
        self._tick += 1
        remaining = self._tick * self.control_dt - self.data.time
        nstep = max(0, round(remaining / PHYSICS_TIMESTEP))
        data = self.data
        if self.cfg.actuation is Actuation.POSITION:
            start = data.ctrl.copy()
            ctrl = self.cfg.limits.limit_step(start, ctrl, self.control_dt, self._jacobian())
            for k in range(1, nstep + 1):
                data.ctrl[:] = start + (ctrl - start) * (k / nstep)
                mujoco.mj_step(self.model, data)
                self._supervise()
        else:
            data.ctrl[:] = ctrl
            for _ in range(nstep):
                mujoco.mj_step(self.model, data)
                self._supervise()
        # mj_step leaves the kinematics of its last step's start: bring the flange's pose up
        # to the joints reached, so that what is observed is where the arm is.
        mujoco.mj_kinematics(self.model, data)
        return ctrl

    def _jacobian(self) -> NDArray[np.float64]:
        """(3, 6) flange position Jacobian at the current state."""
        mujoco.mj_jacSite(self.model, self.data, self._jacp, None, self._ee)
        return self._jacp[:, :6]

    def _supervise(self) -> None:
        """The drives' speed supervision: where a joint or the flange moves faster than its
        limit, every joint's speed is scaled down together (the motion keeps its direction)
        until none does. With the motors' torque-speed curve and rate-limited targets it acts
        only on what inertia and coupling between the links add."""
        qvel = self.data.qvel[:6]
        # No lever arm from a joint axis to the flange is longer than _LEVER: below both
        # limits by that bound, there is nothing to check (the usual case; plain floats,
        # since this runs at every physics step).
        speeds = [abs(v) for v in qvel.tolist()]
        if max(speeds) <= self._slowest and sum(speeds) * _LEVER <= self._tool_speed:
            return
        scale = float(np.min(self._joint_speed / np.maximum(np.abs(qvel), 1e-12)))
        tool = float(np.linalg.norm(self._jacobian() @ qvel))
        if tool > 0.8 * self._tool_speed:
            # Near the limit, the Jacobian at the joints this step has reached, not at those
            # it started from (mj_step leaves the kinematics of its start).
            mujoco.mj_kinematics(self.model, self.data)
            mujoco.mj_comPos(self.model, self.data)
            tool = float(np.linalg.norm(self._jacobian() @ qvel))
        if tool > 0:
            scale = min(scale, self._tool_speed / tool)
        if scale < 1.0:
            # The step has already moved the joints at the speed it ends with: take back the
            # part above the limit from the position too (hinge joints: qpos adds up qvel).
            excess = qvel * (1.0 - scale)
            self.data.qvel[:6] -= excess
            self.data.qpos[:6] -= excess * PHYSICS_TIMESTEP

    # -- rendering ---------------------------------------------------------------------

    def render(self, viewpoint: Viewpoint, width: int = 320, height: int = 240) -> NDArray:
        """An RGB image (height, width, 3) of what the observer at ``viewpoint`` sees."""
        key = (width, height)
        if key not in self._renderers:
            self._renderers[key] = mujoco.Renderer(self.model, height, width)
        renderer = self._renderers[key]
        if viewpoint != self._camera_view:
            point_observer_camera(self.model, viewpoint, self.cfg.scene)
            self._camera_view = viewpoint
        # Camera poses in data are derived from the model during forward kinematics.
        mujoco.mj_camlight(self.model, self.data)
        renderer.update_scene(self.data, camera=OBSERVER_CAMERA)
        if self.cfg.scene.fast_rendering:
            renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 0
            renderer.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
            renderer.scene.flags[mujoco.mjtRndFlag.mjRND_HAZE] = 0
        return renderer.render()

    def close(self) -> None:
        for renderer in self._renderers.values():
            renderer.close()
        self._renderers.clear()
