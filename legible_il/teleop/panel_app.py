"""The browser teleop panel: a viser page that drives the simulated xArm6 and records legible
demonstrations through the durable recorder (in its own process).

Threads. viser runs its callbacks on its own thread pool; they never touch the simulation,
the IK or the recorder. They check who sent the event (only the driving tab may drive) and
hand an operation to the control thread (:meth:`Panel.submit`), which runs queued operations
at the start of each tick and then does one control period: rate-limit the flange target,
IK, physics, record the frame, mirror the scene, and leave a snapshot of the state. Everything
that owns state (the simulation, the IK, the recorder's episode) is therefore touched by one
thread only, in order. A display thread redraws the page at 5 Hz from the latest snapshot:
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

import gc
import ipaddress
import math
import re
import sys
import threading
import time
from collections import deque
from collections.abc import Callable
from concurrent.futures import Future
from dataclasses import dataclass
from queue import Empty, SimpleQueue
from typing import Any, Literal

import numpy as np
import viser
import viser.uplot
from numpy.typing import ArrayLike, NDArray
from PIL import Image, ImageDraw

from legible_il.datasets.process_recorder import ProcessRecorder
from legible_il.datasets.recorder import RecorderConfig
from legible_il.datasets.schema import EpisodeInfo, Source, as_point
from legible_il.eval.legibility import DEFAULT_CONFIDENCE, goal_posterior, observer_score
from legible_il.realtime import promote_current_thread
from legible_il.robots.sim import XArm6Sim
from legible_il.robots.simulation import Simulation, SimulationConfig
from legible_il.robots.xarm6 import HOME_QPOS, JOINT_LIMITS, JOINT_NAMES
from legible_il.task.reward import success as reached
from legible_il.task.sampling import TaskConfig, sample_scene
from legible_il.task.viewpoint import Viewpoint
from legible_il.teleop.ik import IKConfig, IKFollower
from legible_il.teleop.mirror import SceneMirror
from legible_il.teleop.panel import RecordConfig
from legible_il.teleop.safety_panel import ObjectInputs, RealArm, make_robot

__all__ = ["Panel", "Workspace", "clamp_target"]

_GOAL_RGB = (60, 170, 90)
_DISPLAY_PERIOD_S = 0.2  # the observer's view, the plots and the status at 5 Hz
_SWITCH_INTERVAL_S = 0.001
_MIN_PAUSE_S = 0.0005
_DISPLAY_START_S = 120.0  # the first render, on a loaded machine
_DISTRACTOR_RGB = (150, 150, 160)
_SHOULDER = np.array([0.0, 0.0, 0.267])
_ViewChoice = Literal["top", "side", "custom"]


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
    ) -> None:
        """``make_api`` replaces UFACTORY's ``XArmAPI`` for ``--robot xarm6`` (tests)."""
        self.cfg = cfg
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
        self.clamp_note: str | None = None
        """Why the current target was moved into the workspace, if it was."""
        self.ignored_inputs = 0
        """Inputs from tabs that watch (only the driving tab drives)."""
        self.saves_issued = 0
        """Episodes handed to the recorder in this session."""
        self.tick_seconds: deque[float] = deque(maxlen=100_000)
        """Wall time of each control tick (the benchmark reads it)."""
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
        self.driver: int | None = None
        """Id of the viser client that drives; the others watch."""
        self._path: list[NDArray[np.float64]] = []
        self._durable_at_start = 0
        self._target = np.zeros(3)
        self._desired = np.zeros(3)
        self._hold_q: NDArray[np.float64] | None = None
        self._jog_q: NDArray[np.float64] | None = None
        self._syncing_view = False
        self._scene_index = 0
        self._started = False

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
            self._durable_at_start = self._durable()
            self.server = viser.ViserServer(host=cfg.host, port=cfg.port, verbose=False)
        except BaseException:
            if self.robot.is_connected:
                self.robot.disconnect()
            if self.real is not None:
                self.real.close()
            self.recorder.close()
            raise
        self.server.scene.set_up_direction("+z")
        self.server.initial_camera.position = (1.3, -1.1, 0.9)
        self.server.initial_camera.look_at = (0.35, 0.0, 0.1)
        self.mirror = SceneMirror(
            self.server,
            self.sim.model,
            colors={"goal": _GOAL_RGB, "distractor": _DISTRACTOR_RGB},
        )
        self._build_gui()
        self.object_inputs = ObjectInputs(self)
        if self.real is not None:
            self.real.build_gui()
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
        host = self.cfg.host
        try:  # a wildcard bind is reached as localhost from this machine
            wildcard = ipaddress.ip_address(host).is_unspecified
        except ValueError:  # a host name
            wildcard = False
        shown = "localhost" if wildcard else host
        return f"http://{shown}:{self.server.get_port()}"

    def wait_finished(self, timeout: float | None = None) -> bool:
        """Block until the session ends (episodes reached, Escape); True if it did."""
        deadline = None if timeout is None else time.monotonic() + timeout
        # Short waits so that Ctrl-C reaches the main thread promptly.
        while not self._finished.wait(0.2):
            if self.error is not None:
                raise RuntimeError("the control loop failed") from self.error
            if deadline is not None and time.monotonic() > deadline:
                return False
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
        if not self.recorder.recording:
            self._say("no episode to save: press Start first")
            return None
        if self.recorder.frames_in_episode < 2:
            self._say("the episode is too short to save; keep recording")
            return None
        ok = reached(self.sim.ee_pos, self.sim.goal, self.task.success_radius)
        index = self.recorder.save_episode(success=ok, wait=False)
        self.saves_issued += 1
        outcome = "reached the goal" if ok else "did not reach the goal (saved as a failure)"
        self._say(f"episode {index} saved: {outcome}")
        if self.cfg.episodes is not None and self.saves_issued >= self.cfg.episodes:
            self._say(f"{self.saves_issued} episodes saved: finishing")
            self._finished.set()
        elif self.scene_seed >= 0:  # next scene from the same sampler; hand-placed ones stay
            self._new_scene()
        return index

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
            self.viewpoint = viewpoint
            self._say(f"observer: {viewpoint}")
        self._show_viewpoint()

    def _show_viewpoint(self) -> None:
        """Put the viewpoint controls back on the panel's viewpoint (after a refused or
        ignored change: viser's controls are shared by every tab)."""
        vp = self.viewpoint
        choice: _ViewChoice = "top" if vp.name == "top" else "side" if vp.name else "custom"
        self._syncing_view = True
        try:
            self.azimuth_slider.value = vp.azimuth
            self.elevation_slider.value = vp.elevation
            self.view_dropdown.value = choice
            self.azimuth_slider.visible = self.elevation_slider.visible = choice == "custom"
        finally:
            self._syncing_view = False

    def new_scene(self) -> None:
        """A new random scene, ambiguous for the current viewpoint."""
        if self.recorder.recording:
            self._say("the scene is fixed while recording: save or discard first")
            return
        self._new_scene()
        self._say(f"new scene for the {self.viewpoint} observer (seed {self.scene_seed})")

    def _new_scene(self) -> None:
        seq = np.random.SeedSequence([self.cfg.seed, self._scene_index])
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
        if hasattr(self, "object_inputs"):
            self.object_inputs.show(self.sim.goal, self.sim.distractor)
        self.mirror.update(self.sim.data)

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
        if drives:
            client.add_notification(
                "You drive the robot", "Other tabs can watch but not drive.", auto_close_seconds=5
            )
        else:
            client.add_notification(
                "Watching",
                "Another tab drives the robot; your controls are ignored.",
                color="yellow",
            )
        self._refresh_now.set()

    def _on_disconnect(self, client: viser.ClientHandle) -> None:
        with self._clients_lock:
            if client.client_id in self._clients:
                self._clients.remove(client.client_id)
            lost = self.driver == client.client_id
            if lost:
                # The tab connected longest takes over; the arm holds until it moves it.
                self.driver = self._clients[0] if self._clients else None
        if lost:
            self.submit(self.driver_lost)
        self._refresh_now.set()

    def _may_drive(self, client_id: int | None) -> bool:
        """Whether an input may drive: the driving tab's, or the server's own."""
        if client_id is None or client_id == self.driver:
            return True
        self.ignored_inputs += 1
        return False

    def _driven(self, op: Callable[[], Any]) -> Callable[[viser.GuiEvent], None]:
        def callback(event: viser.GuiEvent) -> None:
            if self._may_drive(event.client_id):
                self.submit(op)
            else:
                self.submit(lambda: self._say("only the driving tab can do that"))

        return callback

    # -- the page --------------------------------------------------------------------------

    def _build_gui(self) -> None:
        server, gui = self.server, self.server.gui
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

        self.status_md = gui.add_markdown("")
        with gui.add_folder("Episode"):
            self.start_button = gui.add_button("Start", color="green", hint="Record from home")
            self.save_button = gui.add_button("Save", color="blue", hint="Right arrow")
            self.discard_button = gui.add_button("Discard", color="red")
            self.rerecord_button = gui.add_button("Re-record", hint="Left arrow")
            self.episode_md = gui.add_markdown("")
        self.start_button.on_click(self._driven(self.start_episode))
        self.save_button.on_click(self._driven(self.save_episode))
        self.discard_button.on_click(self._driven(self.discard_episode))
        self.rerecord_button.on_click(self._driven(self.rerecord))
        for label, key, op in (
            ("Save episode", "arrowright", self.save_episode),
            ("Re-record episode", "arrowleft", self.rerecord),
            ("Stop recording (finalise the dataset)", "escape", self.stop_session),
        ):
            command = gui.add_command(label, hotkey=key)  # type: ignore[arg-type]
            command.on_trigger(self._driven(op))  # type: ignore[arg-type]

        with gui.add_folder("Observer"):
            named = self.viewpoint.name
            initial: _ViewChoice = "top" if named == "top" else "side" if named else "custom"
            self.view_dropdown = gui.add_dropdown(
                "Viewpoint", ("top", "side", "custom"), initial_value=initial
            )
            self.azimuth_slider = gui.add_slider(
                "Azimuth",
                -180.0,
                180.0,
                1.0,
                self.viewpoint.azimuth,
                visible=initial == "custom",
            )
            self.elevation_slider = gui.add_slider(
                "Elevation",
                0.0,
                90.0,
                1.0,
                self.viewpoint.elevation,
                visible=initial == "custom",
            )
            self.view_button = gui.add_button("Look from the observer")
            self.observer_image = gui.add_image(
                np.zeros((self.cfg.height, self.cfg.width, 3), np.uint8),
                label="What the observer sees",
            )
            self.posterior_plot = gui.add_uplot(
                (np.zeros(1), np.full(1, 0.5), np.full(1, DEFAULT_CONFIDENCE)),
                (
                    viser.uplot.Series(label="t (s)"),
                    viser.uplot.Series(label="P(goal)", stroke="green", width=2),
                    viser.uplot.Series(label="confidence", stroke="gray", dash=(4.0, 4.0)),
                ),
                title="Observer's belief in the goal",
                scales={"x": viser.uplot.Scale(time=False), "y": viser.uplot.Scale(range=(0, 1))},
                aspect=2.0,
            )
            self.legibility_md = gui.add_markdown("")
        self.view_dropdown.on_update(self._on_view_change)
        self.azimuth_slider.on_update(self._on_view_change)
        self.elevation_slider.on_update(self._on_view_change)
        self.view_button.on_click(self._look_from_observer)

        with gui.add_folder("Joints", expand_by_default=False):
            self.joint_sliders = []
            for i, name in enumerate(JOINT_NAMES):
                lo, hi = np.degrees(JOINT_LIMITS[i])
                slider = gui.add_slider(
                    f"{name} (deg)", float(lo), float(hi), 0.5, float(np.degrees(HOME_QPOS[i]))
                )
                slider.on_update(self._jog_callback(i))
                self.joint_sliders.append(slider)

        with gui.add_folder("Scene"):
            self.new_scene_button = gui.add_button("New scene", hint="Ambiguous for the observer")
            self.home_button = gui.add_button("Home")
        self.new_scene_button.on_click(self._driven(self.new_scene))
        self.home_button.on_click(self._driven(self.home))

    def _jog_callback(self, joint: int) -> Callable[[viser.GuiEvent], None]:
        def callback(event: viser.GuiEvent) -> None:
            if event.client_id is None:  # the panel showing the joints: no motion
                return
            if self._may_drive(event.client_id):
                angle = math.radians(float(self.joint_sliders[joint].value))
                self.submit(lambda: self.jog(joint, angle))

        return callback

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

    def _on_view_change(self, event: viser.GuiEvent) -> None:
        if self._syncing_view:  # the panel itself is showing its viewpoint
            return
        if event.client_id is not None and not self._may_drive(event.client_id):
            self.submit(self._show_viewpoint)
            return
        choice = self.view_dropdown.value
        custom = choice == "custom"
        self.azimuth_slider.visible = custom
        self.elevation_slider.visible = custom
        if choice == "top":
            vp = Viewpoint.top()
        elif choice == "side":
            vp = Viewpoint.side()
        else:
            vp = Viewpoint(float(self.azimuth_slider.value), float(self.elevation_slider.value))
        self.submit(lambda: self.set_viewpoint(vp))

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

    def _durable(self) -> int:
        return sum(self.recorder.episodes_per_task.values())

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
        """One refresh of the page (display thread), from the latest snapshot."""
        view = self._view
        assert view is not None
        path = view.path[:]  # the control thread appends to it
        if self._jog_q is None:  # show the joints, except under the operator's hand
            for slider, q in zip(self.joint_sliders, np.degrees(view.qpos), strict=True):
                slider.value = round(float(q) * 2) / 2
        sim.reset(view.qpos, view.goal, view.distractor)
        image = sim.render(view.viewpoint, self.cfg.width, self.cfg.height)
        self.observer_image.image = self._overlay(image, view, path)
        if len(path) >= 2:
            points = np.stack(path)
            goals = np.stack([view.goal, view.distractor])
            post = np.asarray(goal_posterior(points, goals, view.viewpoint)[:, 0], np.float64)
            t = np.arange(len(points), dtype=np.float64) * self.dt
            self.posterior_plot.data = (t, post, np.full(len(t), DEFAULT_CONFIDENCE))
            res = observer_score(points, goals, view.viewpoint, self.dt)
            guess = int(res.guess)
            if guess < 0:
                seen = "the observer is not yet sure which object the arm is reaching for"
            else:
                which = "the goal" if guess == 0 else "the distractor"
                seen = f"the observer committed to **{which}** at {float(res.t_pause):.1f} s"
            self.legibility_md.content = (
                f"P(goal) now **{post[-1]:.2f}**; {seen}; observer score so far "
                f"**{float(res.score):.2f}** (1 = sure of the goal from the first frame)"
            )
        elif not self.recorder.recording:
            self.legibility_md.content = "Start an episode to see how legible it is."
        self._refresh_status()

    def _refresh_status(self) -> None:
        if not hasattr(self, "status_md"):
            return
        with self._clients_lock:
            watchers = max(0, len(self._clients) - (self.driver is not None))
        lines = [self.real.status()] if self.real is not None else []
        if self.clamp_note:
            lines.append(f"**Target clamped**: {self.clamp_note}")
        if self.message:
            lines.append(self.message)
        lines.append(f"{watchers} watching tab(s); the first tab to connect drives.")
        text = "  \n".join(lines)
        if self.status_md.content != text:
            self.status_md.content = text
        durable = self._durable() - self._durable_at_start
        writing = self.saves_issued - durable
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
        if self.episode_md.content != episode:
            self.episode_md.content = episode

    @property
    def saving(self) -> bool:
        """Whether an episode handed to the recorder is still being written."""
        return self.saves_issued > self._durable() - self._durable_at_start
