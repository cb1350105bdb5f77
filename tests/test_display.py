"""The display's refresh, on pages that record what they are shown: a real simulation and a
real render; the belief of an episode that ended (saved or dropped) is taken off the pages."""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import numpy as np

from legible_il.demonstrator.planner import plan_legible_path
from legible_il.legibility.observer import ObserverConfig
from legible_il.task.simulation import Simulation
from legible_il.task.viewpoint import Viewpoint
from legible_il.teleop.display import Display, Frame, View


def fake_page() -> Any:
    """The four things a refresh writes on a page, as plain attributes."""
    return SimpleNamespace(
        joints=[SimpleNamespace(value=0.0) for _ in range(6)],
        observer=SimpleNamespace(image=None),
        posterior=SimpleNamespace(data=None),
        legibility=SimpleNamespace(content=""),
    )


def test_a_saved_episode_leaves_the_pages_and_the_next_scene_is_shown():
    sim = Simulation.build()
    page = fake_page()
    start = sim.ee_pos.copy()
    goal, distractor = np.array([0.5, 0.15, 0.06]), np.array([0.45, -0.05, 0.06])
    path = list(plan_legible_path(start, goal, distractor, Viewpoint.top()).positions[:40])
    frames = [
        Frame(
            View(sim.qpos, sim.ee_pos, goal, distractor, Viewpoint.top(), path), [page], True, True
        ),
    ]
    writes: list[object] = []

    def write(fn):
        writes.append(fn)
        fn()

    display = Display(
        (48, 64), 1 / 30, ObserverConfig(), 0.1, lambda: frames[-1], lambda: None, print, write
    )
    display.refresh(sim)
    assert len(page.posterior.data[0]) == len(path)  # the episode's belief
    assert "P(goal) now" in page.legibility.content
    first = page.observer.image.copy()
    # Saved: the next scene, no path yet, not recording.
    other_goal = np.array([0.42, -0.18, 0.06])
    frames.append(
        Frame(
            View(sim.qpos, sim.ee_pos, other_goal, goal, Viewpoint.top(), []), [page], True, False
        )
    )
    display.refresh(sim)
    assert len(page.posterior.data[0]) == 1  # the blank plot a page starts with
    assert page.legibility.content == "Start an episode to see how legible it is."
    assert not np.array_equal(page.observer.image, first)  # the new scene, without the old path
    blank = page.posterior.data
    display.refresh(sim)
    assert page.posterior.data is blank  # not sent again every refresh
    assert len(writes) == 3  # each refresh wrote its pages through the one write
    sim.close()


def test_a_save_in_flight_says_how_long_it_has_been_written() -> None:
    """The panel showed nothing while a save was written (a silent wait of seconds)."""
    import re
    import time

    from legible_il.task.viewpoint import Viewpoint
    from legible_il.teleop.display import episode_text
    from legible_il.teleop.session import EpisodeSession

    session = EpisodeSession()
    assert session.writing_for() is None
    session.started()
    session.save_begins(reached=True)
    session.save_issued()
    time.sleep(0.2)
    since = session.writing_for()
    assert since is not None and since >= 0.2
    text = episode_text(Viewpoint.top(), None, 30, {}, len(session.writing), None, since)
    assert re.search(r"\*\*saving\*\*: 1 being written, 0\.\d s so far", text), text
    session.answered()
    assert session.writing_for() is None
