"""legible-il rollout: a policy on the real arm's code path (XArm6Real through UFACTORY's SDK
against the xArm controller emulator) or the simulation, the confirmation, the refusals, the
recorded episode, and a trained policy reaching its goal through the command line."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any, cast

import numpy as np
import pytest
from emulated_arm import EmulatedArm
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


def test_confirmed_run_on_the_emulated_arm_is_recorded_as_a_policy_episode(
    policy_dir, tmp_path, emulator: EmulatedArm
):
    answers = []
    cfg = RolloutConfig(
        policy=policy_dir, robot="xarm6", robot_ip=emulator.ip, goal=GOAL, distractor=DISTRACTOR,
        max_seconds=0.4, dataset=tmp_path / "runs", max_joint_speed=10.0, max_late=0.5,
    )  # fmt: skip  # slow: an untrained policy's random moves must not fold the wrist in
    out = run_rollout(cfg, ask=lambda q: answers.append(q) or "yes", interactive=lambda: True)
    assert answers and "Keep the emergency stop in reach" in answers[0]
    assert len(out["runs"]) == 1
    targets = np.array([q for _, q in emulator.servo_targets()])
    assert len(targets) > 20  # streamed through the real backend and the SDK
    extremes = np.degrees([targets.min(axis=0), targets.max(axis=0)]).round(1).tolist()
    assert emulator.status()["mode"] == 0, (emulator.status(), extremes, emulator.commands()[-12:])
    speeds = np.abs(np.diff(targets, axis=0)).max() * 100
    assert speeds <= np.radians(10.0) + 1e-5
    assert emulator.status()["error"] == 0

    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    ds = LeRobotDataset("local/runs", root=tmp_path / "runs")
    assert ds.meta.total_episodes == 1 and ds.meta.robot_type == "legible_il_xarm6_real"
    assert ds.num_frames == 12  # 0.4 s at 30 Hz
    item = cast(dict[str, Any], ds[0])
    assert item["episode.source"].item() == 2  # policy
    np.testing.assert_allclose(item["observation.goal"].numpy(), GOAL, atol=1e-6)


def test_the_command_rolls_a_trained_policy_out_to_its_goal_on_the_emulated_arm(
    trained_policy, tmp_path, emulator: EmulatedArm
):
    """``legible-il rollout --robot xarm6 --robot-ip`` unchanged, the real SDK on the wire: the
    behaviour-cloned policy reaches a held-out goal; the SDK's status lines go to stderr."""
    from legible_il.task.sampling import TaskConfig, sample_scene
    from legible_il.task.viewpoint import Viewpoint

    run_dir, _ = trained_policy
    scene = sample_scene(TaskConfig(), Viewpoint.parse("top"), 2024)

    def xyz(point: np.ndarray) -> list[str]:
        return [f"{v:.4f}" for v in point]

    out = subprocess.run(
        [sys.executable, "-m", "legible_il.cli", "rollout", "--robot", "xarm6",
         "--robot-ip", emulator.ip, "--policy", str(run_dir / "policy"), "--viewpoint", "top",
         "--goal", *xyz(scene.goal), "--distractor", *xyz(scene.distractor),
         "--max-joint-speed", "60", "--max-seconds", "12", "--max-late", "0.5", "--yes"],
        stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=300,
        env={**os.environ, "MUJOCO_GL": "egl"},
    )  # fmt: skip
    assert out.returncode == 0, out.stderr[-3000:]
    # LeRobot prints "Loading weights ..." before it; the SDK's lines are all on stderr.
    result = json.loads(out.stdout[out.stdout.index("{\n") :])
    assert result["robot"] == "xarm6" and result["runs"][0]["success"], (result, out.stderr[-3000:])
    assert "ROBOT_IP" in out.stderr and "ROBOT_IP" not in out.stdout
    status = emulator.status()
    assert status["servo_commands"] > 100 and status["error"] == 0 and status["mode"] == 0
    assert np.linalg.norm(np.array(status["tcp"][:3]) / 1000 - scene.goal) < 0.05


def test_simulated_run_needs_no_confirmation(policy_dir):
    out = run_rollout(RolloutConfig(policy=policy_dir, max_seconds=0.2), interactive=lambda: False)
    assert len(out["runs"]) == 1 and out["robot"] == "sim"
