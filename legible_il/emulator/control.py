"""A client of the emulator's control channel, for tests and for users who fault-test their own
xArm code: ``EmulatorControl("127.0.0.1").call("error", code=31)``."""

from __future__ import annotations

import json
import socket
import time
from typing import Any

from legible_il.emulator.config import CONTROL_PORT

__all__ = ["EmulatorControl"]


class EmulatorControl:
    """Talks to the control channel of the emulator at ``host``; one connection a call."""

    def __init__(self, host: str, port: int = CONTROL_PORT, timeout: float = 10.0) -> None:
        self.host = host
        self.port = port
        self.timeout = timeout

    def call(self, op: str, **params: Any) -> dict[str, Any]:
        """Run ``op`` with ``params``; its answer, or RuntimeError with the emulator's reason."""
        with socket.create_connection((self.host, self.port), timeout=self.timeout) as sock:
            sock.sendall(json.dumps({"op": op, **params}).encode() + b"\n")
            with sock.makefile("rb") as stream:
                line = stream.readline()
        if not line:
            raise RuntimeError(f"the emulator at {self.host}:{self.port} closed the channel")
        answer = json.loads(line)
        if not answer.pop("ok", False):
            raise RuntimeError(f"emulator {op}: {answer.get('error')}")
        return answer

    def status(self) -> dict[str, Any]:
        return self.call("status")

    def wait_ready(self, timeout: float = 60.0) -> None:
        """Wait until the emulator answers (it binds and builds the arm first)."""
        deadline = time.monotonic() + timeout
        while True:
            try:
                self.status()
                return
            except OSError:
                if time.monotonic() > deadline:
                    raise TimeoutError(
                        f"no xArm emulator answered at {self.host}:{self.port} in {timeout} s"
                    ) from None
                time.sleep(0.05)
