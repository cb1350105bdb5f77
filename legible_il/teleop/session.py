"""The panel's recording session and its tabs, as plain state machines (no viser, no MuJoCo).

:class:`EpisodeSession` is the episode's life cycle: idle, recording, or dead once the
recorder's process is gone; saves handed to the recorder and not yet answered (saving) run
beside it, so the next episode may start while the last one is written. It decides what is
allowed and what the operator is told; the panel does the I/O (the recorder, the arm) and
tells it what happened. Its methods run on the panel's control thread, except
:meth:`EpisodeSession.answered` and :meth:`EpisodeSession.died` (the recorder's reader thread).

:class:`Tabs` is who drives: the first tab to connect drives, the others watch; when the
driving tab leaves, the tab connected longest takes over. Its methods run on viser's threads
(connects, disconnects, every input), under one lock.
"""

from __future__ import annotations

import enum
import threading
import time
from collections import deque
from collections.abc import Callable
from typing import Protocol

__all__ = ["EpisodeSession", "Phase", "Tabs"]


class Phase(enum.Enum):
    IDLE = "idle"
    """No episode in progress: the scene and the viewpoint may change."""
    RECORDING = "recording"
    """An episode is being recorded: the scene and the viewpoint are fixed."""
    DEAD = "dead"
    """The recorder's process is gone: nothing more can be recorded or saved."""


FIXED_WHILE_RECORDING = "the {what} is fixed while recording: save or discard first"


class EpisodeSession:
    """The life cycle of the episodes of one ``legible-il record`` session."""

    def __init__(self, episodes: int | None = None) -> None:
        self.episodes = episodes
        """Episodes to save before the session finishes (None: until stopped)."""
        self.phase = Phase.IDLE
        self.failure: str | None = None
        """Why the recorder died (once it has)."""
        self.saves_issued = 0
        """Episodes handed to the recorder in this session."""
        self.writing: deque[str] = deque()
        """The outcome of each save not yet answered, oldest first."""
        self._handed: deque[float] = deque()
        """When each of those was handed over (time.monotonic())."""
        self._finished = threading.Event()

    @property
    def recording(self) -> bool:
        return self.phase is Phase.RECORDING

    @property
    def saving(self) -> bool:
        """Whether an episode handed to the recorder is still being written."""
        return bool(self.writing)

    def writing_for(self) -> float | None:
        """Seconds since the oldest save still being written was handed over (None: none)."""
        return time.monotonic() - self._handed[0] if self._handed else None

    @property
    def finished(self) -> bool:
        """The session is over: its episodes are saved, it was stopped, or the recorder died."""
        return self._finished.is_set()

    def wait_finished(self, timeout: float) -> bool:
        return self._finished.wait(timeout)

    # -- the operator's requests ------------------------------------------------------------

    def refuse_start(self, failure: str | None = None) -> str | None:
        """Why an episode may not start now (None: it may); ``failure`` is the recorder's
        own word on its death, which may come before its event does."""
        if failure is not None and self.phase is not Phase.DEAD:
            self.died(failure)
        if self.phase is Phase.DEAD:
            return f"nothing can be recorded: {self.failure}"
        return None

    def started(self) -> None:
        """The recorder began an episode (a previous unsaved one was dropped)."""
        if self.phase is Phase.DEAD:
            raise RuntimeError("the recorder is dead: no episode can start")
        self.phase = Phase.RECORDING

    def refuse_save(self, frames: int, failure: str | None = None) -> str | None:
        """Why the episode may not be saved now (None: it may), with ``frames`` recorded."""
        if failure is not None and self.phase is not Phase.DEAD:
            self.died(failure)
        if self.phase is Phase.DEAD:
            return f"nothing can be saved: {self.failure}"
        if self.phase is not Phase.RECORDING:
            return "no episode to save: press Start first"
        if frames < 2:
            return "the episode is too short to save; keep recording"
        return None

    def refuse_change(self, what: str) -> str | None:
        """Why the scene or the viewpoint (``what``) may not change now."""
        return FIXED_WHILE_RECORDING.format(what=what) if self.recording else None

    def save_begins(self, reached: bool) -> str:
        """A save is about to be handed over (its answer may come at once); its outcome."""
        if self.refuse_save(frames=2) is not None:
            raise RuntimeError(f"no episode to save ({self.phase.value})")
        outcome = "reached the goal" if reached else "did not reach the goal, recorded as a failure"
        self.writing.append(outcome)
        self._handed.append(time.monotonic())
        return outcome

    def save_failed(self, still_recording: bool) -> None:
        """The recorder refused the save handed over (it raised)."""
        self.writing.pop()
        self._handed.pop()
        if self.phase is Phase.RECORDING and not still_recording:
            self.phase = Phase.IDLE

    def save_issued(self) -> bool:
        """The recorder took the episode; True if that was the session's last."""
        self.phase = Phase.IDLE
        self.saves_issued += 1
        if self.episodes is not None and self.saves_issued >= self.episodes:
            self._finished.set()
            return True
        return False

    def discarded(self) -> bool:
        """The episode in progress was dropped; True if there was one."""
        had = self.phase is Phase.RECORDING
        if had:
            self.phase = Phase.IDLE
        return had

    def stop(self) -> None:
        """End the session (Escape); an unsaved episode is the panel's to discard first."""
        self._finished.set()

    # -- the recorder's answers (its reader thread) ---------------------------------------

    def answered(self) -> str:
        """A save was answered (saved or not); the outcome it was handed over with."""
        if self._handed:
            self._handed.popleft()
        return self.writing.popleft() if self.writing else ""

    def died(self, failure: str) -> None:
        """The recorder's process is gone: nothing is written any more, the session ends."""
        self.phase = Phase.DEAD
        self.failure = failure
        self.writing.clear()
        self._handed.clear()
        self._finished.set()


class _Page(Protocol):
    def set_driving(self, drives: bool) -> None: ...


class Tabs[P: _Page]:
    """The open tabs (viser client ids), their pages, and which one drives."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._clients: list[int] = []
        self._pages: dict[int, P] = {}
        self.driver: int | None = None
        """Id of the tab that drives; the others watch."""
        self.ignored_inputs = 0
        """Inputs from tabs that watch (only the driving tab drives)."""

    def connect(self, client_id: int) -> bool:
        """A tab connected; True if it drives (no tab did)."""
        with self._lock:
            self._clients.append(client_id)
            drives = self.driver is None
            if drives:
                self.driver = client_id
            return drives

    def attach(self, client_id: int, page: P) -> bool:
        """Give the tab its page (built outside the lock), showing whether it drives now (the
        driver may have left meanwhile and handed over to it); False if the tab is gone."""
        with self._lock:
            if client_id not in self._clients:
                return False
            self._pages[client_id] = page
            page.set_driving(self.driver == client_id)
            return True

    def disconnect(
        self, client_id: int, before_handover: Callable[[], None] | None = None
    ) -> tuple[bool, P | None]:
        """A tab went away: (whether it drove, the page of the tab that drives now). If it
        drove, ``before_handover`` runs before the next driver is named (under the lock, so
        no tab ever drives before it has run)."""
        with self._lock:
            if client_id in self._clients:
                self._clients.remove(client_id)
            self._pages.pop(client_id, None)
            if self.driver != client_id:
                return False, None
            if before_handover is not None:
                before_handover()
            # The tab connected longest takes over.
            self.driver = self._clients[0] if self._clients else None
            heir = self._pages.get(self.driver) if self.driver is not None else None
            if heir is not None:
                heir.set_driving(True)
            return True, heir

    def may_drive(self, client_id: int | None) -> bool:
        """Whether an input may drive: the driving tab's, or the server's own (None); an
        input that may not is counted."""
        if client_id is None or client_id == self.driver:
            return True
        with self._lock:
            self.ignored_inputs += 1
        return False

    def pages(self) -> list[P]:
        """The pages open now (a copy: tabs come and go on viser's threads)."""
        with self._lock:
            return list(self._pages.values())

    def page(self, client_id: int) -> P | None:
        with self._lock:
            return self._pages.get(client_id)

    @property
    def watchers(self) -> int:
        """Tabs open that do not drive."""
        with self._lock:
            return max(0, len(self._clients) - (self.driver is not None))
