"""The panel's control thread: queued operations, then one control period, at a fixed rate.

viser's callbacks never touch the simulation, the IK or the recorder: they hand an operation
to this thread (:meth:`ControlLoop.submit`), which runs the queued operations at the start of
each tick and then the tick itself (:class:`Tick`: rate-limit the flange target, IK,
physics, record the frame, mirror the scene). Everything that owns state is therefore touched by one
thread only, in order.
"""

from __future__ import annotations

import threading
import time
from collections import deque
from collections.abc import Callable
from concurrent.futures import Future
from queue import Empty, SimpleQueue
from typing import Any

from legible_il.arm.xarm6 import JOINT_NAMES
from legible_il.realtime import promote_current_thread
from legible_il.task.simulation import Simulation
from legible_il.task.viewpoint import Viewpoint
from legible_il.teleop.display import View
from legible_il.teleop.mirror import SceneMirror
from legible_il.teleop.motion import Motion
from legible_il.teleop.recording import Recording
from legible_il.teleop.safety_panel import RealArm

__all__ = ["ControlLoop", "Tick"]

_MIN_PAUSE_S = 0.0005


class ControlLoop:
    """Runs ``tick`` every ``dt`` seconds on a thread of its own; the constructor only stores.

    ``on_op_error`` hears of an operation that raised (its future holds the error too);
    ``on_exit`` runs on the thread as it ends, however it ends; ``on_error`` hears of the
    error that ended it.
    """

    def __init__(
        self,
        dt: float,
        tick: Callable[[], None],
        on_op_error: Callable[[Exception], None],
        on_exit: Callable[[], None],
        on_error: Callable[[BaseException], None],
    ) -> None:
        self.dt = dt
        self._tick = tick
        self._on_op_error = on_op_error
        self._on_exit = on_exit
        self._on_error = on_error
        self.tick_seconds: deque[float] = deque(maxlen=100_000)
        """Wall time of each control tick (the benchmark reads it)."""
        self.tick_started: deque[float] = deque(maxlen=100_000)
        """``time.perf_counter()`` at the start of each tick."""
        self.tick_cpu_seconds: deque[float] = deque(maxlen=100_000)
        """CPU time of the control thread in each tick: the tick's own work, without the
        time other threads and processes took the CPU from it."""
        self.realtime = False
        """Whether the loop runs at real-time priority (asked for and allowed)."""
        self.priority_note: str | None = None
        """Why it does not, when it was asked to."""
        self._ops: SimpleQueue[tuple[Callable[[], Any], Future[Any]]] = SimpleQueue()
        self._ticked = threading.Condition()
        self._tick_count = 0
        self._stop = threading.Event()
        self._prioritised = threading.Event()
        self._thread: threading.Thread | None = None

    @property
    def tick_count(self) -> int:
        """Control ticks run so far."""
        return self._tick_count

    def start(self, realtime: bool) -> None:
        """Start the thread (at real-time priority if ``realtime`` and the OS allows it);
        returns once it has tried."""
        self._thread = threading.Thread(
            target=self._run, args=(realtime,), name="legible-il-panel", daemon=True
        )
        self._thread.start()
        self._prioritised.wait(5.0)

    def stop(self) -> None:
        """Stop the loop and wait for it (queued operations are still answered)."""
        self._stop.set()
        if self._thread is not None:
            self._thread.join()

    def submit(self, op: Callable[[], Any]) -> Future[Any]:
        """Run ``op`` on the control thread before its next tick; its result in the future."""
        future: Future[Any] = Future()
        self._ops.put((op, future))
        return future

    def wait_until(
        self, predicate: Callable[[], bool], timeout: float, failed: Callable[[], bool]
    ) -> bool:
        """Wait, tick by tick, until ``predicate()`` holds (checked on the caller's thread);
        False at the timeout or once ``failed()``."""
        deadline = time.monotonic() + timeout
        with self._ticked:
            while not predicate():
                left = deadline - time.monotonic()
                if left <= 0 or failed():
                    return False
                self._ticked.wait(min(left, 0.5))
        return True

    def _run_ops(self) -> None:
        while True:
            try:
                op, future = self._ops.get_nowait()
            except Empty:
                return
            try:
                future.set_result(op())
            except Exception as err:  # told to the operator, and to whoever waits
                self._on_op_error(err)
                future.set_exception(err)

    def _run(self, realtime: bool) -> None:
        if realtime:
            self.priority_note = promote_current_thread()
        self.realtime = realtime and self.priority_note is None
        self._prioritised.set()
        next_tick = time.perf_counter()
        try:
            while not self._stop.is_set():
                self._run_ops()
                t0, c0 = time.perf_counter(), time.thread_time()
                self._tick()
                self.tick_started.append(t0)
                self.tick_seconds.append(time.perf_counter() - t0)
                self.tick_cpu_seconds.append(time.thread_time() - c0)
                with self._ticked:
                    self._tick_count += 1
                    self._ticked.notify_all()
                next_tick += self.dt
                pause = next_tick - time.perf_counter()
                if pause > 0:
                    time.sleep(pause)
                else:
                    if self.realtime:  # a real-time thread that never sleeps starves its core
                        time.sleep(_MIN_PAUSE_S)
                    if pause < -self.dt:  # fell behind (a stall): restart the clock, never race
                        next_tick = time.perf_counter()
        except BaseException as err:  # handed over: the main thread says it in one line
            self._on_error(err)
        finally:
            self._run_ops()  # answer anything still queued
            self._on_exit()


class Tick:
    """One control period (control thread): the flange target's step and the IK, then the
    recorded frame (while recording), physics (or the real arm's command), the mirrored 3D
    view, and a snapshot of the state for the display thread (:attr:`view`)."""

    def __init__(
        self,
        robot: Any,
        real: RealArm | None,
        sim: Simulation,
        motion: Motion,
        recording: Recording,
        mirror: SceneMirror,
        viewpoint: Callable[[], Viewpoint],
    ) -> None:
        self.robot, self.real, self.sim = robot, real, sim
        self.motion, self.recording, self.mirror = motion, recording, mirror
        self._viewpoint = viewpoint
        self.view: View | None = None
        """The latest snapshot, swapped in as one reference."""

    def __call__(self) -> None:
        real = self.real
        q_cmd = self.motion.step()
        action = {f"{j}.pos": float(v) for j, v in zip(JOINT_NAMES, q_cmd, strict=True)}
        observed = False
        if self.recording.recorder.recording:
            obs = self.robot.get_observation() if real is None else real.observe()
            observed = True
            if obs is not None:
                # A real observer camera's frame, if any; else the recorder's process renders
                # the observer's view of the recorded state.
                image = real.observer_image(obs) if real is not None else None
                self.recording.add_frame(obs, action, image)
        if real is not None:  # sends (unless in shadow mode), follows the measured arm
            real.command(action, observed)
        else:
            self.robot.send_action(action)
        self.mirror.update(self.sim.data)
        self.snapshot()

    def snapshot(self) -> None:
        """What the display thread shows: a copy of the state."""
        sim = self.sim
        self.view = View(
            sim.qpos, sim.ee_pos, sim.goal, sim.distractor, self._viewpoint(), self.recording.path
        )
