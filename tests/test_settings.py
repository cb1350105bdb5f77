"""The real arm's settings, checked where they enter (the panel's and rollout's command lines):
each bad value refused with the flag that gave it and what it must be, no heavy import."""

import subprocess
import sys

import pytest

from legible_il.errors import UserError
from legible_il.robots.settings import validate_real_arm


@pytest.mark.parametrize(
    ("ip", "speed", "hz", "message"),
    [
        (None, 30.0, 100.0, "--robot xarm6 needs --robot-ip"),
        ("", 30.0, 100.0, "--robot xarm6 needs --robot-ip"),
        ("10.0.0.2", 0.0, 100.0, r"--max-joint-speed 0.0: it must lie in \(0, 180\]"),
        ("10.0.0.2", 181.0, 100.0, r"--max-joint-speed 181.0: it must lie in \(0, 180\]"),
        ("10.0.0.2", 30.0, 0.0, r"--stream-hz 0.0: it must lie in \(0, 250\]"),
        ("10.0.0.2", 30.0, 251.0, r"--stream-hz 251.0: it must lie in \(0, 250\]"),
    ],
)
def test_a_setting_the_arm_must_not_run_with_is_refused(ip, speed, hz, message):
    with pytest.raises(UserError, match=message):
        validate_real_arm(ip, speed, hz)


def test_the_arms_own_caps_are_allowed():
    validate_real_arm("10.0.0.2", 180.0, 250.0)
    validate_real_arm("10.0.0.2", 0.5, 1.0)


def test_it_imports_nothing_heavy():
    code = (
        "import sys, legible_il.robots.settings\n"
        "heavy = {'mujoco', 'torch', 'lerobot', 'xarm'} & set(sys.modules)\n"
        "assert not heavy, heavy"
    )
    subprocess.run([sys.executable, "-c", code], check=True)
