"""FakeXArmAPI against the SDK it stands in for: same methods and signatures, same codes."""

import inspect
import math
import time

import pytest
from xarm.wrapper import XArmAPI
from xarm.x3.code import APIState

from legible_il.robots.fake_xarm import FakeXArmAPI

USED = [
    "connect",
    "disconnect",
    "clean_error",
    "clean_warn",
    "motion_enable",
    "set_mode",
    "set_state",
    "get_state",
    "get_err_warn_code",
    "get_servo_angle",
    "get_joint_states",
    "set_servo_angle_j",
    "emergency_stop",
    "register_report_callback",
    "release_report_callback",
]
PROPERTIES = [
    "connected",
    "mode",
    "state",
    "error_code",
    "warn_code",
    "has_error",
    "axis",
    "realtime_joint_speeds",
]


@pytest.mark.parametrize("name", USED)
def test_methods_take_the_sdks_arguments(name):
    sdk = inspect.signature(getattr(XArmAPI, name))
    fake = inspect.signature(getattr(FakeXArmAPI, name))
    for param, spec in sdk.parameters.items():
        if spec.kind is inspect.Parameter.VAR_KEYWORD:
            continue
        assert param in fake.parameters, f"{name} lacks {param}"
        assert fake.parameters[param].default == spec.default, f"{name}({param}=...)"


def test_properties_exist_on_both():
    for name in PROPERTIES:
        assert isinstance(getattr(XArmAPI, name), property)
        assert hasattr(FakeXArmAPI(do_not_open=True), name)


def ready(fake: FakeXArmAPI) -> FakeXArmAPI:
    assert fake.motion_enable(True) == 0
    assert fake.set_mode(1) == 0
    assert fake.set_state(0) == 0
    return fake


def test_not_connected_answers_not_connected():
    fake = FakeXArmAPI(do_not_open=True)
    assert fake.set_servo_angle_j([0] * 6) == APIState.NOT_CONNECTED
    assert fake.get_servo_angle()[0] == APIState.NOT_CONNECTED
    assert fake.motion_enable(True) == APIState.NOT_CONNECTED


def test_mode_takes_effect_at_set_state_and_servo_moves_with_a_lag():
    fake = FakeXArmAPI(is_radian=True)
    assert fake.set_servo_angle_j([0.1, 0, 0, 0, 0, 0]) == APIState.STATE_NOT_READY
    fake.motion_enable(True)
    fake.set_mode(1)
    assert fake.mode == 0  # not yet: the controller switches at set_state(0)
    fake.set_state(0)
    assert fake.mode == 1 and fake.state == 2
    assert fake.set_servo_angle_j([0.3, 0, 0, 0, 0, 0]) == 0
    time.sleep(0.01)
    q_early = fake.get_servo_angle()[1][0]
    time.sleep(0.3)
    code, q = fake.get_servo_angle()
    assert code == 0 and 0 < q_early < q[0] and abs(q[0] - 0.3) < 1e-3
    # Degrees unless asked for radians, as the SDK.
    assert abs(fake.get_servo_angle(is_radian=False)[1][0] - math.degrees(q[0])) < 1e-3


def test_out_of_range_target_is_refused_with_the_sdks_code():
    fake = ready(FakeXArmAPI(is_radian=True))
    assert fake.set_servo_angle_j([0, 0, 1.0, 0, 0, 0]) == APIState.OUT_OF_RANGE  # j3 <= 11 deg


def test_error_stops_and_needs_clearing_warning_does_not_stop():
    fake = ready(FakeXArmAPI(is_radian=True))
    fake.inject_warning(11)
    assert fake.set_servo_angle_j([0.1, 0, 0, 0, 0, 0]) == 0 and fake.warn_code == 11
    fake.inject_error(31)
    assert fake.state == 4 and fake.get_err_warn_code() == (0, [31, 11])
    assert fake.set_servo_angle_j([0.1, 0, 0, 0, 0, 0]) == APIState.HAS_ERROR
    fake.clean_error()
    assert fake.set_servo_angle_j([0.1, 0, 0, 0, 0, 0]) == APIState.STATE_NOT_READY
    ready(fake)
    assert fake.set_servo_angle_j([0.1, 0, 0, 0, 0, 0]) == 0


def test_position_mode_ignores_servo_targets():
    fake = FakeXArmAPI(is_radian=True)
    fake.motion_enable(True)
    fake.set_mode(0)
    fake.set_state(0)
    assert fake.set_servo_angle_j([0.3, 0, 0, 0, 0, 0]) == 0
    time.sleep(0.1)
    assert fake.get_servo_angle()[1][0] == 0.0
