"""check_robot must catch backends that break the contract, not only pass good ones."""

from typing import Any

import numpy as np
import pytest

from legible_il.robots.check import RobotContractError, check_robot
from legible_il.robots.sim import XArm6Sim, XArm6SimConfig


class SilentClipSim(XArm6Sim):
    """Clips NaN and out-of-range targets silently instead of refusing them."""

    def send_action(self, action: dict[str, Any]) -> dict[str, Any]:
        keys = list(self.action_features)
        safe = {k: float(np.nan_to_num(action.get(k, 0.0))) for k in keys}
        safe = {k: float(np.clip(v, -1.0, 0.1)) for k, v in safe.items()}
        return super().send_action(safe)


class ForgetfulSim(XArm6Sim):
    """Drops a feature it promised."""

    def get_observation(self) -> dict[str, Any]:
        obs = super().get_observation()
        obs.pop("ee.z")
        return obs


class DriftingSim(XArm6Sim):
    """Moves although told to hold still."""

    def send_action(self, action: dict[str, Any]) -> dict[str, Any]:
        return super().send_action({**action, "joint1.pos": float(action["joint1.pos"]) + 0.05})


@pytest.mark.parametrize(
    ("cls", "rule"),
    [
        (SilentClipSim, "must refuse a NaN"),
        (ForgetfulSim, "observation keys"),
        (DriftingSim, "holding position moved the arm"),
    ],
)
def test_contract_catches_broken_backends(cls, rule, tmp_path):
    robot = cls(XArm6SimConfig(calibration_dir=tmp_path))
    with pytest.raises(RobotContractError, match=rule):
        check_robot(robot)
    assert not robot.is_connected  # the checker always disconnects


def test_contract_needs_a_disconnected_robot(tmp_path):
    robot = XArm6Sim(XArm6SimConfig(calibration_dir=tmp_path))
    robot.connect()
    with pytest.raises(RobotContractError, match="not connected yet"):
        check_robot(robot)
    robot.disconnect()
