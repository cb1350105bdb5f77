"""An xArm controller emulator for tests: :class:`legible_il.emulator.process.EmulatedArm`
(``legible-il emulate-xarm`` on a free loopback address, with its control channel), and a
polling helper."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

from legible_il.emulator.process import EmulatedArm

__all__ = ["EmulatedArm", "wait_for"]


def wait_for(predicate: Callable[[], Any], timeout: float = 10.0, step: float = 0.01) -> bool:
    """Poll ``predicate`` until it is true (True) or ``timeout`` s pass (False)."""
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            return False
        time.sleep(step)
    return True
