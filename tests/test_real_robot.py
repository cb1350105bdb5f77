"""XArm6Real through UFACTORY's own SDK (``xarm.wrapper.XArmAPI``) against the xArm controller
emulator: the real backend's code path end to end (the SDK's handshake, report thread,
codes and timing, the stream thread, the safety filter, fault handling), with only the arm
simulated. The ``hardware`` test runs against a physical arm when LEGIBLE_IL_XARM_IP is set."""

from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from typing import Any

import numpy as np
import pytest
from helpers.emulated_arm import EmulatedArm, wait_for
from lerobot.robots.config import RobotConfig
from xarm.x3.code import APIState

from legible_il.arm.xarm6 import JOINT_LIMITS, JOINT_NAMES
from legible_il.robots.arm_process import ArmProcess
from legible_il.robots.arm_stream import ArmStream
from legible_il.robots.check import check_robot
from legible_il.robots.real import (
    ROBOT_TYPE,
    ArmNotReadyError,
    ArmStoppedError,
    XArm6Real,
    XArm6RealConfig,
)
from legible_il.robots.safety import FaultKind, SafetyConfig, SafetyFilter, error_meaning


def action(q) -> dict[str, float]:
    return {f"{j}.pos": float(v) for j, v in zip(JOINT_NAMES, q, strict=True)}


def config(ip: str, **kw) -> XArm6RealConfig:
    kw.setdefault("shadow", False)
    kw.setdefault("pace_actions", False)
    # Generous: this shared two-core machine stalls a thread for 0.1 s at times.
    kw.setdefault("max_late", 0.5)
    kw.setdefault("max_report_gap", 2.0)
    return XArm6RealConfig(ip=ip, **kw)


@pytest.fixture
def arm(emulator: EmulatedArm, tmp_path) -> Iterator[tuple[XArm6Real, EmulatedArm]]:
    robot = XArm6Real(config(emulator.ip, calibration_dir=tmp_path))
    robot.connect()
    try:
        yield robot, emulator
    finally:
        if robot.is_connected:
            robot.disconnect()


def settings(commands: list[str]) -> list[str]:
    """The state-changing commands, without queries and servo targets."""
    return [c for c in commands if not c.startswith(("GET_", "MOVE_SERVOJ"))]


def test_config_is_registered_with_lerobot():
    assert RobotConfig.get_choice_class(ROBOT_TYPE) is XArm6RealConfig


@pytest.mark.parametrize("shadow", [False, True])
def test_real_backend_passes_the_robot_contract(shadow, emulator, tmp_path):
    check_robot(XArm6Real(config(emulator.ip, shadow=shadow, calibration_dir=tmp_path)))
    commands = emulator.commands()
    assert commands[0] == "GET_VERSION"  # the SDK's handshake
    done = settings(commands)
    assert done[:3] == ["MOTION_EN(8,1)", "SET_MODE(1)", "SET_STATE(0)"]
    # disconnect stops, then leaves position mode (0) holding still.
    assert done[-3:] == ["SET_STATE(4)", "SET_MODE(0)", "SET_STATE(0)"]
    status = emulator.status()
    assert status["mode"] == 0 and status["error"] == 0
    assert (status["servo_commands"] > 0) is not shadow


def test_stream_rate_is_steady_and_interpolates_between_targets(arm):
    robot, emulator = arm
    t0 = time.perf_counter()  # CLOCK_MONOTONIC: the emulator's stamps share it
    robot.send_action(action([0.05, 0, 0, 0, 0, 0]))
    assert wait_for(lambda: sum(t > t0 for t, _ in emulator.servo_targets()) >= 40)
    calls = [(t, q) for t, q in emulator.servo_targets() if t > t0]
    times = np.array([t for t, _ in calls])
    assert 0.008 < np.median(np.diff(times)) < 0.012  # 100 Hz at the controller
    j1 = np.array([q[0] for _, q in calls])
    assert (np.diff(j1) >= -1e-7).all() and j1[0] < 0.02  # approached in small steps
    assert abs(j1[-1] - 0.05) < 1e-6  # fp32 on the wire
    assert wait_for(lambda: abs(robot.get_observation()["joint1.pos"] - 0.05) < 2e-3)


def test_adversarial_targets_are_clamped_speed_limited_and_kept_off_the_table(arm):
    robot, emulator = arm
    cfg = robot.config.safety
    lo, hi = JOINT_LIMITS[:, 0], JOINT_LIMITS[:, 1]
    # At the SDK's limits (accepted), then into the table (joint 2 forward, joint 3 down).
    t0 = time.perf_counter()
    robot.send_action(action([hi[0], 0, 0, hi[3], 0.0, lo[5]]))
    assert wait_for(lambda: robot.safety_note is not None)
    robot.send_action(action([0.0, 0.9, -0.2, 0.0, 0.0, 0.0]))
    boundary = lambda: robot.safety_note is not None and "boundary" in robot.safety_note  # noqa: E731
    assert wait_for(boundary, 20), (robot.fault, robot.safety_note, emulator.status())
    q = np.array([q for t, q in emulator.servo_targets() if t > t0])
    margin = cfg.joint_margin - 1e-6  # fp32 on the wire
    assert (q >= lo + margin).all() and (q <= hi - margin).all()
    step = np.abs(np.diff(q, axis=0)).max()
    assert step <= cfg.max_joint_speed / robot.config.stream_hz + 1e-6
    fk = SafetyFilter(cfg)
    z = np.array([fk.ee_pos(p)[2] for p in q])
    assert z.min() >= cfg.box_min[2] - 1e-4
    # Limits are enforced silently: no fault here, and the emulated arm never touched the table.
    assert robot.fault is None and emulator.status()["error"] == 0


def test_targets_at_the_sdks_limits_are_clamped_inside_its_margin(emulator, tmp_path):
    # Joint 6 (joint 5 near its limit folds the wrist into the base at this pose: the
    # emulator raises self-collision there, as the arm's own check would).
    hi = JOINT_LIMITS[:, 1]
    emulator.reset(qpos=[0.0, 0.0, 0.0, 0.0, 0.0, hi[5] - 0.2])
    cfg = config(emulator.ip, safety=SafetyConfig(max_joint_speed=1.0), calibration_dir=tmp_path)
    robot = XArm6Real(cfg)
    robot.connect()
    try:
        robot.send_action(action([0, 0, 0, 0, 0, hi[5]]))  # joint 6 at its limit: accepted
        assert wait_for(lambda: robot.safety_note == "clamped to the joint limits")
        assert wait_for(lambda: max(q[5] for _, q in emulator.servo_targets()) > hi[5] - 0.02)
    finally:
        robot.disconnect()
    j6 = np.array([q[5] for _, q in emulator.servo_targets()])
    assert j6.max() == pytest.approx(hi[5] - cfg.safety.joint_margin, abs=1e-6)
    assert emulator.status()["error"] == 0


def test_out_of_range_and_nan_actions_are_refused_naming_the_joint(arm):
    robot, _ = arm
    with pytest.raises(ValueError, match="joint3"):
        robot.send_action(action([0, 0, 1.0, 0, 0, 0]))
    with pytest.raises(ValueError, match="joint1"):
        robot.send_action(action([math.nan, 0, 0, 0, 0, 0]))


Inject = Callable[[EmulatedArm], Any]
# A dropped socket reaches the stream as the SDK notices it: not connected (no code, or -1
# once its reader gave up) or the in-flight command's timeout (3, after the SDK's 2 s).
DROPPED = {None, APIState.NOT_CONNECTED, APIState.RES_TIMEOUT}
FAULTS: list[tuple[str, Inject, FaultKind, set[int | None], str]] = [
    ("error", lambda e: e.call("error", code=31), FaultKind.ERROR, {31}, error_meaning(31)),
    ("warning", lambda e: e.call("warn", code=11), FaultKind.WARNING, {11}, "cache is full"),
    ("estop-button", lambda e: e.call("estop"), FaultKind.ERROR, {1}, "Emergency Stop Button"),
    (
        "drop-at-3rd-servo",
        lambda e: e.call("close", register=29, after=3),
        FaultKind.DISCONNECTED,
        DROPPED,
        "does not answer",
    ),
    (
        "reports-dropped",
        lambda e: e.call("reports", drop=True),
        FaultKind.REPORTS,
        {None},
        "no report",
    ),
    (
        "reports-late",
        lambda e: e.call("reports", delay=5.0),
        FaultKind.REPORTS,
        {None},
        "no report",
    ),
    ("command-stall", lambda e: e.call("stall", seconds=1.0), FaultKind.DEADLINE, {None}, "late"),
]


def test_late_reports_in_shadow_mode_hold_motion_off_without_a_fault(emulator, tmp_path):
    # Nothing is sent in shadow mode: late reports there (a loaded machine held them 3 s)
    # must not latch a fault that the operator has to clear; they only keep motion off.
    robot = XArm6Real(config(emulator.ip, shadow=True, calibration_dir=tmp_path))
    robot.connect()
    try:
        emulator.call("reports", drop=True)
        assert wait_for(lambda: robot.reports_late is not None)
        cycles = len(robot.periods)
        assert wait_for(lambda: len(robot.periods) > cycles + 20)  # the stream watched on
        assert robot.fault is None
        with pytest.raises(ArmNotReadyError, match="no report from the controller"):
            robot.enable_motion()
        assert not robot.motion_enabled and emulator.status()["servo_commands"] == 0
        emulator.call("reports", drop=False)
        assert wait_for(lambda: robot.reports_late is None)
        robot.enable_motion()
        robot.send_action(action([0.3, 0, 0, 0, 0, 0]))
        assert wait_for(lambda: emulator.status()["qpos"][0] > 0.02)  # it moves
        emulator.call("reports", drop=True)  # streaming, the same gap is a fault
        assert wait_for(lambda: robot.fault is not None)
        fault = robot.fault
        assert fault is not None and fault.kind is FaultKind.REPORTS
    finally:
        robot.disconnect()


def test_reports_read_late_by_this_process_are_not_a_silent_controller(emulator, tmp_path):
    # Under load the SDK's reader waited for the interpreter lock while the controller's
    # reports sat in our own socket (measured: 1 to 4 of them, up to a second): the
    # controller was reporting. Here the reader wakes 2.5 gaps late once, while streaming.
    # In this process, so that the test can reach the SDK's reader.
    robot = XArm6Real(config(emulator.ip, isolate=False, calibration_dir=tmp_path))
    robot.connect()
    try:
        _read_late(robot, emulator)
    finally:
        robot.disconnect()


def _read_late(robot: XArm6Real, emulator: EmulatedArm) -> None:
    robot.send_action(action([0.3, 0, 0, 0, 0, 0]))
    assert wait_for(lambda: emulator.status()["qpos"][0] > 0.02)  # streaming
    stream = robot.stream
    assert isinstance(stream, ArmStream)
    port = stream.api._arm._stream_report
    recv = port.com_read
    hold = 2.5 * robot.config.max_report_gap
    held = []

    def late_recv(size: int) -> bytes:
        if not held:
            held.append(time.monotonic())
            time.sleep(hold)
        return recv(size)

    port.com_read = late_recv
    assert wait_for(lambda: held)
    sent = emulator.status()["servo_commands"]
    while time.monotonic() < held[0] + hold:
        assert robot.fault is None, robot.fault
        assert robot.reports_late is None
        time.sleep(0.05)
    assert emulator.status()["servo_commands"] > sent  # the stream went on
    assert wait_for(lambda: time.monotonic() - stream._last_report < 0.5)  # read once awake
    assert robot.fault is None
    emulator.call("reports", drop=True)  # a controller that stops reporting is still a fault
    assert wait_for(lambda: robot.fault is not None)
    fault = robot.fault
    assert fault is not None and fault.kind is FaultKind.REPORTS


@pytest.mark.parametrize("isolate", [True, False], ids=["own-process", "this-process"])
def test_a_thread_that_holds_the_interpreter_here_does_not_hold_the_stream_up(
    isolate, emulator, tmp_path
):
    # In the panel's process a second browser tab connecting held the stream's real-time
    # thread up for 1.5 s (the interpreter lock), and the arm stopped. Here a busy thread
    # keeps the lock for up to a second at a time, as a long call into C does: in this
    # process that stops the arm (which shows the fault is real); in its own, the stream
    # runs on untouched.
    robot = XArm6Real(config(emulator.ip, isolate=isolate, calibration_dir=tmp_path))
    robot.connect()
    try:
        robot.send_action(action([0.3, 0, 0, 0, 0, 0]))
        assert wait_for(lambda: emulator.status()["qpos"][0] > 0.02)  # streaming
        sent = emulator.status()["servo_commands"]
        switch = sys.getswitchinterval()
        sys.setswitchinterval(1.0)  # a thread gives the lock up only after 1 s of asking
        try:
            busy = threading.Thread(target=_spin, args=(3.0,))
            busy.start()
            busy.join()
        finally:
            sys.setswitchinterval(switch)
        if not isolate:
            # The stream thread may still be taking the lock back when the busy one ends.
            assert wait_for(lambda: robot.fault is not None)
            fault = robot.fault
            assert fault is not None and fault.kind in (FaultKind.DEADLINE, FaultKind.REPORTS)
            return
        fault = robot.fault
        assert fault is None, fault
        assert robot.motion_enabled
        # 100 Hz for 3 s: the stream did not stop (a generous floor for a loaded machine).
        assert emulator.status()["servo_commands"] - sent > 150
    finally:
        robot.disconnect()


def test_the_arms_process_dying_is_a_fault_told_once(arm):
    robot, emulator = arm
    seen = []
    robot.on_fault = seen.append
    robot.send_action(action([0.3, 0, 0, 0, 0, 0]))
    assert wait_for(lambda: emulator.status()["qpos"][0] > 0.02)  # streaming
    stream = robot.stream
    assert isinstance(stream, ArmProcess) and stream._process is not None
    os.kill(stream._process.pid, signal.SIGKILL)
    assert wait_for(lambda: robot.fault is not None)
    fault = robot.fault
    assert fault is not None and fault.kind is FaultKind.DISCONNECTED, fault
    assert "died" in fault.meaning
    assert wait_for(lambda: seen) and seen == [fault]
    with pytest.raises(ArmStoppedError, match="died"):
        robot.send_action(action([0.3, 0, 0, 0, 0, 0]))
    assert not robot.motion_enabled
    assert wait_for(lambda: emulator.status()["command_clients"] == 0)  # its socket went too
    robot.disconnect()  # reaps it, does not hang
    assert not robot.is_connected


_PARENT = """
import sys, time
from legible_il.robots.real import XArm6Real, XArm6RealConfig
robot = XArm6Real(XArm6RealConfig(ip=sys.argv[1], shadow=False, max_late=0.5))
robot.connect()
robot.send_action({f"joint{i}.pos": 0.3 if i == 1 else 0.0 for i in range(1, 7)})
print("streaming", flush=True)
if sys.argv[2] == "exit":
    sys.stdin.readline()
    raise SystemExit(3)  # without disconnecting
time.sleep(600)
"""


@pytest.mark.parametrize("end", ["kill-9", "ctrl-c", "exit"])
def test_a_parent_that_ends_without_disconnecting_leaves_the_arm_stopped(emulator, end):
    # kill -9: nothing of the parent runs, the child sees its pipe end. Ctrl-C: the terminal
    # signals the whole process group, the child too. An exit without disconnect:
    # multiprocessing ends the daemon child with SIGTERM.
    parent = subprocess.Popen(
        [sys.executable, "-c", _PARENT, emulator.ip, end],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        text=True,
        start_new_session=True,  # a process group of its own, as a terminal's job has
    )
    try:
        assert parent.stdout is not None and parent.stdout.readline().strip() == "streaming"
        assert wait_for(lambda: emulator.status()["servo_commands"] > 10)
        if end == "kill-9":
            parent.kill()
        elif end == "ctrl-c":
            os.killpg(parent.pid, signal.SIGINT)
        else:
            assert parent.stdin is not None
            parent.stdin.write("\n")
            parent.stdin.flush()
        parent.wait(30)
    finally:
        if parent.poll() is None:
            parent.kill()
            parent.wait()
    # The child stopped the arm and left position mode, holding still.
    assert wait_for(lambda: emulator.status()["command_clients"] == 0, 20)
    assert settings(emulator.commands())[-3:] == ["SET_STATE(4)", "SET_MODE(0)", "SET_STATE(0)"]
    sent = emulator.status()["servo_commands"]
    time.sleep(0.3)
    assert emulator.status()["servo_commands"] == sent


def _spin(seconds: float) -> None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        pass


@pytest.mark.parametrize(
    ("inject", "kind", "codes", "words"), [f[1:] for f in FAULTS], ids=[f[0] for f in FAULTS]
)
def test_each_fault_stops_the_arm_and_is_reported_with_the_sdks_code(
    arm, inject, kind, codes, words
):
    robot, emulator = arm
    seen = []
    robot.on_fault = seen.append
    robot.send_action(action([0.3, 0, 0, 0, 0, 0]))
    assert wait_for(lambda: emulator.status()["qpos"][0] > 0.02)  # moving
    inject(emulator)
    assert wait_for(lambda: robot.fault is not None)
    fault = robot.fault
    assert fault is not None and fault.kind is kind and fault.code in codes, fault
    assert words in fault.meaning
    assert wait_for(lambda: seen) and seen == [fault]  # told once, after the stop was sent
    if kind is not FaultKind.DISCONNECTED:
        assert wait_for(lambda: emulator.status()["state"] == 4)  # set_state(4) reached it
    sent = emulator.status()["servo_commands"]
    cycles = len(robot.periods)
    assert wait_for(lambda: len(robot.periods) > cycles + 20)  # the stream goes on watching
    assert emulator.status()["servo_commands"] == sent  # and sends nothing
    with pytest.raises(ArmStoppedError, match=words.split(".")[0]):
        robot.send_action(action([0.3, 0, 0, 0, 0, 0]))
    if kind is FaultKind.DISCONNECTED:  # a dropped socket stops cleanly: no hang, no raise
        t0 = time.monotonic()
        robot.disconnect()
        assert time.monotonic() - t0 < 5.0 and not robot.is_connected
        q = emulator.status()["qpos"]  # the controller holds the last target
        assert wait_for(lambda: np.allclose(emulator.status()["qpos"], q, atol=1e-3))


def test_fault_clears_back_to_shadow_mode(arm):
    robot, emulator = arm
    emulator.call("error", code=22)
    assert wait_for(lambda: robot.fault is not None)
    robot.clear_fault()
    assert robot.fault is None and not robot.motion_enabled
    assert emulator.status()["error"] == 0
    robot.enable_motion()
    robot.send_action(action([0.1, 0, 0, 0, 0, 0]))
    assert wait_for(lambda: abs(robot.get_observation()["joint1.pos"] - 0.1) < 2e-3)
    assert robot.fault is None


def test_shadow_mode_sends_nothing_and_enabling_starts_where_the_arm_is(emulator, tmp_path):
    emulator.reset(qpos=[0.2, 0, 0, 0, 0, 0])
    robot = XArm6Real(config(emulator.ip, shadow=True, calibration_dir=tmp_path))
    robot.connect()
    try:
        robot.send_action(action([0.6, 0, 0, 0, 0, 0]))
        cycles = len(robot.periods)
        assert wait_for(lambda: len(robot.periods) > cycles + 20)
        assert emulator.status()["servo_commands"] == 0
        assert robot.commanded[0] == 0.6  # kept for the ghost
        robot.enable_motion()
        assert wait_for(lambda: len(emulator.servo_targets()) > 3)
        first = emulator.servo_targets()[0][1]
        assert abs(first[0] - 0.2) < 1e-4  # from the measured pose, not the old target
    finally:
        robot.disconnect()


def test_connect_refuses_standing_errors_unless_asked_to_clear_them(emulator, tmp_path):
    emulator.call("error", code=35)
    robot = XArm6Real(config(emulator.ip, calibration_dir=tmp_path))
    with pytest.raises(ConnectionError, match=r"error 35 \(Safety Boundary Limit"):
        robot.connect()
    assert not robot.is_connected and "MOTION_EN(8,1)" not in emulator.commands()
    robot = XArm6Real(config(emulator.ip, clear_errors=True, calibration_dir=tmp_path))
    robot.connect()
    try:
        assert "CLEAN_ERR" in emulator.commands() and emulator.status()["error"] == 0
    finally:
        robot.disconnect()


def test_connect_refuses_a_mirrored_joint_variant_and_bad_rates(emulator, tmp_path):
    emulator.reset(arm_type=8)
    robot = XArm6Real(config(emulator.ip, calibration_dir=tmp_path))
    with pytest.raises(ConnectionError, match="joint 3 runs the other way"):
        robot.connect()
    assert not robot.is_connected
    assert wait_for(lambda: emulator.status()["command_clients"] == 0)  # the SDK hung up
    with pytest.raises(ValueError, match="250"):
        config(emulator.ip, stream_hz=500.0)
    emulator.reset()
    with pytest.raises(ValueError, match="180"):
        XArm6Real(config(emulator.ip, safety=SafetyConfig(max_joint_speed=5.0))).connect()


def test_unreachable_arm_is_a_clear_error(tmp_path):
    ip = "127.0.0.254"  # nothing listens there
    with pytest.raises(ConnectionError, match=r"cannot reach the xArm at '127\.0\.0\.254'"):
        XArm6Real(config(ip, calibration_dir=tmp_path)).connect()


@pytest.mark.hardware
def test_real_arm_contract_in_shadow_mode(xarm_ip, tmp_path):
    """On a physical arm (LEGIBLE_IL_XARM_IP) or the emulator: connect, read, hold (shadow:
    nothing moves), disconnect."""
    check_robot(XArm6Real(XArm6RealConfig(ip=xarm_ip, shadow=True, calibration_dir=tmp_path)))


def test_a_camera_that_fails_to_open_stops_the_connect_before_the_arm_is_touched(
    emulator, tmp_path
):
    from lerobot.cameras.opencv import OpenCVCameraConfig

    missing = OpenCVCameraConfig(index_or_path=tmp_path / "none.mp4", fps=30, width=64, height=48)
    robot = XArm6Real(config(emulator.ip, cameras={"observer": missing}))
    assert robot.observation_features["observer"] == (48, 64, 3)
    with pytest.raises(Exception, match=r"none\.mp4"):
        robot.connect()
    assert not robot.is_connected
    assert settings(emulator.commands()) == []  # never enabled, never in servo mode
    assert emulator.status()["servo_commands"] == 0 and emulator.status()["mode"] == 0


def test_old_firmware_without_joint_states_is_read_by_angle_query(tmp_path):
    """FakeXArmAPI: what firmware before 1.9.0 answers to get_joint_states is not documented,
    so the emulator does not claim it; the fake answers the SDK's timeout code."""
    from helpers.fake_arms import Fakes

    fakes = Fakes()
    robot = XArm6Real(config("192.0.2.1", calibration_dir=tmp_path), make_api=fakes)
    robot.connect()
    try:
        fakes.fake.joint_states_code = 3
        robot.send_action(action([0.1, 0, 0, 0, 0, 0]))
        assert wait_for(lambda: abs(robot.get_observation()["joint1.pos"] - 0.1) < 1e-3)
        assert robot.fault is None
    finally:
        robot.disconnect()


def test_the_1305_revision_gets_its_tighter_sdk_limits(emulator, tmp_path):
    emulator.reset(sn="XI130512345678")
    robot = XArm6Real(config(emulator.ip, calibration_dir=tmp_path))
    robot.connect()
    try:
        margin = robot.config.safety.joint_margin
        limits = robot.joint_limits
        assert limits[1, 1] == pytest.approx(2.024581 - margin)  # joint 2: 116 deg
        assert limits[2, 0] == pytest.approx(-3.822271 + margin)  # joint 3: -219 deg
    finally:
        robot.disconnect()
