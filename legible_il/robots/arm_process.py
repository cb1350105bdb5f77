"""The real xArm6's stream in a process of its own: :class:`ArmProcess` runs an
:class:`~legible_il.robots.arm_stream.ArmStream` (UFACTORY's SDK, the servo stream and its
watchdog) in a child process and offers the same methods over pipes.

Why: in one interpreter the stream's real-time thread waits for the interpreter lock behind
every other thread of the process. On the 2-core test machine under load the panel's own
threads (a second browser tab connecting, the pages being written) held it up for 1.5 s, and
the SDK's report reader for a second; each such stall stops the arm. In its own process the
stream shares the lock only with the SDK's threads.

Three pipes, each served by its own thread in the child: calls (one at a time, under a lock),
the emergency stop (never queued behind a slow call), and the child's events (faults, pushed as
they happen). If the parent dies, the child's call pipe ends and it stops the arm and
disconnects; if the child dies or stops answering, every call raises
:class:`~legible_il.robots.arm_stream.ArmStoppedError` with a ``DISCONNECTED`` fault, and
``on_fault`` is told once.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import signal
import threading
from collections.abc import Callable
from multiprocessing.connection import Connection
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from legible_il.realtime import CONTROL_PRIORITY, promote_current_thread
from legible_il.robots.arm_stream import (
    ArmConnectionError,
    ArmNotReadyError,
    ArmStoppedError,
    ArmStream,
    StreamSettings,
)
from legible_il.robots.safety import Fault, FaultKind
from legible_il.robots.xarm_sdk import sdk_api

__all__ = ["ArmProcess"]

CALL_TIMEOUT = 15.0
"""A call the child has not answered in this long (s) means it hangs: it is killed. The SDK's
own command timeout is 2 s; a clear_fault makes a handful of commands."""
CONNECT_TIMEOUT = 60.0
"""The SDK's connect to an address that does not answer, and the child's start (s)."""

# Exceptions the child's calls raise on purpose, sent back as themselves; anything else is a
# bug or an SDK surprise, sent back as its text.
_PASSED = (ArmConnectionError, ArmNotReadyError, ArmStoppedError, ValueError, TimeoutError)


def _serve(
    settings: StreamSettings, calls: Connection, stops: Connection, events: Connection
) -> None:
    """The child: connect, then answer calls until told to disconnect or the parent goes."""
    # Ctrl-C at the terminal reaches the whole process group: the parent handles it (and
    # disconnects this child), so that the arm is not stopped under a call in flight. At
    # exit, multiprocessing ends a daemon child with SIGTERM: stop the arm first (finally).
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _exit_on_term)
    arm = ArmStream(settings, sdk_api)
    sending = threading.Lock()  # faults can trip on any of the child's threads

    def tell(fault: Fault) -> None:
        with sending, contextlib.suppress(OSError):  # the parent is gone: nobody to tell
            events.send(fault)

    arm.on_fault = tell
    try:
        arm.connect()
    except BaseException as err:
        calls.send(("err", _passed(err)))
        return
    calls.send(("ok", (arm.joint_limits, arm.priority_note)))
    if settings.realtime:  # the calls carry the targets: they must not wait behind anything
        promote_current_thread(CONTROL_PRIORITY)
    threading.Thread(target=_serve_stops, args=(arm, stops), daemon=True).start()
    try:
        while True:
            try:
                name, args = calls.recv()
            except (EOFError, OSError):  # the parent died: stop the arm (finally)
                return
            if name == "disconnect":
                break
            try:
                result = _CALLS[name](arm, *args)
            except Exception as err:
                calls.send(("err", _passed(err)))
            else:
                calls.send(("ok", result))
    finally:
        arm.disconnect()
    calls.send(("ok", None))


def _exit_on_term(signum: int, frame: object) -> None:
    raise SystemExit(128 + signum)


def _serve_stops(arm: ArmStream, stops: Connection) -> None:
    if arm.config.realtime:
        promote_current_thread(CONTROL_PRIORITY + 1)
    while True:
        try:
            stops.recv()
        except (EOFError, OSError):
            return
        arm.emergency_stop()
        stops.send(None)


def _passed(err: BaseException) -> BaseException:
    if isinstance(err, _PASSED):
        return err
    return RuntimeError(f"the arm's process failed: {err!r}")


_CALLS: dict[str, Callable[..., Any]] = {
    "fault": lambda arm: arm.fault,
    "motion_enabled": lambda arm: arm.motion_enabled,
    "reports_late": lambda arm: arm.reports_late,
    "commanded": lambda arm: arm.commanded,
    "streamed": lambda arm: arm.streamed,
    "safety_note": lambda arm: arm.safety_note,
    "limited_periods": lambda arm: arm.limited_periods,
    "late_limited_periods": lambda arm: arm.late_limited_periods,
    "enable_motion": ArmStream.enable_motion,
    "disable_motion": ArmStream.disable_motion,
    "clear_fault": ArmStream.clear_fault,
    "measured": ArmStream.measured,
    "joint_states": ArmStream.joint_states,
    "set_goal": ArmStream.set_goal,
    "trip": ArmStream.trip,
    "stream_periods": ArmStream.stream_periods,
}


class ArmProcess:
    """:class:`~legible_il.robots.arm_stream.ArmStream`'s methods, run in a child process
    that holds the SDK (UFACTORY's ``XArmAPI``). ``__init__`` only stores; :meth:`connect`
    starts the child."""

    def __init__(self, config: StreamSettings) -> None:
        self.config = config
        self.on_fault: Callable[[Fault], None] | None = None
        """Called (on this object's event thread) when a fault stops the arm."""
        self.priority_note: str | None = None
        """Why the stream runs at normal priority, if it was asked for real-time and refused."""
        self._process: Any = None
        self._calls: Connection | None = None
        self._stops: Connection | None = None
        self._lock = threading.Lock()
        self._stop_lock = threading.Lock()
        self._dead_lock = threading.Lock()
        self._dead: Fault | None = None
        self._closing = False
        self._limits = np.zeros((6, 2))
        self._events: threading.Thread | None = None
        self._last: dict[str, Any] = {"commanded": np.zeros(6), "streamed": np.zeros(6)}

    # -- lifecycle ---------------------------------------------------------------------

    @property
    def connected(self) -> bool:
        return self._process is not None

    def connect(self) -> None:
        if self._process is not None:
            raise ArmConnectionError(f"the xArm at {self.config.ip} is already connected")
        # spawn, not fork: this process has threads (viser's, the recorder's) that a fork
        # would copy mid-flight.
        ctx = mp.get_context("spawn")
        calls, child_calls = ctx.Pipe()
        stops, child_stops = ctx.Pipe()
        events, child_events = ctx.Pipe(duplex=False)
        process = ctx.Process(
            target=_serve,
            args=(self.config, child_calls, child_stops, child_events),
            name=f"xarm-{self.config.ip}",
            daemon=True,  # multiprocessing ends it (SIGTERM) at exit; it stops the arm first
        )
        process.start()
        for end in (child_calls, child_stops, child_events):
            end.close()  # so that the child's death ends these pipes here
        try:
            status, value = self._receive(calls, process, CONNECT_TIMEOUT, "connect")
        except BaseException:
            process.kill()
            process.join()
            raise
        if status == "err":
            process.join(5.0)
            raise value
        self._limits, self.priority_note = value
        self._process, self._calls, self._stops = process, calls, stops
        self._dead, self._closing = None, False
        self._events = threading.Thread(
            target=self._watch, args=(events,), name="xarm-events", daemon=True
        )
        self._events.start()

    def disconnect(self) -> None:
        """Stop the arm (the child leaves it in position mode, holding still) and end the
        child; a dead child is only reaped."""
        process, calls = self._process, self._calls
        if process is None or calls is None:
            return
        self._closing = True
        with self._lock:
            if self._dead is None and process.is_alive():
                try:
                    calls.send(("disconnect", ()))
                    self._receive(calls, process, CALL_TIMEOUT, "disconnect")
                except (ArmStoppedError, OSError):
                    pass
            process.join(5.0)
            if process.is_alive():
                process.kill()
                process.join()
            for pipe in (calls, self._stops):
                if pipe is not None:
                    pipe.close()
            self._process = self._calls = self._stops = None
        if self._events is not None:
            self._events.join(5.0)
            self._events = None

    # -- the child -------------------------------------------------------------------

    def _died(self, why: str) -> Fault:
        """The child is gone or hangs: kill it (its death drops the SDK's socket, and the
        controller holds the arm), keep the fault, tell ``on_fault`` once."""
        with self._dead_lock:
            first = self._dead is None
            if first:
                self._dead = Fault(FaultKind.DISCONNECTED, None, why)
            fault = self._dead
        assert fault is not None
        process = self._process
        if process is not None and process.is_alive():
            process.kill()
        if first and not self._closing and self.on_fault is not None:
            self.on_fault(fault)
        return fault

    def _receive(self, pipe: Connection, process: Any, timeout: float, what: str) -> Any:
        try:
            if pipe.poll(timeout):
                return pipe.recv()
        except (EOFError, OSError):
            pass
        else:
            if process.is_alive():
                raise ArmStoppedError(
                    self._died(f"the arm's process did not answer {what} in {timeout:.0f} s")
                )
        process.join(1.0)
        raise ArmStoppedError(
            self._died(f"the arm's process died (exit code {process.exitcode}) during {what}")
        )

    def _call(self, name: str, *args: Any, timeout: float = CALL_TIMEOUT) -> Any:
        with self._lock:
            calls, process = self._calls, self._process
            if calls is None or process is None:
                raise ArmConnectionError(f"the xArm at {self.config.ip} is not connected")
            if self._dead is not None:
                raise ArmStoppedError(self._dead)
            try:
                calls.send((name, args))
            except OSError:
                process.join(1.0)
                raise ArmStoppedError(
                    self._died(f"the arm's process died (exit code {process.exitcode})")
                ) from None
            status, value = self._receive(calls, process, timeout, name)
        if status == "err":
            raise value
        return value

    def _watch(self, events: Connection) -> None:
        """Faults as the child's stream finds them; the pipe's end is the child's end."""
        while True:
            try:
                fault = events.recv()
            except (EOFError, OSError):
                break
            if self.on_fault is not None:
                self.on_fault(fault)
        events.close()
        process = self._process
        if not self._closing and process is not None:
            process.join(1.0)
            self._died(f"the arm's process died (exit code {process.exitcode})")

    # -- state -----------------------------------------------------------------------

    def _state(self, name: str) -> Any:
        """A reading; once the child is gone, the last one it gave (displays read these)."""
        if self._dead is None and self._calls is not None:
            with contextlib.suppress(ArmStoppedError, ArmConnectionError):  # gone meanwhile
                self._last[name] = self._call(name)
        return self._last.get(name)

    @property
    def fault(self) -> Fault | None:
        return self._dead or self._state("fault")

    @property
    def motion_enabled(self) -> bool:
        return self._dead is None and bool(self._state("motion_enabled"))

    @property
    def reports_late(self) -> float | None:
        return None if self._dead else self._state("reports_late")

    @property
    def commanded(self) -> NDArray[np.float64]:
        return np.array(self._state("commanded"), dtype=float)

    @property
    def streamed(self) -> NDArray[np.float64]:
        return np.array(self._state("streamed"), dtype=float)

    @property
    def safety_note(self) -> str | None:
        return self._state("safety_note")

    @property
    def limited_periods(self) -> int:
        return int(self._state("limited_periods"))

    @property
    def late_limited_periods(self) -> int:
        return int(self._state("late_limited_periods"))

    @property
    def joint_limits(self) -> NDArray[np.float64]:
        return self._limits.copy()

    # -- commands --------------------------------------------------------------------

    def enable_motion(self) -> None:
        self._call("enable_motion")

    def disable_motion(self) -> None:
        self._call("disable_motion")

    def emergency_stop(self) -> None:
        """Sent on a pipe of its own, so that it never waits behind another call."""
        stops, process = self._stops, self._process
        if stops is None or process is None:
            return
        with self._stop_lock:
            try:
                stops.send(None)
                if stops.poll(CALL_TIMEOUT):
                    stops.recv()
                    return
            except (EOFError, OSError):
                pass
        self._died("the arm's process did not take the emergency stop")

    def clear_fault(self) -> None:
        self._call("clear_fault", timeout=4 * CALL_TIMEOUT)

    def measured(self) -> NDArray[np.float64]:
        return self._call("measured")

    def joint_states(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        return self._call("joint_states")

    def set_goal(self, q: ArrayLike) -> None:
        self._call("set_goal", np.asarray(q, dtype=float))

    def trip(self, fault: Fault) -> None:
        self._call("trip", fault)

    def stream_periods(self) -> NDArray[np.float64]:
        return self._call("stream_periods")
