"""The real xArm6's servo stream and watchdog, through UFACTORY's SDK
(``xarm.wrapper.XArmAPI``): what :class:`legible_il.robots.real.XArm6Real` runs, in a process
of its own by default (:mod:`legible_il.robots.arm_process`) or in the caller's.

The arm runs in servo mode (mode 1): a streaming thread sends ``set_servo_angle_j`` at
``stream_hz`` (100 Hz by default, at most the 250 Hz the controller takes), interpolating
between the targets of :meth:`ArmStream.set_goal` (30 Hz teleop or policy), each streamed
target first passed through :class:`legible_il.robots.safety.SafetyFilter`.

The stream thread also watches the arm: any controller error or warning, a lost connection, a
failed SDK call, a missed control deadline or a gap in the controller's reports (which carry
its errors and warnings) stops the arm (``set_state(4)``) and is kept in
:attr:`ArmStream.fault` with the SDK's code and meaning, until :meth:`ArmStream.clear_fault`.

Shadow mode (the default): connected, in servo mode, reading the arm, but nothing is streamed
until :meth:`ArmStream.enable_motion`.

This module imports neither LeRobot nor torch, so that the arm's own process starts fast.
"""

from __future__ import annotations

import sys
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from legible_il.arm.xarm6 import JOINT_LIMITS
from legible_il.errors import LegibleILError, UserError
from legible_il.realtime import CONTROL_PRIORITY, promote_current_thread
from legible_il.robots.safety import (
    Fault,
    FaultKind,
    SafetyConfig,
    SafetyFilter,
    api_code_meaning,
    error_meaning,
    warning_meaning,
)
from legible_il.robots.xarm_sdk import promote_sdk_readers, reports_waiting

__all__ = [
    "ArmConnectionError",
    "ArmNotReadyError",
    "ArmStoppedError",
    "ArmStream",
    "StreamSettings",
]

LATE_PERIOD = 1.05
"""A stream period this many times its nominal length or longer counts as late."""

# SDK device types whose joints follow this model (XCONF.Robot.Type); XARM6_X8 has joint 3
# mirrored (its range is (-0.19, 3.93) rad), so a target of this model would go the other way.
_MATCHING_TYPES = (1, 6, 61305)
_REFUSED_TYPES = {8: "joint 3 runs the other way (range -11 to 225 deg)"}


class ArmConnectionError(ConnectionError, UserError):
    """The arm cannot be reached or is not one legible-il may drive; the message says why
    and what to do."""


class ArmNotReadyError(LegibleILError, RuntimeError):
    """Motion cannot start now (no fault stands): the controller's reports are late."""


class ArmStoppedError(LegibleILError, RuntimeError):
    """The arm was stopped by a fault; :attr:`fault` says why."""

    def __init__(self, fault: Fault) -> None:
        super().__init__(f"the xArm was stopped: {fault}")
        self.fault = fault

    def __reduce__(self) -> tuple[Any, ...]:  # pickled across the arm's process by its fault
        return (type(self), (self.fault,))


@dataclass(frozen=True)
class StreamSettings:
    """What the stream needs of :class:`legible_il.robots.real.XArm6RealConfig` (documented
    there), in a form the arm's own process can take without importing LeRobot."""

    ip: str
    control_hz: float = 30.0
    stream_hz: float = 100.0
    safety: SafetyConfig = field(default_factory=SafetyConfig)
    shadow: bool = True
    clear_errors: bool = False
    max_late: float = 0.05
    max_report_gap: float = 2.0
    realtime: bool = True


class ArmStream:
    """The SDK connection, the servo stream and its watchdog. ``__init__`` only stores;
    :meth:`connect` opens the SDK and starts the stream thread."""

    def __init__(self, config: StreamSettings, make_api: Callable[[str], Any]) -> None:
        self.config = config
        self._make_api = make_api
        self._api: Any = None
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._fault: Fault | None = None
        self._motion = False
        self._prev = np.zeros(6)
        self._goal = np.zeros(6)
        self._goal_time = 0.0
        self._sent = np.zeros(6)
        self.safety_note: str | None = None
        """Why the latest streamed target differed from the wanted one, if it did."""
        self.limited_periods = 0
        """Stream periods whose target the safety layer changed (clamped, slowed, cut short)."""
        self.late_limited_periods = 0
        """Those of them that came after the stream itself ran late, or while it caught up on
        one: the target had moved on by more than one period's worth, and the step is capped
        at one period's (safe)."""
        self._elapsed = 0.0
        self._behind = False
        self.periods: deque[float] = deque(maxlen=100_000)
        """Measured stream periods, s (for jitter figures)."""
        self.priority_note: str | None = None
        """Why the stream runs at normal priority, if it was asked for real-time and refused."""
        self.on_fault: Callable[[Fault], None] | None = None
        """Called (on the stream thread) when a fault stops the arm."""
        self._last_report = 0.0
        self._held_up = 0.0
        self._report_thread_promoted = False

    # -- lifecycle ---------------------------------------------------------------------

    def _check(self, code: int, what: str) -> None:
        if code != 0:
            raise ArmConnectionError(f"xArm {what} failed: code {code} ({api_code_meaning(code)})")

    def connect(self) -> None:
        """Connect, check the arm, enter servo mode (shadow mode unless ``shadow`` is off)
        and start the stream; raises :class:`ArmConnectionError` saying why not."""
        if self._api is not None:
            raise ArmConnectionError(f"the xArm at {self.config.ip} is already connected")
        cfg = self.config
        api = self._make_api(cfg.ip)
        try:
            api.connect()
        except Exception as err:
            raise ArmConnectionError(f"cannot reach the xArm at {cfg.ip!r}: {err}") from err
        try:
            self._start(api)
        except BaseException:
            if api.connected:  # leave it as disconnect() does: stopped, position mode
                api.set_state(4)
                api.set_mode(0)
                api.set_state(0)
            api.disconnect()
            raise
        self._api = api

    def _start(self, api: Any) -> None:
        cfg = self.config
        if not api.connected:
            raise ArmConnectionError(f"cannot reach the xArm at {cfg.ip!r}")
        if api.axis != 6:
            raise ArmConnectionError(f"the arm at {cfg.ip} has {api.axis} axes; this is an xArm6")
        if api.device_type in _REFUSED_TYPES:
            raise ArmConnectionError(
                f"xArm type {api.device_type}: {_REFUSED_TYPES[api.device_type]}, unlike the "
                "model legible-il uses; refusing to drive it"
            )
        from xarm.core.config.x_config import XCONF

        limits = np.array(JOINT_LIMITS)
        device_type = api.device_type
        sn = str(getattr(api, "sn", "") or "")
        if sn[2:6].isdigit() and 1305 <= int(sn[2:6]) < 8500:  # as the SDK's own range check
            device_type = int(f"{api.axis}1305")
        sdk_limits = XCONF.Robot.JOINT_LIMITS[6].get(device_type)
        if sdk_limits is not None:  # e.g. the 1305 variant has tighter joints 2 and 3
            limits[:, 0] = np.maximum(limits[:, 0], np.array(sdk_limits)[:, 0])
            limits[:, 1] = np.minimum(limits[:, 1], np.array(sdk_limits)[:, 1])
        # Asked, not read from the report, which may not have arrived yet.
        code, (error, warn) = api.get_err_warn_code()
        self._check(code, "get_err_warn_code")
        if error or warn:
            if not cfg.clear_errors:
                raise ArmConnectionError(
                    f"the xArm reports {self._codes_text(error, warn)}; fix the cause, then "
                    "clear it (UFACTORY Studio, or connect with clear_errors=True / "
                    "--clear-errors)"
                )
            error, warn = self._clean(api)
            if error or warn:
                raise ArmConnectionError(
                    f"the xArm still reports {self._codes_text(error, warn)} after clearing: "
                    "fix the cause first"
                )
        self._check(api.motion_enable(True), "motion_enable")
        self._check(api.set_mode(1), "set_mode(1)")
        self._check(api.set_state(0), "set_state(0)")
        self.safety = SafetyFilter(cfg.safety, joint_limits=limits)
        self._last_report = time.monotonic()
        self._report_thread_promoted = False  # each connect starts a report thread of its own
        api.register_report_callback(
            self._on_report, report_cartesian=False, report_joints=False, report_state=False,
            report_error_code=False, report_warn_code=False, report_mtable=False,
            report_mtbrake=False, report_cmd_num=False,
        )  # fmt: skip
        if cfg.realtime and sys.platform.startswith("linux"):
            self.priority_note = promote_sdk_readers(CONTROL_PRIORITY + 1)
        code, q = api.get_servo_angle(is_radian=True)
        self._check(code, "get_servo_angle")
        q0 = np.asarray(q[:6], dtype=float)
        self._api = api  # the stream and _trip need it from here on
        try:
            with self._lock:
                self._fault = None
                self._motion = not cfg.shadow
                self._prev = self._goal = self._sent = q0.copy()
                self._goal_time = time.perf_counter()
            self._stop.clear()
            self._thread = threading.Thread(target=self._stream, name="xarm-stream", daemon=True)
            self._thread.start()
        except BaseException:
            self._api = None
            raise

    @staticmethod
    def _codes_text(error: int, warn: int) -> str:
        what = f"error {error} ({error_meaning(error)})" if error else ""
        what += " and " if error and warn else ""
        return what + (f"warning {warn} ({warning_meaning(warn)})" if warn else "")

    def _clean(self, api: Any) -> tuple[int, int]:
        """Clear the controller's error and warning; the codes that still stand, asked (which
        also refreshes the SDK's own, otherwise only updated by the next report)."""
        from xarm.x3.code import APIState

        # Their replies carry the controller's state: 1 while an error stands, 2 while a
        # warning does (the other one, or one the controller keeps, like a pressed button).
        for call, what in ((api.clean_error, "clean_error"), (api.clean_warn, "clean_warn")):
            code = call()
            if code not in (0, APIState.HAS_ERROR, APIState.HAS_WARN):
                self._check(code, what)
        code, (error, warn) = api.get_err_warn_code()
        self._check(code, "get_err_warn_code")
        return error, warn

    def _on_report(self, _: dict[str, Any]) -> None:
        """Called on the SDK's report thread, once a report: the watchdog's heartbeat."""
        self._last_report = time.monotonic()
        if self.config.realtime and not self._report_thread_promoted:
            # It carries the controller's errors and warnings: left at normal priority, a
            # loaded machine starved it for seconds while the stream ran on time. It sleeps
            # 1 ms a poll, so at real-time priority it cannot starve anything itself.
            self._report_thread_promoted = True
            promote_current_thread(CONTROL_PRIORITY)

    def disconnect(self) -> None:
        """Stop the stream and the arm, and leave it in position mode, holding still."""
        if self._api is None:
            return
        api = self._api
        self._stop.set()
        if self._thread is not None:
            self._thread.join()
            self._thread = None
        api.release_report_callback(self._on_report)
        try:
            if api.connected:
                # Stop, then leave position mode holding the pose: no servo target stays live.
                api.set_state(4)
                api.set_mode(0)
                api.set_state(0)
        finally:
            api.disconnect()
            self._api = None
            self._motion = False

    # -- state -------------------------------------------------------------------------

    @property
    def api(self) -> Any:
        """The SDK's ``XArmAPI`` (or the fake a test passed)."""
        if self._api is None:
            raise ArmConnectionError(f"the xArm at {self.config.ip} is not connected")
        return self._api

    @property
    def connected(self) -> bool:
        return self._api is not None

    @property
    def joint_limits(self) -> NDArray[np.float64]:
        """(6, 2) joint ranges the stream keeps targets inside (the SDK's for this arm, less
        the safety margin), rad."""
        return np.stack([self.safety.lo, self.safety.hi], axis=1)

    @property
    def fault(self) -> Fault | None:
        """Why the arm was stopped, or None."""
        return self._fault

    @property
    def motion_enabled(self) -> bool:
        """False in shadow mode and after a fault: nothing is streamed."""
        return self._motion

    @property
    def reports_late(self) -> float | None:
        """How long (s) the controller's reports have been missing, once past
        ``max_report_gap``; None while they arrive, or while one it sent waits unread here.
        Streaming, that is a fault; in shadow mode it only holds motion off."""
        gap = time.monotonic() - max(self._last_report, self._held_up)
        if gap <= self.config.max_report_gap or reports_waiting(self._api):
            return None
        return gap

    @property
    def commanded(self) -> NDArray[np.float64]:
        """The latest accepted ``send_action`` target, rad (what the panel's ghost shows)."""
        with self._lock:
            return self._goal.copy()

    @property
    def streamed(self) -> NDArray[np.float64]:
        """The latest target streamed to the arm (or, in shadow mode, the measured pose)."""
        with self._lock:
            return self._sent.copy()

    def measured(self) -> NDArray[np.float64]:
        """The joint angles, asked of the controller, rad; a failed query trips a fault."""
        code, q = self.api.get_servo_angle(is_radian=True)
        if code != 0:
            fault = self._fault_from_code(code, "get_servo_angle")
            self._trip(fault)
            raise ArmStoppedError(fault)
        return np.asarray(q[:6], dtype=float)

    def enable_motion(self) -> None:
        """Leave shadow mode: stream from the measured pose (the arm does not jump to an old
        target); refused while a fault stands."""
        if self._fault is not None:
            raise ArmStoppedError(self._fault)
        late = self.reports_late
        if late is not None:
            raise ArmNotReadyError(
                f"no report from the controller for {late:.1f} s (its errors and warnings "
                "cannot be seen): motion stays off; press Enable motion again once they arrive"
            )
        q = self.measured()
        with self._lock:
            self._prev = self._goal = self._sent = q
            self._goal_time = time.perf_counter()
            self._motion = True

    def disable_motion(self) -> None:
        """Back to shadow mode: streaming stops, the arm holds its last target."""
        with self._lock:
            self._motion = False

    def emergency_stop(self) -> None:
        """Stop the arm now (any thread), as a fault that must be cleared."""
        self._trip(Fault(FaultKind.EMERGENCY_STOP, None, "stopped by the operator"))

    def clear_fault(self) -> None:
        """After a fault: clear the controller's error and warning, re-enter servo mode and
        go back to shadow mode at the measured pose."""
        api = self.api
        if not api.connected:
            raise ArmConnectionError(f"the xArm at {self.config.ip} is not connected")
        error, warn = self._clean(api)
        if error or warn:
            raise ArmStoppedError(
                Fault(FaultKind.ERROR, error, error_meaning(error))
                if error
                else Fault(FaultKind.WARNING, warn, warning_meaning(warn))
            )
        self._check(api.motion_enable(True), "motion_enable")
        self._check(api.set_mode(1), "set_mode(1)")
        self._check(api.set_state(0), "set_state(0)")
        code, q = api.get_servo_angle(is_radian=True)
        self._check(code, "get_servo_angle")
        with self._lock:
            self._prev = self._goal = self._sent = np.asarray(q[:6], dtype=float)
            self._fault = None
            self._motion = False

    def _fault_from_code(self, code: int, what: str) -> Fault:
        api = self._api
        if api is None or not api.connected:
            return Fault(FaultKind.DISCONNECTED, code, f"{what}: the controller does not answer")
        if code == 1:  # HAS_ERROR: name the controller's error, asked if not yet reported
            error = api.error_code
            if not error:
                asked, (error, _) = api.get_err_warn_code()
                error = error if asked == 0 else 0
            if error:
                return Fault(FaultKind.ERROR, error, error_meaning(error))
        return Fault(FaultKind.API, code, f"{what} returned {code} ({api_code_meaning(code)})")

    def _trip(self, fault: Fault) -> None:
        """Stop the arm and keep the first fault."""
        with self._lock:
            first = self._fault is None
            if first:
                self._fault = fault
            self._motion = False
        api = self._api
        if api is not None and api.connected:
            api.set_state(4)
        if first and self.on_fault is not None:
            self.on_fault(fault)

    # -- the stream --------------------------------------------------------------------

    def _stream(self) -> None:
        if self.config.realtime:
            self.priority_note = promote_current_thread(CONTROL_PRIORITY + 1) or self.priority_note
        period = 1.0 / self.config.stream_hz
        next_t = time.perf_counter()
        last = None
        while not self._stop.is_set():
            now = time.perf_counter()
            if last is not None:
                self.periods.append(now - last)
                self._elapsed = now - last
            last = now
            try:
                self._cycle(now, period)
            except Exception as err:  # never let the watcher die silently
                self._trip(Fault(FaultKind.API, None, f"stream failed: {err!r}"))
            next_t += period
            pause = next_t - time.perf_counter()
            if pause > 0:
                time.sleep(pause)
            else:
                time.sleep(0.0002)  # never spin: a real-time thread would starve its core
            if pause < -period:
                # Held up (the interpreter lock, the host): the report thread was too, so the
                # report watchdog counts from now, not across a stall of our own.
                self._held_up = time.monotonic()
            if pause < -self.config.max_late:
                if self._motion:
                    late = -1000 * pause
                    self._trip(
                        Fault(FaultKind.DEADLINE, None, f"the stream ran {late:.0f} ms late")
                    )
                next_t = time.perf_counter()  # do not race to catch up

    def _cycle(self, now: float, period: float) -> None:
        api = self._api
        if api is None:
            return
        if not api.connected:
            if self._fault is None:
                self._trip(Fault(FaultKind.DISCONNECTED, None, "the controller does not answer"))
            return
        if self._fault is not None:
            return
        error, warn = api.error_code, api.warn_code  # from the latest report
        if error or warn:
            # A report can predate a clean_error (they come 5 a second): ask the controller.
            asked, codes = api.get_err_warn_code()
            if asked == 0:
                error, warn = codes
        if error:
            self._trip(Fault(FaultKind.ERROR, error, error_meaning(error)))
            return
        if warn:
            self._trip(Fault(FaultKind.WARNING, warn, warning_meaning(warn)))
            return
        gap = self.reports_late
        if gap is not None:
            # In shadow mode nothing is sent and the controller holds the arm, so late reports
            # stop nothing there (a loaded machine delayed them by 3 s at times): motion
            # stays off until they come (enable_motion refuses), and any error they then
            # carry trips as usual. Streaming, the arm cannot be left unwatched.
            with self._lock:
                if not self._motion:
                    return
            self._trip(
                Fault(
                    FaultKind.REPORTS,
                    None,
                    f"no report from the controller for {gap:.1f} s: its errors and warnings "
                    "cannot be seen",
                )
            )
            return
        with self._lock:
            if not self._motion:
                return
            a = min(1.0, (now - self._goal_time) * self.config.control_hz)
            wanted = self._prev + a * (self._goal - self._prev)
            q, note = self.safety.limit(wanted, self._sent, period)
            self._sent = q
        self.safety_note = note
        if note is not None:
            self.limited_periods += 1
            # Late, or still catching up on a late one: the step it was asked for is more
            # than one period's worth because the stream, not the caller, fell behind.
            self._behind = self._behind or self._elapsed > LATE_PERIOD * period
            if self._behind:
                self.late_limited_periods += 1
        else:
            self._behind = False
        code = api.set_servo_angle_j([float(v) for v in q], is_radian=True)
        if code != 0:
            self._trip(self._fault_from_code(code, "set_servo_angle_j"))

    # -- targets and readings ----------------------------------------------------------

    def joint_states(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Joint angles (rad) and speeds (rad/s), asked of the controller; a failed query
        trips a fault and raises :class:`ArmStoppedError`."""
        api = self.api
        code, states = api.get_joint_states(is_radian=True, num=2)
        if code == 0:
            return (
                np.asarray(states[0][:6], dtype=float),
                np.asarray(states[1][:6], dtype=float),
            )
        # Firmware before 1.9.0: angles by query, speeds from the report.
        return self.measured(), np.asarray(api.realtime_joint_speeds[:6], dtype=float)

    def set_goal(self, q: ArrayLike) -> None:
        """The target of the next control period, already checked (finite, in range); the
        stream interpolates to it from where the previous one had got to. Raises
        :class:`ArmStoppedError` after a fault. In shadow mode it is kept for display only."""
        if self._fault is not None:
            raise ArmStoppedError(self._fault)
        now = time.perf_counter()
        with self._lock:
            a = min(1.0, (now - self._goal_time) * self.config.control_hz)
            self._prev = self._prev + a * (self._goal - self._prev)
            self._goal = np.array(q, dtype=float)
            self._goal_time = now

    def trip(self, fault: Fault) -> None:
        """Stop the arm for a fault found outside the stream (a camera the operator needs)."""
        self._trip(fault)

    def stream_periods(self) -> NDArray[np.float64]:
        """The measured stream periods so far, s."""
        return np.asarray(self.periods, dtype=float)
