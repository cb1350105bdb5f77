"""The command registers the emulator answers, each as xarm-python-sdk 1.18.4 encodes it
(``xarm/core/wrapper/uxbus_cmd.py``) and UFACTORY's private Modbus-TCP protocol documents.

Implemented (register: SDK call):

====  =====================  ==============================================================
1     GET_VERSION            ``get_version`` and ``connect``: "AXIS,TYPE,SN,BOX,vX.Y.Z"
2     GET_ROBOT_SN           ``get_robot_sn``: arm and control box serial numbers
11    MOTION_EN              ``motion_enable`` (joint 1 to 6, or 8 for all)
12    SET_STATE              ``set_state`` (0 go, 3 pause, 4 stop), ``emergency_stop``
13    GET_STATE              ``get_state``
14    GET_CMDNUM             ``get_cmdnum`` (queued position-mode moves)
15    GET_ERROR              ``get_err_warn_code``
16    CLEAN_ERR              ``clean_error``
17    CLEAN_WAR              ``clean_warn``
19    SET_MODE               ``set_mode`` (0 position, 1 servo)
23    MOVE_JOINT             ``set_servo_angle`` (position mode; speed and acceleration)
25    MOVE_HOME              ``move_gohome``, ``reset``
29    MOVE_SERVOJ            ``set_servo_angle_j`` (servo mode)
37    SET_COLLIS_SENS        ``set_collision_sensitivity`` (0 turns collision detection off)
38    SET_TEACH_SENS         ``set_teach_sensitivity``
41    GET_TCP_POSE           ``get_position``
42    GET_JOINT_POS          ``get_servo_angle``, ``get_joint_states`` (angles, speeds,
                             efforts)
44    GET_FK                 ``get_forward_kinematics``
55    GET_JOINT_TAU          ``get_joints_torque``
253   FEEDBACK_CHECK         ``wait_all_task_finish`` (acknowledged; the emulator sends no
                             feedback frames, so the SDK waits by polling the state)
====  =====================  ==============================================================

Every other register gets the controller's failure reply (the state byte with the
invalid-result bit, 0x08, which the SDK returns as code 10, and zeroed data) and a log line
naming it; a
standard Modbus-TCP request (protocol 0: the control box's GPIO and the tool's RS-485) gets
Modbus's own "illegal function" exception. Motion commands with ``only_check_type`` (a
trailing byte asking the controller to only check a move) are not implemented either.
"""

from __future__ import annotations

import contextlib
import logging
import struct
import sys
from collections.abc import Callable

from legible_il.emulator.controller import Controller
from legible_il.emulator.protocol import Flag, floats, pack_floats

with contextlib.redirect_stdout(sys.stderr):
    from xarm.core.config.x_config import XCONF

__all__ = ["IMPLEMENTED", "Identity", "describe", "handle", "register_name"]

log = logging.getLogger("legible_il.emulator")

R = XCONF.UxbusReg
_NAMES = {v: k for k, v in vars(R).items() if not k.startswith("_") and isinstance(v, int)}


def register_name(register: int) -> str:
    """The SDK's name of a register (``XCONF.UxbusReg``), or "unknown"."""
    return _NAMES.get(register, "unknown")


_ONE_BYTE = (R.SET_STATE, R.SET_MODE, R.SET_COLLIS_SENS, R.SET_TEACH_SENS)


def describe(register: int, payload: bytes) -> str:
    """A command as the emulator's command log keeps it, e.g. ``SET_STATE(4)``."""
    name = register_name(register)
    if register in _ONE_BYTE and payload:
        return f"{name}({payload[0]})"
    if register == R.MOTION_EN and len(payload) >= 2:
        return f"{name}({payload[0]},{payload[1]})"
    return name


class Identity:
    """What the arm says it is: version string and serial numbers."""

    def __init__(self, sn: str, arm_type: int, firmware: str) -> None:
        self.sn = sn
        self.arm_type = arm_type
        self.firmware = firmware
        self.box_sn = "AC130012345678"

    @property
    def version(self) -> str:
        # UFACTORY's example: "6,6,XI1202,AC1302,v1.12.10": axes, type, arm and box models.
        return f"6,{self.arm_type},{self.sn[:6]},{self.box_sn[:6]},v{self.firmware}"


FAILURE_DATA = bytes(512)
"""Zeroed data sent with a failure reply: the SDK's getters index their reply before they look
at its code, so a reply without data would raise IndexError inside the SDK."""

Reply = tuple[Flag, bytes]
Handler = Callable[[Controller, Identity, bytes], Reply]


def _text(value: str, size: int = 40) -> bytes:
    return value.encode("ascii")[:size].ljust(size, b"\0")


def _version(c: Controller, ident: Identity, p: bytes) -> Reply:
    return Flag.NONE, _text(ident.version)


def _sn(c: Controller, ident: Identity, p: bytes) -> Reply:
    return Flag.NONE, (ident.sn.encode() + b"\0" + ident.box_sn.encode() + b"\n").ljust(40, b"\0")


def _motion_enable(c: Controller, ident: Identity, p: bytes) -> Reply:
    if len(p) < 2:
        return Flag.INVALID, b""
    return c.motion_enable(p[0], bool(p[1])), b""


def _set_state(c: Controller, ident: Identity, p: bytes) -> Reply:
    return (c.set_state(p[0]) if p else Flag.INVALID), b""


def _get_state(c: Controller, ident: Identity, p: bytes) -> Reply:
    return Flag.NONE, bytes([c.snapshot.state])


def _cmdnum(c: Controller, ident: Identity, p: bytes) -> Reply:
    return Flag.NONE, struct.pack(">H", c.snapshot.cmdnum)


def _error(c: Controller, ident: Identity, p: bytes) -> Reply:
    s = c.snapshot
    return Flag.NONE, bytes([s.error & 0xFF, s.warn & 0xFF])


def _clean_error(c: Controller, ident: Identity, p: bytes) -> Reply:
    c.clean_error()
    return Flag.NONE, b""


def _clean_warn(c: Controller, ident: Identity, p: bytes) -> Reply:
    c.clean_warn()
    return Flag.NONE, b""


def _set_mode(c: Controller, ident: Identity, p: bytes) -> Reply:
    return (c.set_mode(p[0]) if p else Flag.INVALID), b""


def _move_joint(c: Controller, ident: Identity, p: bytes) -> Reply:
    values = floats(p, 10)
    if values is None or len(p) != 40:
        return Flag.INVALID, b""
    flags, count = c.move_joint(values[:7], values[7], values[8])
    return flags, struct.pack(">H", count)


def _move_home(c: Controller, ident: Identity, p: bytes) -> Reply:
    values = floats(p, 3)
    if values is None or len(p) != 12:
        return Flag.INVALID, b""
    flags, count = c.move_joint([0.0] * 7, values[0], values[1])
    return flags, struct.pack(">H", count)


def _servo_j(c: Controller, ident: Identity, p: bytes) -> Reply:
    values = floats(p, 10)
    if values is None:
        return Flag.INVALID, b""
    return c.servo_j(values[:7]), b""


def _collision_sens(c: Controller, ident: Identity, p: bytes) -> Reply:
    return (c.set_collision_sensitivity(p[0]) if p else Flag.INVALID), b""


def _teach_sens(c: Controller, ident: Identity, p: bytes) -> Reply:
    return (c.set_teach_sensitivity(p[0]) if p else Flag.INVALID), b""


def _tcp_pose(c: Controller, ident: Identity, p: bytes) -> Reply:
    return Flag.NONE, pack_floats(c.snapshot.tcp)


def _joint_pos(c: Controller, ident: Identity, p: bytes) -> Reply:
    s = c.snapshot
    rows = [s.q, s.dq, s.torque]
    num = (p[0] & 0x0F) if p else 1  # without a parameter: the angles only (old firmware)
    if not 1 <= num <= 3:
        return Flag.INVALID, b""
    return Flag.NONE, b"".join(pack_floats([*row, 0.0]) for row in rows[:num])


def _fk(c: Controller, ident: Identity, p: bytes) -> Reply:
    values = floats(p, 7)
    if values is None:
        return Flag.INVALID, b""
    return Flag.NONE, pack_floats(c.forward_kinematics(values))


def _joint_tau(c: Controller, ident: Identity, p: bytes) -> Reply:
    return Flag.NONE, pack_floats([*c.snapshot.torque, 0.0])


def _feedback_check(c: Controller, ident: Identity, p: bytes) -> Reply:
    return Flag.NONE, b""


IMPLEMENTED: dict[int, Handler] = {
    R.GET_VERSION: _version,
    R.GET_ROBOT_SN: _sn,
    R.MOTION_EN: _motion_enable,
    R.SET_STATE: _set_state,
    R.GET_STATE: _get_state,
    R.GET_CMDNUM: _cmdnum,
    R.GET_ERROR: _error,
    R.CLEAN_ERR: _clean_error,
    R.CLEAN_WAR: _clean_warn,
    R.SET_MODE: _set_mode,
    R.MOVE_JOINT: _move_joint,
    R.MOVE_HOME: _move_home,
    R.MOVE_SERVOJ: _servo_j,
    R.SET_COLLIS_SENS: _collision_sens,
    R.SET_TEACH_SENS: _teach_sens,
    R.GET_TCP_POSE: _tcp_pose,
    R.GET_JOINT_POS: _joint_pos,
    R.GET_FK: _fk,
    R.GET_JOINT_TAU: _joint_tau,
    R.FEEDBACK_CHECK: _feedback_check,
}


def handle(c: Controller, ident: Identity, register: int, payload: bytes, peer: str) -> Reply:
    """The state byte and data of the reply to ``register`` with ``payload``."""
    handler = IMPLEMENTED.get(register)
    if handler is None:
        log.warning(
            "register %d (%s) from %s is not implemented by the emulator: replied with the "
            "invalid-result flag (the SDK returns code 10)",
            register,
            register_name(register),
            peer,
        )
        return c.flags() | Flag.INVALID, FAILURE_DATA
    flags, data = handler(c, ident, payload)
    return c.flags() | flags, data
