"""UiLoop: page writes from any thread run on the event loop's own thread, in order; a closed
loop drops posts and refuses waits; Posted copies what it writes."""

from __future__ import annotations

import asyncio
import threading
from collections.abc import Iterator

import numpy as np
import pytest

from legible_il.teleop.ui import Posted, UiClosed, UiLoop


@pytest.fixture
def loop() -> Iterator[asyncio.AbstractEventLoop]:
    loop = asyncio.new_event_loop()
    thread = threading.Thread(target=loop.run_forever, daemon=True)
    thread.start()
    yield loop
    loop.call_soon_threadsafe(loop.stop)
    thread.join(5)
    loop.close()


def loop_thread(ui: UiLoop) -> threading.Thread:
    return ui.run(threading.current_thread)


def test_writes_from_many_threads_run_on_the_loop_in_order(loop):
    ui = UiLoop(loop)
    home = loop_thread(ui)
    assert home is not threading.current_thread()
    seen: list[tuple[int, int, threading.Thread]] = []

    def writer(k: int) -> None:
        for n in range(200):
            ui.post(lambda n=n: seen.append((k, n, threading.current_thread())))

    threads = [threading.Thread(target=writer, args=(k,)) for k in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    ui.run(lambda: None)  # every earlier post has run
    assert len(seen) == 8 * 200
    assert {t for _, _, t in seen} == {home}
    for k in range(8):  # each thread's writes in the order it made them
        assert [n for kk, n, _ in seen if kk == k] == list(range(200))


def test_run_returns_and_raises_what_the_write_does(loop):
    ui = UiLoop(loop)
    assert ui.run(lambda: 41 + 1) == 42
    with pytest.raises(ZeroDivisionError):
        ui.run(lambda: 1 / 0)
    # Called from the loop itself, a run or a post happens at once (no deadlock).
    assert ui.run(lambda: ui.run(lambda: "inner")) == "inner"


def test_a_failing_post_is_told_and_the_loop_goes_on(loop):
    told: list[BaseException] = []
    ui = UiLoop(loop, on_error=told.append)
    ui.post(lambda: 1 / 0)
    assert ui.run(lambda: "still here") == "still here"
    assert ui.failed_posts == 1 and isinstance(told[0], ZeroDivisionError)


def test_a_stalled_loop_times_a_run_out_and_drops_it(loop):
    ui = UiLoop(loop)
    release = threading.Event()
    ui.post(lambda: release.wait(5))  # the loop is busy
    ran = []
    with pytest.raises(TimeoutError):
        ui.run(lambda: ran.append(1), timeout=0.1)
    release.set()
    ui.run(lambda: None)
    assert ran == []  # given up on: it never ran late


def test_after_the_server_stops_posts_are_dropped_and_runs_refused():
    loop = asyncio.new_event_loop()
    loop.close()
    ui = UiLoop(loop)
    ui.post(lambda: pytest.fail("ran on a closed loop"))
    with pytest.raises(UiClosed):
        ui.run(lambda: None)


class Handle:
    position = (0.0, 0.0, 0.0)


def test_posted_handles_write_a_copy_on_the_loop(loop):
    ui = UiLoop(loop)
    handle = Handle()
    proxy = Posted(handle, ui)
    where = np.array([0.1, 0.2, 0.3])
    proxy.position = where
    where[:] = 9.0  # the caller reuses its array at once
    ui.run(lambda: None)
    np.testing.assert_allclose(handle.position, [0.1, 0.2, 0.3])
    assert proxy.position is handle.position  # reads are the handle's own
