"""legible-il rollout: a policy on the real arm's code path (XArm6Real over FakeXArmAPI) or the
simulation, the confirmation, the refusals, and the recorded episode."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any, cast

import numpy as np
import pytest
from fake_arms import Fakes

from legible_il.errors import UserError
from legible_il.policies.deploy import RolloutConfig, policy_actuation, run_rollout

GOAL, DISTRACTOR = (0.45, 0.1, 0.05), (0.45, -0.1, 0.05)


@pytest.fixture(scope="module")
def policy_dir(tmp_path_factory) -> Path:
    """An untrained (random) legible_mlp: enough to drive the loop, not to reach anything."""
    from legible_il.policies.mlp import LegibleMLPConfig, LegibleMLPPolicy

    out = tmp_path_factory.mktemp("policy") / "policy"
    LegibleMLPPolicy(LegibleMLPConfig(hidden=(8,), device="cpu")).save_pretrained(out)
    return out


def real(policy: Path, **kw) -> RolloutConfig:
    return RolloutConfig(
        policy=policy, robot="xarm6", robot_ip="192.0.2.1", goal=GOAL, distractor=DISTRACTOR, **kw
    )


def test_refused_without_a_terminal_and_nothing_is_connected(policy_dir):
    fakes = Fakes()
    with pytest.raises(UserError, match="without a confirmation"):
        run_rollout(real(policy_dir), make_api=fakes, interactive=lambda: False)
    with pytest.raises(UserError, match="not confirmed"):
        run_rollout(real(policy_dir), make_api=fakes, ask=lambda _: "n", interactive=lambda: True)
    assert fakes.made == []


def test_the_command_refuses_without_a_terminal(policy_dir):
    out = subprocess.run(
        [sys.executable, "-m", "legible_il.cli", "rollout", "--robot", "xarm6", "--robot-ip",
         "192.0.2.1", "--policy", str(policy_dir), "--goal", "0.45", "0.1", "0.05",
         "--distractor", "0.45", "-0.1", "0.05"],
        stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=120,
        env={**os.environ, "MUJOCO_GL": "egl"},
    )  # fmt: skip
    assert out.returncode == 2
    assert "without a confirmation" in out.stderr and "Traceback" not in out.stderr


def test_a_torque_policy_is_refused_on_the_real_arm(policy_dir, tmp_path):
    torque = tmp_path / "torque"
    torque.mkdir()
    cfg = json.loads((policy_dir / "config.json").read_text())
    (torque / "config.json").write_text(json.dumps({**cfg, "actuation": "torque"}))
    assert policy_actuation(torque) == "torque" and policy_actuation(policy_dir) == "position"
    with pytest.raises(UserError, match="servo mode"):
        run_rollout(real(torque, yes=True), make_api=Fakes())


def test_the_real_arm_needs_the_objects_positions(policy_dir):
    cfg = RolloutConfig(policy=policy_dir, robot="xarm6", robot_ip="192.0.2.1", yes=True)
    with pytest.raises(UserError, match="--goal"):
        run_rollout(cfg, make_api=Fakes())


def test_confirmed_run_on_the_fake_arm_is_recorded_as_a_policy_episode(policy_dir, tmp_path):
    fakes = Fakes()
    answers = []
    cfg = real(policy_dir, max_seconds=0.4, dataset=tmp_path / "runs", max_joint_speed=60.0)
    out = run_rollout(
        cfg, make_api=fakes, ask=lambda q: answers.append(q) or "yes", interactive=lambda: True
    )
    assert answers and "Keep the emergency stop in reach" in answers[0]
    assert len(out["runs"]) == 1
    fake = fakes.fake
    assert len(fake.servo_calls) > 20  # streamed through the real backend
    assert fake.mode == 0  # and left in position mode
    speeds = np.abs(np.diff([q for _, q in fake.servo_calls], axis=0)).max() * 100
    assert speeds <= np.radians(60.0) + 1e-9

    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    ds = LeRobotDataset("local/runs", root=tmp_path / "runs")
    assert ds.meta.total_episodes == 1 and ds.meta.robot_type == "legible_il_xarm6_real"
    assert ds.num_frames == 12  # 0.4 s at 30 Hz
    item = cast(dict[str, Any], ds[0])
    assert item["episode.source"].item() == 2  # policy
    np.testing.assert_allclose(item["observation.goal"].numpy(), GOAL, atol=1e-6)


def test_simulated_run_needs_no_confirmation(policy_dir):
    out = run_rollout(RolloutConfig(policy=policy_dir, max_seconds=0.2), interactive=lambda: False)
    assert len(out["runs"]) == 1 and out["robot"] == "sim"
