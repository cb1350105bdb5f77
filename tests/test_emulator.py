"""The emulated controller through UFACTORY's SDK alone (no legible-il in between): what a user's
own xArm code sees. The handshake and identity, servo mode's latest-target-only stream at the
arm's joint speed, position-mode moves, the conditions that raise the controller's errors, the
emergency stop button, the failure reply to what is not emulated, the control channel and the
command line."""

from __future__ import annotations

import json
import math
import subprocess
import sys
import time
from collections.abc import Iterator

import numpy as np
import pytest
from helpers.emulated_arm import EmulatedArm, wait_for
from xarm.wrapper import XArmAPI
from xarm.x3.code import APIState

from legible_il.emulator.config import EmulatorConfig
from legible_il.emulator.server import EmulatorServer
from legible_il.errors import UserError
from legible_il.robots.safety import error_meaning


@pytest.fixture
def sdk(emulator: EmulatedArm) -> Iterator[XArmAPI]:
    """UFACTORY's XArmAPI connected to the emulator, radians in and out."""
    api = XArmAPI(emulator.ip, is_radian=True, do_not_open=True, check_joint_limit=False)
    api.connect()
    try:
        yield api
    finally:
        api.disconnect()


def ready(api: XArmAPI, mode: int) -> None:
    assert api.motion_enable(True) == 0
    assert api.set_mode(mode) == 0
    assert api.set_state(0) == 0
    assert wait_for(lambda: api.mode == mode and api.state in (1, 2))  # from the reports


def test_the_sdk_connects_and_reads_the_arms_identity(emulator, sdk):
    assert sdk.connected and sdk.version_number == (2, 5, 0)
    assert (sdk.axis, sdk.device_type) == (6, 6)
    assert sdk.get_robot_sn() == (0, "XI130012345678")
    assert wait_for(lambda: sdk.motor_enable_states[:6] == [0] * 6)  # a rich report arrived
    code, pose = sdk.get_position(is_radian=True)  # the xArm6's documented zero pose
    assert code == 0 and pose == pytest.approx([207, 0, 112, math.pi, 0, 0], abs=0.01)
    code, fk = sdk.get_forward_kinematics([0, -0.5, -0.5, 0, 1.0, 0])
    assert code == 0 and fk[2] > 112 + 50  # shoulder back, elbow up: the flange rises
    assert sdk.get_err_warn_code() == (0, [0, 0])
    assert emulator.status()["command_clients"] == 1


def test_servo_mode_runs_only_the_latest_target_at_the_arms_joint_speed(emulator, sdk):
    ready(sdk, 1)
    assert sdk.set_servo_angle_j([0.8, 0, 0, 0, 0, 0]) == 0
    assert sdk.set_servo_angle_j([-0.6, 0, 0, 0, 0, 0]) == 0  # at once: only this one counts
    t0 = time.monotonic()
    samples = []

    def arrived() -> bool:
        code, states = sdk.get_joint_states(num=2)
        samples.append((states[0][0], states[1][0]))
        return code == 0 and abs(states[0][0] + 0.6) < 2e-3

    assert wait_for(arrived)
    assert time.monotonic() - t0 >= 0.6 / math.pi - 0.05  # no faster than 180 deg/s
    q, dq = np.array(samples).T
    assert q.max() < 0.05  # it never went towards the first target
    assert np.abs(dq).max() <= math.pi * 1.1
    assert sdk.error_code == 0 and emulator.status()["servo_commands"] == 2


def test_position_mode_moves_and_goes_home(sdk):
    ready(sdk, 0)
    assert sdk.set_servo_angle(angle=[0.4, -0.2, -0.3, 0, 0.5, 0], speed=1.5, wait=True) == 0
    code, q = sdk.get_servo_angle()
    assert code == 0 and q[:6] == pytest.approx([0.4, -0.2, -0.3, 0, 0.5, 0], abs=3e-3)
    assert sdk.move_gohome(speed=1.5, wait=True) == 0
    assert sdk.get_servo_angle()[1][:6] == pytest.approx([0] * 6, abs=3e-3)


def test_a_target_beyond_the_joint_range_raises_error_23(emulator, sdk):
    ready(sdk, 1)  # the SDK's own range check is off (check_joint_limit=False)
    assert sdk.set_servo_angle_j([0, 0, 0.5, 0, 0, 0]) == APIState.HAS_ERROR  # joint 3 <= 11 deg
    assert wait_for(lambda: sdk.error_code == 23 and sdk.state == 4)
    assert "Joints Angle Exceed Limit" in error_meaning(sdk.error_code)
    assert sdk.set_servo_angle_j([0, 0, 0, 0, 0, 0]) == APIState.HAS_ERROR
    assert sdk.clean_error() == 0 and sdk.get_err_warn_code() == (0, [0, 0])
    assert sdk.set_servo_angle_j([0.1, 0, 0, 0, 0, 0]) == APIState.STATE_NOT_READY  # motors off
    ready(sdk, 1)
    assert sdk.set_servo_angle_j([0.1, 0, 0, 0, 0, 0]) == 0


def drive_into_the_table(sdk: XArmAPI) -> int:
    """Stream a servo target 3 cm below the table top until the controller refuses; the
    SDK's code of the last command."""
    target = np.array([0, 0.9, -0.2, 0, 0, 0])
    code = 0
    # A 1.5 s ramp at 100 Hz, well under the speed limit, then the target held until the
    # controller reports the collision: a loaded machine runs the emulator's physics late,
    # so the wait is for the report (up to 30 s), not for a fixed count of commands.
    deadline = time.monotonic() + 30.0
    k = 0
    while code == 0 and time.monotonic() < deadline:
        k += 1
        code = sdk.set_servo_angle_j((target * min(1.0, k / 150)).tolist())
        time.sleep(0.01)
    return code


def test_driving_into_the_table_raises_error_31_and_stops_the_arm(emulator, sdk):
    ready(sdk, 1)
    assert drive_into_the_table(sdk) == APIState.HAS_ERROR
    assert wait_for(lambda: sdk.error_code == 31 and sdk.state == 4)
    assert "Collision Caused Abnormal Current" in error_meaning(sdk.error_code)
    tcp = emulator.status()["tcp"]
    assert tcp[2] > -5.0  # stopped at the table top (mm), not through it
    assert sdk.clean_error() == 0
    # The SDK refuses motion while its cached error (from the reports, 5 a second) stands:
    # a report taken before the clean still says 31, as with the real controller.
    assert wait_for(lambda: sdk.error_code == 0)
    ready(sdk, 1)
    assert sdk.set_servo_angle_j([0, 0, 0, 0, 0, 0]) == 0  # back up and home, off the table
    assert wait_for(lambda: emulator.status()["tcp"][2] > 100.0)
    assert sdk.get_err_warn_code() == (0, [0, 0])


def test_an_arm_stopped_on_the_table_raises_no_new_error_once_cleared(emulator, sdk):
    # Cleared at once, while it still presses on the table: the stop ended the driving, so
    # the held contact is no collision, before or after the motors are enabled again.
    ready(sdk, 1)
    assert drive_into_the_table(sdk) == APIState.HAS_ERROR
    assert sdk.clean_error() == 0
    ready(sdk, 1)
    time.sleep(0.5)
    status = emulator.status()
    assert status["error"] == 0 and status["state"] in (1, 2)
    assert wait_for(lambda: sdk.error_code == 0)


def test_the_emergency_stop_button_holds_error_1_until_released(emulator, sdk):
    ready(sdk, 1)
    emulator.call("estop", pressed=True)
    assert wait_for(lambda: sdk.error_code == 1)
    assert sdk.clean_error() == APIState.HAS_ERROR  # still pressed: error 1 stays
    assert sdk.get_err_warn_code() == (0, [1, 0])
    assert sdk.motion_enable(True) == 0
    assert not emulator.status()["enabled"]  # the button holds the motors off
    emulator.call("estop", pressed=False)
    assert sdk.clean_error() == 0 and sdk.get_err_warn_code() == (0, [0, 0])
    ready(sdk, 1)


def test_what_is_not_emulated_gets_the_failure_reply_and_a_log_line(emulator, sdk):
    assert sdk.get_reduced_mode() == (APIState.RET_IS_INVALID, 0)
    assert wait_for(lambda: "register 49 (GET_REDUCED_MODE)" in emulator.log_text())
    code, _ = sdk.read_holding_registers(0x10, 2)  # standard Modbus TCP (the control box GPIO)
    assert code == 0x81  # Modbus exception 1, illegal function
    assert wait_for(lambda: "standard Modbus-TCP function 0x03" in emulator.log_text())
    assert sdk.set_mode(4) == APIState.RET_IS_INVALID  # joint velocity mode
    assert wait_for(lambda: "set_mode(4) is not emulated" in emulator.log_text())
    assert sdk.connected and sdk.get_state() == (0, 4)  # and the connection carries on


def test_the_control_channel_names_what_it_refuses(emulator):
    with pytest.raises(RuntimeError, match="unknown op 'explode'"):
        emulator.call("explode")
    with pytest.raises(RuntimeError, match="stall seconds -1"):
        emulator.call("stall", seconds=-1)
    with pytest.raises(RuntimeError, match="qpos"):
        emulator.call("reset", qpos=[0, 0])
    assert emulator.status()["state"] == 4  # still serving


def test_a_taken_address_is_refused_with_the_way_out(emulator):
    server = EmulatorServer(EmulatorConfig(host=emulator.ip))
    with pytest.raises(UserError, match=r"address is in use .* --host 127\.0\.0\.2"):
        server.start()
    with pytest.raises(UserError, match="--sn 'bad'"):
        EmulatorServer(EmulatorConfig(host=emulator.ip, sn="bad")).start()


def test_the_command_serves_until_sigterm_and_exits_cleanly(tmp_path):
    arm = EmulatedArm(tmp_path / "emulator.log").start()
    api = XArmAPI(arm.ip, is_radian=True, do_not_open=True)
    api.connect()
    assert api.connected and api.get_state() == (0, 4)
    api.disconnect()
    arm.stop()
    assert arm.returncode == 0  # SIGTERM is a clean stop
    summary = json.loads(arm.output)
    assert summary["host"] == arm.ip and summary["connections"] >= 2
    command = ["emulate-xarm", "--host", arm.ip, "--firmware", "2"]
    out = subprocess.run(
        [sys.executable, "-m", "legible_il.cli", *command],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.returncode == 2 and "--firmware '2'" in out.stderr
    assert "Traceback" not in out.stderr
