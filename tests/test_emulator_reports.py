"""The emulator's report frames through the SDK's own parsers: the handler its report thread
runs (``_handle_report_data``, which closes the socket on a frame it finds malformed) and its
documented layouts (``xarm.x3.report.ReportDataStructure``)."""

from __future__ import annotations

import ctypes
import math
from types import SimpleNamespace
from typing import Any

import pytest
from xarm.wrapper import XArmAPI
from xarm.x3.report import ReportDataStructure

from legible_il.emulator.controller import Snapshot
from legible_il.emulator.reports import NORMAL_PORT, REALTIME_PORT, RICH_PORT, SIZES, build_report

SNAP = Snapshot(
    state=1,
    mode=1,
    cmdnum=3,
    q=(0.1, -0.2, -0.3, 0.4, 0.5, -0.6),
    dq=(0.01, 0.02, -0.03, 0.04, 0.05, 0.06),
    torque=(1.0, -2.0, 3.0, 0.5, 0.25, 0.125),
    tcp=(300.0, -50.0, 120.0, math.pi, 0.1, -0.2),
    tcp_aa=(3.0, 0.1, -0.1),
    error=0,
    warn=11,
    enabled=0x3F,
    collision_sens=3,
    teach_sens=2,
    cycles=12345,
)
VERSION = "6,6,XI1300,AC1300,v2.5.0"


def sdk_reading(report_type: str) -> XArmAPI:
    """An SDK object that has not connected, ready to take report frames."""
    api = XArmAPI("127.0.0.1", is_radian=True, do_not_open=True, report_type=report_type)
    arm: Any = api._arm
    arm._init()
    arm.arm_cmd = SimpleNamespace(has_err_warn=False)  # what the handler sets on its command link
    arm._stream = SimpleNamespace(connected=True)
    arm._stream_report = SimpleNamespace(
        connected=True, close=lambda: pytest.fail("the SDK rejected the frame")
    )
    return api


@pytest.mark.parametrize("port", [NORMAL_PORT, RICH_PORT, REALTIME_PORT])
def test_frames_have_the_sdks_layout(port):
    frame = build_report(port, SNAP, VERSION, 6)
    assert len(frame) == SIZES[port] == int.from_bytes(frame[:4], "big")
    layout: Any = ReportDataStructure.create(port, is_radian=True)
    if port != REALTIME_PORT:  # 30003's layout there includes the force sensor (135 bytes)
        assert ctypes.sizeof(layout) == len(frame)
    layout.update(frame)
    assert (layout.state, layout.mode, layout.cmd_num) == (1, 1, 3)
    assert layout.actual_joint_angle == pytest.approx([*SNAP.q, 0.0])
    assert layout.actual_tcp_pose == pytest.approx(SNAP.tcp)
    assert layout.estimated_joint_torque == pytest.approx([*SNAP.torque, 0.0])
    if port == REALTIME_PORT:
        return
    assert (layout.error_code, layout.warn_code) == (0, 11)
    assert (layout.motor_enable_status, layout.motor_brake_status) == (0x3F, 0x3F)
    assert (layout.collision_sens, layout.teaching_sens) == (3, 2)
    assert layout.gravity_direction == pytest.approx([0, 0, -1])
    if port == RICH_PORT:
        assert (layout.robot_type, layout.robot_axis) == (6, 6)
        assert layout.version == VERSION
        assert layout.target_joint_speed == pytest.approx([*SNAP.dq, 0.0])
        assert layout.axis_angle == pytest.approx(SNAP.tcp_aa)
        assert layout.counter == 12345 and not layout.is_simulation_robot
        assert layout.joint_max_speed == pytest.approx(math.pi)


@pytest.mark.parametrize("report_type", ["normal", "rich", "real"])
def test_the_sdks_report_thread_takes_the_frames(report_type):
    port = {"normal": NORMAL_PORT, "rich": RICH_PORT, "real": REALTIME_PORT}[report_type]
    api = sdk_reading(report_type)
    api._arm._handle_report_data(build_report(port, SNAP, VERSION, 6))
    api._arm._handle_report_data(build_report(port, SNAP, VERSION, 6))  # past the first one
    assert (api.state, api.mode, api.cmd_num) == (1, 1, 3)
    assert api.angles == pytest.approx([*SNAP.q, 0.0], abs=1e-6)
    assert api.position == pytest.approx(SNAP.tcp, abs=1e-4)
    if report_type == "real":
        return
    assert (api.error_code, api.warn_code) == (0, 11)
    assert api.motor_enable_states[:6] == [1] * 6 and api.motor_brake_states[:6] == [1] * 6
    if report_type == "rich":
        assert api.realtime_joint_speeds == pytest.approx([*SNAP.dq, 0.0], abs=1e-6)
        assert api.axis == 6 and api.device_type == 6
        assert not api.is_simulation_robot  # else the SDK would skip motion_enable
    error = Snapshot(**{**vars(SNAP), "error": 31, "state": 4})
    api._arm._handle_report_data(build_report(port, error, VERSION, 6))
    assert api.error_code == 31 and api.state == 4 and not api._arm._is_ready
