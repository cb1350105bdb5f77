"""UFACTORY's own SDK (``UxbusCmdTcp``) over an in-memory port: what it writes is what the
emulator reads, and what the emulator answers is what the SDK decodes."""

from __future__ import annotations

import queue
from collections.abc import Callable

from xarm.core.wrapper.uxbus_cmd_tcp import UxbusCmdTcp

from legible_il.emulator.protocol import PRIVATE, Request, RequestReader


class MemoryPort:
    """The SDK's port interface (``flush``, ``write``, ``read``), answering each request
    with ``answer(request)`` in the emulator's framing."""

    def __init__(self, answer: Callable[[Request], bytes]) -> None:
        self.answer = answer
        self.reader = RequestReader()
        self.requests: list[Request] = []
        self.replies: queue.Queue[bytes] = queue.Queue()

    def flush(self) -> int:
        return 0

    def write(self, data: bytes) -> int:
        for request in self.reader.feed(data):
            self.requests.append(request)
            self.replies.put(self.answer(request))
        return 0

    def read(self, timeout: float | None = None) -> bytes | int:
        try:
            return self.replies.get(timeout=timeout)
        except queue.Empty:
            return -1


def sdk(answer: Callable[[Request], bytes]) -> tuple[UxbusCmdTcp, MemoryPort]:
    port = MemoryPort(answer)
    cmd = UxbusCmdTcp(port)
    cmd.set_protocol_identifier(PRIVATE)
    return cmd, port
