"""Real-time priority for control loops, where the OS allows it.

A 30 Hz control tick needs a few milliseconds of CPU, but on a busy machine (a browser
rendering WebGL in software, a video encoder) the scheduler can leave it waiting tens of
milliseconds. Like ``ros2_control``, legible-il asks for ``SCHED_FIFO`` for its control
threads and carries on at normal priority, saying why, when it is refused (a user needs
root, ``CAP_SYS_NICE`` or an ``rtprio`` limit in ``/etc/security/limits.conf``). Other
threads of the process are left at normal priority, not lowered: one holding the interpreter
lock would then keep a control thread waiting behind every other process. Linux only;
elsewhere it is a no-op that says so.
"""

from __future__ import annotations

import os
import sys

__all__ = ["CONTROL_PRIORITY", "promote_current_thread"]

CONTROL_PRIORITY = 10
"""``SCHED_FIFO`` priority of control threads: above every normal thread, below the
kernel's own real-time threads (50 and up) and the usual audio and IRQ ones."""


def promote_current_thread(priority: int = CONTROL_PRIORITY) -> str | None:
    """Run the calling thread under ``SCHED_FIFO`` at ``priority``.

    Returns None on success, else one line saying why not (nothing is changed then). The
    thread must sleep every cycle: a real-time thread that spins starves its core (Linux
    keeps 5% for everything else).
    """
    if not sys.platform.startswith("linux"):
        return f"real-time priority is Linux only (this is {sys.platform})"
    try:
        # pid 0 is the calling thread (Linux schedules threads, not processes). Reset on
        # fork: threads it starts later (a queue's feeder) and children run at normal priority.
        policy = os.SCHED_FIFO | os.SCHED_RESET_ON_FORK
        os.sched_setscheduler(0, policy, os.sched_param(priority))
    except PermissionError:
        return (
            "real-time priority refused (needs root, CAP_SYS_NICE or an rtprio limit of "
            f"{priority} in /etc/security/limits.conf): control runs at normal priority"
        )
    except OSError as err:
        return f"real-time priority unavailable ({err}): control runs at normal priority"
    return None
