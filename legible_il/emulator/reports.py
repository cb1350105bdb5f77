"""The report frames the controller pushes on ports 30001 (normal), 30002 (rich) and 30003
(real-time), in the layouts xarm-python-sdk 1.18.4 parses (``xarm/x3/base.py``,
``_handle_report_data``; ``xarm/x3/report.py``) and UFACTORY documents ("Data Description of
TCP port"): a u32 byte count (big-endian) then the fields; integers big-endian, fp32
little-endian.

Fields filled from the emulated arm: state and mode, command count, joint angles, the TCP
pose (flange, mm and rad), joint torques (the servos' efforts), motor brake and enable bits,
error and warning codes, collision and teach sensitivities, gravity direction, robot type and
axes, the version string, the controller's speed and acceleration limits, joint speeds (the
rich report's "target joint speed", which the SDK exposes as ``realtime_joint_speeds``) and a
counter. The rest is what an arm without accessories reports: zeros (no force sensor, tool
I/O, payload or offsets), temperatures 30 C, voltages 48 V, the safety features off.
"""

from __future__ import annotations

import math
import struct

from legible_il.emulator.controller import Snapshot

__all__ = ["NORMAL_PORT", "REALTIME_PORT", "RICH_PORT", "SIZES", "build_report"]

NORMAL_PORT, RICH_PORT, REALTIME_PORT = 30001, 30002, 30003
SIZES = {NORMAL_PORT: 145, RICH_PORT: 587, REALTIME_PORT: 87}
"""Frame length per port (30003 without a force-torque sensor)."""


def _f(*values: float) -> bytes:
    return struct.pack(f"<{len(values)}f", *values)


def _seven(values: tuple[float, ...]) -> bytes:
    return _f(*values, *([0.0] * (7 - len(values))))


def _common(s: Snapshot, size: int) -> bytes:
    """Bytes 0 to 86: shared by every port."""
    return (
        struct.pack(">IBH", size, (s.state & 0x0F) | ((s.mode & 0x0F) << 4), s.cmdnum & 0xFFFF)
        + _seven(s.q)
        + _f(*s.tcp)
        + _seven(s.torque)
    )


def _normal(s: Snapshot, size: int) -> bytes:
    """Bytes 0 to 144."""
    brakes = s.enabled  # a motor's brake is released while it is enabled
    return (
        _common(s, size)
        + bytes([brakes & 0xFF, s.enabled & 0xFF, s.error & 0xFF, s.warn & 0xFF])
        + _f(*([0.0] * 6))  # TCP offset
        + _f(*([0.0] * 4))  # payload: mass and centre of mass
        + bytes([s.collision_sens & 0xFF, s.teach_sens & 0xFF])
        + _f(0.0, 0.0, -1.0)  # gravity direction: mounted on a table
    )


def _rich(s: Snapshot, version: str, arm_type: int) -> bytes:
    size = SIZES[RICH_PORT]
    out = bytearray(_normal(s, size))
    out += bytes([arm_type & 0xFF, 6, 0xAA, 0x55, 0, 0])  # type, axes, master/slave ids
    out += version.encode("ascii")[:30].ljust(30, b"\0")
    out += _f(10000.0, 1.0, 50000.0, 0.1, 1000.0)  # TCP jerk, acc min/max, speed min/max
    out += _f(20.0, 0.01, 20.0, 0.0001, math.pi)  # joint jerk, acc min/max, speed min/max
    out += _f(2.3, 2.7)  # orientation jerk and acceleration
    out += bytes(14 + 2)  # servo and tool-I/O status and error codes
    out += struct.pack(">7b", *([30] * 7))  # temperatures, C
    out += _f(0.0)  # target TCP speed
    out += _seven(s.dq)  # joint speeds, rad/s
    out += struct.pack(">I", s.cycles & 0xFFFFFFFF)  # counter
    out += _f(*([0.0] * 6))  # world (user) offset
    out += bytes([0, 0])  # controller and tool outputs reset on stop
    out += bytes([0, 1, 0])  # not a simulation robot, self-collision detection on, no tool model
    out += _f(*([0.0] * 6))  # tool model parameters
    out += struct.pack(">7H", *([4800] * 7))  # joint voltages x100
    out += _f(*([0.0] * 7))  # joint currents
    out += bytes(2) + bytes(16) + bytes(32)  # control box GPIO: status, I/O states, configs
    out += _f(*([0.0] * 12))  # force-torque sensor: filtered, raw
    out += bytes([0])  # identification progress
    out += _f(*s.tcp_aa)  # orientation as an axis-angle vector
    out += bytes([0, 0])  # config bits, reduced mode off
    out += struct.pack(">6h", 9999, -9999, 9999, -9999, 9999, -9999)  # safety boundary, mm
    out += _f(1000.0, math.pi)  # reduced TCP and joint speed
    out += _f(*[v for _ in range(7) for v in (-2 * math.pi, 2 * math.pi)])  # reduced ranges
    out += bytes([0, 0])  # fence off, collision rebound off
    out += struct.pack(">I", 0) + bytes([0, 0, 0]) + struct.pack(">3h", 0, 0, 0)
    assert len(out) == size, len(out)
    return bytes(out)


def build_report(port: int, s: Snapshot, version: str, arm_type: int) -> bytes:
    """The frame the controller pushes on ``port`` now."""
    if port == NORMAL_PORT:
        return _normal(s, SIZES[NORMAL_PORT])
    if port == RICH_PORT:
        return _rich(s, version, arm_type)
    if port == REALTIME_PORT:
        return _common(s, SIZES[REALTIME_PORT])
    raise ValueError(f"no report is pushed on port {port}")
