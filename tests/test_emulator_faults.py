"""The faults the emulator can be told to cause (legible_il.emulator.faults): what each setting
accepts, and when a close-at-a-command rule fires. The server's use of them (a stalled socket,
late reports, a dropped connection) is in test_emulator.py."""

from __future__ import annotations

import threading
import time

import pytest

from legible_il.emulator.faults import Faults

SET_STATE, MOVE_SERVOJ = 12, 29


def test_nothing_is_in_force_at_first() -> None:
    faults = Faults()
    assert faults.stall_left() == 0.0
    assert faults.report_delay == 0.0 and not faults.reports_dropped
    assert faults.closes_at(SET_STATE) is None
    assert faults.status() == {
        "stall_left": 0.0,
        "report_delay": 0.0,
        "reports_dropped": False,
        "close": None,
    }


def test_a_stall_counts_down_and_ends() -> None:
    faults = Faults()
    faults.stall(0.2)
    left = faults.stall_left()
    assert 0.1 < left <= 0.2
    time.sleep(0.21)
    assert faults.stall_left() == 0.0  # over: never negative
    faults.stall(600)  # the longest allowed
    assert faults.stall_left() > 599
    faults.stall(0)  # a new stall replaces the old one
    assert faults.stall_left() == 0.0


@pytest.mark.parametrize("seconds", [-0.1, 600.5, float("nan")])
def test_a_stall_out_of_range_is_refused(seconds: float) -> None:
    faults = Faults()
    with pytest.raises(ValueError, match="give 0 to 600"):
        faults.stall(seconds)
    assert faults.stall_left() == 0.0


def test_reports_are_dropped_and_delayed_independently() -> None:
    faults = Faults()
    faults.set_reports(drop=True)
    assert faults.reports_dropped and faults.report_delay == 0.0
    faults.set_reports(delay=1.5)
    assert faults.reports_dropped and faults.report_delay == 1.5  # drop left as it was
    faults.set_reports(drop=False)
    assert not faults.reports_dropped and faults.report_delay == 1.5
    faults.set_reports()  # neither given: nothing changes
    assert faults.status()["report_delay"] == 1.5


@pytest.mark.parametrize("delay", [-1.0, 60.01, float("nan")])
def test_a_report_delay_out_of_range_is_refused_and_leaves_the_last(delay: float) -> None:
    faults = Faults()
    faults.set_reports(delay=2.0)
    with pytest.raises(ValueError, match="give 0 to 60 s"):
        faults.set_reports(delay=delay)
    assert faults.report_delay == 2.0


def test_a_refused_report_setting_changes_nothing() -> None:
    faults = Faults()
    with pytest.raises(ValueError, match="give 0 to 60 s"):
        faults.set_reports(drop=True, delay=100.0)
    assert not faults.reports_dropped


def test_a_close_rule_fires_at_the_nth_matching_command_then_is_gone() -> None:
    faults = Faults()
    faults.close_on(MOVE_SERVOJ, after=3, which="command")
    assert faults.closes_at(MOVE_SERVOJ) is None
    assert faults.closes_at(SET_STATE) is None  # another register: not counted
    assert faults.status()["close"] == {"register": MOVE_SERVOJ, "count": 2, "which": "command"}
    assert faults.closes_at(MOVE_SERVOJ) is None
    assert faults.closes_at(MOVE_SERVOJ) == "command"  # the third servo command
    assert faults.closes_at(MOVE_SERVOJ) is None  # once only
    assert faults.status()["close"] is None


def test_a_close_rule_on_every_register_counts_every_command() -> None:
    faults = Faults()
    faults.close_on(None, after=2, which="all")
    assert faults.closes_at(SET_STATE) is None
    assert faults.closes_at(MOVE_SERVOJ) == "all"


def test_the_status_is_a_copy_not_the_live_rule() -> None:
    faults = Faults()
    faults.close_on(None, after=1, which="reports")
    status = faults.status()
    status["close"]["count"] = 99  # type: ignore[index]
    assert faults.closes_at(SET_STATE) == "reports"


@pytest.mark.parametrize(
    ("after", "which", "message"),
    [(0, "all", "count from 1"), (1, "both", "choose all, command or reports")],
)
def test_a_bad_close_rule_is_refused_and_the_last_one_stays(
    after: int, which: str, message: str
) -> None:
    faults = Faults()
    faults.close_on(None, after=1, which="command")
    with pytest.raises(ValueError, match=message):
        faults.close_on(SET_STATE, after=after, which=which)
    assert faults.closes_at(MOVE_SERVOJ) == "command"


def test_clear_ends_every_fault() -> None:
    faults = Faults()
    faults.stall(60)
    faults.set_reports(drop=True, delay=3)
    faults.close_on(None, after=5, which="all")
    faults.clear()
    assert faults.status() == {
        "stall_left": 0.0,
        "report_delay": 0.0,
        "reports_dropped": False,
        "close": None,
    }


def test_a_close_rule_fires_exactly_once_under_concurrent_commands() -> None:
    """The command and report connections count on their own threads: one of 8 threads'
    400 commands is the 250th, and only that one is told to close."""
    faults = Faults()
    faults.close_on(None, after=250, which="all")
    fired: list[str] = []
    start = threading.Barrier(8)

    def commands() -> None:
        start.wait()
        for _ in range(50):
            which = faults.closes_at(MOVE_SERVOJ)
            if which is not None:
                fired.append(which)

    threads = [threading.Thread(target=commands) for _ in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert fired == ["all"]
