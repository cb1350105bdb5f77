"""The real xArm6 as a LeRobot ``Robot``, through UFACTORY's SDK (``xarm.wrapper.XArmAPI``).

Same features and joint conventions as :class:`legible_il.robots.sim.XArm6Sim` (radians, the
SDK's joint order and zero: the MuJoCo model is built from UFACTORY's URDF, whose zero pose
is the SDK's home). The arm runs in servo mode: :class:`~legible_il.robots.arm_stream.
ArmStream` streams ``set_servo_angle_j`` at ``stream_hz``, interpolating between the targets
of ``send_action`` (30 Hz teleop or policy) under the safety filter, and watches the arm: any
controller error or warning, a lost connection, a failed SDK call, a missed control deadline
or a gap in the controller's reports stops the arm (``set_state(4)``) and is kept in
:attr:`XArm6Real.fault` with the SDK's code and meaning; :meth:`XArm6Real.send_action` then
raises :class:`ArmStoppedError` until :meth:`XArm6Real.clear_fault`.

By default the stream runs in a process of its own (:mod:`legible_il.robots.arm_process`):
in one interpreter, the other threads of a busy process held its real-time thread up for
over a second. This class keeps the LeRobot side: features, cameras, action checks, pacing.

Shadow mode (the default): connected, in servo mode, reading the arm, but nothing is streamed
until :meth:`XArm6Real.enable_motion`.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from lerobot.cameras.configs import CameraConfig
from lerobot.cameras.utils import make_cameras_from_configs
from lerobot.robots.config import RobotConfig
from lerobot.robots.robot import Robot
from lerobot.utils.errors import DeviceAlreadyConnectedError, DeviceNotConnectedError
from numpy.typing import ArrayLike, NDArray

from legible_il.arm.xarm6 import HOME_QPOS, JOINT_NAMES, Actuation
from legible_il.robots.arm_process import ArmProcess
from legible_il.robots.arm_stream import (
    ArmConnectionError,
    ArmNotReadyError,
    ArmStoppedError,
    ArmStream,
    StreamSettings,
)
from legible_il.robots.safety import Fault, FaultKind, SafetyConfig, SafetyFilter
from legible_il.robots.xarm_sdk import sdk_api
from legible_il.task.simulation import check_joint_targets

__all__ = [
    "ArmConnectionError",
    "ArmNotReadyError",
    "ArmStoppedError",
    "XArm6Real",
    "XArm6RealConfig",
]

ROBOT_TYPE = "legible_il_xarm6_real"
MAX_STREAM_HZ = 250.0
"""The servo mode's highest command rate (UFACTORY)."""


@RobotConfig.register_subclass(ROBOT_TYPE)
@dataclass(kw_only=True)
class XArm6RealConfig(RobotConfig):
    """A real xArm6 reached over the network."""

    ip: str = ""
    """The controller's address (UFACTORY's default is 192.168.1.185)."""
    control_hz: float = 30.0
    """Rate of ``send_action`` targets; the stream interpolates between them."""
    stream_hz: float = 100.0
    """Rate at which servo targets are streamed to the controller, Hz (at most 250)."""
    pace_actions: bool = True
    """``send_action`` waits out its control period (1/control_hz), so that a plain loop runs
    in real time as the simulation's does; a caller with its own clock turns this off."""
    safety: SafetyConfig = field(default_factory=SafetyConfig)
    """Joint, speed and workspace limits on every streamed target."""
    shadow: bool = True
    """Start in shadow mode: nothing is sent until ``enable_motion()``."""
    clear_errors: bool = False
    """Clear the controller's errors and warnings at connect (otherwise connect refuses)."""
    max_late: float = 0.05
    """A stream cycle later than this (s) counts as a missed deadline and stops the arm."""
    max_report_gap: float = 2.0
    """No report from the controller for this long (s) stops the arm: its errors and warnings
    arrive in the reports (5 a second on the SDK's default report port). Time the stream
    itself was held up (the process stalled) does not count."""
    realtime: bool = True
    """Stream at real-time priority (SCHED_FIFO, one above the panel's control loop) when
    the OS allows it; ``priority_note`` says why not otherwise."""
    cameras: dict[str, CameraConfig] = field(default_factory=dict)
    """Observer cameras (LeRobot camera configs; LeRobot requires width, height and fps)."""
    isolate: bool = True
    """Run UFACTORY's SDK, the servo stream and its watchdog in a process of their own, so
    that nothing else in this process (the panel's pages, a browser tab connecting, a
    policy) can hold the stream up by the interpreter lock; False runs them in this process.
    A ``make_api`` passed to :class:`XArm6Real` (a test's fake) always runs in this process."""

    def __post_init__(self) -> None:
        super().__post_init__()
        if not 0 < self.stream_hz <= MAX_STREAM_HZ:
            raise ValueError(
                f"stream_hz = {self.stream_hz}: it must lie in (0, {MAX_STREAM_HZ:g}] Hz "
                "(the xArm's servo mode takes at most 250 commands a second)"
            )
        if not 0 < self.control_hz <= self.stream_hz:
            raise ValueError(f"control_hz = {self.control_hz}: it must lie in (0, stream_hz]")
        if not self.max_report_gap > 0:
            raise ValueError(f"max_report_gap = {self.max_report_gap}: it must be positive (s)")


class XArm6Real(Robot):
    """A real xArm6; ``connect()`` opens the SDK and starts streaming, ``disconnect()`` stops
    the arm and leaves it in position mode, holding still."""

    config_class = XArm6RealConfig
    name = ROBOT_TYPE

    def __init__(
        self, config: XArm6RealConfig, make_api: Callable[[str], Any] | None = None
    ) -> None:
        """``make_api(ip)`` builds the SDK object in this process (tests pass
        :class:`legible_il.robots.fake_xarm.FakeXArmAPI`); by default UFACTORY's ``XArmAPI``
        runs in the stream's own process (``config.isolate``)."""
        super().__init__(config)
        self.config = config
        self.actuation = Actuation.POSITION
        self._make_api = make_api
        self.stream: ArmStream | ArmProcess | None = None
        """The stream while connected: in this process or in its own."""
        self._cameras: dict[str, Any] = {}
        self._last_send = 0.0
        self._fk: SafetyFilter | None = None
        self.on_fault: Callable[[Fault], None] | None = None
        """Called (on the stream's thread) when a fault stops the arm."""

    # -- features ----------------------------------------------------------------------

    @property
    def observation_features(self) -> dict[str, Any]:
        feats: dict[str, Any] = {f"{j}.pos": float for j in JOINT_NAMES}
        feats |= {f"{j}.vel": float for j in JOINT_NAMES}
        feats |= {"ee.x": float, "ee.y": float, "ee.z": float}
        for key, cam in self.config.cameras.items():
            feats[key] = (int(cam.height or 0), int(cam.width or 0), 3)
        return feats

    @property
    def action_features(self) -> dict[str, type]:
        return {f"{j}.pos": float for j in JOINT_NAMES}

    # -- lifecycle ---------------------------------------------------------------------

    @property
    def is_connected(self) -> bool:
        return self.stream is not None

    @property
    def is_calibrated(self) -> bool:
        return True  # the controller holds its own calibration

    def calibrate(self) -> None:
        """The xArm is calibrated at the factory; nothing to do."""

    def configure(self) -> None:
        """Servo mode is entered in :meth:`connect`."""

    def _settings(self) -> StreamSettings:
        c = self.config
        return StreamSettings(
            ip=c.ip, control_hz=c.control_hz, stream_hz=c.stream_hz, safety=c.safety,
            shadow=c.shadow, clear_errors=c.clear_errors, max_late=c.max_late,
            max_report_gap=c.max_report_gap, realtime=c.realtime,
        )  # fmt: skip

    def connect(self, calibrate: bool = True) -> None:
        if self.stream is not None:
            raise DeviceAlreadyConnectedError(f"{self} is already connected")
        if self._make_api is None and self.config.isolate:
            stream: ArmStream | ArmProcess = ArmProcess(self._settings())
        else:
            stream = ArmStream(self._settings(), self._make_api or sdk_api)
        stream.on_fault = self._told
        # The cameras first: the operator must not drive blind, so none may fail once the
        # stream has started.
        try:
            self._fk = SafetyFilter(self.config.safety)  # forward kinematics for ee.*
            self._cameras = make_cameras_from_configs(self.config.cameras)
            for cam in self._cameras.values():
                cam.connect()
            stream.connect()
        except BaseException:
            self._close_cameras()
            raise
        self._last_send = 0.0
        self.stream = stream

    def _told(self, fault: Fault) -> None:
        if self.on_fault is not None:
            self.on_fault(fault)

    def _close_cameras(self) -> None:
        for cam in self._cameras.values():
            if cam.is_connected:
                cam.disconnect()
        self._cameras = {}

    def disconnect(self) -> None:
        stream = self._connected()
        try:
            stream.disconnect()
        finally:
            self._close_cameras()
            self.stream = None

    def _connected(self) -> ArmStream | ArmProcess:
        if self.stream is None:
            raise DeviceNotConnectedError(f"{self} is not connected; call connect() first")
        return self.stream

    # -- state -------------------------------------------------------------------------

    @property
    def fault(self) -> Fault | None:
        """Why the arm was stopped, or None."""
        return None if self.stream is None else self.stream.fault

    @property
    def motion_enabled(self) -> bool:
        """False in shadow mode and after a fault: nothing is streamed."""
        return self.stream is not None and self.stream.motion_enabled

    @property
    def reports_late(self) -> float | None:
        """How long (s) the controller's reports have been missing, once past
        ``max_report_gap``; None while they arrive, or while one it sent waits unread in the
        stream's process. Streaming, that is a fault; in shadow mode it only holds motion off."""
        return None if self.stream is None else self.stream.reports_late

    @property
    def commanded(self) -> NDArray[np.float64]:
        """The latest accepted ``send_action`` target, rad (what the panel's ghost shows)."""
        return self._connected().commanded

    @property
    def streamed(self) -> NDArray[np.float64]:
        """The latest target streamed to the arm (or, in shadow mode, the measured pose)."""
        return self._connected().streamed

    @property
    def safety_note(self) -> str | None:
        """Why the latest streamed target differed from the wanted one, if it did."""
        return None if self.stream is None else self.stream.safety_note

    @property
    def limited_periods(self) -> int:
        """Stream periods so far whose target the safety layer changed (0: every command
        went out as it was asked)."""
        return 0 if self.stream is None else self.stream.limited_periods

    @property
    def late_limited_periods(self) -> int:
        """Those of :attr:`limited_periods` that followed a late stream period (the host
        held the stream thread up): the target had moved on, and the step was capped."""
        return 0 if self.stream is None else self.stream.late_limited_periods

    @property
    def priority_note(self) -> str | None:
        """Why the stream runs at normal priority, if it was asked for real-time and refused."""
        return None if self.stream is None else self.stream.priority_note

    @property
    def joint_limits(self) -> NDArray[np.float64]:
        """(6, 2) joint ranges streamed targets are kept inside: the SDK's for this arm's
        revision, less the safety margin, rad."""
        return self._connected().joint_limits

    @property
    def periods(self) -> NDArray[np.float64]:
        """The stream's measured periods so far, s (for jitter figures)."""
        return self._connected().stream_periods()

    def enable_motion(self) -> None:
        """Leave shadow mode: stream from the measured pose (the arm does not jump to an old
        target); refused while a fault stands (:class:`ArmStoppedError`) or while the
        controller's reports are late (:class:`ArmNotReadyError`)."""
        self._connected().enable_motion()

    def disable_motion(self) -> None:
        """Back to shadow mode: streaming stops, the arm holds its last target."""
        self._connected().disable_motion()

    def emergency_stop(self) -> None:
        """Stop the arm now (any thread), as a fault that must be cleared."""
        if self.stream is not None:
            self.stream.emergency_stop()

    def clear_fault(self) -> None:
        """After a fault: clear the controller's error and warning, re-enter servo mode and
        go back to shadow mode at the measured pose."""
        self._connected().clear_fault()

    # -- I/O ---------------------------------------------------------------------------

    def get_observation(self) -> dict[str, Any]:
        stream = self._connected()
        q, dq = stream.joint_states()
        assert self._fk is not None
        ee = self._fk.ee_pos(q)
        obs: dict[str, Any] = {f"{j}.pos": float(q[i]) for i, j in enumerate(JOINT_NAMES)}
        obs |= {f"{j}.vel": float(dq[i]) for i, j in enumerate(JOINT_NAMES)}
        obs |= {"ee.x": float(ee[0]), "ee.y": float(ee[1]), "ee.z": float(ee[2])}
        for key, cam in self._cameras.items():
            try:
                frame = np.asarray(cam.async_read(), dtype=np.uint8)
            except Exception as err:  # the operator must not drive blind: stop
                fault = Fault(FaultKind.API, None, f"camera {key!r} failed: {err}")
                stream.trip(fault)
                raise ArmStoppedError(fault) from err
            obs[key] = frame
        return obs

    def send_action(self, action: dict[str, Any]) -> dict[str, Any]:
        """Set the joint target of the next control period (streamed, interpolated and
        limited by the stream thread); raises ValueError, naming the joint and its range, for
        a missing, non-finite or out-of-range value, and :class:`ArmStoppedError` after a
        fault. In shadow mode the target is kept (for display) and nothing moves."""
        stream = self._connected()
        keys = list(self.action_features)
        missing = [k for k in keys if k not in action]
        if missing:
            raise ValueError(f"action lacks {missing}; expected keys {keys}")
        q = check_joint_targets([float(action[k]) for k in keys], Actuation.POSITION)
        if self.config.pace_actions and self._last_send:
            pause = self._last_send + 1.0 / self.config.control_hz - time.perf_counter()
            if pause > 0:
                time.sleep(pause)
        stream.set_goal(q)
        self._last_send = time.perf_counter()
        return {k: float(v) for k, v in zip(keys, q, strict=True)}

    # -- what rollouts use -------------------------------------------------------------

    def reset(self, qpos: ArrayLike = HOME_QPOS, timeout: float = 60.0) -> None:
        """Glide to ``qpos`` under the safety limits and wait until the arm is there."""
        stream = self._connected()
        if not stream.motion_enabled:
            raise ArmStoppedError(
                stream.fault or Fault(FaultKind.API, None, "motion is not enabled (shadow mode)")
            )
        goal = check_joint_targets(qpos, Actuation.POSITION)
        action = {f"{j}.pos": float(v) for j, v in zip(JOINT_NAMES, goal, strict=True)}
        self.send_action(action)
        deadline = time.monotonic() + timeout
        while np.abs(stream.measured() - goal).max() > 0.01:
            fault = stream.fault
            if fault is not None:
                raise ArmStoppedError(fault)
            if time.monotonic() > deadline:
                raise TimeoutError(f"the xArm did not reach {goal.round(3)} in {timeout} s")
            time.sleep(0.02)

    def set_scene(self, goal: ArrayLike, distractor: ArrayLike) -> None:
        """The real objects stand where they stand: nothing to do (the scene is recorded)."""

    def stream_jitter(self) -> tuple[float, float]:
        """p50 and p99 of the stream period so far, s."""
        p = self.periods
        return float(np.percentile(p, 50)), float(np.percentile(p, 99))
