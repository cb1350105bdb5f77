"""The durable recorder run in a child process, for callers that must never stall.

:class:`legible_il.datasets.recorder.Recorder` writes an episode (LeRobot's ``save_episode``,
parquet, statistics, video encoding, the atomic publish) on the caller's interpreter: even on
a background thread it holds the GIL for most of a second with video, which stalls a 30 Hz
control loop on the same interpreter. :class:`ProcessRecorder` has the same interface, but the
``Recorder`` lives in a child process (``spawn``, so no inherited threads or EGL contexts):

- every call returns at once: frames are validated here, then handed to a
  ``multiprocessing.Queue``, whose feeder thread pickles them to the child in the background
  (the child may be busy writing the previous episode);
- the child keeps the episode in memory and writes it on ``save``, exactly as the in-process
  recorder does, so the durability guarantee is the recorder's own;
- the child acknowledges each save; a reader thread here updates the counts, so
  :attr:`episodes_per_task` counts durable episodes only;
- the child runs at a lower CPU priority (nice 10), so writing never starves the caller;
- the child ignores SIGINT and SIGTERM (Ctrl-C, or a service manager stopping the whole
  process group, is the parent's to handle, which closes it cleanly) and, if
  the parent dies (``kill -9``), finishes what it was sent and finalises the dataset itself.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import queue
import signal
import threading
import time
import traceback
from collections import Counter
from typing import Any

import numpy as np

from legible_il.datasets.recorder import Recorder, RecorderConfig
from legible_il.datasets.schema import (
    OBSERVER_IMAGE,
    EpisodeInfo,
    dataset_features,
    frame_values,
)
from legible_il.errors import UserError
from legible_il.robots.simulation import Simulation, SimulationConfig
from legible_il.task.viewpoint import Viewpoint

__all__ = ["ProcessRecorder"]

_START_TIMEOUT_S = 120.0  # the child imports LeRobot (seconds on a loaded machine)
_ORPHAN_POLL_S = 1.0
_NICE = 10


class RecorderProcessError(RuntimeError):
    """The child failed; the message carries its traceback."""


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
    parent: int,
) -> None:
    """The child: one Recorder, driven by messages until ``close`` or the parent's death."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)  # a service manager's stop, as Ctrl-C
    os.environ.setdefault("SVT_LOG", "2")  # SVT-AV1 prints its whole config per episode at info
    # Below the control loop: on two cores the video encoder's threads would otherwise take
    # the CPU the 30 Hz loop needs while an episode is written.
    os.nice(_NICE)
    recorder = Recorder(cfg)
    try:
        recorder.open()
    except UserError as err:
        outbox.put(("user_error", str(err)))
        return
    except BaseException:
        outbox.put(("error", traceback.format_exc()))
        return
    outbox.put(("opened", recorder.num_episodes, recorder.episodes_per_task))
    renderer = None
    if render is not None and cfg.image_size is not None:
        renderer = _StateRenderer(render, cfg.image_size)
    viewpoint: Viewpoint | None = None
    try:
        while True:
            try:
                msg = inbox.get(timeout=_ORPHAN_POLL_S)
            except queue.Empty:
                if os.getppid() != parent:  # orphaned: nobody will send "close"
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
                try:
                    index = recorder.save_episode(success=msg[1], wait=True)
                except Exception:
                    outbox.put(("error", traceback.format_exc()))
                else:
                    outbox.put(("saved", index, recorder.episodes_per_task))
            elif kind == "close":
                return
    finally:
        if renderer is not None:
            renderer.close()
        recorder.close()  # finalises; an unsaved episode is discarded
        outbox.put(("closed",))


class ProcessRecorder:
    """A :class:`Recorder` in a child process; ``open()`` starts it, ``close()`` finishes.

    With ``render`` (the configuration of the simulation being recorded), frames of a dataset
    with observer video may come without an image: the child renders the observer's view of
    the recorded state itself (joints, goal, distractor, the episode's viewpoint), so the
    caller spends nothing on video. A real camera's frames are passed in as images instead.
    """

    def __init__(self, cfg: RecorderConfig, render: SimulationConfig | None = None) -> None:
        self.cfg = cfg
        self.render = render
        self.root = cfg.root
        self.repo_id = cfg.repo_id or f"local/{cfg.root.name}"
        self.features = dataset_features(cfg.image_size)
        self._process: Any = None
        self._inbox: Any = None
        self._outbox: Any = None
        self._reader: threading.Thread | None = None
        self._lock = threading.Condition()
        self._counts: Counter[str] = Counter()
        self._pending = 0
        self._error: BaseException | None = None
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
        ctx = mp.get_context("spawn")
        self._inbox, self._outbox = ctx.Queue(), ctx.Queue()
        self._process = ctx.Process(
            target=_serve,
            args=(self.cfg, self.render, self._inbox, self._outbox, os.getpid()),
            name="legible-il-recorder",
            daemon=False,  # a daemon would be killed at exit before finalising
        )
        self._process.start()
        deadline = time.monotonic() + _START_TIMEOUT_S
        while True:
            try:
                reply = self._outbox.get(timeout=0.5)
                break
            except queue.Empty:
                if not self._process.is_alive():
                    code = self._process.exitcode
                    self._process = None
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
            self._process = None
            if reply[0] == "user_error":
                raise UserError(reply[1])
            raise RecorderProcessError(f"the recorder process failed to open:\n{reply[1]}")
        self._counts = Counter(reply[2])
        self._opened_with = int(reply[1])
        self._reader = threading.Thread(
            target=self._read, name="legible-il-recorder-acks", daemon=True
        )
        self._reader.start()

    def _abandon(self) -> None:
        if self._process is not None:
            self._process.kill()
            self._process.join()
            self._process = None

    def _read(self) -> None:
        """Acknowledgements from the child (its own thread: ``get`` blocks without the GIL)."""
        while True:
            try:
                msg = self._outbox.get()
            except (EOFError, OSError):
                return
            with self._lock:
                if msg[0] == "saved":
                    self._counts = Counter(msg[2])
                    self._pending -= 1
                elif msg[0] == "error":
                    self._pending -= 1
                    self._error = RecorderProcessError(f"saving an episode failed:\n{msg[1]}")
                self._lock.notify_all()
            if msg[0] == "closed":
                return

    def close(self) -> None:
        """Finish the recording: wait for saves in flight, finalise, stop the child; an
        unsaved episode is discarded."""
        if self._process is None:
            return
        self._info = None
        self._inbox.put(("close",))
        self._process.join()
        if self._reader is not None:
            self._reader.join(timeout=5.0)
        self._process = None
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
        return self._info is not None

    @property
    def frames_in_episode(self) -> int:
        return self._frames if self._info is not None else 0

    def _check_open(self) -> None:
        if self._process is None:
            raise RuntimeError("open() the recorder before recording")

    def _raise_error(self) -> None:
        with self._lock:
            err, self._error = self._error, None
        if err is not None:
            raise err

    def start_episode(self, info: EpisodeInfo) -> None:
        """Begin an episode; a previous unsaved one is discarded."""
        self._check_open()
        self._raise_error()
        self._info, self._frames = info, 0
        self._inbox.put(("start", info))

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
        self._inbox.put(("frame", frame))
        self._frames += 1

    def discard_episode(self) -> None:
        """Drop the episode in progress; nothing on disk changes."""
        if self._info is not None:
            self._inbox.put(("discard",))
        self._info = None

    def save_episode(self, success: bool, wait: bool = True) -> int:
        """Hand the episode to the child; its index. With ``wait``, durable on return."""
        self._check_open()
        if self._info is None:
            raise RuntimeError("no episode in progress")
        if self._frames < 2:
            self._info = None
            self._inbox.put(("discard",))
            raise ValueError(f"an episode needs at least 2 frames, got {self._frames}")
        self._raise_error()
        self._info = None
        with self._lock:
            index = sum(self._counts.values()) + self._pending
            self._pending += 1
        self._inbox.put(("save", success))
        if wait:
            self.wait()
        return index

    def wait(self, timeout: float | None = None) -> bool:
        """Wait until every save handed over is durable (True), re-raising a failed one."""
        deadline = None if timeout is None else time.monotonic() + timeout
        with self._lock:
            while self._pending > 0 and self._error is None:
                if self._process is None or not self._process.is_alive():
                    self._error = RecorderProcessError(
                        f"the recorder process for {self.root} died with "
                        f"{self._pending} episode(s) unsaved"
                    )
                    self._pending = 0
                    break
                left = None if deadline is None else deadline - time.monotonic()
                if left is not None and left <= 0:
                    break
                self._lock.wait(0.5 if left is None else min(left, 0.5))
            done = self._pending <= 0
        self._raise_error()
        return done
