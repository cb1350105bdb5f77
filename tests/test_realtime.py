"""Control threads ask for real-time priority and say why when refused. Checked on the
calling thread's real scheduler state (Linux)."""

import os
import subprocess
import sys
import threading

import pytest

from legible_il.realtime import CONTROL_PRIORITY, promote_current_thread

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="Linux scheduling")


def in_thread(fn):
    out = {}
    t = threading.Thread(target=lambda: out.update(fn()))
    t.start()
    t.join()
    return out


def test_a_promoted_thread_runs_fifo_and_its_children_do_not():
    def body():
        note = promote_current_thread()
        mine = os.sched_getscheduler(0)
        child = in_thread(lambda: {"policy": os.sched_getscheduler(0)})
        return {"note": note, "mine": mine, "prio": os.sched_getparam(0).sched_priority, **child}

    got = in_thread(body)
    assert os.sched_getscheduler(0) == os.SCHED_OTHER  # the caller's thread is untouched
    if got["note"] is None:
        assert got["mine"] & ~os.SCHED_RESET_ON_FORK == os.SCHED_FIFO
        assert got["prio"] == CONTROL_PRIORITY
        assert got["policy"] == os.SCHED_OTHER  # reset on fork: a thread it starts is normal
    else:  # not allowed here: nothing changed, and the note says what would allow it
        assert "CAP_SYS_NICE" in got["note"] and got["mine"] == os.SCHED_OTHER


def test_refused_without_privilege_is_a_note_not_an_error():
    # A user without an rtprio limit: as root, become nobody first (after the imports).
    code = (
        "import os, resource; from legible_il.realtime import promote_current_thread as p\n"
        "resource.setrlimit(resource.RLIMIT_RTPRIO, (0, 0))\n"
        "if os.geteuid() == 0: os.setuid(65534)\n"
        "print(p()); assert os.sched_getscheduler(0) == os.SCHED_OTHER"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "real-time priority refused" in run.stdout and "rtprio" in run.stdout
