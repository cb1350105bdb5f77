"""What legible-il does to UFACTORY's SDK and reads from it, beside the SDK's public API:
its output sent to stderr, its socket readers promoted to real-time priority, and whether a
report the controller sent still waits unread in this process."""

from __future__ import annotations

import logging
import sys
import threading
from typing import Any


class _Stderr:
    """sys.stderr as it is at each write (test runners and redirections swap it)."""

    def write(self, text: str) -> int:
        return sys.stderr.write(text)

    def flush(self) -> None:
        sys.stderr.flush()


def _stderr_print(*args: Any, **kwargs: Any) -> None:
    kwargs.setdefault("file", sys.stderr)
    print(*args, **kwargs)


def sdk_output_to_stderr() -> None:
    """The SDK logs and prints its status lines ("ROBOT_IP: ...", "change protocol identifier",
    "xArm is ready to move") to stdout, some from its report thread, where legible-il's
    commands print their JSON results: send them to stderr."""
    import importlib

    from xarm.core.utils import log as sdk_log

    for logger in (sdk_log.logger, sdk_log.origin_logger):
        for handler in logger.handlers:
            if isinstance(handler, logging.StreamHandler) and not isinstance(
                handler.stream, _Stderr
            ):
                handler.setStream(_Stderr())  # type: ignore[arg-type]
    for name in ("xarm.x3.base", "xarm.x3.xarm", "xarm.core.wrapper.uxbus_cmd_tcp"):
        module: Any = importlib.import_module(name)
        module.print = _stderr_print  # shadows the builtin print there


def promote_sdk_readers(priority: int) -> str | None:
    """Run the SDK's socket readers at real-time ``priority``: every servo command waits for
    its reply on the command socket's reader, so a reader left at normal priority would make
    a real-time stream wait behind every other process. None, or why not."""
    import os

    from xarm.core.comm import SocketPort

    for thread in threading.enumerate():
        if isinstance(thread, SocketPort) and thread.native_id is not None:
            try:
                policy = os.SCHED_FIFO | os.SCHED_RESET_ON_FORK
                os.sched_setscheduler(thread.native_id, policy, os.sched_param(priority))
            except (OSError, AttributeError) as err:
                return f"the SDK's socket readers run at normal priority ({err})"
    return None


def reports_waiting(api: Any) -> bool:
    """True when a report the controller sent still waits in this process, in the report
    socket or the SDK's queue, and the SDK's reader and report threads are alive: the
    controller is reporting and this process is behind. Under load the SDK's reader, though
    real-time, waits for the interpreter lock that normal-priority threads hold (reports were
    measured sitting unread in the socket for up to a second); that is not a silent controller.
    """
    import array
    import fcntl
    import termios

    arm = getattr(api, "_arm", None)  # XArmAPI wraps the SDK's XArm
    port = getattr(arm, "_stream_report", None)
    handler = getattr(arm, "_report_thread", None)
    if port is None or handler is None or not (port.is_alive() and handler.is_alive()):
        return False
    try:
        if port.rx_que.qsize() > 0:
            return True
        waiting = array.array("i", [0])
        fcntl.ioctl(port.com.fileno(), termios.FIONREAD, waiting)
    except (AttributeError, OSError, ValueError):
        return False
    return waiting[0] > 0


def sdk_api(ip: str) -> Any:
    import contextlib

    with contextlib.redirect_stdout(sys.stderr):  # it prints its version on import
        from xarm.wrapper import XArmAPI
    sdk_output_to_stderr()
    # is_radian: every angle in and out is in radians, like the rest of legible-il.
    return XArmAPI(ip, is_radian=True, do_not_open=True)
