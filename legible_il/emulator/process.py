"""``legible-il emulate-xarm`` in a process of its own on a free loopback address, with its
control channel: what the tests and the benchmark drive, and a user's own test suite can too
(the SDK on the other side is UFACTORY's own ``XArmAPI``)."""

from __future__ import annotations

import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

from legible_il.emulator.control import EmulatorControl

__all__ = ["EmulatedArm"]


class EmulatedArm:
    """A running emulator process; :meth:`start` picks an address and waits until it answers."""

    def __init__(self, log_path: Path) -> None:
        self.log_path = log_path
        self.ip = ""
        self.control = EmulatorControl("")
        self._proc: subprocess.Popen[bytes] | None = None
        self.returncode: int | None = None
        self.output = b""
        """What the emulator printed on stdout (its JSON summary), once stopped."""

    def start(self, *args: str, tries: int = 5) -> EmulatedArm:
        for _ in range(tries):
            ip = f"127.{random.randint(1, 254)}.{random.randint(1, 254)}.{random.randint(2, 254)}"
            with self.log_path.open("ab") as log:
                proc = subprocess.Popen(
                    [sys.executable, "-m", "legible_il.cli", "emulate-xarm", "--host", ip, *args],
                    stdout=subprocess.PIPE, stderr=log, stdin=subprocess.DEVNULL,
                    env={**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")},
                )  # fmt: skip
            control = EmulatorControl(ip)
            deadline = time.monotonic() + 120
            while proc.poll() is None and time.monotonic() < deadline:
                try:
                    control.status()
                except OSError:
                    time.sleep(0.05)
                    continue
                self.ip, self.control, self._proc = ip, control, proc
                return self
            proc.kill()
            proc.communicate()
            text = self.log_text()
            if "need root or CAP_NET_BIND_SERVICE" in text:
                raise PermissionError(text.strip().splitlines()[-1])
            if "in use" not in text:
                raise RuntimeError(f"the emulator did not start at {ip}:\n{text}")
        raise RuntimeError(f"no free loopback address for the emulator after {tries} tries")

    def call(self, op: str, **params: Any) -> dict[str, Any]:
        return self.control.call(op, **params)

    def status(self) -> dict[str, Any]:
        return self.control.call("status")

    def reset(self, **params: Any) -> None:
        self.control.call("reset", **params)

    def servo_targets(self) -> list[tuple[float, list[float]]]:
        log = self.control.call("servo_log")
        return list(zip(log["times"], log["targets"], strict=True))

    def commands(self) -> list[str]:
        return self.control.call("command_log")["commands"]

    def log_text(self) -> str:
        return self.log_path.read_text(errors="replace") if self.log_path.exists() else ""

    def stop(self) -> None:
        """SIGTERM, as a service manager stops it (a background job ignores SIGINT)."""
        if self._proc is None:
            return
        self._proc.send_signal(signal.SIGTERM)
        try:
            self.output, _ = self._proc.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            self._proc.kill()
            self.output, _ = self._proc.communicate()
        self.returncode = self._proc.returncode
        self._proc = None
