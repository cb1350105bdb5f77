"""``check_robot``: the contract every legible-il robot backend must pass, simulated or real.

In the spirit of Gymnasium's ``check_env``: it drives the robot through its life cycle and
raises :class:`RobotContractError` naming the first broken rule. It moves the arm only by
commanding the position it already holds, so it is safe to run against a real arm's
(faked or shadowed) SDK.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from lerobot.robots.robot import Robot
from lerobot.utils.errors import DeviceAlreadyConnectedError, DeviceNotConnectedError

from legible_il.arm.xarm6 import JOINT_LIMITS, JOINT_NAMES
from legible_il.errors import LegibleILError

__all__ = ["RobotContractError", "check_robot"]


class RobotContractError(LegibleILError, AssertionError):
    """A robot backend broke the legible-il robot contract."""


def _require(cond: bool, rule: str) -> None:
    if not cond:
        raise RobotContractError(rule)


def _check_features(feats: Any, what: str) -> None:
    _require(isinstance(feats, dict) and len(feats) > 0, f"{what} must be a non-empty dict")
    for key, kind in feats.items():
        _require(isinstance(key, str), f"{what} key {key!r} must be a str")
        ok = kind is float or (
            isinstance(kind, tuple) and len(kind) == 3 and all(isinstance(n, int) for n in kind)
        )
        _require(ok, f"{what}[{key!r}] = {kind!r}: must be float or an (h, w, c) shape")


def _check_observation(robot: Robot, obs: Any) -> None:
    feats = robot.observation_features
    _require(isinstance(obs, dict), "get_observation() must return a dict")
    _require(set(obs) == set(feats), f"observation keys {sorted(obs)} != features {sorted(feats)}")
    for key, kind in feats.items():
        value = obs[key]
        if kind is float:
            _require(
                isinstance(value, float | np.floating) and math.isfinite(float(value)),
                f"observation[{key!r}] = {value!r} must be a finite float",
            )
        else:
            _require(
                isinstance(value, np.ndarray) and value.shape == kind and value.dtype == np.uint8,
                f"observation[{key!r}] must be a uint8 array of shape {kind}",
            )


def _hold_action(robot: Robot, obs: dict[str, Any]) -> dict[str, float]:
    """An action that keeps the arm where it is: current positions, or zero torques."""
    action = {}
    for key in robot.action_features:
        joint, _, kind = key.rpartition(".")
        action[key] = float(obs[f"{joint}.pos"]) if kind == "pos" else 0.0
    return action


def check_robot(robot: Robot, steps: int = 5) -> None:
    """Run the contract on a robot that is not yet connected; leaves it disconnected."""
    _require(not robot.is_connected, "check_robot needs a robot that is not connected yet")
    _require(isinstance(getattr(type(robot), "name", None), str), "Robot.name must be a str")
    # Features are readable before connecting (LeRobot builds datasets from them).
    _check_features(robot.observation_features, "observation_features")
    _check_features(robot.action_features, "action_features")
    for j in JOINT_NAMES:
        _require(f"{j}.pos" in robot.observation_features, f"observation lacks {j}.pos")
    _require(len(robot.action_features) == len(JOINT_NAMES), "one action per xArm6 joint")

    zeros = dict.fromkeys(robot.action_features, 0.0)
    for call in (robot.get_observation, lambda: robot.send_action(zeros)):
        try:
            call()
        except DeviceNotConnectedError:
            pass
        else:
            raise RobotContractError("I/O before connect() must raise DeviceNotConnectedError")

    robot.connect()
    try:
        _require(robot.is_connected, "is_connected must be True after connect()")
        _require(robot.is_calibrated, "is_calibrated must be True after connect()")
        try:
            robot.connect()
        except DeviceAlreadyConnectedError:
            pass
        else:
            raise RobotContractError("a second connect() must raise DeviceAlreadyConnectedError")

        obs = robot.get_observation()
        _check_observation(robot, obs)
        q0 = np.array([obs[f"{j}.pos"] for j in JOINT_NAMES])
        _require(
            bool(np.all((q0 >= JOINT_LIMITS[:, 0] - 1e-3) & (q0 <= JOINT_LIMITS[:, 1] + 1e-3))),
            f"joint positions {q0.round(4).tolist()} lie outside the xArm6 joint limits",
        )

        hold = _hold_action(robot, obs)
        for _ in range(steps):
            sent = robot.send_action(hold)
            _require(
                isinstance(sent, dict) and set(sent) == set(robot.action_features),
                "send_action() must return the action sent, keyed like action_features",
            )
            _require(
                all(math.isfinite(float(v)) for v in sent.values()),
                "send_action() returned a non-finite value",
            )
        obs = robot.get_observation()
        _check_observation(robot, obs)
        q1 = np.array([obs[f"{j}.pos"] for j in JOINT_NAMES])
        _require(
            float(np.abs(q1 - q0).max()) < 0.02,
            f"holding position moved the arm by {np.abs(q1 - q0).max():.4f} rad",
        )

        first = next(iter(robot.action_features))
        for bad, why in ((float("nan"), "a NaN"), (1e3, "an out-of-range")):
            try:
                robot.send_action({**hold, first: bad})
            except ValueError as err:
                _require(
                    first.split(".")[0] in str(err),
                    f"the error for {why} {first} must name the joint: {err}",
                )
            else:
                raise RobotContractError(f"send_action() must refuse {why} {first} (ValueError)")
        try:
            robot.send_action({k: v for k, v in hold.items() if k != first})
        except ValueError:
            pass
        else:
            raise RobotContractError("send_action() must refuse an action that lacks a joint")
    finally:
        robot.disconnect()
    _require(not robot.is_connected, "is_connected must be False after disconnect()")
