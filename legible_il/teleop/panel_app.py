"""The browser teleop panel: a viser page that drives the simulated xArm6 and records legible
demonstrations through the durable recorder (in its own process).

Threads. viser runs its callbacks on its own thread pool; they never touch the simulation,
the IK or the recorder. They check who sent the event (only the driving tab may drive) and
hand an operation to the control thread (:meth:`Panel.submit`), which runs queued operations
at the start of each tick and then does one control period: rate-limit the flange target,
IK, physics, record the frame, mirror the scene, and leave a snapshot of the state. Everything
that owns state (the simulation, the IK, the recorder's episode) is therefore touched by one
thread only, in order. Each tab gets a page of its own (:mod:`legible_il.teleop.page`), so
that a watching tab's controls are greyed out; the 3D scene is one for all. A display thread
redraws every page at 5 Hz from the latest snapshot:
the observer's view (its own renderer and state, so it never reads the simulation mid-step),
the path, the posterior and the status. The recorder is a process of its own
(:class:`ProcessRecorder`): it renders the observer video from the recorded states and writes
episodes there, so control never waits for rendering, parquet or video encoding, nor for the
interpreter lock they would hold.

The real arm (``--robot xarm6``): :mod:`legible_il.teleop.safety_panel` builds the robot and
a digital twin that stands in for the simulation here (drawn, rendered, holding the objects,
its arm set to the measured joints each tick); ``self.real`` is then set and the few places
that differ (sending, homing, starting an episode) ask it.
"""

from __future__ import annotations

import contextlib
import gc
import ipaddress
import math
import re
import sys
import threading
import time
import warnings
from collections import deque
from collections.abc import Callable
from concurrent.futures import Future
from dataclasses import dataclass
from queue import Empty, SimpleQueue
from typing import Any

import numpy as np
import viser
from numpy.typing import ArrayLike, NDArray
from PIL import Image, ImageDraw

from legible_il.datasets.process_recorder import (
    ProcessRecorder,
    RecorderEvent,
    RecorderProcessError,
)
from legible_il.datasets.recorder import RecorderConfig
from legible_il.datasets.schema import EpisodeInfo, Source, as_point
from legible_il.eval.episode import GUESS_NAMES, score_episode
from legible_il.eval.observer import DEFAULT_OBSERVER, ObserverConfig
from legible_il.realtime import promote_current_thread
from legible_il.robots.sim import XArm6Sim
from legible_il.robots.simulation import Simulation, SimulationConfig
from legible_il.robots.xarm6 import HOME_QPOS, JOINT_LIMITS, JOINT_NAMES
from legible_il.task.reward import success as reached
from legible_il.task.sampling import TaskConfig, sample_scene
from legible_il.task.viewpoint import Viewpoint
from legible_il.task.viewregion import ViewRegion
from legible_il.teleop.access import AccessGuard, new_token, serve_panel
from legible_il.teleop.ik import IKConfig, IKFollower
from legible_il.teleop.mirror import SceneMirror
from legible_il.teleop.page import RANDOM_CHOICE, Page, build_page
from legible_il.teleop.panel import RecordConfig
from legible_il.teleop.safety_panel import RealArm, make_robot

__all__ = ["Panel", "Workspace", "clamp_target"]

_GOAL_RGB = (60, 170, 90)
_DISPLAY_PERIOD_S = 0.2  # the observer's view, the plots and the status at 5 Hz
_SWITCH_INTERVAL_S = 0.001
_MIN_PAUSE_S = 0.0005
_DISPLAY_START_S = 120.0  # the first render, on a loaded machine
_DISTRACTOR_RGB = (150, 150, 160)
_SHOULDER = np.array([0.0, 0.0, 0.267])


@dataclass(frozen=True)
class Workspace:
    """Where the flange target may go: the reach of the xArm6 with the flange pointing down,
    kept off its own base and above the table."""

    max_reach: float = 0.62
    """Farthest target from the shoulder (joint 2's axis), m."""
    min_radius: float = 0.15
    """Nearest target to the base's vertical axis, m (closer, the arm folds into itself)."""
    z: tuple[float, float] = (0.035, 0.55)
    """Target height range above the table, m (the IK lifts below the lower bound too)."""
    max_speed: float = 0.4
    """Fastest the flange target moves, m/s: a gizmo dragged far away is approached, not
    jumped to."""
    object_x: tuple[float, float] = (0.2, 0.7)
    """Range of x where the goal and the distractor may be dragged, m."""
    object_y: tuple[float, float] = (-0.45, 0.45)
    """Range of y where the goal and the distractor may be dragged, m."""


def clamp_target(p: ArrayLike, ws: Workspace) -> tuple[NDArray[np.float64], str | None]:
    """The nearest reachable target to ``p``, and why it was moved (None when it was not)."""
    q = np.array(p, dtype=float).reshape(3)
    if not np.isfinite(q).all():
        return _SHOULDER + np.array([0.3, 0.0, -0.1]), "target was not a finite point"
    why = []
    lo, hi = ws.z
    if not lo <= q[2] <= hi:
        why.append(f"height {q[2]:.2f} m outside [{lo:.3f}, {hi:.2f}] m")
        q[2] = min(max(q[2], lo), hi)
    radial = math.hypot(q[0], q[1])
    if radial < ws.min_radius:
        why.append(f"{radial:.2f} m from the base's axis, nearer than {ws.min_radius:.2f} m")
        direction = np.array([1.0, 0.0]) if radial < 1e-9 else q[:2] / radial
        q[:2] = direction * ws.min_radius
    reach = float(np.linalg.norm(q - _SHOULDER))
    if reach > ws.max_reach:
        why.append(f"{reach:.2f} m from the shoulder, beyond the arm's {ws.max_reach:.2f} m")
        q = _SHOULDER + (q - _SHOULDER) * (ws.max_reach / reach)
        q[2] = max(q[2], lo)
    return q, ("; ".join(why) if why else None)


@dataclass(frozen=True)
class _View:
    """The state the display thread draws, copied at the end of a control tick."""

    qpos: NDArray[np.float64]
    ee: NDArray[np.float64]
    goal: NDArray[np.float64]
    distractor: NDArray[np.float64]
    viewpoint: Viewpoint
    path: list[NDArray[np.float64]]


def _task_label(task: str) -> str:
    """The viewpoint named in a task string (see :func:`task_string`)."""
    m = re.search(r"at the (.+?) view", task)
    return m.group(1) if m else task


class Panel:
    """The panel; the constructor only stores, :meth:`start` does the I/O, :meth:`stop`
    finishes (the dataset is finalised)."""

    def __init__(
        self,
        cfg: RecordConfig,
        workspace: Workspace | None = None,
        make_api: Callable[[str], Any] | None = None,
        observer: ObserverConfig = DEFAULT_OBSERVER,
    ) -> None:
        """``make_api`` replaces UFACTORY's ``XArmAPI`` for ``--robot xarm6`` (tests);
        ``observer`` is the automatic observer whose pause and guess the pages show."""
        self.cfg = cfg
        self.observer = observer
        self._make_api = make_api
        self.real: RealArm | None = None
        """The real arm's additions (``--robot xarm6``), else None."""
        self.workspace = workspace or Workspace()
        self.dt = 1.0 / cfg.fps
        self.task = TaskConfig()
        self.viewpoint = Viewpoint.parse(cfg.viewpoint)
        self.scene_seed = -1
        self.message = ""
        """The latest thing the panel told the operator."""
        self.status_text = ""
        """The status every page shows (the real arm, a clamped target, the latest message)."""
        self.episode_text = ""
        """The episode's state and the saved counts, as every page shows them."""
        self.legibility_text = ""
        """The live legibility feedback, as every page shows it."""
        self.clamp_note: str | None = None
        """Why the current target was moved into the workspace, if it was."""
        self.ignored_inputs = 0
        """Inputs from tabs that watch (only the driving tab drives)."""
        self.saves_issued = 0
        """Episodes handed to the recorder in this session."""
        self.tick_seconds: deque[float] = deque(maxlen=100_000)
        """Wall time of each control tick (the benchmark reads it)."""
        self.tick_started: deque[float] = deque(maxlen=100_000)
        """``time.perf_counter()`` at the start of each tick."""
        self.tick_cpu_seconds: deque[float] = deque(maxlen=100_000)
        """CPU time of the control thread in each tick: the tick's own work, without the
        time other threads and processes took the CPU from it."""
        self.realtime = False
        """Whether the control loop runs at real-time priority (``cfg.realtime`` and allowed)."""
        self.priority_note: str | None = None
        """Why it does not, when it was asked to."""
        self.error: BaseException | None = None
        self._prioritised = threading.Event()
        self._display_ready = threading.Event()
        self._ops: SimpleQueue[tuple[Callable[[], Any], Future[Any]]] = SimpleQueue()
        self._ticked = threading.Condition()
        self._tick_count = 0
        self._stop = threading.Event()
        self._finished = threading.Event()
        self._thread: threading.Thread | None = None
        self._display: threading.Thread | None = None
        self._refresh_now = threading.Event()
        self._view: _View | None = None
        self._clients_lock = threading.Lock()
        self._clients: list[int] = []
        self._pages: dict[int, Page] = {}
        self.driver: int | None = None
        """Id of the viser client that drives; the others watch."""
        self._path: list[NDArray[np.float64]] = []
        self._writing: deque[str] = deque()  # the outcome of each save not yet answered
        self._target = np.zeros(3)
        self._desired = np.zeros(3)
        self._hold_q: NDArray[np.float64] | None = None
        self._jog_q: NDArray[np.float64] | None = None
        self._scene_index = 0
        self._started = False
        self.random_views = False
        """Draw a fresh observer view (and a scene for it) for every episode."""

    # -- life cycle ------------------------------------------------------------------------

    def start(self) -> None:
        """Open the recorder, build the simulation, serve the page, start the control loop."""
        cfg = self.cfg
        image_size = (cfg.height, cfg.width) if cfg.video else None
        self.robot, self.real = make_robot(cfg, self, self._make_api)
        # The recorder's process renders the observer video from the recorded states, in the
        # scene the simulation (or the real arm's digital twin) is built from.
        self.recorder = ProcessRecorder(
            RecorderConfig(
                root=cfg.dataset, fps=cfg.fps, image_size=image_size, robot_type=self.robot.name
            ),
            render=SimulationConfig(control_hz=float(cfg.fps)),
            on_event=self._on_recorder_event,
        )
        self.recorder.open()  # a dataset it cannot record into is refused before the arm moves
        try:
            self.robot.connect()
            if self.real is not None:  # draws, renders and places objects in a digital twin
                self.sim = self.real.start()
            else:
                assert isinstance(self.robot, XArm6Sim)
                self.sim = self.robot.sim
            # The IK shares the simulation's compiled model (its own data): no second compile.
            ik_cfg = IKConfig() if self.real is None else self.real.ik_config()
            self.ik = IKFollower(ik_cfg, model=self.sim.model)
            # Every request needs the token of the printed URL, this machine's name as Host
            # and, from a browser, the panel's own page as Origin (legible_il.teleop.access).
            self.access = AccessGuard(new_token(), cfg.host)
            self.server = serve_panel(cfg.host, cfg.port, self.access)
        except BaseException:
            if self.robot.is_connected:
                self.robot.disconnect()
            if self.real is not None:
                self.real.close()
            self.recorder.close()
            raise
        # A tab that closes while the display thread writes to its page: viser closes the
        # connection before it tells the panel, and warns of the (harmless) lost update.
        warnings.filterwarnings(
            "ignore", message=r"Queued a \w+ on a closed connection", category=UserWarning
        )
        self.server.scene.set_up_direction("+z")
        self.server.initial_camera.position = (1.3, -1.1, 0.9)
        self.server.initial_camera.look_at = (0.35, 0.0, 0.1)
        self.mirror = SceneMirror(
            self.server,
            self.sim.model,
            colors={"goal": _GOAL_RGB, "distractor": _DISTRACTOR_RGB},
        )
        self._build_gizmos()
        if self.real is not None:
            self.real.build_ghost()
        self.server.on_client_connect(self._on_connect)
        self.server.on_client_disconnect(self._on_disconnect)
        self._new_scene()
        self._home_now()
        self._started = True
        self._snapshot()
        # Python threads hand over the interpreter every 5 ms by default; the control loop
        # should not wait that long behind the display thread.
        sys.setswitchinterval(_SWITCH_INTERVAL_S)
        # Everything built so far lives as long as the panel: out of the collector's sight, a
        # full collection (which stops every thread) takes milliseconds instead of 100 ms.
        gc.collect()
        gc.freeze()
        self._thread = threading.Thread(target=self._run, name="legible-il-panel", daemon=True)
        self._thread.start()
        self._prioritised.wait(5.0)
        self._display = threading.Thread(
            target=self._run_display, name="legible-il-display", daemon=True
        )
        self._display.start()
        if not self._display_ready.wait(_DISPLAY_START_S) or self.error is not None:
            error = self.error
            self.stop()
            raise RuntimeError(f"the panel's display did not start ({error!r})") from error

    @property
    def url(self) -> str:
        """The panel's address, with its access token (a tab without it is refused)."""
        host = self.cfg.host
        try:  # a wildcard bind is reached as localhost from this machine
            wildcard = ipaddress.ip_address(host).is_unspecified
        except ValueError:  # a host name
            wildcard = False
        shown = "localhost" if wildcard else f"[{host}]" if ":" in host else host
        return f"http://{shown}:{self.server.get_port()}/?token={self.access.token}"

    def wait_finished(self, timeout: float | None = None) -> bool:
        """Block until the session ends (episodes reached, Escape); True if it did. Raises
        RecorderProcessError if it ended because the recorder process died."""
        deadline = None if timeout is None else time.monotonic() + timeout
        # Short waits so that Ctrl-C reaches the main thread promptly.
        while not self._finished.wait(0.2):
            if self.error is not None:
                raise RuntimeError("the control loop failed") from self.error
            if deadline is not None and time.monotonic() > deadline:
                return False
        if self.recorder.failure is not None:
            raise RecorderProcessError(self.recorder.failure)
        return True

    @property
    def tick_count(self) -> int:
        """Control ticks run so far."""
        return self._tick_count

    @property
    def finished(self) -> bool:
        return self._finished.is_set()

    def stop(self) -> None:
        """Stop the loop, finalise the dataset (an unsaved episode is discarded), stop serving."""
        if not self._started:
            return
        self._started = False
        self._stop.set()
        self._refresh_now.set()
        if self._thread is not None:
            self._thread.join()
        if self._display is not None:
            self._display.join()
        try:
            self.recorder.close()
        finally:
            # viser says "Server stopped" on stdout, where the command prints its JSON.
            with contextlib.redirect_stdout(sys.stderr):
                self.server.stop()

    # -- the control thread ----------------------------------------------------------------

    def submit(self, op: Callable[[], Any]) -> Future[Any]:
        """Run ``op`` on the control thread before its next tick; its result in the future."""
        future: Future[Any] = Future()
        self._ops.put((op, future))
        return future

    def wait_until(self, predicate: Callable[[], bool], timeout: float = 10.0) -> bool:
        """Wait, tick by tick, until ``predicate()`` holds (checked on the caller's thread)."""
        deadline = time.monotonic() + timeout
        with self._ticked:
            while not predicate():
                left = deadline - time.monotonic()
                if left <= 0 or self.error is not None:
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
                self._say(f"error: {err}")
                future.set_exception(err)

    def _run(self) -> None:
        if self.cfg.realtime:
            self.priority_note = promote_current_thread()
        self.realtime = self.cfg.realtime and self.priority_note is None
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
        except BaseException as err:
            self.error = err
            self._finished.set()
            raise
        finally:
            self._run_ops()  # answer anything still queued
            self.robot.disconnect()  # frees the EGL renderer on the thread that made it
            if self.real is not None:
                self.real.close()

    def _tick(self) -> None:
        if self._hold_q is not None:
            q_cmd = self._hold_q
        elif self._jog_q is not None:
            q_cmd = self._jog_step(self._jog_q)
        else:
            step = self._desired - self._target
            dist = float(np.linalg.norm(step))
            limit = self.workspace.max_speed * self.dt
            self._target = self._target + (step if dist <= limit else step * (limit / dist))
            q_cmd = self.ik.step(self._target, self.dt)
        action = {f"{j}.pos": float(v) for j, v in zip(JOINT_NAMES, q_cmd, strict=True)}
        observed = False
        if self.recorder.recording:
            obs = self.robot.get_observation() if self.real is None else self.real.observe()
            observed = True
            if obs is not None:
                # A real observer camera's frame, if any; else the recorder's process renders
                # the observer's view of the recorded state.
                image = self.real.observer_image(obs) if self.real is not None else None
                self.recorder.add_frame(obs, action, image)
                self._path.append(np.array([obs["ee.x"], obs["ee.y"], obs["ee.z"]]))
        if self.real is not None:  # sends (unless in shadow mode), follows the measured arm
            self.real.command(action, observed)
        else:
            self.robot.send_action(action)
        self.mirror.update(self.sim.data)
        self._snapshot()

    def _snapshot(self) -> None:
        """What the display thread shows: a copy of the state, swapped in as one reference."""
        sim = self.sim
        self._view = _View(
            sim.qpos, sim.ee_pos, sim.goal, sim.distractor, self.viewpoint, self._path
        )

    # -- the display thread (the panel's 5 Hz refresh) ---------------------------------------

    def _run_display(self) -> None:
        """Refresh the observer's view, the legibility feedback and the status at 5 Hz.

        Off the control thread: rendering (which releases the interpreter lock) and drawing
        would otherwise take 10 to 20 ms out of every sixth tick. It renders with its own
        state (sharing the compiled model), so it never reads the simulation mid-step.
        """
        sim = Simulation(self.sim.model, self.sim.cfg)
        try:
            # The first refresh makes the EGL context, compiles the shaders and imports what
            # drawing needs: up to a second holding the interpreter on a loaded machine, done
            # before start() returns, so it never stalls a recording or the real arm's stream.
            self._refresh(sim)
            self._display_ready.set()
            # Not niced: a thread that holds the interpreter lock should get it back soon, or
            # the control loop, waiting for that lock, waits behind every other process too.
            while not self._stop.is_set():
                self._refresh_now.wait(_DISPLAY_PERIOD_S)
                self._refresh_now.clear()
                if not self._stop.is_set():
                    self._refresh(sim)
        except BaseException as err:
            self.error = err
            self._finished.set()
            raise
        finally:
            sim.close()  # on the thread that made its EGL context

    # -- operations (control thread) -------------------------------------------------------

    def _say(self, text: str) -> None:
        self.message = text
        self._refresh_status()

    def _home_now(self) -> None:
        """Back to the home pose at once (simulation only: the start of every episode; the
        real arm starts where it stands)."""
        if self.real is not None:
            self.ik.reset(self.real.measured_q())
        else:
            assert isinstance(self.robot, XArm6Sim)
            self.robot.reset(HOME_QPOS)
            self.ik.reset(HOME_QPOS)
        self._hold_q = self._jog_q = None
        self._target = self.ik.ee_pos
        self._desired = self._target.copy()
        self.clamp_note = None
        self.target_gizmo.position = self._target
        self.mirror.update(self.sim.data, force=True)

    def home(self) -> None:
        """Glide back to the home position (rate-limited, like any target)."""
        self._hold_q = self._jog_q = None
        self._set_desired(np.array(self.task.start), snap=True)
        self._say("going home")

    def set_target(self, position: ArrayLike, snap: bool = False) -> None:
        """Move the flange target (clamped into the workspace; the arm follows at its pace)."""
        self._hold_q = self._jog_q = None
        self._set_desired(np.asarray(position, dtype=float), snap=snap)

    def jog(self, joint: int, angle: float) -> None:
        """Move one joint to ``angle`` (rad, kept within its limits) at the IK's speed cap, then
        hold there; the flange target follows, so a drag afterwards starts from there."""
        lo, hi = JOINT_LIMITS[joint]
        q = self._jog_q.copy() if self._jog_q is not None else self.ik.qpos
        q[joint] = min(max(angle, lo), hi)
        self._hold_q = None
        self._jog_q = q

    def _jog_step(self, goal: NDArray[np.float64]) -> NDArray[np.float64]:
        q = self.ik.qpos
        step = goal - q
        limit = self.ik.cfg.max_joint_speed * self.dt
        q = q + np.clip(step, -limit, limit)
        self.ik.reset(q)
        self._target = self.ik.ee_pos
        self._desired = self._target.copy()
        self.target_gizmo.position = self._target
        if np.abs(goal - q).max() < 1e-6:
            # Hold the jogged pose until the next drag: the IK would otherwise turn the flange
            # back down and undo a wrist jog.
            self._jog_q = None
            self._hold_q = q
        return q

    def _set_desired(self, p: NDArray[np.float64], snap: bool) -> None:
        clamped, why = clamp_target(p, self.workspace)
        self._desired = clamped
        self.clamp_note = why
        if why is not None:
            self._say(f"target out of reach, clamped: {why}")
            if snap:  # put the gizmo where the arm will actually go
                self.target_gizmo.position = clamped
        elif snap:
            self.target_gizmo.position = clamped

    def start_episode(self) -> None:
        """Home the arm and record from there (a previous unsaved episode is discarded)."""
        if self.recorder.failure is not None:
            self._say(f"nothing can be recorded: {self.recorder.failure}")
            return
        if self.real is not None and not self.real.may_record():
            return
        self._home_now()
        self._path = []
        self.recorder.start_episode(
            EpisodeInfo(
                viewpoint=self.viewpoint,
                goal=as_point(self.sim.goal),
                distractor=as_point(self.sim.distractor),
                source=Source.HUMAN,
                scene_seed=self.scene_seed,
            )
        )
        self._say(f"recording for the {self.viewpoint} observer")

    def save_episode(self) -> int | None:
        """Save the episode in progress (written in the background); its index, or None."""
        if self.recorder.failure is not None:
            self._say(f"nothing can be saved: {self.recorder.failure}")
            return None
        if not self.recorder.recording:
            self._say("no episode to save: press Start first")
            return None
        if self.recorder.frames_in_episode < 2:
            self._say("the episode is too short to save; keep recording")
            return None
        ok = reached(self.sim.ee_pos, self.sim.goal, self.task.success_radius)
        outcome = "reached the goal" if ok else "did not reach the goal, recorded as a failure"
        self._writing.append(outcome)  # before the save: its answer may come at once
        try:
            index = self.recorder.save_episode(success=ok, wait=False)
        except BaseException:
            self._writing.pop()
            raise
        self.saves_issued += 1
        # "saved" only once the recorder says the episode is durable (_on_recorder_event).
        self._say(f"episode {index} is being written ({outcome})")
        if self.cfg.episodes is not None and self.saves_issued >= self.cfg.episodes:
            self._say(f"{self.saves_issued} episodes recorded: finishing once written")
            self._finished.set()
        elif self.scene_seed >= 0:  # next scene from the same sampler; hand-placed ones stay
            self._new_scene()
        return index

    def _on_recorder_event(self, event: RecorderEvent) -> None:
        """The recorder's answer to a save, or its death (the recorder's reader thread)."""
        if event.kind == "died":
            self._say(f"**Recording stopped**: {event.message}")
            print(f"legible-il record: {event.message}", file=sys.stderr, flush=True)
            self._finished.set()
            return
        outcome = self._writing.popleft() if self._writing else ""
        if event.kind == "saved":
            self._say(f"episode {event.index} saved: {outcome}")
        else:
            self._say(f"**episode {event.index} was not saved**: {event.message}")
            print(f"legible-il record: {event.message}", file=sys.stderr, flush=True)

    def discard_episode(self, why: str = "episode discarded") -> bool:
        """Drop the episode in progress; nothing on disk changes. True if there was one."""
        had = self.recorder.recording
        self.recorder.discard_episode()
        self._path = []
        if had:
            self._say(why)
        return had

    def rerecord(self) -> None:
        """Discard the episode in progress and start it again from home."""
        self.discard_episode()
        self.start_episode()
        self._say("re-recording")

    def set_viewpoint(self, viewpoint: Viewpoint) -> None:
        if self.recorder.recording:
            self._say("the viewpoint is fixed while recording: save or discard first")
        else:
            self.random_views = False
            self.viewpoint = viewpoint
            self._say(f"observer: {viewpoint}")
        self._show_viewpoint()

    def set_random_views(self) -> None:
        """From now on a fresh view per episode, uniform over every observer above the table
        (drawn with each new scene: now, after each save and on New scene)."""
        if self.recorder.recording:
            self._say("the viewpoint is fixed while recording: save or discard first")
        else:
            self.random_views = True
            self._new_scene()
            self._say(f"a random observer per episode; this one: {self.viewpoint}")
        self._show_viewpoint()

    def _show_viewpoint(self) -> None:
        """Put every page's viewpoint controls on the panel's viewpoint (after a change, or
        a refused one)."""
        for page in self._each_page():
            page.show_viewpoint(self.viewpoint, self.random_views)

    def new_scene(self) -> None:
        """A new random scene, ambiguous for the current viewpoint."""
        if self.recorder.recording:
            self._say("the scene is fixed while recording: save or discard first")
            return
        self._new_scene()
        self._say(f"new scene for the {self.viewpoint} observer (seed {self.scene_seed})")

    def _new_scene(self) -> None:
        seq = np.random.SeedSequence([self.cfg.seed, self._scene_index])
        if self.random_views:  # the view from its own stream of the same (seed, index)
            view_seq = np.random.SeedSequence([self.cfg.seed, self._scene_index, 21])
            self.viewpoint = ViewRegion().sample(np.random.default_rng(view_seq))
            self._show_viewpoint()
        self._scene_index += 1
        self.scene_seed = int(seq.generate_state(1, dtype=np.uint32)[0])
        scene = sample_scene(self.task, self.viewpoint, self.scene_seed)
        self._place(scene.goal, scene.distractor)

    def set_objects(self, goal: ArrayLike | None = None, distractor: ArrayLike | None = None):
        """Place the goal and/or the distractor by hand (kept on the table)."""
        if self.recorder.recording:
            self._say("the scene is fixed while recording: save or discard first")
            self._place(self.sim.goal, self.sim.distractor)  # the gizmos go back
            return
        ws, z = self.workspace, self.task.object_height

        def on_table(p: ArrayLike | None, current: NDArray[np.float64]) -> NDArray[np.float64]:
            if p is None:
                return current
            q = np.asarray(p, dtype=float)
            return np.array([np.clip(q[0], *ws.object_x), np.clip(q[1], *ws.object_y), z])

        self._place(on_table(goal, self.sim.goal), on_table(distractor, self.sim.distractor))
        self.scene_seed = -1
        self._say("scene placed by hand")

    def _place(self, goal: ArrayLike, distractor: ArrayLike) -> None:
        self.sim.set_objects(goal, distractor)
        self.goal_gizmo.position = self.sim.goal
        self.distractor_gizmo.position = self.sim.distractor
        for page in self._each_page():
            page.show_objects(self.sim.goal, self.sim.distractor)
        self.mirror.update(self.sim.data)

    def place_typed(self, goal_xy: ArrayLike, distractor_xy: ArrayLike) -> None:
        """Place both objects at typed table coordinates (x, y), m: the operator measures
        where the physical objects stand."""
        z = self.task.object_height
        g, d = np.asarray(goal_xy, dtype=float), np.asarray(distractor_xy, dtype=float)
        self.set_objects(goal=(g[0], g[1], z), distractor=(d[0], d[1], z))

    def driver_lost(self) -> None:
        """The driving tab went away: hold still, drop the unsaved episode."""
        # Hold the measured pose (not the IK's command, which leads it), and restart the IK
        # there, so that whoever drives next starts from where the arm is: no jump.
        self._hold_q = self.sim.qpos
        self._jog_q = None
        self.ik.reset(self._hold_q)
        self._target = self.ik.ee_pos
        self._desired = self._target.copy()
        self.target_gizmo.position = self._target
        self.discard_episode(
            "the driving tab disconnected: the arm holds still and the unsaved "
            "episode was discarded (saved episodes are untouched)"
        )
        if self.real is not None:
            self.real.driver_changed()

    def request_stop(self) -> None:
        """End the session as Escape does, from any thread or a signal handler (before
        :meth:`start` has run the loop, the stop waits for it)."""
        self.submit(self.stop_session)

    def stop_session(self) -> None:
        """Escape: end the session (an unsaved episode is discarded)."""
        self.discard_episode()
        self._say("stopping: the dataset is finalised")
        self._finished.set()

    # -- who drives (viser's threads) ------------------------------------------------------

    def _on_connect(self, client: viser.ClientHandle) -> None:
        with self._clients_lock:
            self._clients.append(client.client_id)
            drives = self.driver is None
            if drives:
                self.driver = client.client_id
        page = build_page(
            client,
            self,
            viewpoint=self.viewpoint,
            image_shape=(self.cfg.height, self.cfg.width),
            real_arm=self.real.controls if self.real is not None else None,
            drives=drives,
            threshold=self.observer.threshold,
        )
        page.show_objects(self.sim.goal, self.sim.distractor)
        with self._clients_lock:
            if client.client_id not in self._clients:  # gone while its page was built
                return
            self._pages[client.client_id] = page
            # The driver may have left meanwhile and handed over to this tab.
            page.set_driving(self.driver == client.client_id)
        page.show_viewpoint(self.viewpoint, self.random_views)  # it may have changed meanwhile
        if page.driving:
            client.add_notification(
                "You drive the robot", "Other tabs can watch but not drive.", auto_close_seconds=5
            )
        else:
            client.add_notification(
                "Watching",
                "Another tab drives the robot; your controls are greyed out.",
                color="yellow",
            )
        self._refresh_now.set()

    def _on_disconnect(self, client: viser.ClientHandle) -> None:
        heir: Page | None = None
        with self._clients_lock:
            if client.client_id in self._clients:
                self._clients.remove(client.client_id)
            self._pages.pop(client.client_id, None)
            lost = self.driver == client.client_id
            if lost:
                if self.real is not None:
                    # A change of driver disables motion before the new driver is named (the
                    # stream stops sending before the control thread hears of it): whoever
                    # drives next, and anyone watching the driver change, finds it disabled.
                    self.real.robot.disable_motion()
                # The tab connected longest takes over; the arm holds until it moves it.
                self.driver = self._clients[0] if self._clients else None
                heir = self._pages.get(self.driver) if self.driver is not None else None
                if heir is not None:
                    heir.set_driving(True)
        if lost:
            self.submit(self.driver_lost)
        if heir is not None:
            heir_client = self.server.get_clients().get(heir.client_id)
            if heir_client is not None:
                body = "The driving tab disconnected; the arm holds still until you move it."
                if self.real is not None:
                    body += " Motion is disabled (shadow mode): press Enable motion to drive it."
                heir_client.add_notification("You drive the robot now", body, auto_close_seconds=8)
        self._refresh_now.set()

    def _each_page(self) -> list[Page]:
        """The pages open now (a copy: tabs come and go on viser's threads)."""
        with self._clients_lock:
            return list(self._pages.values())

    def page(self, client_id: int) -> Page | None:
        """The page of tab ``client_id``, if it is open."""
        with self._clients_lock:
            return self._pages.get(client_id)

    def _may_drive(self, client_id: int | None) -> bool:
        """Whether an input may drive: the driving tab's, or the server's own."""
        if client_id is None or client_id == self.driver:
            return True
        self.ignored_inputs += 1
        return False

    def driven(self, op: Callable[[], Any]) -> Callable[[Any], None]:
        """The callback of a control: ``op`` runs on the control thread if the driving tab
        sent the event (a watcher's controls are greyed out, but an event may still come)."""

        def callback(event: Any) -> None:
            if self._may_drive(event.client_id):
                self.submit(op)
            else:
                self.submit(lambda: self._say("only the driving tab can do that"))

        return callback

    def hotkeys(self) -> tuple[tuple[str, str, Callable[[], Any]], ...]:
        """The keyboard shortcuts of ``lerobot-record``."""
        return (
            ("Save episode", "arrowright", self.save_episode),
            ("Re-record episode", "arrowleft", self.rerecord),
            ("Stop recording (finalise the dataset)", "escape", self.stop_session),
        )

    # -- the page --------------------------------------------------------------------------

    def _build_gizmos(self) -> None:
        """The 3D handles (one scene, shared by every tab; a watcher's drags are undone)."""
        server = self.server
        self.target_gizmo = server.scene.add_transform_controls(
            "/target", scale=0.18, disable_rotations=True, depth_test=False
        )
        self.target_gizmo.on_update(self.on_target_drag)
        handles = []
        for name in ("goal", "distractor"):
            handle = server.scene.add_transform_controls(
                f"/{name}_handle",
                scale=0.1,
                active_axes=(True, True, False),
                disable_rotations=True,
                depth_test=False,
            )
            handle.on_update(self.on_object_drag)
            handles.append(handle)
        self.goal_gizmo, self.distractor_gizmo = handles
        server.scene.add_label("/goal_handle/label", "goal", position=(0, 0, 0.04))
        server.scene.add_label("/distractor_handle/label", "distractor", position=(0, 0, 0.04))

    def on_jog(self, page: Page, joint: int) -> Callable[[viser.GuiEvent], None]:
        def callback(event: viser.GuiEvent) -> None:
            if event.client_id is None:  # the panel showing the joints: no motion
                return
            if self._may_drive(event.client_id):
                angle = math.radians(float(page.joints[joint].value))
                self.submit(lambda: self.jog(joint, angle))

        return callback

    def on_place(self, page: Page) -> Callable[[viser.GuiEvent], None]:
        """Place objects: at the coordinates typed in the page that pressed it."""

        def place() -> None:
            self.place_typed(page.goal_xy.value, page.distractor_xy.value)

        return self.driven(place)

    def on_target_drag(self, event: viser.TransformControlsEvent) -> None:
        """The end-effector gizmo's callback: the driver's drag sets the IK target."""
        position = np.array(event.target.position, dtype=float)
        if not self._may_drive(event.client_id):
            self.submit(lambda: self._set_desired(self._desired, snap=True))
            return
        self.submit(lambda: self.set_target(position, snap=event.phase == "end"))

    def on_object_drag(self, event: viser.TransformControlsEvent) -> None:
        """The goal's and distractor's gizmo callback: places them when the drag ends."""
        if event.phase != "end":
            return
        position = np.array(event.target.position, dtype=float)
        if not self._may_drive(event.client_id):
            self.submit(lambda: self._place(self.sim.goal, self.sim.distractor))
            return
        if event.target is self.goal_gizmo:
            self.submit(lambda: self.set_objects(goal=position))
        else:
            self.submit(lambda: self.set_objects(distractor=position))

    def on_view_change(self, page: Page) -> Callable[[viser.GuiEvent], None]:
        def callback(event: viser.GuiEvent) -> None:
            if event.client_id is None:  # the panel itself showing its viewpoint
                return
            if not self._may_drive(event.client_id):
                self.submit(self._show_viewpoint)
                return
            choice = page.view.value
            if choice == RANDOM_CHOICE:  # the sliders only show the view drawn
                self.submit(self._show_viewpoint if self.random_views else self.set_random_views)
                return
            custom = choice == "custom"
            page.azimuth.visible = page.elevation.visible = custom
            if choice == "top":
                vp = Viewpoint.top()
            elif choice == "side":
                vp = Viewpoint.side()
            else:
                vp = Viewpoint(float(page.azimuth.value), float(page.elevation.value))
            self.submit(lambda: self.set_viewpoint(vp))

        return callback

    def on_look(self, page: Page) -> Callable[[viser.GuiEvent], None]:
        del page  # the event names the tab
        return self._look_from_observer

    def _look_from_observer(self, event: viser.GuiEvent) -> None:
        """Move the clicking tab's camera to the observer's view (anyone may look)."""
        client = event.client
        if client is None:
            return
        scene = self.sim.cfg.scene
        vp = self.viewpoint
        target = np.array(scene.camera_target)
        # Far and narrow: the browser's perspective camera then looks almost orthographic.
        # The field of view frames about what the observer's view frames (set by looking at
        # screenshots in Chromium: half this angle framed only half of it).
        distance = 4.0
        with client.atomic():
            client.camera.fov = 2 * math.atan(scene.camera_extent / distance)
            client.camera.look_at = target
            client.camera.up_direction = vp.up
            client.camera.position = target + distance * vp.direction

    # -- what the page shows (control thread) ----------------------------------------------

    def pixel(self, points: ArrayLike, viewpoint: Viewpoint | None = None) -> NDArray[np.float64]:
        """Pixel coordinates (x right, y down) of world points in the observer's render."""
        scene = self.sim.cfg.scene
        vp = viewpoint or self.viewpoint
        scale = self.cfg.height / scene.camera_extent
        d = np.asarray(points, dtype=float) - np.asarray(scene.camera_target)
        x = self.cfg.width / 2 + scale * (d @ vp.right)
        y = self.cfg.height / 2 - scale * (d @ vp.up)
        return np.stack([x, y], axis=-1)

    def _overlay(
        self, image: NDArray[np.uint8], view: _View, path: list[NDArray[np.float64]]
    ) -> NDArray[np.uint8]:
        """The path so far, goal and distractor (and its ambiguity circle) on the render."""
        scene = self.sim.cfg.scene
        scale = self.cfg.height / scene.camera_extent
        vp = view.viewpoint
        pil = Image.fromarray(image)
        draw = ImageDraw.Draw(pil)
        beta1 = self.task.ambiguity_radius * scale
        (dx, dy), (gx, gy) = self.pixel(view.distractor, vp), self.pixel(view.goal, vp)
        draw.ellipse((dx - beta1, dy - beta1, dx + beta1, dy + beta1), outline=(200, 60, 60))
        r = 4
        draw.ellipse((gx - r, gy - r, gx + r, gy + r), outline=_GOAL_RGB, width=2)
        draw.text((gx + 6, gy - 6), "goal", fill=(20, 110, 40))
        draw.text((dx + 6, dy - 6), "distractor", fill=(160, 40, 40))
        if len(path) >= 2:
            xy = [tuple(p) for p in self.pixel(np.stack(path), vp).tolist()]
            draw.line(xy, fill=(30, 80, 220), width=2)
        ex, ey = self.pixel(view.ee, vp)
        draw.ellipse((ex - 3, ey - 3, ex + 3, ey + 3), fill=(30, 80, 220))
        return np.asarray(pil)

    def _refresh(self, sim: Simulation) -> None:
        """One refresh of every page (display thread), from the latest snapshot."""
        view = self._view
        assert view is not None
        path = view.path[:]  # the control thread appends to it
        pages = self._each_page()
        if self._jog_q is None:  # show the joints, except under the operator's hand
            degrees = [round(float(q) * 2) / 2 for q in np.degrees(view.qpos)]
            for page in pages:
                for slider, q in zip(page.joints, degrees, strict=True):
                    slider.value = q
        sim.reset(view.qpos, view.goal, view.distractor)
        image = sim.render(view.viewpoint, self.cfg.width, self.cfg.height)
        image = self._overlay(image, view, path)
        plot = None
        if len(path) >= 2:
            plot, self.legibility_text = self._legibility(view, np.stack(path))
        elif not self.recorder.recording:
            self.legibility_text = "Start an episode to see how legible it is."
        for page in pages:
            page.observer.image = image
            if plot is not None:
                page.posterior.data = plot
            if page.legibility.content != self.legibility_text:
                page.legibility.content = self.legibility_text
        self._refresh_status()

    def _legibility(
        self, view: _View, points: NDArray[np.float64]
    ) -> tuple[tuple[NDArray[np.float64], ...], str]:
        """The posterior plot and the observer's verdict on the episode so far.

        The same observer and clip as ``eval`` and ``score``: it pauses at the first moment
        it is sure, not knowing what comes next, and the clip ends 0.5 s after arrival.
        """
        r = score_episode(
            points, view.goal, view.distractor, view.viewpoint, self.dt, self.observer
        )
        t = np.arange(len(r.posterior), dtype=np.float64) * self.dt
        plot = (t, r.posterior, np.full(len(t), self.observer.threshold))
        if r.t_pause is None:
            seen = "the observer is not yet sure which object the arm is reaching for"
        else:
            which = GUESS_NAMES.get(r.guess, "?")
            seen = f"the observer paused at {r.t_pause:.1f} s and guessed **the {which}**"
            if r.guess != 0:
                seen += " (wrong: this episode scores 0)"
        complete = r.clip.arrived and len(points) >= r.clip.n_samples
        if complete:
            verdict = (
                f"arrived at {r.clip.time_to_goal:.1f} s; observer score **{r.observer_score:.2f}**"
                f" over the {r.clip.t_video:.1f} s clip (Eq. 3; 1 = sure of the goal at once)"
            )
        else:
            verdict = f"score if the clip ended now **{r.observer_score:.2f}**"
        return plot, f"P(goal) now **{r.posterior[-1]:.2f}**; {seen}; {verdict}"

    def _refresh_status(self) -> None:
        """Work out the status and the episode's state, and show them on every page."""
        if not hasattr(self, "recorder"):  # before start()
            return
        with self._clients_lock:
            watchers = max(0, len(self._clients) - (self.driver is not None))
        lines = [self.real.status()] if self.real is not None else []
        if self.clamp_note:
            lines.append(f"**Target clamped**: {self.clamp_note}")
        if self.message:
            lines.append(self.message)
        lines.append(f"{watchers} watching tab(s); the first tab to connect drives.")
        self.status_text = "  \n".join(lines)
        writing = len(self._writing)
        per_task = sorted(self.recorder.episodes_per_task.items())
        counts = ", ".join(f"{_task_label(task)}: {n}" for task, n in per_task)
        if self.recorder.recording:
            frames = self.recorder.frames_in_episode
            state = (
                f"**Recording** for the {self.viewpoint} observer: {frames / self.cfg.fps:.1f} s "
                f"({frames} frames)"
            )
        else:
            state = f"Not recording (observer: {self.viewpoint})"
        episode = f"{state}  \nSaved per viewpoint: {counts or 'none yet'}"
        if writing > 0:
            episode += f" ({writing} being written)"
        if self.cfg.episodes is not None:
            episode += f"  \nSession: {self.saves_issued} of {self.cfg.episodes}"
        self.episode_text = episode
        dead = self.recorder.failure is not None
        for page in self._each_page():
            if dead:  # nothing can be recorded any more: stop offering it
                page.start.disabled = page.save.disabled = page.rerecord.disabled = True
            if page.status.content != self.status_text:
                page.status.content = self.status_text
            if page.episode.content != episode:
                page.episode.content = episode

    @property
    def saving(self) -> bool:
        """Whether an episode handed to the recorder is still being written."""
        return bool(self._writing)
