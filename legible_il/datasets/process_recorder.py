"""The durable recorder run in a child process, for callers that must never stall.

:class:`legible_il.datasets.recorder.Recorder` writes an episode (LeRobot's ``save_episode``,
parquet, statistics, video encoding, the atomic publish) on the caller's interpreter: even on
a background thread it holds the GIL for most of a second with video, which stalls a 30 Hz
control loop on the same interpreter. :class:`ProcessRecorder` has the same interface, but the
``Recorder`` lives in a child process, forked from a fork server that has imported LeRobot
once (:mod:`legible_il.datasets.recorder_server`; a fresh interpreter, so no inherited threads
or EGL contexts; ``spawn`` where the platform has no fork server):

- every call returns at once: frames are validated here, then handed to a
  ``multiprocessing.Queue``, whose feeder thread pickles them to the child in the background
  (the child may be busy writing the previous episode);
- the child keeps the episode in memory and writes it on ``save``, exactly as the in-process
  recorder does, so the durability guarantee is the recorder's own;
- the child acknowledges each save, or says why it failed (a full disk); a reader thread
  here updates the counts, so :attr:`episodes_per_task` counts durable episodes only, and
  hands each outcome to ``on_event`` (the panel says "saved" only then);
- the same thread watches the child: if it dies (killed, a render or EGL failure, any error
  outside a save) :attr:`failure` says so within a second, ``on_event`` hears it, and every
  later call raises; the episodes it saved before stay in the dataset, durable;
- the queue to the child is bounded, and given up on once the child is gone, so a dead
  child can neither fill the memory nor hang the interpreter's exit;
- the child runs at a lower CPU priority (nice 10), so writing never starves the caller;
- the child ignores SIGINT and SIGTERM (Ctrl-C, or a service manager stopping the whole
  process group, is the parent's to handle, which closes it cleanly) and, if
  the parent dies (``kill -9``), finishes what it was sent and finalises the dataset itself;
- the child runs with the caller's environment as it is at ``open`` (variables read only on
  import, such as ``MUJOCO_GL``, as they were when the fork server started).
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import multiprocessing.connection
import multiprocessing.util
import os
import queue
import signal
import threading
import time
import traceback
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from legible_il.datasets.recorder import Recorder, RecorderConfig, SaveError
from legible_il.datasets.schema import (
    OBSERVER_IMAGE,
    EpisodeInfo,
    dataset_features,
    frame_values,
)
from legible_il.errors import LegibleILError, UserError
from legible_il.task.simulation import Simulation, SimulationConfig
from legible_il.task.viewpoint import Viewpoint

__all__ = ["ProcessRecorder", "RecorderEvent", "RecorderProcessError"]

_START_TIMEOUT_S = 120.0  # the child imports LeRobot (seconds on a loaded machine)
_ORPHAN_POLL_S = 1.0
_WATCH_S = 0.2  # how often the parent checks that the child lives
_NICE = 10
# Messages waiting for the child: five minutes of frames at 30 Hz. The child reads them as
# they come except while it writes an episode (seconds), so only a stuck child fills it.
_QUEUE_MAX = 30 * 60 * 5
_CLOSE_TIMEOUT_S = 600.0  # the last save and finalising, on a loaded machine


class RecorderProcessError(LegibleILError, RuntimeError):
    """The child failed or is gone; the message says how."""


def _context() -> Any:
    """Where children come from: the fork server (whose preload imports LeRobot once for
    every recorder this process opens), else ``spawn``."""
    if "forkserver" not in mp.get_all_start_methods():
        return mp.get_context("spawn")
    ctx = mp.get_context("forkserver")
    ctx.set_forkserver_preload(["legible_il.datasets.recorder_server"])  # no-op once running
    return ctx


@dataclass(frozen=True)
class RecorderEvent:
    """What became of a save, or of the child, told to ``on_event`` (the reader thread)."""

    kind: Literal["saved", "failed", "died"]
    """saved: the episode is durable; failed: it was not saved (the dataset keeps every
    episode saved before); died: the recorder process is gone, nothing more is saved."""
    index: int | None
    """The episode index (None when the child died)."""
    message: str
    """For failed and died: why, in a sentence."""


class _StateRenderer:
    """The observer's view of a recorded state, from the child's own simulation."""

    def __init__(self, cfg: SimulationConfig, image_size: tuple[int, int]) -> None:
        self.cfg, (self.height, self.width) = cfg, image_size
        self.sim: Simulation | None = None

    def __call__(self, frame: dict[str, np.ndarray], viewpoint: Viewpoint) -> np.ndarray:
        if self.sim is None:  # built here, so its EGL context belongs to this process
            self.sim = Simulation.build(self.cfg)
        self.sim.reset(
            frame["observation.state"][:6],
            frame["observation.goal"],
            frame["observation.distractor"],
        )
        return self.sim.render(viewpoint, self.width, self.height)

    def close(self) -> None:
        if self.sim is not None:
            self.sim.close()


def _serve(
    cfg: RecorderConfig,
    render: SimulationConfig | None,
    inbox: Any,
    outbox: Any,
    parent: multiprocessing.connection.Connection,
    env: dict[str, str],
) -> None:
    """The child: one Recorder, driven by messages until ``close`` or the parent's death
    (``parent`` ends then: the parent holds its only other end)."""
    os.environ.clear()  # forked from the server: its environment, not the caller's
    os.environ.update(env)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)  # a service manager's stop, as Ctrl-C
    os.environ.setdefault("SVT_LOG", "2")  # SVT-AV1 prints its whole config per episode at info
    recorder = Recorder(cfg)
    try:
        recorder.open()
    except UserError as err:
        outbox.put(("user_error", str(err)))
        return
    except BaseException:
        outbox.put(("error", traceback.format_exc()))
        return
    # Below the control loop from now on: on two cores the video encoder's threads would
    # otherwise take the CPU the 30 Hz loop needs while an episode is written. Not before:
    # the caller waits for the open, and at nice 10 beside busy processes the start-up
    # (importing LeRobot, opening the dataset) took over 120 s.
    os.nice(_NICE)
    outbox.put(("opened", recorder.num_episodes, recorder.episodes_per_task))
    renderer = None
    if render is not None and cfg.image_size is not None:
        renderer = _StateRenderer(render, cfg.image_size)
    try:
        _serve_messages(recorder, renderer, inbox, outbox, parent)
    except BaseException:  # a render or EGL failure, anything outside a save: the end
        outbox.put(("fatal", traceback.format_exc()))
        raise
    finally:
        if renderer is not None:
            renderer.close()
        recorder.close()  # finalises; an unsaved episode is discarded
        outbox.put(("closed",))


def _serve_messages(
    recorder: Recorder,
    renderer: _StateRenderer | None,
    inbox: Any,
    outbox: Any,
    parent: multiprocessing.connection.Connection,
) -> None:
    """The child's loop: until ``close``, or the parent's death (nobody would send it)."""
    viewpoint: Viewpoint | None = None
    while True:
        try:
            msg = inbox.get(timeout=_ORPHAN_POLL_S)
        except queue.Empty:
            if parent.poll():  # the parent's end closed: orphaned, nobody will send "close"
                return
            continue
        kind = msg[0]
        if kind == "start":
            recorder.start_episode(msg[1])
            viewpoint = msg[1].viewpoint
        elif kind == "frame":
            frame = msg[1]
            if renderer is not None and OBSERVER_IMAGE not in frame:
                assert viewpoint is not None
                frame[OBSERVER_IMAGE] = renderer(frame, viewpoint)
            recorder.add_frame_values(frame)
        elif kind == "discard":
            recorder.discard_episode()
        elif kind == "save":
            index = recorder.num_episodes
            try:
                recorder.save_episode(success=msg[1], wait=True)
            except SaveError as err:  # nothing was published; the next save may work
                outbox.put(("failed", index, str(err)))
            except Exception as err:  # the recorder rebuilt itself; say why, go on
                traceback.print_exc()
                outbox.put(("failed", index, f"{type(err).__name__}: {err}"))
            else:
                outbox.put(("saved", index, recorder.episodes_per_task))
        elif kind == "close":
            return


def _let_go_if_dead(process: Any, inbox: Any) -> None:
    """At exit: messages queued for a child that is gone are dropped, or the interpreter
    would wait forever for the queue's feeder thread to push them into a pipe nobody reads
    (the child may die an instant before the exit, too soon for the watch to see it)."""
    if not process.is_alive():
        inbox.cancel_join_thread()


class ProcessRecorder:
    """A :class:`Recorder` in a child process; ``open()`` starts it, ``close()`` finishes.

    With ``render`` (the configuration of the simulation being recorded), frames of a dataset
    with observer video may come without an image: the child renders the observer's view of
    the recorded state itself (joints, goal, distractor, the episode's viewpoint), so the
    caller spends nothing on video. A real camera's frames are passed in as images instead.

    ``on_event`` (called on the reader thread) hears what became of every save and of the
    child; a failed save it heard of is not raised again. Without it, a failed save is
    raised by the next call.
    """

    def __init__(
        self,
        cfg: RecorderConfig,
        render: SimulationConfig | None = None,
        on_event: Callable[[RecorderEvent], None] | None = None,
    ) -> None:
        self.cfg = cfg
        self.render = render
        self.on_event = on_event
        self.root = cfg.root
        self.repo_id = cfg.repo_id or f"local/{cfg.root.name}"
        self.features = dataset_features(cfg.image_size)
        self._process: Any = None
        self._alive: multiprocessing.connection.Connection | None = None
        self._lifeline_at_exit: multiprocessing.util.Finalize | None = None
        self._inbox: Any = None
        self._outbox: Any = None
        self._reader: threading.Thread | None = None
        self._lock = threading.Condition()
        self._counts: Counter[str] = Counter()
        self._pending = 0
        self._error: BaseException | None = None
        self._failure: str | None = None
        self._info: EpisodeInfo | None = None
        self._frames = 0

    def __enter__(self) -> ProcessRecorder:
        self.open()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- life cycle --------------------------------------------------------------------

    def open(self) -> None:
        """Start the child and open (or resume) the dataset there; raises its UserError."""
        if self._process is not None:
            raise RuntimeError("recorder is already open")
        ctx = _context()
        self._inbox, self._outbox = ctx.Queue(maxsize=_QUEUE_MAX), ctx.Queue()
        self._failure = None
        child_end, alive = ctx.Pipe(duplex=False)
        self._alive = alive
        self._process = ctx.Process(
            target=_serve,
            args=(self.cfg, self.render, self._inbox, self._outbox, child_end, dict(os.environ)),
            name="legible-il-recorder",
            daemon=False,  # a daemon would be killed at exit before finalising
        )
        self._process.start()
        child_end.close()  # the child reads it; our end, _alive, closes when this process ends
        # At exit, after multiprocessing has joined its children and before it joins the
        # queue's feeder thread (exit priority -5): see _let_go_if_dead.
        multiprocessing.util.Finalize(
            None, _let_go_if_dead, args=(self._process, self._inbox), exitpriority=-1
        )
        # At exit, before multiprocessing joins its children (a caller that never closed,
        # such as a script that raised): the lifeline ends, so the child finalises as if this
        # process had died; else the join would wait for a child that waits for this process.
        self._lifeline_at_exit = multiprocessing.util.Finalize(None, alive.close, exitpriority=10)
        deadline = time.monotonic() + _START_TIMEOUT_S
        while True:
            try:
                reply = self._outbox.get(timeout=0.5)
                break
            except queue.Empty:
                if not self._process.is_alive():
                    code = self._process.exitcode
                    self._forget_child()
                    raise RecorderProcessError(
                        f"the recorder process exited (code {code}) before opening {self.root}"
                    ) from None
                if time.monotonic() > deadline:
                    self._abandon()
                    raise RecorderProcessError(
                        f"the recorder process did not open {self.root} in {_START_TIMEOUT_S:.0f} s"
                    ) from None
        if reply[0] != "opened":
            self._process.join()
            self._forget_child()
            if reply[0] == "user_error":
                raise UserError(reply[1])
            raise RecorderProcessError(f"the recorder process failed to open:\n{reply[1]}")
        self._counts = Counter(reply[2])
        self._opened_with = int(reply[1])
        self._reader = threading.Thread(
            target=self._read, name="legible-il-recorder-acks", daemon=True
        )
        self._reader.start()

    def _forget_child(self) -> None:
        """The child is gone: nothing queued for it is ever delivered, and the interpreter
        must not wait at exit for the queue's feeder thread to deliver it."""
        if self._inbox is not None:
            self._inbox.cancel_join_thread()
        if self._alive is not None:
            self._alive.close()
            self._alive = None
        if self._lifeline_at_exit is not None:
            self._lifeline_at_exit.cancel()
            self._lifeline_at_exit = None
        self._process = None

    def _abandon(self) -> None:
        if self._process is not None:
            self._process.kill()
            self._process.join()
            self._forget_child()

    def _read(self) -> None:
        """Acknowledgements from the child, and a watch on its life (its own thread: ``get``
        blocks without the GIL)."""
        process = self._process
        fatal = None
        while True:
            try:
                msg = self._outbox.get(timeout=_WATCH_S)
            except queue.Empty:
                if process.is_alive():
                    continue
                self._died(process, fatal)
                return
            except (EOFError, OSError):
                self._died(process, fatal)
                return
            event = None
            with self._lock:
                if msg[0] == "saved":
                    self._counts = Counter(msg[2])
                    self._pending -= 1
                    event = RecorderEvent("saved", int(msg[1]), "")
                elif msg[0] == "failed":
                    self._pending -= 1
                    event = RecorderEvent("failed", int(msg[1]), msg[2])
                    if self.on_event is None:
                        self._error = RecorderProcessError(msg[2])
                elif msg[0] == "fatal":
                    fatal = msg[1]
                self._lock.notify_all()
            if event is not None and self.on_event is not None:
                self.on_event(event)
            if msg[0] == "closed":
                if fatal is not None:  # it finalised, but it stopped on an error
                    process.join(timeout=5.0)
                    self._died(process, fatal)
                return

    def _died(self, process: Any, fatal: str | None) -> None:
        """The child is gone before ``close``: say how, and what was kept (once)."""
        with self._lock:
            if self._failure is not None:
                return
        process.join(timeout=1.0)
        code = process.exitcode
        if fatal is not None:
            last = fatal.strip().splitlines()[-1]
            how = f"stopped on an error ({last})"
        elif code is not None and code < 0:
            try:
                name = signal.Signals(-code).name
            except ValueError:
                name = f"signal {-code}"
            how = f"was killed ({name})"
        else:
            how = f"exited (code {code})"
        with self._lock:
            lost = self._pending
            self._pending = 0
            saved = sum(self._counts.values())
            self._failure = (
                f"the recorder process (pid {process.pid}) {how}: nothing more can be saved. "
                f"The {saved} episode(s) saved in {self.root} are intact"
                + (f"; {lost} episode(s) being written were lost" if lost else "")
            )
            self._lock.notify_all()
        if self._inbox is not None:
            self._inbox.cancel_join_thread()
        if self.on_event is not None:
            self.on_event(RecorderEvent("died", None, self._failure))

    @property
    def failure(self) -> str | None:
        """Why the recorder process is gone (None while it works): read it to stop
        offering Save."""
        return self._failure

    def close(self) -> None:
        """Finish the recording: wait for saves in flight, finalise, stop the child; an
        unsaved episode is discarded. After the child died, only tidies up."""
        if self._process is None:
            return
        self._info = None
        if self._failure is None:
            with contextlib.suppress(queue.Full):  # a stuck child: given up on below
                self._inbox.put(("close",), timeout=_CLOSE_TIMEOUT_S)
            # Waiting while the child lives: the last save and finalising take seconds.
            while self._process.is_alive() and self._failure is None:
                self._process.join(timeout=_WATCH_S)
        self._process.join(timeout=_CLOSE_TIMEOUT_S)
        if self._reader is not None:
            self._reader.join(timeout=5.0)
        self._forget_child()
        self._raise_error()

    # -- episodes ----------------------------------------------------------------------

    @property
    def num_episodes(self) -> int:
        """Episodes durably saved in the dataset."""
        with self._lock:
            return sum(self._counts.values())

    @property
    def episodes_per_task(self) -> dict[str, int]:
        """Durably saved episodes per task string (one task per viewpoint)."""
        with self._lock:
            return dict(self._counts)

    @property
    def pending(self) -> int:
        """Saves handed to the child and not yet durable."""
        with self._lock:
            return self._pending

    @property
    def recording(self) -> bool:
        return self._info is not None and self._failure is None

    @property
    def frames_in_episode(self) -> int:
        return self._frames if self._info is not None else 0

    def _check_open(self) -> None:
        if self._process is None:
            raise RuntimeError("open() the recorder before recording")
        if self._failure is not None:
            raise RecorderProcessError(self._failure)

    def _raise_error(self) -> None:
        with self._lock:
            err, self._error = self._error, None
        if err is not None:
            raise err

    def _send(self, msg: tuple[Any, ...]) -> None:
        """Hand a message to the child without blocking the caller."""
        self._check_open()
        process = self._process
        if not process.is_alive():  # found before the watch: let it read what is left
            if self._reader is not None:
                self._reader.join(timeout=2.0)
            self._died(process, None)
            self._check_open()
        try:
            self._inbox.put_nowait(msg)
        except queue.Full:
            raise RecorderProcessError(
                f"the recorder process is {_QUEUE_MAX} messages behind (is it stuck, or the "
                f"disk under {self.root} very slow?); this was not recorded"
            ) from None

    def start_episode(self, info: EpisodeInfo) -> None:
        """Begin an episode; a previous unsaved one is discarded."""
        self._check_open()
        self._raise_error()
        self._send(("start", info))
        self._info, self._frames = info, 0

    def add_frame(
        self, obs: dict[str, Any], action: dict[str, Any], image: np.ndarray | None = None
    ) -> None:
        """One frame (validated here, written by the child on save)."""
        if self._info is None:
            raise RuntimeError("start_episode() before add_frame()")
        frame = frame_values(obs, action, self._info)
        if image is not None and OBSERVER_IMAGE in self.features:
            frame[OBSERVER_IMAGE] = image
        elif OBSERVER_IMAGE in self.features and self.render is None:
            raise ValueError(f"this dataset records {OBSERVER_IMAGE}: pass the image")
        self._send(("frame", frame))
        self._frames += 1

    def discard_episode(self) -> None:
        """Drop the episode in progress; nothing on disk changes."""
        if self._info is not None and self._failure is None:
            self._send(("discard",))
        self._info = None

    def save_episode(self, success: bool, wait: bool = True) -> int:
        """Hand the episode to the child; its index. With ``wait``, durable on return (or
        raises why not); without, ``on_event`` hears when it is."""
        self._check_open()
        if self._info is None:
            raise RuntimeError("no episode in progress")
        if self._frames < 2:
            self._info = None
            self._send(("discard",))
            raise ValueError(f"an episode needs at least 2 frames, got {self._frames}")
        self._raise_error()
        self._info = None
        with self._lock:
            index = sum(self._counts.values()) + self._pending
            self._pending += 1
        try:
            self._send(("save", success))
        except RecorderProcessError:
            with self._lock:
                self._pending -= 1
            raise
        if wait:
            self.wait()
        return index

    def wait(self, timeout: float | None = None) -> bool:
        """Wait until every save handed over is durable (True), re-raising a failed one
        (when there is no ``on_event``) or the child's death."""
        deadline = None if timeout is None else time.monotonic() + timeout
        with self._lock:
            while self._pending > 0 and self._error is None and self._failure is None:
                left = None if deadline is None else deadline - time.monotonic()
                if left is not None and left <= 0:
                    break
                self._lock.wait(_WATCH_S if left is None else min(left, _WATCH_S))
            done = self._pending <= 0
            failure = self._failure
        self._raise_error()
        if failure is not None:
            raise RecorderProcessError(failure)
        return done
