"""What the recorder's fork server loads before it forks recorder processes.

:class:`~legible_il.datasets.process_recorder.ProcessRecorder` starts its child from a
``multiprocessing`` fork server that names this module as its preload: LeRobot, torch and
MuJoCo are then imported once per calling process, not once per recording session (7 s each
here; 0.3 s a later start, benchmarks/bench_recorder_start.py). The server is a fresh
interpreter that only imports (no threads of the caller, no EGL context), so a child forked
from it starts as clean as a spawned one.

Imported anywhere else, this module only imports.
"""

from __future__ import annotations

import multiprocessing.forkserver
import signal
import sys

import lerobot.datasets.lerobot_dataset  # noqa: F401  (what the child's Recorder opens)

import legible_il.datasets.process_recorder  # the child's own code
import legible_il.task.simulation  # noqa: F401  (the observer video's renderer)

__all__: list[str] = []


def _in_fork_server() -> bool:
    """Whether this import is the fork server's preload (its ``main`` is on the stack)."""
    code = multiprocessing.forkserver.main.__code__
    frame = sys._getframe()
    while frame is not None:
        if frame.f_code is code:
            return True
        frame = frame.f_back
    return False


if _in_fork_server():
    # A service manager stops a command with SIGTERM to its whole process group. The caller
    # then closes its recorders itself (their processes ignore it), and it hears of their end
    # through this server: the server must outlive that. It exits with its caller.
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
