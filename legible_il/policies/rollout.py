"""Run a policy on an xArm6 (simulated or real): one episode per scene, the end-effector path
out. The loop uses only the LeRobot robot interface (observation in, action out), so the same
code drives :class:`~legible_il.robots.sim.XArm6Sim` and
:class:`~legible_il.robots.real.XArm6Real`."""

from __future__ import annotations

import contextlib
import importlib
import json
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
from lerobot.policies.pretrained import PreTrainedPolicy
from lerobot.robots.robot import Robot

from legible_il.arm.xarm6 import EFFORT_LIMITS, JOINT_LIMITS, Actuation
from legible_il.datasets.schema import (
    OBSERVERS,
    EpisodeInfo,
    Source,
    as_point,
    observation_values,
)
from legible_il.errors import UserError
from legible_il.policies.kinds import POLICY_CLASSES
from legible_il.policies.runner import PolicyRunner
from legible_il.task.reward import success
from legible_il.task.sampling import Scene, TaskConfig

__all__ = [
    "POLICY_CLASSES",
    "NonFiniteActionError",
    "Rollout",
    "check_finite",
    "clip_command",
    "load_policy",
    "policy_actuation",
    "policy_type",
    "reads_observers",
    "robot_actuation",
    "rollout",
]


@dataclass(frozen=True)
class Rollout:
    """What one episode did."""

    ee_path: np.ndarray
    """(T, 3) flange positions, one per control step, the start included."""
    success: bool
    """Reached the goal (3 cm) at any step."""
    steps_to_goal: int | None
    """Control steps until the goal was first reached."""


def policy_type(path: str | Path) -> str | None:
    """The ``type`` in a policy folder's config.json."""
    return json.loads((Path(path) / "config.json").read_text()).get("type")


def load_policy(path: str, device: str = "cpu") -> Any:
    """A saved policy (the folder holding config.json and model.safetensors), of the class
    its config's ``type`` names (see :data:`POLICY_CLASSES`)."""
    kind = policy_type(path)
    if kind not in POLICY_CLASSES:
        raise ValueError(f"{path}: a {kind!r} policy; legible-il runs {sorted(POLICY_CLASSES)}")
    module, name = POLICY_CLASSES[kind]
    cls: type[PreTrainedPolicy] = getattr(importlib.import_module(module), name)
    # strict: a checkpoint missing a weight must fail, not run with a fresh initialisation.
    # LeRobot prints "Loading weights from local directory" on stdout, where the commands
    # print their JSON result: send it to stderr.
    with contextlib.redirect_stdout(sys.stderr):
        policy = cls.from_pretrained(path, strict=True)
    return policy.to(device).eval()


def policy_actuation(policy: Any) -> Actuation:
    """What the policy's action is, as its class declares it: joint position targets (BC) or
    torques (SAC). A policy between its processors (a ``PolicyRunner``) is judged by the policy
    inside. A class that declares nothing (LeRobot's ACT, Diffusion, ...) trained on
    legible-il datasets, whose ``action`` is joint position targets, outputs positions. Raises
    ValueError for a config that says otherwise (a config field never decides how the arm is
    driven)."""
    inner = policy.policy if isinstance(policy, PolicyRunner) else policy
    declared_by_class = getattr(type(inner), "actuation", None)
    actuation = (
        declared_by_class if isinstance(declared_by_class, Actuation) else Actuation.POSITION
    )
    declared = getattr(inner.config, "actuation", actuation)
    if declared != actuation:
        raise ValueError(
            f"the policy's config says actuation {declared!r}, but {type(inner).__name__} "
            f"outputs {actuation} commands; refusing it"
        )
    return actuation


def reads_observers(policy: Any) -> bool:
    """Whether the policy was trained on observer sets (it reads ``observation.observers``)."""
    return OBSERVERS in (getattr(policy.config, "input_features", None) or {})


def robot_actuation(robot: Any) -> Actuation:
    """What the robot's ``send_action`` takes, from its action feature names."""
    torque = all(k.endswith(".effort") for k in robot.action_features)
    return Actuation.TORQUE if torque else Actuation.POSITION


class NonFiniteActionError(UserError):
    """The policy output NaN or infinity: nothing of it was sent (a broken checkpoint, or
    inputs far outside what it was trained on)."""


def check_finite(command: np.ndarray, step: int | None = None) -> None:
    """Raise :class:`NonFiniteActionError` unless every value of ``command`` is finite."""
    bad = ~np.isfinite(command)
    if bad.any():
        at = "" if step is None else f" at step {step}"
        raise NonFiniteActionError(
            f"the policy output a non-finite action{at} ({np.asarray(command).tolist()}): the "
            "run was stopped and the arm holds its position; nothing of that action was sent "
            "(check the policy: a broken checkpoint, or observations it was not trained on)"
        )


def clip_command(command: np.ndarray, actuation: Actuation) -> np.ndarray:
    """Into the joint limits (position) or the effort limits (torque). A non-finite value is
    refused first (:class:`NonFiniteActionError`): clipped, +inf would become a joint limit."""
    check_finite(command)
    if actuation is Actuation.TORQUE:
        return np.clip(command, -EFFORT_LIMITS, EFFORT_LIMITS)
    return np.clip(command, JOINT_LIMITS[:, 0], JOINT_LIMITS[:, 1])


def _hold(robot: Robot, obs: dict[str, Any], actuation: Actuation) -> None:
    """Hold the arm still: its measured joints as the target (position), or no torque beyond
    the gravity compensation, the joints' damping stopping it (torque, simulation only)."""
    if actuation is Actuation.POSITION:
        held = [float(obs[k]) for k in robot.action_features]
    else:
        held = [0.0] * len(robot.action_features)
    robot.send_action(dict(zip(robot.action_features, held, strict=True)))


def _ee(obs: dict[str, Any]) -> np.ndarray:
    return np.array([obs["ee.x"], obs["ee.y"], obs["ee.z"]])


def rollout(
    policy: Any,
    robot: Robot,
    scene: Scene,
    max_seconds: float = 8.0,
    stop_at_goal: bool = True,
    on_step: Callable[[dict[str, Any], dict[str, Any]], None] | None = None,
) -> Rollout:
    """Reset the arm to home in ``scene`` and let ``policy`` drive it (told ``scene.viewpoint``).

    The robot needs ``reset()``, ``set_scene(goal, distractor)`` and ``config.control_hz``
    besides LeRobot's interface, and must take the policy's kind of action (joint positions,
    or torques: ``XArm6SimConfig(actuation="torque")``). ``on_step(obs, action)`` sees each
    observation and the action sent on it (a recorder's frame)."""
    actuation = policy_actuation(policy)
    if robot_actuation(robot) is not actuation:
        raise ValueError(
            f"the policy outputs {actuation} commands but the robot takes "
            f"{list(robot.action_features)}; connect it with actuation='{actuation}'"
        )
    robot.reset()  # pyright: ignore[reportAttributeAccessIssue]
    robot.set_scene(scene.goal, scene.distractor)  # pyright: ignore[reportAttributeAccessIssue]
    policy.reset()
    info = EpisodeInfo(
        scene.viewpoint,
        as_point(scene.goal),
        as_point(scene.distractor),
        Source.POLICY,
        observers=(scene.viewpoint,) if reads_observers(policy) else (),
    )
    radius = TaskConfig().success_radius
    device = next(policy.parameters()).device
    obs = robot.get_observation()
    path = [_ee(obs)]
    reached: int | None = None
    control_hz = float(robot.config.control_hz)  # pyright: ignore[reportAttributeAccessIssue]
    for step in range(round(max_seconds * control_hz)):
        values = observation_values(obs, info)
        batch = {k: torch.from_numpy(v).unsqueeze(0).to(device) for k, v in values.items()}
        q = policy.select_action(batch)[0].cpu().numpy().astype(float)
        if not np.isfinite(q).all():  # before any clipping: stop, holding where the arm is
            _hold(robot, obs, actuation)
            check_finite(q, step)
        q = clip_command(q, actuation)
        sent = robot.send_action(dict(zip(robot.action_features, q.tolist(), strict=True)))
        if on_step is not None:
            on_step(obs, sent)
        obs = robot.get_observation()
        path.append(_ee(obs))
        if reached is None and success(path[-1], scene.goal, radius):
            reached = step + 1
            if stop_at_goal:
                break
    return Rollout(ee_path=np.array(path), success=reached is not None, steps_to_goal=reached)
