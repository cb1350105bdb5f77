"""A torque policy on the (emulated) xArm6: simulated, re-timed to the arm's limit, streamed
through UFACTORY's SDK with nothing for the safety layer to clip."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest
import torch
from helpers.emulated_arm import EmulatedArm

from legible_il.arm.xarm6 import Actuation
from legible_il.policies.replay import STREAM_MARGIN, retime, stream_policy
from legible_il.task.sampling import Scene
from legible_il.task.viewpoint import Viewpoint

SCENE = Scene(
    goal=np.array([0.45, 0.12, 0.05]),
    distractor=np.array([0.45, -0.12, 0.05]),
    viewpoint=Viewpoint.side(),
)


class ReachingTorques(torch.nn.Module):
    """A torque policy that reaches its goal: PD torques towards the goal's joint angles
    (gravity is compensated in the simulation, as on the real controller). It ignores the
    viewpoint, like any fixed controller; what it stands in for is a trained SAC policy."""

    actuation = Actuation.TORQUE

    def __init__(self, q_goal: np.ndarray) -> None:
        super().__init__()
        self.q_goal = torch.tensor(q_goal, dtype=torch.float32)
        self.gain = torch.nn.Parameter(torch.tensor([100.0, 10.0]), requires_grad=False)
        self.config = SimpleNamespace(actuation="torque", input_features={})

    def reset(self) -> None:
        pass

    def select_action(self, batch: dict[str, torch.Tensor]) -> torch.Tensor:
        s = batch["observation.state"][0]
        return (self.gain[0] * (self.q_goal - s[:6]) - self.gain[1] * s[6:12]).unsqueeze(0)


def test_retiming_slows_a_fast_path_to_the_limit_and_leaves_a_slow_one():
    dt = 1 / 30
    fast = np.outer(np.linspace(0.0, 1.0, 11), np.ones(6))  # 3 rad/s per joint
    slowed, factor = retime(fast, dt, max_speed=0.5)
    assert factor == pytest.approx(3.0 / (STREAM_MARGIN * 0.5))
    assert np.abs(np.diff(slowed, axis=0)).max() / dt <= STREAM_MARGIN * 0.5 + 1e-9
    np.testing.assert_allclose(slowed[[0, -1]], fast[[0, -1]])
    slow = np.outer(np.linspace(0.0, 0.01, 11), np.ones(6))
    same, factor = retime(slow, dt, max_speed=0.5)
    assert factor == 1.0 and np.allclose(same, slow)


def test_a_torque_policy_reaches_its_goal_on_the_emulated_arm_with_nothing_clipped(
    emulator: EmulatedArm, tmp_path
):
    from legible_il.eval.rollouts import rollout_demonstrator
    from legible_il.robots.real import XArm6Real, XArm6RealConfig

    ((_, joints),) = rollout_demonstrator([SCENE])
    policy = ReachingTorques(joints[-1])
    robot = XArm6Real(
        XArm6RealConfig(
            ip=emulator.ip,
            shadow=False,
            max_late=0.5,
            max_report_gap=2.0,
            calibration_dir=tmp_path,
        )
    )
    robot.connect()
    try:
        limit = robot.config.safety.max_joint_speed
        done = stream_policy(policy, robot, SCENE, max_speed=limit, max_seconds=4.0)
    finally:
        robot.disconnect()
    assert done.sim_success and done.success, done
    # The safety layer had nothing to clip, slow down or cut, but where the loaded host held
    # the stream thread up (the target moved on meanwhile, and one step was capped).
    assert done.limited - done.limited_late == 0, done
    assert done.slowdown > 1.5  # the simulated motion (up to 180 deg/s) was re-timed
    assert done.streamed_s == pytest.approx(done.simulated_s * done.slowdown, abs=2 / 30)
    targets = np.array([q for _, q in emulator.servo_targets()])
    status = emulator.status()
    assert status["error"] == 0
    assert np.linalg.norm(np.array(status["tcp"][:3]) / 1000 - SCENE.goal) < 0.03
    # What the arm was sent never moved faster than its limit. The SDK sends float32 angles,
    # so a step capped exactly at the limit arrives up to two float32 roundings over it.
    wire = 2 * float(np.spacing(np.float32(np.abs(targets).max())))
    step = np.abs(np.diff(targets, axis=0)).max()
    assert step * robot.config.stream_hz <= limit + wire * robot.config.stream_hz
    assert math.degrees(limit) == pytest.approx(30.0)


def test_rollout_streams_a_saved_sac_policy_to_the_arm_and_records_it(emulator, tmp_path):
    """``rollout --robot xarm6`` of a torque policy (it was refused: servo mode takes
    positions): simulated, streamed, recorded as a policy episode."""
    from lerobot.datasets.lerobot_dataset import LeRobotDataset
    from test_deploy import saved

    from legible_il.deploy.rollout import RolloutConfig, run_rollout

    sac = saved(tmp_path, "sac", "legible_sac")
    cfg = RolloutConfig(
        policy=sac, robot="xarm6", robot_ip=emulator.ip, goal=tuple(SCENE.goal),
        distractor=tuple(SCENE.distractor), max_seconds=0.5, dataset=tmp_path / "runs",
        max_late=0.5, yes=True,
    )  # fmt: skip
    out = run_rollout(cfg)
    (run,) = out["runs"]
    assert set(run["streamed"]) == {
        "reached_in_simulation", "simulated_s", "streamed_s", "slowdown", "limited_periods",
        "limited_after_a_late_period",
    }  # fmt: skip
    assert run["streamed"]["simulated_s"] == pytest.approx(0.5, abs=0.04)
    ds = LeRobotDataset("local/runs", root=tmp_path / "runs")
    assert ds.meta.total_episodes == 1 and ds.meta.robot_type == "legible_il_xarm6_real"
    assert int(ds.hf_dataset["episode.source"][0]) == 2  # policy
