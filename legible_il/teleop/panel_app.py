"""The browser teleop panel: a viser page that drives the simulated xArm6 and records legible
demonstrations through the durable recorder (in its own process).

:class:`Panel` wires together small parts, each in a module of its own:

- :mod:`~legible_il.teleop.session`: the episode's life cycle (idle, recording, saving, dead)
  and who drives (the first tab; the others watch), as plain state machines;
- :mod:`~legible_il.teleop.control`: the control thread. viser's callbacks never touch the
  simulation, the IK or the recorder: they check who sent the event and hand an operation to
  it (:meth:`Panel.submit`); it runs them at the start of each tick, then :meth:`Panel._tick`
  (the flange target's :mod:`~legible_il.teleop.motion`, IK, physics, the recorded frame,
  the mirrored scene, a snapshot of the state). What owns state is touched by one thread;
- :mod:`~legible_il.teleop.display`: the display thread, which redraws every page at 5 Hz
  from the latest snapshot (the observer's view with its own renderer, the path, the
  posterior, the verdict);
- :mod:`~legible_il.teleop.ui`: viser's event loop, where every thread's page writes run
  (``self.ui``);
- :mod:`~legible_il.teleop.page` (one page per tab, so a watcher's controls are greyed
  out), :mod:`~legible_il.teleop.gizmos` (the 3D handles, one scene for all) and
  :mod:`~legible_il.teleop.events` (what their events do).

The recorder is a process of its own (:class:`ProcessRecorder`): it renders the observer
video from the recorded states and writes episodes there, so control never waits for
rendering, parquet or video encoding, nor for the interpreter lock they would hold.

The real arm (``--robot xarm6``): :mod:`legible_il.teleop.safety_panel` builds the robot and
a digital twin that stands in for the simulation here (drawn, rendered, holding the objects,
its arm set to the measured joints each tick); ``self.real`` is then set and the few places
that differ (sending, homing, starting an episode) ask it.
"""

from __future__ import annotations

import contextlib
import gc
import sys
import time
from collections.abc import Callable
from concurrent.futures import Future
from typing import Any

import numpy as np
import viser
from numpy.typing import ArrayLike, NDArray

from legible_il.arm.xarm6 import HOME_QPOS
from legible_il.datasets.process_recorder import ProcessRecorder, RecorderProcessError
from legible_il.legibility.observer import DEFAULT_OBSERVER, ObserverConfig
from legible_il.robots.sim import XArm6Sim
from legible_il.task.sampling import TaskConfig
from legible_il.task.viewpoint import Viewpoint
from legible_il.teleop.access import panel_url
from legible_il.teleop.config import RecordConfig
from legible_il.teleop.connect import connect
from legible_il.teleop.control import ControlLoop, Tick
from legible_il.teleop.display import Display, Frame, View, episode_text, legibility, show_status
from legible_il.teleop.display import pixel as _pixel
from legible_il.teleop.display import status_text as _status_text
from legible_il.teleop.events import PanelEvents
from legible_il.teleop.gizmos import Gizmos, build_scene
from legible_il.teleop.motion import Motion
from legible_il.teleop.page import Page
from legible_il.teleop.recording import Recording
from legible_il.teleop.safety_panel import RealArm
from legible_il.teleop.scenes import Scenes
from legible_il.teleop.session import EpisodeSession, Phase, Tabs
from legible_il.teleop.ui import Posted, UiLoop
from legible_il.teleop.workspace import Workspace, clamp_target

__all__ = ["Panel", "Workspace", "clamp_target"]

STATUS_DURING_SAVE_S = 0.5
"""How often the status (the save's time so far) is refreshed while a save is written."""

_View = View  # the name the tests know
_SWITCH_INTERVAL_S = 0.001
_DISPLAY_START_S = 120.0  # the first render, on a loaded machine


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
        self.message = ""
        self._status_at = 0.0
        """When the status was last worked out (time.monotonic())."""
        """The latest thing the panel told the operator."""
        self.status_text = ""
        """The status every page shows (the real arm, a clamped target, the latest message)."""
        self.episode_text = ""
        """The episode's state and the saved counts, as every page shows them."""
        self.error: BaseException | None = None
        self.lost_on_failure = "no unsaved episode"
        """What the failure that ended the session lost (see :meth:`lost`)."""
        self.session = EpisodeSession(cfg.episodes)
        self.tabs: Tabs[Page] = Tabs()
        self.scenes = Scenes(
            cfg.viewpoint,
            cfg.seed,
            self.task,
            self.workspace,
            self.session,
            self.pages,
            self._say,
            lambda write: self.ui.post(write),
        )
        # The tick is looked up at each call, so that a benchmark may wrap it.
        self.loop = ControlLoop(
            self.dt, lambda: self._tick(), self._op_failed, self._loop_ended, self._failed
        )
        self.display = Display(
            (cfg.height, cfg.width),
            self.dt,
            observer,
            self.task.ambiguity_radius,
            self._frame,
            self._refresh_status,
            self._failed,
            write=lambda write: self.ui.run(write),
            on_problem=self._say,
        )
        self.recording = Recording(self.session, self.scenes, self.task, self._say)
        self.events = PanelEvents(self)
        self._motion: Motion | None = None
        self._started = False

    # -- life cycle ------------------------------------------------------------------------

    def start(self) -> None:
        """Open the recorder, build the simulation, serve the page, start the control loop."""
        cfg = self.cfg
        # The recorder's class is looked up here, so that a benchmark may swap it.
        parts = connect(cfg, self, self.recording.on_event, self._make_api, ProcessRecorder)
        self.robot, self.real, self.recorder = parts.robot, parts.real, parts.recorder
        self.sim, self.ik = parts.sim, parts.ik
        self.access, self.server = parts.access, parts.server
        self.ui = UiLoop(self.server.get_event_loop())
        self.mirror = build_scene(self.server, self.sim.model, self.ui.post)
        self.gizmos = Gizmos(self.server, self.events.on_target_drag, self.events.on_object_drag)
        target = Posted(self.gizmos.target, self.ui)
        self._motion = Motion(self.ik, target, self.workspace, self.dt, self._say)
        self.scenes.bind(self.sim, self.gizmos, self.mirror)
        self.recording.bind(self.recorder, self.sim, self.real, self._home_now)
        self.step = Tick(
            self.robot,
            self.real,
            self.sim,
            self.motion,
            self.recording,
            self.mirror,
            lambda: self.scenes.viewpoint,
        )
        if self.real is not None:
            self.real.build_ghost()
        self.server.on_client_connect(self._on_connect)
        self.server.on_client_disconnect(self._on_disconnect)
        self.scenes.continue_from(self.recorder.num_episodes)
        self.scenes.draw()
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
        self.loop.start(cfg.realtime)
        self.display.start(self.sim.model, self.sim.cfg)
        if not self.display.ready.wait(_DISPLAY_START_S) or self.error is not None:
            error = self.error
            self.stop()
            raise RuntimeError(f"the panel's display did not start ({error!r})") from error

    @property
    def url(self) -> str:
        """The panel's address, with its access token (a tab without it is refused)."""
        return panel_url(self.cfg.host, self.server.get_port(), self.access.token)

    def wait_finished(self, timeout: float | None = None) -> bool:
        """Block until the session ends (episodes reached, Escape); True if it did. Raises
        RecorderProcessError if it ended because the recorder process died."""
        deadline = None if timeout is None else time.monotonic() + timeout
        # Short waits so that Ctrl-C reaches the main thread promptly.
        while not self.session.wait_finished(0.2):
            if deadline is not None and time.monotonic() > deadline:
                return False
        if self.error is not None:  # it ended itself: not a finish
            raise RuntimeError(f"the panel failed: {self.error!r}") from self.error
        if self.recorder.failure is not None:
            raise RecorderProcessError(self.recorder.failure)
        return True

    @property
    def finished(self) -> bool:
        return self.session.finished

    def stop(self) -> None:
        """Stop the loop, finalise the dataset (an unsaved episode is discarded), stop serving."""
        if not self._started:
            return
        self._started = False
        self.display.stop()
        self.loop.stop()
        try:
            self.recorder.close()
        finally:
            # viser says "Server stopped" on stdout, where the command prints its JSON.
            with contextlib.redirect_stdout(sys.stderr):
                self.server.stop()

    def _failed(self, err: BaseException) -> None:
        """The control thread (or the display's first refresh) died of ``err``: the session
        ends; :meth:`lost` says what it cost."""
        if self.error is None:
            self.lost_on_failure = self.lost()
        self.error = err
        self.session.stop()

    def lost(self) -> str:
        """What ending the session now would lose: the unsaved episode, if one is recording
        (the saved ones are in the dataset)."""
        if self.session.phase is not Phase.RECORDING or not hasattr(self, "recorder"):
            return "no unsaved episode"
        frames = self.recorder.frames_in_episode
        return f"the unsaved episode ({frames} frames, {frames / self.cfg.fps:.1f} s)"

    # -- the control thread ----------------------------------------------------------------

    def submit(self, op: Callable[[], Any]) -> Future[Any]:
        """Run ``op`` on the control thread before its next tick; its result in the future."""
        return self.loop.submit(op)

    def wait_until(self, predicate: Callable[[], bool], timeout: float = 10.0) -> bool:
        """Wait, tick by tick, until ``predicate()`` holds (checked on the caller's thread)."""
        return self.loop.wait_until(predicate, timeout, lambda: self.error is not None)

    def _op_failed(self, err: Exception) -> None:
        self._say(f"error: {err}")

    def _loop_ended(self) -> None:
        self.robot.disconnect()  # frees the EGL renderer on the thread that made it
        if self.real is not None:
            self.real.close()

    def _tick(self) -> None:
        self.step()
        # While a save is written the status says how long it has taken, twice a second.
        if self.session.saving and time.monotonic() - self._status_at >= STATUS_DURING_SAVE_S:
            self._refresh_status()

    def _snapshot(self) -> None:
        self.step.snapshot()

    # -- operations (control thread) -------------------------------------------------------

    def say(self, text: str) -> None:
        """Tell the operator (the status of every page)."""
        self.message = text
        self._refresh_status()

    _say = say

    def _home_now(self) -> None:
        """Back to the home pose at once (simulation only: the start of every episode; the
        real arm starts where it stands)."""
        if self.real is not None:
            q = self.real.measured_q()
        else:
            assert isinstance(self.robot, XArm6Sim)
            self.robot.reset(HOME_QPOS)
            q = HOME_QPOS
        self.motion.restart(np.array(q, dtype=float))
        self.motion.clamp_note = None
        self.mirror.update(self.sim.data, force=True)

    def home(self) -> None:
        """Glide back to the home position (rate-limited, like any target)."""
        self.motion.set_target(np.array(self.task.start), snap=True)
        self._say("going home")

    def set_target(self, position: ArrayLike, snap: bool = False) -> None:
        """Move the flange target (clamped into the workspace; the arm follows at its pace)."""
        self.motion.set_target(np.asarray(position, dtype=float), snap=snap)

    def nudge(self, step: ArrayLike) -> None:
        """Move the flange target by ``step`` (m) from where it is wanted now: the keyboard's
        and the gamepad's jog (clamped into the workspace like a drag)."""
        self.motion.set_target(self.motion.desired + np.asarray(step, dtype=float), snap=True)

    def jog(self, joint: int, angle: float) -> None:
        """Move one joint to ``angle`` (rad, kept within its limits) at the IK's speed cap, then
        hold there; the flange target follows, so a drag afterwards starts from there."""
        self.motion.jog(joint, angle)

    def start_episode(self) -> None:
        """Home the arm and record from there (a previous unsaved episode is discarded)."""
        self.recording.start_episode()

    def save_episode(self) -> int | None:
        """Save the episode in progress (written in the background); its index, or None."""
        return self.recording.save_episode()

    def discard_episode(self, why: str = "episode discarded") -> bool:
        """Drop the episode in progress; nothing on disk changes. True if there was one."""
        return self.recording.discard_episode(why)

    def rerecord(self) -> None:
        """Discard the episode in progress and start it again from home."""
        self.recording.rerecord()

    def set_viewpoint(self, viewpoint: Viewpoint) -> None:
        self.scenes.set_viewpoint(viewpoint)

    def set_random_views(self) -> None:
        """A fresh view per episode from now on (see :meth:`Scenes.set_random_views`)."""
        self.scenes.set_random_views()

    def new_scene(self) -> None:
        """A new random scene, ambiguous for the current viewpoint."""
        self.scenes.new_scene()

    def set_objects(
        self, goal: ArrayLike | None = None, distractor: ArrayLike | None = None
    ) -> None:
        """Place the goal and/or the distractor by hand (kept on the table)."""
        self.scenes.set_objects(goal, distractor)

    def place_typed(self, goal_xy: ArrayLike, distractor_xy: ArrayLike) -> None:
        """Place both objects at typed table coordinates (x, y), m."""
        self.scenes.place_typed(goal_xy, distractor_xy)

    def driver_lost(self) -> None:
        """The driving tab went away: hold still, drop the unsaved episode."""
        # Hold the measured pose (not the IK's command, which leads it), and restart the IK
        # there, so that whoever drives next starts from where the arm is: no jump.
        self.motion.restart(self.sim.qpos, hold=True)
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
        self.recording.stop_session()

    # -- tabs and their inputs (viser's threads; see legible_il.teleop.events) --------------

    def _on_connect(self, client: viser.ClientHandle) -> None:
        self.events.on_connect(client)

    def _on_disconnect(self, client: viser.ClientHandle) -> None:
        self.events.on_disconnect(client)

    def pages(self) -> list[Page]:
        """The pages open now (a copy: tabs come and go on viser's threads)."""
        return self.tabs.pages()

    _each_page = pages

    def page(self, client_id: int) -> Page | None:
        """The page of tab ``client_id``, if it is open."""
        return self.tabs.page(client_id)

    def driven(self, op: Callable[[], Any]) -> Callable[[Any], None]:
        """The callback of a control: ``op`` runs on the control thread if the driving tab
        sent the event (a watcher's controls are greyed out, but an event may still come)."""
        return self.events.driven(op)

    def on_target_drag(self, event: viser.TransformControlsEvent) -> None:
        """The end-effector gizmo's callback: the driver's drag sets the IK target."""
        self.events.on_target_drag(event)

    # -- what the pages show ---------------------------------------------------------------

    def pixel(self, points: ArrayLike, viewpoint: Viewpoint | None = None) -> NDArray[np.float64]:
        """Pixel coordinates (x right, y down) of world points in the observer's render."""
        size = (self.cfg.height, self.cfg.width)
        return _pixel(points, viewpoint or self.viewpoint, self.sim.cfg.scene, size)

    def _legibility(
        self, view: View, points: NDArray[np.float64]
    ) -> tuple[tuple[NDArray[np.float64], ...], str]:
        """The posterior plot and the observer's verdict on the episode so far."""
        return legibility(view, points, self.dt, self.observer)

    def _frame(self) -> Frame:
        """What the display thread draws next (display thread)."""
        view = self.step.view
        assert view is not None
        recording = self.recorder.recording
        return Frame(view, self.pages(), not self.motion.jogging, recording)

    def _refresh_status(self) -> None:
        """Work out the status and the episode's state, and show them on every page."""
        if not hasattr(self, "ui"):  # before start()
            return
        real = self.real.status() if self.real is not None else None
        status_text = _status_text(real, self.clamp_note, self.message, self.tabs.watchers)
        self.status_text = status_text
        recorder, cfg = self.recorder, self.cfg
        self.episode_text = episode_text(
            self.viewpoint,
            recorder.frames_in_episode if recorder.recording else None,
            cfg.fps,
            recorder.episodes_per_task,
            len(self.session.writing),
            None if cfg.episodes is None else (self.saves_issued, cfg.episodes),
            self.session.writing_for(),
        )
        self._status_at = time.monotonic()
        dead, pages, episode = recorder.failure is not None, self.pages(), self.episode_text
        self.ui.post(lambda: show_status(pages, status_text, episode, dead))

    # -- the parts' state, under the names the panel has always had (documented there) ----

    @property
    def observer_threshold(self) -> float:
        return self.observer.threshold

    @property
    def motion(self) -> Motion:
        assert self._motion is not None, "start() the panel first"
        return self._motion

    @property
    def viewpoint(self) -> Viewpoint:
        return self.scenes.viewpoint

    @property
    def random_views(self) -> bool:
        return self.scenes.random_views

    @property
    def scene_seed(self) -> int:
        return self.scenes.scene_seed

    @property
    def clamp_note(self) -> str | None:
        return self._motion.clamp_note if self._motion is not None else None

    @property
    def _desired(self) -> NDArray[np.float64]:
        return self.motion.desired

    @property
    def target_gizmo(self) -> viser.TransformControlsHandle:
        return self.gizmos.target

    @property
    def driver(self) -> int | None:
        return self.tabs.driver

    @property
    def ignored_inputs(self) -> int:
        return self.tabs.ignored_inputs

    @property
    def saves_issued(self) -> int:
        return self.session.saves_issued

    @property
    def saving(self) -> bool:
        return self.session.saving

    @property
    def legibility_text(self) -> str:
        return self.display.legibility_text

    @property
    def tick_count(self) -> int:
        return self.loop.tick_count

    @property
    def realtime(self) -> bool:
        return self.loop.realtime

    @property
    def priority_note(self) -> str | None:
        return self.loop.priority_note

    # The control loop's timing, for the benchmarks: see ControlLoop.
    tick_seconds = property(lambda self: self.loop.tick_seconds)
    tick_started = property(lambda self: self.loop.tick_started)
    tick_cpu_seconds = property(lambda self: self.loop.tick_cpu_seconds)
