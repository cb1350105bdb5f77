"""The panel's episodes: start, save, discard, and the recorder's answers.

The :class:`~legible_il.teleop.session.EpisodeSession` decides what is allowed and what the
operator is told; this does it, with the recorder (a process of its own, which answers each
save once it is durable) and the arm. Control thread, except :meth:`Recording.on_event` (the
recorder's reader thread).
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

from legible_il.datasets.process_recorder import ProcessRecorder, RecorderEvent
from legible_il.datasets.schema import EpisodeInfo, Source, as_point
from legible_il.task.reward import success as reached
from legible_il.task.sampling import TaskConfig
from legible_il.task.simulation import Simulation
from legible_il.teleop.safety_panel import RealArm
from legible_il.teleop.scenes import Scenes
from legible_il.teleop.session import EpisodeSession

__all__ = ["Recording"]


class Recording:
    """The episode operations; :meth:`bind` gives it the recorder, the simulation (or the real
    arm's twin), the real arm's additions and ``home`` (back to the start pose, at once)."""

    def __init__(
        self,
        session: EpisodeSession,
        scenes: Scenes,
        task: TaskConfig,
        say: Callable[[str], None],
    ) -> None:
        self.session = session
        self.scenes = scenes
        self.task = task
        self._say = say
        self.path: list[NDArray[np.float64]] = []
        """The flange positions recorded in this episode (the display draws them)."""

    def bind(
        self,
        recorder: ProcessRecorder,
        sim: Simulation,
        real: RealArm | None,
        home: Callable[[], None],
    ) -> None:
        self.recorder, self.sim, self.real, self._home = recorder, sim, real, home

    def add_frame(
        self, obs: dict[str, Any], action: dict[str, float], image: NDArray[np.uint8] | None
    ) -> None:
        """This tick's frame (control thread, while recording)."""
        self.recorder.add_frame(obs, action, image)
        self.path.append(np.array([obs["ee.x"], obs["ee.y"], obs["ee.z"]]))

    def start_episode(self) -> None:
        """Home the arm and record from there (a previous unsaved episode is discarded)."""
        if refused := self.session.refuse_start(self.recorder.failure):
            self._say(refused)
            return
        if self.real is not None and not self.real.may_record():
            return
        self._home()
        self.path = []
        viewpoint = self.scenes.viewpoint
        self.recorder.start_episode(
            EpisodeInfo(
                viewpoint=viewpoint,
                goal=as_point(self.sim.goal),
                distractor=as_point(self.sim.distractor),
                source=Source.HUMAN,
                scene_seed=self.scenes.scene_seed,
            )
        )
        self.session.started()
        self._say(f"recording for the {viewpoint} observer")

    def save_episode(self) -> int | None:
        """Save the episode in progress (written in the background); its index, or None."""
        session, recorder = self.session, self.recorder
        if refused := session.refuse_save(recorder.frames_in_episode, recorder.failure):
            self._say(refused)
            return None
        ok = reached(self.sim.ee_pos, self.sim.goal, self.task.success_radius)
        outcome = session.save_begins(ok)  # before the save: its answer may come at once
        try:
            index = recorder.save_episode(success=ok, wait=False)
        except BaseException:
            session.save_failed(still_recording=recorder.recording)
            raise
        self.path = []  # the pages stop showing it: the next scene is drawn below
        # "saved" only once the recorder says the episode is durable (on_event).
        self._say(f"episode {index} is being written ({outcome})")
        if session.save_issued():  # the session's last
            self._say(f"{session.saves_issued} episodes recorded: finishing once written")
        elif self.scenes.scene_seed >= 0:  # the next scene of the sampler; hand-placed ones stay
            self.scenes.draw()
        return index

    def on_event(self, event: RecorderEvent) -> None:
        """The recorder's answer to a save, or its death (the recorder's reader thread)."""
        if event.kind == "died":
            self._say(f"**Recording stopped**: {event.message}")
            print(f"legible-il record: {event.message}", file=sys.stderr, flush=True)
            self.session.died(event.message)  # told first: the session ends with this
            return
        outcome = self.session.answered()
        if event.kind == "saved":
            self._say(f"episode {event.index} saved: {outcome}")
        else:
            self._say(f"**episode {event.index} was not saved**: {event.message}")
            print(f"legible-il record: {event.message}", file=sys.stderr, flush=True)

    def discard_episode(self, why: str = "episode discarded") -> bool:
        """Drop the episode in progress; nothing on disk changes. True if there was one."""
        had = self.recorder.recording
        self.recorder.discard_episode()
        self.session.discarded()
        self.path = []
        if had:
            self._say(why)
        return had

    def rerecord(self) -> None:
        """Discard the episode in progress and start it again from home."""
        self.discard_episode()
        self.start_episode()
        self._say("re-recording")

    def stop_session(self) -> None:
        """Escape: end the session (an unsaved episode is discarded)."""
        self.discard_episode()
        self._say("stopping: the dataset is finalised")
        self.session.stop()
