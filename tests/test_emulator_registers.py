"""The command registers the emulator answers (legible_il.emulator.registers), decoded by
UFACTORY's own SDK (``UxbusCmdTcp`` over an in-memory port): the identity, the getters' data
layouts, the failure reply to a register it does not implement, and malformed parameters
refused. A controller that is not started stands behind them (no simulation runs): the
commands that move or change the arm are tested on the running emulator (test_emulator.py)."""

from __future__ import annotations

import logging
import math
import struct

import pytest
from helpers.sdk_port import sdk as sdk_over
from xarm.core.config.x_config import XCONF
from xarm.core.wrapper.uxbus_cmd_tcp import UxbusCmdTcp

from legible_il.emulator.config import EmulatorConfig
from legible_il.emulator.controller import Controller, Snapshot
from legible_il.emulator.protocol import Flag, Request, reply
from legible_il.emulator.registers import (
    FAILURE_DATA,
    IMPLEMENTED,
    Identity,
    describe,
    handle,
    register_name,
)

R = XCONF.UxbusReg


@pytest.fixture
def controller() -> Controller:
    return Controller(EmulatorConfig(sn="XI130012345678", arm_type=6, firmware="2.5.0"))


@pytest.fixture
def ident() -> Identity:
    return Identity("XI130012345678", 6, "2.5.0")


@pytest.fixture
def sdk(controller: Controller, ident: Identity) -> UxbusCmdTcp:
    """The SDK, each request answered by :func:`handle` as the server does."""

    def answer(request: Request) -> bytes:
        flags, body = handle(controller, ident, request.register, request.payload, "test-peer")
        return reply(request, flags, body)

    return sdk_over(answer)[0]


def _text(data: list[int]) -> str:
    return bytes(data).decode("ascii")


def test_register_names_are_the_sdks() -> None:
    assert register_name(R.SET_STATE) == "SET_STATE"
    assert register_name(R.MOVE_SERVOJ) == "MOVE_SERVOJ"
    assert register_name(R.GET_REDUCED_MODE) == "GET_REDUCED_MODE"
    assert register_name(0) == "unknown"
    assert all(register_name(r) != "unknown" for r in IMPLEMENTED)


def test_the_command_log_shows_the_one_byte_parameters() -> None:
    assert describe(R.SET_STATE, b"\x04") == "SET_STATE(4)"
    assert describe(R.SET_MODE, b"\x01") == "SET_MODE(1)"
    assert describe(R.SET_COLLIS_SENS, b"\x00") == "SET_COLLIS_SENS(0)"
    assert describe(R.MOTION_EN, b"\x08\x01") == "MOTION_EN(8,1)"
    assert describe(R.SET_STATE, b"") == "SET_STATE"  # malformed: the name alone
    assert describe(R.MOTION_EN, b"\x08") == "MOTION_EN"
    assert describe(R.MOVE_SERVOJ, struct.pack("<10f", *range(10))) == "MOVE_SERVOJ"


def test_the_version_reads_axes_type_arm_and_box_models_and_firmware(sdk: UxbusCmdTcp) -> None:
    ident = Identity("XI130012345678", 8, "1.12.10")
    assert ident.version == "6,8,XI1300,AC1300,v1.12.10"  # UFACTORY's "6,6,XI1202,AC1302,v…"
    code, *data = sdk.get_version()
    assert code == 0 and len(data) == 40
    assert _text(data).rstrip("\0") == "6,6,XI1300,AC1300,v2.5.0"


def test_the_serial_numbers_come_as_the_sdk_splits_them(sdk: UxbusCmdTcp) -> None:
    code, *data = sdk.get_robot_sn()
    assert code == 0 and len(data) == 40
    arm, box = _text(data).split("\0", 1)
    assert arm == "XI130012345678" and box.rstrip("\0") == "AC130012345678\n"


def test_a_stopped_arm_with_its_motors_off_says_so_in_every_reply(sdk: UxbusCmdTcp) -> None:
    assert sdk.get_state() == [0, 4]
    assert not sdk.state_is_ready  # the NOT_READY bit: a motion command would return 9
    assert sdk.get_cmdnum() == [0, 0]
    assert sdk.get_err_code() == [0, 0, 0]


def test_the_feedback_check_is_acknowledged_with_no_data(
    controller: Controller, ident: Identity
) -> None:
    """The SDK's ``wait_all_task_finish``: it then polls the state (no feedback frames)."""
    flags, body = handle(controller, ident, R.FEEDBACK_CHECK, b"\x00\x01", "peer")
    assert not flags & Flag.INVALID and body == b""


def test_the_getters_carry_the_published_snapshot_in_the_sdks_layout(
    controller: Controller, sdk: UxbusCmdTcp
) -> None:
    q = (0.5, -1.25, 0.25, 0.0, 1.5, -2.0)
    dq = (0.1, 0.2, -0.3, 0.0, 0.0, 1.0)
    torque = (10.0, -20.0, 5.5, 1.0, 0.5, -0.25)
    tcp = (300.0, -50.0, 200.0, math.pi, 0.0, 0.5)
    controller.snapshot = Snapshot(
        state=2, cmdnum=513, q=q, dq=dq, torque=torque, tcp=tcp, error=31, warn=12
    )
    assert sdk.get_state() == [0, 2]
    assert sdk.get_cmdnum() == [0, 513]  # big-endian u16
    assert sdk.get_err_code() == [0, 31, 12]
    code, *pose = sdk.get_tcp_pose()
    assert code == 0 and pose == pytest.approx(tcp)
    code, *angles = sdk.get_joint_pos()  # old firmware: angles only, joint 7 is 0
    assert code == 0 and angles == pytest.approx([*q, 0.0])
    code, *states = sdk.get_joint_states(3)
    assert code == 0 and states == pytest.approx([*q, 0.0, *dq, 0.0, *torque, 0.0])
    code, *speeds = sdk.get_joint_states(2)
    assert code == 0 and speeds == pytest.approx([*q, 0.0, *dq, 0.0])
    code, *tau = sdk.get_joint_tau()
    assert code == 0 and tau == pytest.approx([*torque, 0.0])


def test_an_unimplemented_register_gets_the_failure_reply_and_a_log_line(
    controller: Controller,
    ident: Identity,
    sdk: UxbusCmdTcp,
    caplog: pytest.LogCaptureFixture,
) -> None:
    with caplog.at_level(logging.WARNING, logger="legible_il.emulator"):
        code, *data = sdk.get_reduced_mode()
    assert code == XCONF.UxbusState.INVALID == 10 and data and not any(data)
    assert "register 49 (GET_REDUCED_MODE) from test-peer is not implemented" in caplog.text
    flags, body = handle(controller, ident, 200, b"\x01\x02", "peer")
    assert flags & Flag.INVALID and flags & Flag.NOT_READY  # the state bits still say how it is
    assert body == FAILURE_DATA == bytes(512)  # the SDK indexes its reply before its code


@pytest.mark.parametrize(
    ("register", "payload"),
    [
        (R.MOTION_EN, b"\x08"),  # no enable byte
        (R.SET_STATE, b""),
        (R.SET_MODE, b""),
        (R.SET_COLLIS_SENS, b""),
        (R.SET_TEACH_SENS, b""),
        (R.MOVE_JOINT, struct.pack("<9f", *range(9))),  # one float short
        (R.MOVE_JOINT, struct.pack("<10f", *range(10)) + b"\x01"),  # only_check_type
        (R.MOVE_HOME, struct.pack("<2f", 1, 2)),
        (R.MOVE_HOME, struct.pack("<3f", 1, 2, 0) + b"\x01"),  # only_check_type
        (R.MOVE_SERVOJ, struct.pack("<9f", *range(9))),
        (R.GET_FK, struct.pack("<6f", *range(6))),
        (R.GET_JOINT_POS, b"\x00"),  # no rows asked for
        (R.GET_JOINT_POS, b"\x04"),  # angles, speeds, efforts: there is no fourth
    ],
)
def test_malformed_parameters_are_refused_without_touching_the_arm(
    controller: Controller, ident: Identity, register: int, payload: bytes
) -> None:
    """(An unstarted controller would fail on any change: these never reach it.)"""
    before = controller.snapshot
    flags, body = handle(controller, ident, register, payload, "peer")
    assert flags & Flag.INVALID and body == b""
    assert controller.snapshot is before


def test_get_joint_pos_reads_only_the_low_nibble_of_its_row_count(
    controller: Controller, ident: Identity
) -> None:
    controller.snapshot = Snapshot(q=(1.0,) * 6, dq=(2.0,) * 6, torque=(3.0,) * 6)
    flags, body = handle(controller, ident, R.GET_JOINT_POS, b"\x12", "peer")  # 0x12: 2 rows
    assert not flags & Flag.INVALID
    assert struct.unpack("<14f", body) == (1.0,) * 6 + (0.0,) + (2.0,) * 6 + (0.0,)
