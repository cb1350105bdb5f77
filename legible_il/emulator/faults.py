"""Faults the emulator can be told to cause, for tests and for users checking their own code:
stall the command socket, delay or drop the reports, close the connection now or at a chosen
command. (Controller errors, warnings and the emergency stop button live in the controller.)
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass

__all__ = ["CloseRule", "Faults"]


@dataclass
class CloseRule:
    """Close the clients' connections when the ``count``-th matching command arrives."""

    register: int | None
    """Only commands to this register count (None: every command)."""
    count: int
    which: str
    """"all" (command and report sockets), "command" or "reports"."""


class Faults:
    """The faults in force; thread-safe."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self.clear()

    def clear(self) -> None:
        with self._lock:
            self._stall_until = 0.0
            self._report_delay = 0.0
            self._reports_dropped = False
            self._close: CloseRule | None = None

    # -- set (control channel) -------------------------------------------------------------

    def stall(self, seconds: float) -> None:
        """The controller stops reading and answering commands for ``seconds``; what the
        client sent meanwhile is handled afterwards, in order (TCP keeps it)."""
        if not 0 <= seconds <= 600:
            raise ValueError(f"stall seconds {seconds}: give 0 to 600")
        with self._lock:
            self._stall_until = time.monotonic() + seconds

    def set_reports(self, drop: bool | None = None, delay: float | None = None) -> None:
        """``drop``: stop pushing reports (the sockets stay open); ``delay``: push each report
        ``delay`` s after it was taken (the first one is late by that much)."""
        if delay is not None and not 0 <= delay <= 60:  # refused whole: nothing changes
            raise ValueError(f"report delay {delay}: give 0 to 60 s")
        with self._lock:
            if drop is not None:
                self._reports_dropped = bool(drop)
            if delay is not None:
                self._report_delay = float(delay)

    def close_on(self, register: int | None, after: int, which: str) -> None:
        if which not in ("all", "command", "reports"):
            raise ValueError(f"close which={which!r}: choose all, command or reports")
        if after < 1:
            raise ValueError(f"close after={after}: count from 1")
        with self._lock:
            self._close = CloseRule(register, after, which)

    # -- read (server) ---------------------------------------------------------------------

    def stall_left(self) -> float:
        with self._lock:
            return max(0.0, self._stall_until - time.monotonic())

    @property
    def report_delay(self) -> float:
        return self._report_delay

    @property
    def reports_dropped(self) -> bool:
        return self._reports_dropped

    def closes_at(self, register: int) -> str | None:
        """Count a command to ``register``; what to close now, if this one is the moment."""
        with self._lock:
            rule = self._close
            if rule is None or rule.register not in (None, register):
                return None
            rule.count -= 1
            if rule.count > 0:
                return None
            self._close = None
            return rule.which

    def status(self) -> dict[str, object]:
        with self._lock:
            rule = self._close
            return {
                "stall_left": max(0.0, self._stall_until - time.monotonic()),
                "report_delay": self._report_delay,
                "reports_dropped": self._reports_dropped,
                "close": None if rule is None else vars(rule).copy(),
            }
