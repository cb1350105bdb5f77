"""XArm6Real on FakeXArmAPI: the real backend's own code path (stream thread, safety filter,
fault handling), with only the controller on the other side of the network faked."""

from __future__ import annotations

import math
import os
import time
from collections.abc import Iterator

import numpy as np
import pytest
from fake_arms import Fakes
from lerobot.robots.config import RobotConfig

from legible_il.robots.check import check_robot
from legible_il.robots.real import ROBOT_TYPE, ArmStoppedError, XArm6Real, XArm6RealConfig
from legible_il.robots.safety import FaultKind, SafetyConfig, SafetyFilter
from legible_il.robots.xarm6 import JOINT_LIMITS, JOINT_NAMES


def action(q) -> dict[str, float]:
    return {f"{j}.pos": float(v) for j, v in zip(JOINT_NAMES, q, strict=True)}


def config(**kw) -> XArm6RealConfig:
    kw.setdefault("shadow", False)
    kw.setdefault("pace_actions", False)
    # Generous: this shared two-core machine stalls a thread for 0.1 s at times.
    kw.setdefault("max_late", 0.5)
    return XArm6RealConfig(ip="192.0.2.1", **kw)


@pytest.fixture
def arm(tmp_path) -> Iterator[tuple[XArm6Real, Fakes]]:
    fakes = Fakes()
    robot = XArm6Real(config(calibration_dir=tmp_path), make_api=fakes)
    robot.connect()
    try:
        yield robot, fakes
    finally:
        if robot.is_connected:
            robot.disconnect()


def wait_for(predicate, timeout: float = 3.0) -> bool:
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            return False
        time.sleep(0.005)
    return True


def test_config_is_registered_with_lerobot():
    assert RobotConfig.get_choice_class(ROBOT_TYPE) is XArm6RealConfig


@pytest.mark.parametrize("shadow", [False, True])
def test_real_backend_passes_the_robot_contract(shadow, tmp_path):
    fakes = Fakes()
    check_robot(XArm6Real(config(shadow=shadow, calibration_dir=tmp_path), make_api=fakes))
    fake = fakes.fake
    assert fake.calls[:4] == ["connect", "motion_enable(True)", "set_mode(1)", "set_state(0)"]
    # disconnect stops, then leaves position mode (0) holding still.
    assert fake.calls[-4:] == ["set_state(4)", "set_mode(0)", "set_state(0)", "disconnect"]
    assert fake.mode == 0
    assert bool(fake.servo_calls) is not shadow


def test_stream_rate_is_steady_and_interpolates_between_targets(arm):
    robot, fakes = arm
    t0 = time.perf_counter()
    robot.send_action(action([0.05, 0, 0, 0, 0, 0]))
    time.sleep(0.5)
    calls = [(t, q) for t, q in fakes.fake.servo_calls if t > t0]
    times = np.array([t for t, _ in calls])
    assert 25 <= len(calls) <= 60  # 100 Hz for 0.5 s (a loaded machine drops some)
    assert 0.008 < np.median(np.diff(times)) < 0.012
    j1 = np.array([q[0] for _, q in calls])
    assert (np.diff(j1) >= -1e-12).all() and j1[0] < 0.02  # approached in small steps
    assert abs(j1[-1] - 0.05) < 1e-9


def test_adversarial_targets_are_clamped_speed_limited_and_kept_off_the_table(arm):
    robot, fakes = arm
    cfg = robot.config.safety
    lo, hi = JOINT_LIMITS[:, 0], JOINT_LIMITS[:, 1]
    # At the SDK's limits (accepted), then into the table (joint 2 forward, joint 3 down).
    t0 = time.perf_counter()
    robot.send_action(action([hi[0], 0, 0, hi[3], hi[4], lo[5]]))
    time.sleep(0.3)
    robot.send_action(action([0.0, 0.9, -0.2, 0.0, 0.0, 0.0]))
    assert wait_for(lambda: robot.safety_note is not None and "boundary" in robot.safety_note, 10)
    time.sleep(0.1)
    q = np.array([q for t, q in fakes.fake.servo_calls if t > t0])
    assert (q >= lo + cfg.joint_margin - 1e-12).all() and (q <= hi - cfg.joint_margin).all()
    step = np.abs(np.diff(q, axis=0)).max()
    assert step <= cfg.max_joint_speed / robot.config.stream_hz + 1e-9
    fk = SafetyFilter(cfg)
    z = np.array([fk.ee_pos(p)[2] for p in q])
    assert z.min() >= cfg.box_min[2] - 1e-4
    assert robot.fault is None  # limits are enforced silently, they are not faults


def test_targets_at_the_sdks_limits_are_clamped_inside_its_margin(tmp_path):
    hi = JOINT_LIMITS[:, 1]
    start = (0.0, 0.0, 0.0, 0.0, hi[4] - 0.2, 0.0)
    fakes = Fakes(start_qpos=start)
    cfg = config(safety=SafetyConfig(max_joint_speed=1.0), calibration_dir=tmp_path)
    robot = XArm6Real(cfg, make_api=fakes)
    robot.connect()
    try:
        robot.send_action(action([0, 0, 0, 0, hi[4], 0]))  # joint 5 at its limit: accepted
        assert wait_for(lambda: robot.safety_note == "clamped to the joint limits")
        time.sleep(0.05)
    finally:
        robot.disconnect()
    j5 = np.array([q[4] for _, q in fakes.fake.servo_calls])
    assert j5.max() == pytest.approx(hi[4] - cfg.safety.joint_margin, abs=1e-12)


def test_out_of_range_and_nan_actions_are_refused_naming_the_joint(arm):
    robot, _ = arm
    with pytest.raises(ValueError, match="joint3"):
        robot.send_action(action([0, 0, 1.0, 0, 0, 0]))
    with pytest.raises(ValueError, match="joint1"):
        robot.send_action(action([math.nan, 0, 0, 0, 0, 0]))


@pytest.mark.parametrize(
    ("inject", "kind", "code", "words"),
    [
        (lambda f: f.inject_error(31), FaultKind.ERROR, 31, "Collision Caused Abnormal Current"),
        (lambda f: f.inject_warning(11), FaultKind.WARNING, 11, "cache is full"),
        (lambda f: f.drop_connection(), FaultKind.DISCONNECTED, None, "does not answer"),
    ],
    ids=["error", "warning", "disconnect"],
)
def test_error_warning_and_disconnect_stop_the_arm(arm, inject, kind, code, words):
    robot, fakes = arm
    fake = fakes.fake
    seen = []
    robot.on_fault = seen.append
    robot.send_action(action([0.3, 0, 0, 0, 0, 0]))
    time.sleep(0.1)
    inject(fake)
    assert wait_for(lambda: robot.fault is not None)
    fault = robot.fault
    assert fault is not None and fault.kind is kind and fault.code == code
    assert words in fault.meaning and seen == [fault]
    if kind is not FaultKind.DISCONNECTED:
        assert fake.state == 4 and "set_state(4)" in fake.calls
    sent = len(fake.servo_calls)
    time.sleep(0.1)
    assert len(fake.servo_calls) == sent  # nothing streamed after the fault
    with pytest.raises(ArmStoppedError, match=words):
        robot.send_action(action([0.3, 0, 0, 0, 0, 0]))


def test_fault_clears_back_to_shadow_mode(arm):
    robot, fakes = arm
    fakes.fake.inject_error(22)
    assert wait_for(lambda: robot.fault is not None)
    robot.clear_fault()
    assert robot.fault is None and not robot.motion_enabled and fakes.fake.error_code == 0
    robot.enable_motion()
    robot.send_action(action([0.1, 0, 0, 0, 0, 0]))
    assert wait_for(lambda: abs(robot.get_observation()["joint1.pos"] - 0.1) < 1e-3)


def test_missed_deadline_stops_the_arm(arm):
    robot, fakes = arm
    fake = fakes.fake
    servo = fake.set_servo_angle_j

    def stalled(*args, **kwargs):
        fake.set_servo_angle_j = servo  # once
        time.sleep(1.0)
        return servo(*args, **kwargs)

    fake.set_servo_angle_j = stalled  # type: ignore[method-assign]
    assert wait_for(lambda: robot.fault is not None)
    assert robot.fault is not None and robot.fault.kind is FaultKind.DEADLINE
    assert fake.state == 4


def test_shadow_mode_sends_nothing_and_enabling_starts_where_the_arm_is(tmp_path):
    fakes = Fakes(start_qpos=(0.2, 0, 0, 0, 0, 0))
    robot = XArm6Real(config(shadow=True, calibration_dir=tmp_path), make_api=fakes)
    robot.connect()
    try:
        robot.send_action(action([0.6, 0, 0, 0, 0, 0]))
        time.sleep(0.2)
        assert fakes.fake.servo_calls == []
        assert robot.commanded[0] == 0.6  # kept for the ghost
        robot.enable_motion()
        assert wait_for(lambda: len(fakes.fake.servo_calls) > 3)
        first = fakes.fake.servo_calls[0][1]
        assert abs(first[0] - 0.2) < 1e-9  # from the measured pose, not the old target
    finally:
        robot.disconnect()


def test_connect_refuses_standing_errors_unless_asked_to_clear_them(tmp_path):
    fakes = Fakes()

    def erroring(ip):
        fake = fakes(ip)
        fake.connect()
        fake.inject_error(35)
        fake.connect = lambda *a, **k: None  # type: ignore[method-assign]
        return fake

    robot = XArm6Real(config(calibration_dir=tmp_path), make_api=erroring)
    with pytest.raises(ConnectionError, match=r"error 35 \(Safety Boundary Limit"):
        robot.connect()
    assert not robot.is_connected and "motion_enable(True)" not in fakes.fake.calls
    robot = XArm6Real(config(clear_errors=True, calibration_dir=tmp_path), make_api=erroring)
    robot.connect()
    try:
        assert "clean_error" in fakes.fake.calls and fakes.fake.error_code == 0
    finally:
        robot.disconnect()


def test_connect_refuses_a_mirrored_joint_variant_and_bad_rates(tmp_path):
    robot = XArm6Real(config(calibration_dir=tmp_path), make_api=Fakes(device_type=8))
    with pytest.raises(ConnectionError, match="joint 3 runs the other way"):
        robot.connect()
    with pytest.raises(ValueError, match="250"):
        config(stream_hz=500.0)
    with pytest.raises(ValueError, match="180"):
        XArm6Real(config(safety=SafetyConfig(max_joint_speed=5.0)), make_api=Fakes()).connect()


def test_unreachable_arm_is_a_clear_error(tmp_path):
    fakes = Fakes()

    def unreachable(ip):
        fake = fakes(ip)
        fake.refuse_connect = True
        return fake

    with pytest.raises(ConnectionError, match=r"cannot reach the xArm at '192\.0\.2\.1'"):
        XArm6Real(config(calibration_dir=tmp_path), make_api=unreachable).connect()


@pytest.mark.hardware
@pytest.mark.skipif(not os.environ.get("LEGIBLE_IL_XARM_IP"), reason="LEGIBLE_IL_XARM_IP unset")
def test_real_arm_contract_in_shadow_mode(tmp_path):
    """On a real arm: connect, read, hold (shadow: nothing moves), disconnect."""
    ip = os.environ["LEGIBLE_IL_XARM_IP"]
    check_robot(XArm6Real(XArm6RealConfig(ip=ip, shadow=True, calibration_dir=tmp_path)))


def test_a_camera_that_fails_to_open_leaves_the_arm_stopped_in_position_mode(tmp_path):
    from lerobot.cameras.opencv import OpenCVCameraConfig

    fakes = Fakes()
    missing = OpenCVCameraConfig(index_or_path=tmp_path / "none.mp4", fps=30, width=64, height=48)
    robot = XArm6Real(config(cameras={"observer": missing}), make_api=fakes)
    assert robot.observation_features["observer"] == (48, 64, 3)
    with pytest.raises(Exception, match=r"none\.mp4"):
        robot.connect()
    assert not robot.is_connected
    assert fakes.fake.calls[-4:] == ["set_state(4)", "set_mode(0)", "set_state(0)", "disconnect"]
    assert fakes.fake.servo_calls == []


def test_old_firmware_without_joint_states_is_read_by_angle_query(arm):
    robot, fakes = arm
    fakes.fake.joint_states_code = 3  # what the controller answers to an unknown command
    robot.send_action(action([0.1, 0, 0, 0, 0, 0]))
    assert wait_for(lambda: abs(robot.get_observation()["joint1.pos"] - 0.1) < 1e-3)
    assert robot.fault is None


def test_the_1305_revision_gets_its_tighter_sdk_limits(tmp_path):
    robot = XArm6Real(config(calibration_dir=tmp_path), make_api=Fakes(sn="XI130512345678"))
    robot.connect()
    try:
        margin = robot.config.safety.joint_margin
        assert robot.safety.hi[1] == pytest.approx(2.024581 - margin)  # joint 2: 116 deg
        assert robot.safety.lo[2] == pytest.approx(-3.822271 + margin)  # joint 3: -219 deg
    finally:
        robot.disconnect()
