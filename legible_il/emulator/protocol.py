"""The framing of the xArm command socket (port 502), as xarm-python-sdk 1.18.4 speaks it
(``xarm/core/wrapper/uxbus_cmd_tcp.py``, ``xarm/core/comm/base.py``).

A request is a Modbus-TCP-like frame: transaction id (u16), protocol id (u16; 2 = UFACTORY's
private protocol, 3 = the same with the SDK's heartbeat, 0 = standard Modbus TCP, 1 = the
SDK's keep-alive), length (u16: the bytes that follow), then the register (u8) and its
parameters. The reply repeats the transaction id, protocol id and register, then a *state*
byte whose bits say how the controller stands (:class:`Flag`), then the data. All header
fields are big-endian; fp32 values are little-endian.
"""

from __future__ import annotations

import struct
from collections.abc import Sequence
from dataclasses import dataclass
from enum import IntFlag

from legible_il.errors import LegibleILError

__all__ = [
    "HEARTBEAT",
    "PRIVATE",
    "PRIVATE_WITH_HEARTBEAT",
    "STANDARD_MODBUS",
    "Flag",
    "ProtocolError",
    "Request",
    "RequestReader",
    "floats",
    "pack_floats",
    "reply",
    "standard_exception",
]

STANDARD_MODBUS = 0
HEARTBEAT = 1
PRIVATE = 2
PRIVATE_WITH_HEARTBEAT = 3

_HEADER = struct.Struct(">HHH")
MAX_LENGTH = 4096
"""Longest frame body accepted; the SDK's longest command is well under 1 KiB."""


class Flag(IntFlag):
    """Bits of the reply's state byte (``UxbusCmdTcp.check_private_protocol``)."""

    NONE = 0
    INVALID = 0x08
    """The command failed or is unknown: the SDK returns 10 (``RET_IS_INVALID``)."""
    NOT_READY = 0x10
    """The arm cannot move (stopped, motors off or an error): a motion command returns 9."""
    WARNING = 0x20
    """A warning stands: the SDK returns 2, mapped to 0 by most calls."""
    ERROR = 0x40
    """An error stands: the SDK returns 1 (``HAS_ERROR``)."""


class ProtocolError(LegibleILError, ValueError):
    """A frame no SDK would send (the connection is closed)."""


@dataclass(frozen=True)
class Request:
    transaction: int
    protocol: int
    register: int
    """The register (private protocol) or the unit id (standard Modbus)."""
    payload: bytes


class RequestReader:
    """Cuts a byte stream into requests (one reader per connection)."""

    def __init__(self) -> None:
        self._buffer = b""

    def feed(self, data: bytes) -> list[Request]:
        self._buffer += data
        out = []
        while len(self._buffer) >= _HEADER.size:
            transaction, protocol, length = _HEADER.unpack_from(self._buffer)
            if not 1 <= length <= MAX_LENGTH:
                raise ProtocolError(f"frame length {length} (transaction {transaction})")
            end = _HEADER.size + length
            if len(self._buffer) < end:
                break
            body, self._buffer = self._buffer[_HEADER.size : end], self._buffer[end:]
            out.append(Request(transaction, protocol, body[0], bytes(body[1:])))
        return out


def reply(request: Request, flags: int, data: bytes = b"") -> bytes:
    """The controller's answer to a private-protocol request."""
    body = bytes([request.register, int(flags) & 0xFF]) + data
    return _HEADER.pack(request.transaction, request.protocol, len(body)) + body


def standard_exception(request: Request, exception_code: int = 0x01) -> bytes:
    """A standard Modbus exception reply (function code + 0x80; 1 = illegal function)."""
    function = request.payload[0] if request.payload else 0
    body = bytes([request.register, (function | 0x80) & 0xFF, exception_code])
    return _HEADER.pack(request.transaction, request.protocol, len(body)) + body


def pack_floats(values: Sequence[float]) -> bytes:
    return struct.pack(f"<{len(values)}f", *values)


def floats(payload: bytes, n: int) -> list[float] | None:
    """The first ``n`` little-endian fp32 values of ``payload``, or None if it is too short."""
    if len(payload) < 4 * n:
        return None
    return list(struct.unpack_from(f"<{n}f", payload))
