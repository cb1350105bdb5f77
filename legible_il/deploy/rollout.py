"""``legible-il rollout``: run a trained policy on the real xArm6 (or the simulation), after a
confirmation, under the real arm's safety limits, optionally recording each run as a dataset
episode whose source is the policy.

Its config, :class:`legible_il.deploy.config.RolloutConfig`, is light (the command line parses
it at once); this module is not.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from legible_il.datasets.recorder import Recorder, RecorderConfig
from legible_il.datasets.schema import EpisodeInfo, Source, as_point
from legible_il.deploy.config import RolloutConfig
from legible_il.errors import UserError
from legible_il.hub.resolve import hub_source, resolve_policy
from legible_il.policies.kinds import saved_actuation
from legible_il.policies.replay import stream_policy
from legible_il.policies.rollout import load_policy, rollout
from legible_il.robots.real import ArmStoppedError, XArm6Real, XArm6RealConfig
from legible_il.robots.safety import SafetyConfig
from legible_il.robots.settings import validate_real_arm
from legible_il.robots.sim import XArm6Sim, XArm6SimConfig
from legible_il.task.sampling import Scene, TaskConfig, objects_refusal, sample_scene

__all__ = ["RolloutConfig", "confirm", "policy_actuation", "run_rollout"]


def policy_actuation(policy_dir: Path) -> str:
    """'position' or 'torque': what the policy's actions are, decided by its class (see
    :func:`legible_il.policies.kinds.saved_actuation`; a config.json whose ``actuation``
    field disagrees is refused)."""
    return saved_actuation(policy_dir)


def validate(cfg: RolloutConfig) -> None:
    if cfg.robot not in ("sim", "xarm6"):
        raise UserError(f"--robot {cfg.robot!r}: choose 'sim' or 'xarm6' (a real arm)")
    if cfg.episodes < 1 or cfg.max_seconds <= 0:
        raise UserError("--episodes must be at least 1 and --max-seconds positive")
    if (cfg.goal is None) != (cfg.distractor is None):
        raise UserError("give both --goal and --distractor, or neither")
    if (
        cfg.goal is not None
        and cfg.distractor is not None
        and (why := objects_refusal(cfg.goal, cfg.distractor, TaskConfig()))
    ):
        raise UserError(f"--goal / --distractor: {why}")
    if cfg.robot == "xarm6":
        validate_real_arm(cfg.robot_ip, cfg.max_joint_speed, cfg.stream_hz)
        if not cfg.max_late > 0:
            raise UserError(f"--max-late {cfg.max_late}: give a positive number of seconds")
        if cfg.goal is None:
            raise UserError(
                "--robot xarm6 needs --goal X Y Z and --distractor X Y Z: where the physical "
                "objects stand, in metres from the arm's base"
            )
    policy_actuation(cfg.policy)  # a config that disagrees with its class is refused


def confirm(
    cfg: RolloutConfig,
    ask: Callable[[str], str] = input,
    interactive: Callable[[], bool] = lambda: sys.stdin.isatty(),
    source: str | None = None,
) -> None:
    """Ask the operator before the real arm moves; raise UserError unless they type yes.
    ``source``: the Hub repo id, revision and commit the policy was pulled from, if it was."""
    if cfg.yes:
        return
    if not interactive():
        raise UserError(
            "refusing to move the real xArm6 without a confirmation: run in a terminal, "
            "or pass --yes if someone stands at the emergency stop"
        )
    policy = f"the Hub policy {source}, pulled into {cfg.policy}," if source else cfg.policy
    answer = ask(
        f"About to run {policy} on the real xArm6 at {cfg.robot_ip}: {cfg.episodes} run(s) "
        f"of {cfg.max_seconds:g} s from home, joints at most {cfg.max_joint_speed:g} deg/s, "
        f"goal at {cfg.goal}. Keep the emergency stop in reach. Type 'yes' to start: "
    )
    if answer.strip().lower() != "yes":
        raise UserError("not confirmed: nothing moved")


def run_rollout(
    cfg: RolloutConfig,
    make_api: Callable[[str], Any] | None = None,
    ask: Callable[[str], str] = input,
    interactive: Callable[[], bool] = lambda: sys.stdin.isatty(),
) -> dict[str, Any]:
    """Run the policy; returns per-run results (and the dataset, if recorded).

    ``make_api`` replaces UFACTORY's ``XArmAPI`` (tests)."""
    from dataclasses import replace

    cfg = replace(cfg, policy=resolve_policy(cfg.policy))  # a Hub repo id is pulled first
    validate(cfg)
    if cfg.robot == "xarm6":
        confirm(cfg, ask, interactive, source=hub_source(cfg.policy))

    import math

    import numpy as np

    viewpoint = cfg.viewpoint
    try:
        policy = load_policy(str(cfg.policy))
    except Exception as err:  # a broken or mismatched checkpoint: one line, before any motion
        first = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
        raise UserError(f"--policy {cfg.policy}: cannot load it ({first})") from None
    # The real arm takes joint positions: a torque policy's motion is simulated first and
    # its joint path streamed, at a pace within --max-joint-speed (policies/replay.py).
    streamed = cfg.robot == "xarm6" and policy_actuation(cfg.policy) == "torque"
    robot = _make_robot(cfg, make_api)
    recorder = None
    if cfg.dataset is not None:
        recorder = Recorder(RecorderConfig(root=cfg.dataset, robot_type=robot.name))
        recorder.open()
    stopped: tuple[type[BaseException], ...] = ()
    if cfg.robot == "xarm6":
        stopped = (ArmStoppedError,)
    runs = []
    try:
        robot.connect()
        _enable(robot)
        for k in range(cfg.episodes):
            if cfg.goal is not None and cfg.distractor is not None:
                scene = Scene(
                    goal=np.asarray(cfg.goal, float),
                    distractor=np.asarray(cfg.distractor, float),
                    viewpoint=viewpoint,
                )
                seed = -1
            else:
                seed = int(np.random.SeedSequence([cfg.seed, k]).generate_state(1)[0])
                scene = sample_scene(TaskConfig(), viewpoint, seed)
            info = EpisodeInfo(
                viewpoint, as_point(scene.goal), as_point(scene.distractor), Source.POLICY, seed
            )
            on_step = None
            if recorder is not None:
                recorder.start_episode(info)
                on_step = recorder.add_frame
            run: dict[str, Any]
            try:
                if streamed:
                    done = stream_policy(
                        policy, robot, scene, math.radians(cfg.max_joint_speed),
                        cfg.max_seconds, seed=cfg.seed, on_step=on_step,
                    )  # fmt: skip
                    run = {
                        "success": done.success,
                        "steps_to_goal": done.steps_to_goal,
                        "streamed": {
                            "reached_in_simulation": done.sim_success,
                            "simulated_s": round(done.simulated_s, 3),
                            "streamed_s": round(done.streamed_s, 3),
                            "slowdown": round(done.slowdown, 3),
                            "limited_periods": done.limited,
                            "limited_after_a_late_period": done.limited_late,
                        },
                    }
                else:
                    result = rollout(policy, robot, scene, cfg.max_seconds, on_step=on_step)
                    run = {"success": result.success, "steps_to_goal": result.steps_to_goal}
            except stopped as err:
                raise UserError(f"{err}; the run was abandoned (nothing more was sent)") from None
            if recorder is not None:
                recorder.save_episode(success=run["success"])
            runs.append(run)
    finally:
        if robot.is_connected:
            robot.disconnect()
        if recorder is not None:
            recorder.close()
    out: dict[str, Any] = {"robot": cfg.robot, "runs": runs}
    if cfg.dataset is not None:
        out["dataset"] = str(cfg.dataset)
    return out


def _make_robot(cfg: RolloutConfig, make_api: Callable[[str], Any] | None) -> Any:
    if cfg.robot == "sim":
        # Joint targets for a BC policy, torques for an RL one (the simulation takes both).
        return XArm6Sim(XArm6SimConfig(seed=cfg.seed, actuation=policy_actuation(cfg.policy)))
    import math

    real = XArm6RealConfig(
        ip=cfg.robot_ip or "",
        stream_hz=cfg.stream_hz,
        clear_errors=cfg.clear_errors,
        max_late=cfg.max_late,
        safety=SafetyConfig(max_joint_speed=math.radians(cfg.max_joint_speed)),
        shadow=True,  # motion is enabled once connected, after the checks of connect()
    )
    return XArm6Real(real, make_api=make_api)


def _enable(robot: Any) -> None:
    if hasattr(robot, "enable_motion"):
        robot.enable_motion()
