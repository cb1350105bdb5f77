"""``FakeXArmAPI``: the part of UFACTORY's ``xarm.wrapper.XArmAPI`` that legible-il uses, with
the controller behind it simulated, for tests and benchmarks where no arm can be reached.

Faithful to xarm-python-sdk 1.18.4 where it matters to a caller:

- the same method names, arguments and return shapes (``code`` or ``(code, value)``), units
  (degrees unless ``is_radian``) and return codes (``xarm.x3.code.APIState``: -1 when not
  connected, -8 for a joint target out of the SDK's range, 1 while a controller error is
  present, 9 when the arm is not ready to move);
- the controller's state machine: ``set_mode`` takes effect at the next ``set_state(0)``;
  state 4 (stopped) after ``set_state(4)``, an error or ``emergency_stop()``; 5 while motors
  are disabled; a controller error stops the arm and is cleared only by ``clean_error()``
  followed by ``motion_enable(True)`` and ``set_state(0)``; a warning does not stop it (the
  controller keeps moving, which is why the caller must);
- servo mode: ``set_servo_angle_j`` moves the arm only in mode 1, and only the latest target
  counts. Each joint follows its target as a first-order lag (``tau``) capped at the xArm's
  180 deg/s.

What a real controller does and this does not: collision detection, self-collision, payload,
the Cartesian API, the network. Report values are computed on demand; report callbacks
(``register_report_callback``) are called at the SDK's default 5 Hz while connected. Faults
are injected with :meth:`inject_error`, :meth:`inject_warning` and :meth:`drop_connection`.

The tests drive the real SDK against :mod:`legible_il.emulator` instead; this stays as the
in-process baseline of ``benchmarks/bench_emulator.py`` (the same stream without the SDK and
the network) and for firmware behaviour the emulator does not claim to know (an old
controller without ``get_joint_states``).
"""

from __future__ import annotations

import contextlib
import math
import sys
import threading
import time
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from legible_il.arm.limits import XARM6_LIMITS

# The SDK prints its version on import; stdout is for our JSON results.
with contextlib.redirect_stdout(sys.stderr):
    from xarm.core.config.x_config import XCONF
    from xarm.x3.code import APIState

__all__ = ["FakeXArmAPI"]

_LIMITS = np.array(XCONF.Robot.JOINT_LIMITS[6][XCONF.Robot.Type.XARM6_X4])
_SPEED_CAP = min(XARM6_LIMITS.joint_speed)  # the one definition: 180 deg/s
_SLACK = math.radians(0.1)  # the SDK's own tolerance on its joint range check


class FakeXArmAPI:
    """A simulated xArm6 controller behind the SDK's ``XArmAPI`` surface."""

    def __init__(
        self,
        port: str | None = None,
        is_radian: bool = False,
        do_not_open: bool = False,
        *,
        start_qpos: Sequence[float] = (0.0,) * 6,
        tau: float = 0.03,
        device_type: int = XCONF.Robot.Type.XARM6_X4,
        sn: str = "XI130000000000",
        **kwargs: Any,
    ) -> None:
        self.port = port
        self._is_radian = is_radian
        self._lock = threading.RLock()
        self._q = np.asarray(start_qpos, dtype=float).copy()
        self._dq = np.zeros(6)
        self._target = self._q.copy()
        self._t = time.monotonic()
        self._tau = tau
        self._connected = False
        self._enabled = False
        self._mode = 0
        self._pending_mode = 0
        self._state = 4
        self._error = 0
        self._warn = 0
        self.device_type = device_type
        self.sn = sn
        """Serial number; its digits 2 to 6 name the hardware revision (1305 and later have
        tighter joints 2 and 3, ``XCONF.Robot.Type.XARM6_X4_1305``)."""
        self.axis = 6
        self.version_number = (2, 6, 0)
        self.is_simulation_robot = False
        self.servo_calls: list[tuple[float, tuple[float, ...]]] = []
        """Every ``set_servo_angle_j`` call: (``time.perf_counter()`` at the call, radians)."""
        self.calls: list[str] = []
        """Names of the state-changing calls, in order."""
        self.on_servo: Callable[[float], None] | None = None
        """Called with ``time.perf_counter()`` as each servo command arrives (benchmarks)."""
        self.refuse_connect = False
        """Make :meth:`connect` fail, as an unreachable address does."""
        self.joint_states_code = 0
        """Code ``get_joint_states`` answers while connected (firmware before 1.9.0 has no
        such command)."""
        self._report_callbacks: list[Callable[[dict[str, Any]], None]] = []
        self._reporter: threading.Thread | None = None
        if not do_not_open:
            self.connect()

    # -- the simulated controller --------------------------------------------------------

    def _advance(self) -> None:
        now = time.monotonic()
        dt = now - self._t
        self._t = now
        if dt <= 0:
            return
        moving = self._connected and self._enabled and self._error == 0 and self._state in (1, 2)
        if not moving:
            self._dq[:] = 0.0
            return
        step = (self._target - self._q) * (1.0 - math.exp(-dt / self._tau))
        step = np.clip(step, -_SPEED_CAP * dt, _SPEED_CAP * dt)
        self._q += step
        self._dq = step / dt
        self._state = 1 if np.abs(self._target - self._q).max() > 1e-4 else 2

    def _stop(self) -> None:
        self._advance()
        self._target = self._q.copy()
        self._dq[:] = 0.0
        self._state = 4

    def inject_error(self, code: int) -> None:
        """The controller reports error ``code`` (see ``ControllerErrorCodeMap``) and stops."""
        with self._lock:
            self._error = int(code)
            self._stop()

    def inject_warning(self, code: int) -> None:
        """The controller reports warning ``code``; like the real one, it keeps moving."""
        with self._lock:
            self._advance()
            self._warn = int(code)

    def drop_connection(self) -> None:
        """The network goes away: every later call answers NOT_CONNECTED."""
        with self._lock:
            self._advance()
            self._connected = False

    def _deg(self, values: np.ndarray, is_radian: bool | None) -> list[float]:
        radian = self._is_radian if is_radian is None else is_radian
        out = values if radian else np.degrees(values)
        return [float(v) for v in out] + [0.0]

    # -- connection ----------------------------------------------------------------------

    def connect(self, port: str | None = None, baudrate=None, timeout=None, axis=None, **kw):
        if self.refuse_connect:  # what the SDK raises when the controller does not answer
            raise Exception(f"can not connect to port/ip {port or self.port}")
        with self._lock:
            self._connected = True
            self._t = time.monotonic()
            self.calls.append("connect")
        self._reporter = threading.Thread(target=self._report, name="fake-xarm-report", daemon=True)
        self._reporter.start()

    def _report(self) -> None:
        """What the SDK's report thread does for callbacks: one call per report (5 Hz)."""
        while self._connected:
            for callback in list(self._report_callbacks):
                callback({"error_code": self._error, "warn_code": self._warn})
            time.sleep(0.2)

    def register_report_callback(
        self, callback: Any = None, report_cartesian=True, report_joints=True, report_state=True,
        report_error_code=True, report_warn_code=True, report_mtable=True, report_mtbrake=True,
        report_cmd_num=True,
    ) -> bool:  # fmt: skip
        if callback not in self._report_callbacks:
            self._report_callbacks.append(callback)
        return True

    def release_report_callback(self, callback: Any = None) -> bool:
        if callback in self._report_callbacks:
            self._report_callbacks.remove(callback)
        return True

    def disconnect(self) -> None:
        with self._lock:
            self._advance()
            self._connected = False
            self.calls.append("disconnect")

    @property
    def connected(self) -> bool:
        return self._connected

    @property
    def default_is_radian(self) -> bool:
        return self._is_radian

    # -- state ---------------------------------------------------------------------------

    @property
    def mode(self) -> int:
        return self._mode

    @property
    def state(self) -> int:
        with self._lock:
            self._advance()
            return self._state

    @property
    def error_code(self) -> int:
        return self._error

    @property
    def warn_code(self) -> int:
        return self._warn

    @property
    def has_error(self) -> bool:
        return self._error != 0

    @property
    def has_warn(self) -> bool:
        return self._warn != 0

    @property
    def has_err_warn(self) -> bool:
        return self.has_error or self.has_warn

    @property
    def angles(self) -> list[float]:
        with self._lock:
            self._advance()
            return self._deg(self._q, None)

    @property
    def realtime_joint_speeds(self) -> list[float]:
        with self._lock:
            self._advance()
            return self._deg(self._dq, None)

    def get_state(self) -> tuple[int, int]:
        if not self._connected:
            return APIState.NOT_CONNECTED, 0
        return 0, self.state

    def get_err_warn_code(self, show: bool = False, lang: str = "en") -> tuple[int, list[int]]:
        if not self._connected:
            return APIState.NOT_CONNECTED, [0, 0]
        return 0, [self._error, self._warn]

    def clean_error(self) -> int:
        with self._lock:
            if not self._connected:
                return APIState.NOT_CONNECTED
            self.calls.append("clean_error")
            self._error = 0
            self._state = 4  # the controller needs motion_enable and set_state(0) again
            self._enabled = False
            return 0

    def clean_warn(self) -> int:
        with self._lock:
            if not self._connected:
                return APIState.NOT_CONNECTED
            self.calls.append("clean_warn")
            self._warn = 0
            return 0

    def motion_enable(self, enable: bool = True, servo_id: int | None = None) -> int:
        with self._lock:
            if not self._connected:
                return APIState.NOT_CONNECTED
            self.calls.append(f"motion_enable({bool(enable)})")
            self._advance()
            self._enabled = bool(enable)
            if not enable:
                self._target = self._q.copy()
                self._state = 5
            elif self._state == 5:
                self._state = 4
            return 0

    def set_mode(self, mode: int = 0, detection_param: int = 0) -> int:
        with self._lock:
            if not self._connected:
                return APIState.NOT_CONNECTED
            self.calls.append(f"set_mode({mode})")
            self._pending_mode = int(mode)
            return 0

    def set_state(self, state: int = 0) -> int:
        with self._lock:
            if not self._connected:
                return APIState.NOT_CONNECTED
            self.calls.append(f"set_state({state})")
            if state == 4:
                self._stop()
            elif state == 0:
                self._advance()
                self._mode = self._pending_mode
                if self._enabled and self._error == 0:
                    self._target = self._q.copy()  # a new mode starts from where the arm is
                    self._state = 2
            elif state == 3:
                self._state = 3
            return 0  # the SDK maps the controller's error/warn replies to 0 here

    def emergency_stop(self) -> None:
        # The SDK's emergency_stop() sets state 4 until it holds and returns nothing.
        self.set_state(4)

    # -- motion --------------------------------------------------------------------------

    def get_servo_angle(
        self, servo_id: int | None = None, is_radian: bool | None = None, is_real: bool = False
    ) -> tuple[int, Any]:
        with self._lock:
            if not self._connected:
                return APIState.NOT_CONNECTED, self._deg(self._q, is_radian)
            self._advance()
            values = self._deg(self._q, is_radian)
            if servo_id is not None and servo_id != 8:
                return 0, values[servo_id - 1]
            return 0, values

    def get_joint_states(
        self, is_radian: bool | None = None, num: int = 3
    ) -> tuple[int, list[list[float]]]:
        with self._lock:
            self._advance()
            code = self.joint_states_code if self._connected else APIState.NOT_CONNECTED
            result = [self._deg(self._q, is_radian)]
            if num >= 2:
                result.append(self._deg(self._dq, is_radian))
            if num >= 3:
                result.append([0.0] * 7)
            return code, result

    def set_servo_angle_j(
        self,
        angles: Sequence[float],
        speed: float | None = None,
        mvacc: float | None = None,
        mvtime: float | None = None,
        is_radian: bool | None = None,
        **kwargs: Any,
    ) -> int:
        now = time.perf_counter()
        with self._lock:
            if not self._connected:
                return APIState.NOT_CONNECTED
            radian = self._is_radian if is_radian is None else is_radian
            q = np.array([a if radian else math.radians(a) for a in list(angles)[:6]], float)
            out = (q < _LIMITS[:, 0] - _SLACK) | (q > _LIMITS[:, 1] + _SLACK) | ~np.isfinite(q)
            if out.any():
                return APIState.OUT_OF_RANGE
            self.servo_calls.append((now, tuple(float(v) for v in q)))
            if self.on_servo is not None:
                self.on_servo(now)
            if self._error:
                return APIState.HAS_ERROR
            self._advance()
            if not self._enabled or self._state not in (1, 2):
                return APIState.STATE_NOT_READY
            if self._mode == 1:  # other modes ignore servo targets (the SDK only logs it)
                self._target = q
            return 0
