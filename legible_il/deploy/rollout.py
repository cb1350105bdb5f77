"""``legible-il rollout``: run a trained policy on the real xArm6 (or the simulation), after a
confirmation, under the real arm's safety limits, optionally recording each run as a dataset
episode whose source is the policy.

This module is light (the command line parses its options at once); :func:`run_rollout`
imports torch, MuJoCo, LeRobot and the xArm SDK when it runs.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from legible_il.errors import UserError
from legible_il.robots.settings import validate_real_arm

__all__ = ["RolloutConfig", "confirm", "policy_actuation", "run_rollout"]


@dataclass(frozen=True)
class RolloutConfig:
    """Run a trained policy on the real xArm6 or the simulated one (the paper's real-world
    IL run), after a confirmation on the real arm."""

    policy: Path
    """Policy folder (holding config.json and model.safetensors, e.g. outputs/bc/policy, or a
    train run folder), or a Hub repo id (user/name), pulled on demand."""
    robot: str = "sim"
    """'sim' (the simulated xArm6) or 'xarm6' (a real one, at --robot-ip)."""
    robot_ip: str | None = None
    """The real xArm6 controller's address."""
    viewpoint: str = "top"
    """Observer viewpoint the policy is told: 'top', 'side' or 'AZ,EL' in degrees."""
    goal: tuple[float, float, float] | None = None
    """Where the goal object stands, m (world frame: base on the table, x forward). Needed on
    the real arm; in simulation a scene is sampled when it is not given."""
    distractor: tuple[float, float, float] | None = None
    """Where the distractor stands, m."""
    episodes: int = 1
    """How many runs (each from home)."""
    seed: int = 0
    """Seed of the sampled simulation scenes."""
    max_seconds: float = 8.0
    """Length of a run, s."""
    dataset: Path | None = None
    """Record every run as an episode (source: policy) of this dataset (no video)."""
    yes: bool = False
    """Skip the confirmation on the real arm (needed without a terminal)."""
    max_joint_speed: float = 30.0
    """Real arm: fastest any joint is commanded to move, deg/s."""
    stream_hz: float = 100.0
    """Real arm: servo command rate, Hz (at most 250)."""
    clear_errors: bool = False
    """Real arm: clear the controller's standing errors and warnings at connect."""
    max_late: float = 0.05
    """Real arm: a stream cycle later than this (s) stops the arm (as record's --max-late)."""


def policy_actuation(policy_dir: Path) -> str:
    """'position' or 'torque': what the policy's actions are, decided by its class (see
    :func:`legible_il.policies.kinds.saved_actuation`; a config.json whose ``actuation``
    field disagrees is refused)."""
    from legible_il.policies.kinds import saved_actuation

    return saved_actuation(policy_dir)


def validate(cfg: RolloutConfig) -> None:
    from legible_il.task.viewpoint import Viewpoint, ViewpointError

    if cfg.robot not in ("sim", "xarm6"):
        raise UserError(f"--robot {cfg.robot!r}: choose 'sim' or 'xarm6' (a real arm)")
    try:
        Viewpoint.parse(cfg.viewpoint)
    except ViewpointError as err:
        raise UserError(f"--viewpoint: {err}") from None
    if cfg.episodes < 1 or cfg.max_seconds <= 0:
        raise UserError("--episodes must be at least 1 and --max-seconds positive")
    if (cfg.goal is None) != (cfg.distractor is None):
        raise UserError("give both --goal and --distractor, or neither")
    if cfg.goal is not None and cfg.distractor is not None:
        from legible_il.task.sampling import TaskConfig, objects_refusal

        if why := objects_refusal(cfg.goal, cfg.distractor, TaskConfig()):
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

    from legible_il.hub.resolve import hub_source, resolve_policy

    cfg = replace(cfg, policy=resolve_policy(cfg.policy))  # a Hub repo id is pulled first
    validate(cfg)
    if cfg.robot == "xarm6":
        confirm(cfg, ask, interactive, source=hub_source(cfg.policy))

    import math

    import numpy as np

    from legible_il.datasets.schema import EpisodeInfo, Source, as_point
    from legible_il.policies.rollout import load_policy, rollout
    from legible_il.task.sampling import Scene, TaskConfig, sample_scene
    from legible_il.task.viewpoint import Viewpoint

    viewpoint = Viewpoint.parse(cfg.viewpoint)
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
        from legible_il.datasets.recorder import Recorder, RecorderConfig

        recorder = Recorder(RecorderConfig(root=cfg.dataset, robot_type=robot.name))
        recorder.open()
    stopped: tuple[type[BaseException], ...] = ()
    if cfg.robot == "xarm6":
        from legible_il.robots.real import ArmStoppedError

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
                    from legible_il.policies.replay import stream_policy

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
        from legible_il.robots.sim import XArm6Sim, XArm6SimConfig

        # Joint targets for a BC policy, torques for an RL one (the simulation takes both).
        return XArm6Sim(XArm6SimConfig(seed=cfg.seed, actuation=policy_actuation(cfg.policy)))
    import math

    from legible_il.robots.real import XArm6Real, XArm6RealConfig
    from legible_il.robots.safety import SafetyConfig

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
