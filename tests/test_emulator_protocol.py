"""The emulator's framing against the SDK's own encoder and parser (``UxbusCmdTcp`` over an
in-memory port: what it writes is what the emulator reads, what the emulator answers is what
the SDK decodes)."""

from __future__ import annotations

import struct

import pytest
from helpers.sdk_port import sdk
from xarm.core.config.x_config import XCONF

from legible_il.emulator.protocol import (
    PRIVATE,
    Flag,
    ProtocolError,
    Request,
    RequestReader,
    floats,
    reply,
    standard_exception,
)


def test_the_sdks_requests_are_read_whole_and_in_order_across_any_split():
    cmd, port = sdk(lambda r: reply(r, Flag.NONE))
    cmd.move_servoj([0.1, -0.2, 0.3, 0, 0, 0.5, 0], 0.35, 8.7, 0)
    cmd.set_state(4)
    raw = b"".join(
        struct.pack(">HHH", r.transaction, r.protocol, len(r.payload) + 1)
        + bytes([r.register])
        + r.payload
        for r in port.requests
    )
    first, second = port.requests
    assert first.register == XCONF.UxbusReg.MOVE_SERVOJ and first.protocol == PRIVATE
    assert floats(first.payload, 10) == pytest.approx([0.1, -0.2, 0.3, 0, 0, 0.5, 0, 0.35, 8.7, 0])
    assert (second.register, second.payload) == (XCONF.UxbusReg.SET_STATE, b"\x04")
    assert second.transaction == first.transaction + 1
    for cut in range(1, len(raw)):  # TCP may cut the stream anywhere
        reader = RequestReader()
        assert reader.feed(raw[:cut]) + reader.feed(raw[cut:]) == [first, second]


def test_a_frame_no_sdk_sends_is_refused():
    with pytest.raises(ProtocolError, match="length 0"):
        RequestReader().feed(struct.pack(">HHH", 7, 2, 0))


@pytest.mark.parametrize(
    ("flags", "code", "ready"),
    [
        (Flag.NONE, 0, True),
        (Flag.ERROR, XCONF.UxbusState.ERR_CODE, True),
        (Flag.WARNING, XCONF.UxbusState.WAR_CODE, True),
        (Flag.INVALID, XCONF.UxbusState.INVALID, True),
        (Flag.NOT_READY, 0, False),
        (Flag.ERROR | Flag.NOT_READY, XCONF.UxbusState.ERR_CODE, False),
    ],
)
def test_the_state_byte_reaches_the_sdk_as_its_codes(flags, code, ready):
    cmd, _ = sdk(lambda r: reply(r, flags, bytes([2])))
    assert cmd.get_state() == [code, 2]
    assert cmd.state_is_ready is ready


def test_replies_carry_data_the_sdk_decodes():
    def answer(r: Request) -> bytes:
        if r.register == XCONF.UxbusReg.GET_JOINT_POS:
            return reply(r, Flag.NONE, struct.pack("<7f", 0.5, -1.25, 0, 0, 0, 2.0, 0))
        return reply(r, Flag.NONE, struct.pack(">H", 513))  # GET_CMDNUM

    cmd, _ = sdk(answer)
    assert cmd.get_joint_pos() == pytest.approx([0, 0.5, -1.25, 0, 0, 0, 2.0, 0])
    assert cmd.get_cmdnum() == [0, 513]


def test_the_sdk_keeps_its_own_protocol_id_in_the_reply():
    cmd, port = sdk(lambda r: reply(r, Flag.NONE, b"\x02"))
    cmd.set_protocol_identifier(3)  # what the SDK switches to once connected (firmware 1.8.6+)
    assert cmd.get_state() == [0, 2]
    assert port.requests[-1].protocol == 3


def test_standard_modbus_requests_get_the_illegal_function_exception():
    cmd, port = sdk(standard_exception)
    code, _ = cmd.read_holding_registers(0x10, 2)
    assert code == 0x80 + 0x01  # the SDK's code for Modbus exception 1
    assert port.requests[-1].protocol == 0
