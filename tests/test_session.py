"""The panel's episode life cycle and its tabs, as plain state machines: no viser, no MuJoCo,
no recorder (the panel's browser tests check the same through the page)."""

from __future__ import annotations

import threading

import pytest

from legible_il.teleop.session import EpisodeSession, Phase, Tabs

DEAD = "the recorder process (pid 1) was killed (SIGKILL): nothing more can be saved"


def test_an_episode_goes_idle_recording_saving_and_back() -> None:
    s = EpisodeSession()
    assert s.phase is Phase.IDLE and not s.recording and not s.saving
    assert s.refuse_save(frames=0) == "no episode to save: press Start first"
    assert s.refuse_start() is None and s.refuse_change("scene") is None
    s.started()
    assert s.recording
    assert s.refuse_change("scene") == "the scene is fixed while recording: save or discard first"
    assert s.refuse_save(frames=1) == "the episode is too short to save; keep recording"
    assert s.refuse_save(frames=2) is None
    assert s.save_begins(reached=True) == "reached the goal"
    assert s.saving and s.recording  # handed over, not yet taken
    assert s.save_issued() is False  # no episode count: never the last
    assert s.phase is Phase.IDLE and s.saving and s.saves_issued == 1
    # The next episode records while the last one is written.
    s.started()
    assert s.save_begins(reached=False) == "did not reach the goal, recorded as a failure"
    s.save_issued()
    assert list(s.writing) == ["reached the goal", "did not reach the goal, recorded as a failure"]
    assert s.answered() == "reached the goal"  # answers come in order
    assert s.answered().startswith("did not") and not s.saving
    assert s.answered() == ""  # an answer nothing waits for
    assert not s.finished


def test_saving_without_an_episode_is_refused_loudly() -> None:
    s = EpisodeSession()
    with pytest.raises(RuntimeError, match="no episode to save"):
        s.save_begins(reached=True)
    assert not s.saving


def test_the_session_finishes_after_its_episodes() -> None:
    s = EpisodeSession(episodes=2)
    for last in (False, True):
        s.started()
        s.save_begins(reached=True)
        assert s.save_issued() is last
    assert s.finished and s.saves_issued == 2
    assert s.wait_finished(0.0)


def test_a_refused_save_leaves_the_episode_as_the_recorder_left_it() -> None:
    s = EpisodeSession()
    s.started()
    s.save_begins(reached=True)
    s.save_failed(still_recording=True)  # e.g. the queue was full: the episode goes on
    assert s.recording and not s.saving and s.saves_issued == 0
    s.save_begins(reached=True)
    s.save_failed(still_recording=False)  # the recorder dropped it
    assert s.phase is Phase.IDLE and not s.saving


def test_discard_and_stop() -> None:
    s = EpisodeSession()
    assert s.discarded() is False  # nothing to discard
    s.started()
    assert s.discarded() is True and s.phase is Phase.IDLE
    s.stop()
    assert s.finished and s.phase is Phase.IDLE


def test_once_the_recorder_dies_nothing_more_is_recorded() -> None:
    s = EpisodeSession()
    s.started()
    s.save_begins(reached=True)
    s.save_issued()
    s.died(DEAD)
    assert s.phase is Phase.DEAD and s.finished
    assert not s.saving  # the recorder says which were lost
    assert s.refuse_start() == f"nothing can be recorded: {DEAD}"
    assert s.refuse_save(frames=100) == f"nothing can be saved: {DEAD}"
    with pytest.raises(RuntimeError, match="dead"):
        s.started()


def test_the_recorders_own_word_on_its_death_counts_before_its_event() -> None:
    s = EpisodeSession()
    s.started()
    assert s.refuse_save(frames=10, failure=DEAD) == f"nothing can be saved: {DEAD}"
    assert s.phase is Phase.DEAD and s.finished


class FakePage:
    """Stands in for a viser page: remembers whether it was told it drives."""

    def __init__(self) -> None:
        self.drives: bool | None = None

    def set_driving(self, drives: bool) -> None:
        self.drives = drives


def test_the_first_tab_drives_and_the_oldest_takes_over() -> None:
    tabs: Tabs[FakePage] = Tabs()
    pages = {cid: FakePage() for cid in (1, 2, 3)}
    assert tabs.connect(1) is True
    assert tabs.connect(2) is False and tabs.connect(3) is False
    for cid, page in pages.items():
        assert tabs.attach(cid, page)
    assert [p.drives for p in pages.values()] == [True, False, False]
    assert tabs.driver == 1 and tabs.watchers == 2
    assert tabs.may_drive(1) and tabs.may_drive(None)  # the driver, and the server itself
    assert not tabs.may_drive(2) and tabs.ignored_inputs == 1
    # A watcher leaving changes nothing.
    assert tabs.disconnect(3) == (False, None)
    assert tabs.driver == 1 and tabs.pages() == [pages[1], pages[2]]
    # The driver leaving hands over to the tab connected longest, which is told.
    assert tabs.disconnect(1) == (True, pages[2])
    assert tabs.driver == 2 and pages[2].drives is True and tabs.watchers == 0
    # The last tab leaving: nobody drives, and the next tab to come does.
    assert tabs.disconnect(2) == (True, None)
    assert tabs.driver is None
    assert tabs.connect(4) is True


def test_what_must_happen_before_a_handover_happens_before_the_next_driver_is_named() -> None:
    tabs: Tabs[FakePage] = Tabs()
    seen: list[int | None] = []
    for cid in (1, 2):
        tabs.connect(cid)
        tabs.attach(cid, FakePage())
    tabs.disconnect(2, before_handover=lambda: seen.append(tabs.driver))  # a watcher: no call
    assert seen == []
    tabs.connect(3)
    tabs.disconnect(1, before_handover=lambda: seen.append(tabs.driver))
    assert seen == [1] and tabs.driver == 3  # it ran while the old driver was still named


def test_a_page_built_after_a_handover_or_a_leave_is_told_the_truth() -> None:
    tabs: Tabs[FakePage] = Tabs()
    first, second = FakePage(), FakePage()
    tabs.connect(1)
    assert tabs.connect(2) is False  # a watcher, while its page is being built...
    tabs.disconnect(1)  # ...the driver leaves (its page was never attached)
    assert tabs.attach(2, second) and second.drives is True
    tabs.connect(3)
    tabs.disconnect(3)  # gone before its page was attached
    assert not tabs.attach(3, first) and tabs.page(3) is None and first.drives is None


def test_tabs_hold_under_concurrent_connects_and_leaves() -> None:
    tabs: Tabs[FakePage] = Tabs()

    def churn(base: int) -> None:
        for i in range(200):
            cid = base + i
            tabs.connect(cid)
            tabs.attach(cid, FakePage())
            tabs.disconnect(cid)

    threads = [threading.Thread(target=churn, args=(k * 1000,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert tabs.driver is None and tabs.pages() == [] and tabs.watchers == 0
