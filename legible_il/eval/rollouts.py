"""The motions ``legible-il eval`` scores: a policy's rollouts (batched, in lockstep) and the
scripted demonstrator's or a straight-line control's, each from home on given scenes, as
(flange path, joints) pairs sampled at the control rate."""

from __future__ import annotations

import json
from typing import Any

import numpy as np

from legible_il.datasets.schema import (
    EpisodeInfo,
    Source,
    as_point,
    dataset_features,
    observation_values,
    task_string,
)
from legible_il.demonstrator.scripted import (
    ScriptedDemonstrator,
    ScriptedDemonstratorConfig,
    baseline_config,
)
from legible_il.errors import UserError
from legible_il.legibility.clip import ARRIVAL_RADIUS, HOLD_AFTER_ARRIVAL
from legible_il.policies.kinds import policy_folder
from legible_il.policies.rollout import clip_command, policy_actuation, reads_observers
from legible_il.policies.runner import UnknownPolicyType, load_runner
from legible_il.robots.sim import XArm6Sim, XArm6SimConfig

__all__ = ["load_policy", "rollout_demonstrator", "rollout_policy"]


def load_policy(path: str) -> Any:
    """Any LeRobot policy (``legible_mlp``, ``legible_sac``, ACT, Diffusion, ...) with its
    processors, checked against the observation features the simulation provides."""
    folder = policy_folder(path)
    config = folder / "config.json"
    if not config.is_file():
        raise UserError(
            f"--policy {path}: no config.json there; give the run folder of legible-il train "
            "or lerobot-train, or a policy folder (config.json + model.safetensors)"
        )
    try:
        kind = json.loads(config.read_text()).get("type")
    except json.JSONDecodeError as err:
        raise UserError(f"{config} is not valid JSON ({err})") from None

    try:
        runner = load_runner(folder)
    except (UnknownPolicyType, FileNotFoundError) as err:
        raise UserError(f"--policy {path}: {err}") from None
    except Exception as err:  # a broken or mismatched checkpoint
        raise UserError(f"--policy {path}: cannot load its {kind!r} policy ({err})") from None
    provided = {
        k: tuple(v["shape"])
        for k, v in dataset_features(observers=True).items()
        if k.startswith("observation.")
    }
    feats = runner.config.input_features or {}
    wrong = {k: tuple(f.shape) for k, f in feats.items() if provided.get(k) != tuple(f.shape)}
    if wrong:
        raise UserError(
            f"--policy {path}: its {kind!r} policy reads {wrong}, which the simulation does not "
            f"provide (it provides {provided}); images are not rendered for policies"
        )
    action = (runner.config.output_features or {}).get("action")
    if action is None or tuple(action.shape) != (6,):
        shape = None if action is None else tuple(action.shape)
        raise UserError(f"--policy {path}: its action has shape {shape}, the xArm6 takes (6,)")
    return runner


def rollout_policy(
    policy: Any,
    scenes: list[Any],
    *,
    name: str,
    batch: int,
    max_seconds: float,
    observers: tuple[Any, ...] | None = None,
) -> list[tuple[np.ndarray, np.ndarray]]:
    """Batched lockstep rollouts: one policy call per control step for all (a chunking policy
    answers most calls from its action queue). An arm that is done is no longer stepped; its
    last observation stays in the batch, so the batch keeps its size.

    ``observers``: the set a policy trained on observer sets is told (default: each scene's
    viewpoint alone); a policy that reads one viewpoint cannot be told a set."""
    import torch

    # Joint targets for BC, torques for SAC: the robot takes what the policy outputs.
    actuation = policy_actuation(policy)
    with_sets = reads_observers(policy)
    if observers is not None and len(observers) > 1 and not with_sets:
        raise UserError(
            f"--observer-sets: --policy {name} reads one viewpoint; train it on a "
            "dataset recorded for observer sets (generate --viewpoints top+side ...) to tell "
            "it a set, or evaluate the set with --demonstrator"
        )
    paths: list[tuple[np.ndarray, np.ndarray]] = []
    for first in range(0, len(scenes), batch):
        chunk = scenes[first : first + batch]
        robots = [XArm6Sim(XArm6SimConfig(actuation=str(actuation))) for _ in chunk]
        for robot in robots:
            robot.connect()
        infos = [
            EpisodeInfo(
                s.viewpoint,
                as_point(s.goal),
                as_point(s.distractor),
                Source.POLICY,
                observers=tuple(observers or (s.viewpoint,)) if with_sets else (),
            )
            for s in chunk
        ]
        for robot, scene in zip(robots, chunk, strict=True):
            robot.set_scene(scene.goal, scene.distractor)
            robot.reset()
        traces = [[robot.sim.ee_pos] for robot in robots]
        joints = [[robot.sim.qpos] for robot in robots]
        # The clip ends HOLD_AFTER_ARRIVAL after arrival: an arm is stepped until then.
        hz = float(robots[0].config.control_hz)
        hold = round(HOLD_AFTER_ARRIVAL * hz)
        arrived: list[int | None] = [None] * len(robots)
        done = [False] * len(robots)
        policy.reset()  # new episodes: empties ACT's and Diffusion's action queues
        tasks = [task_string(s.viewpoint) for s in chunk]
        for step in range(round(max_seconds * hz)):
            if all(done):
                break
            rows = [
                observation_values(robot.get_observation(), info)
                for robot, info in zip(robots, infos, strict=True)
            ]
            inputs: dict[str, Any] = {
                k: torch.from_numpy(np.stack([r[k] for r in rows])) for k in rows[0]
            }
            inputs["task"] = tasks
            q = policy.select_action(inputs).numpy().astype(float)
            q = clip_command(q, actuation)
            for k, (robot, target, scene) in enumerate(zip(robots, q, chunk, strict=True)):
                if done[k]:
                    continue
                robot.send_action(dict(zip(robot.action_features, target.tolist(), strict=True)))
                traces[k].append(robot.sim.ee_pos)
                joints[k].append(robot.sim.qpos)
                at = arrived[k]
                if at is None and np.linalg.norm(robot.sim.ee_pos - scene.goal) <= ARRIVAL_RADIUS:
                    arrived[k] = at = step
                done[k] = at is not None and step - at >= hold
        paths += [(np.array(t), np.array(j)) for t, j in zip(traces, joints, strict=True)]
        for robot in robots:
            robot.disconnect()
    return paths


def rollout_demonstrator(
    scenes: list[Any], observers: tuple[Any, ...] | None = None, baseline: str | None = None
) -> list[tuple[np.ndarray, np.ndarray]]:
    # Its plan holds at the goal for HOLD_AFTER_ARRIVAL (ScriptedDemonstratorConfig.hold):
    # the clip is all recorded frames.
    """The scripted demonstrator, noise-free, exactly as generate drives it (planning for
    ``observers`` together, when given, instead of each scene's viewpoint), or the
    straight-line control ``baseline`` driven the same way."""
    robot = XArm6Sim(XArm6SimConfig())
    teleop = ScriptedDemonstrator(
        baseline_config(baseline) if baseline else ScriptedDemonstratorConfig()
    )
    robot.connect()
    teleop.connect()
    paths = []
    try:
        for scene in scenes:
            robot.set_scene(scene.goal, scene.distractor)
            robot.reset()
            teleop.start(scene, robot.sim.qpos, observers)
            trace, joints = [robot.sim.ee_pos], [robot.sim.qpos]
            while not teleop.done:
                robot.send_action(teleop.get_action())
                trace.append(robot.sim.ee_pos)
                joints.append(robot.sim.qpos)
            paths.append((np.array(trace), np.array(joints)))
    finally:
        teleop.disconnect()
        robot.disconnect()
    return paths
