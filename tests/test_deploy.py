"""legible-il rollout: a policy on the real arm's code path (XArm6Real through UFACTORY's SDK
against the xArm controller emulator) or the simulation, the confirmation, the refusals, the
recorded episode, and a trained policy reaching its goal through the command line."""

from __future__ import annotations

import importlib
import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any, cast

import numpy as np
import pytest
import torch
from helpers.emulated_arm import EmulatedArm
from helpers.fake_arms import Fakes

from legible_il.arm.xarm6 import HOME_QPOS
from legible_il.deploy.rollout import RolloutConfig, policy_actuation, run_rollout
from legible_il.errors import UserError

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


def saved(tmp_path: Path, name: str, kind: str, **config_fields: Any) -> Path:
    """A saved untrained policy of ``kind``, its config.json changed by ``config_fields``
    (as a hand edit, or a Hub repo, can change it)."""
    if kind == "legible_sac":
        from legible_il.policies.sac import LegibleSACConfig, LegibleSACPolicy

        policy: Any = LegibleSACPolicy(LegibleSACConfig(hidden=(8,), device="cpu"))
    else:
        from legible_il.policies.mlp import LegibleMLPConfig, LegibleMLPPolicy

        policy = LegibleMLPPolicy(LegibleMLPConfig(hidden=(8,), device="cpu"))
    out = tmp_path / name
    policy.save_pretrained(out)
    if config_fields:
        cfg = json.loads((out / "config.json").read_text())
        (out / "config.json").write_text(json.dumps({**cfg, **config_fields}))
    return out


def test_actuation_comes_from_the_policy_class_and_a_disagreeing_config_is_refused(tmp_path):
    from legible_il.policies.kinds import POLICY_ACTUATION, POLICY_CLASSES
    from legible_il.policies.rollout import load_policy
    from legible_il.policies.rollout import policy_actuation as loaded_actuation

    sac = saved(tmp_path, "sac", "legible_sac")
    assert policy_actuation(sac) == "torque"
    assert policy_actuation(saved(tmp_path, "bc", "legible_mlp")) == "position"
    for kind, (module, name) in POLICY_CLASSES.items():  # the light table agrees with the class
        cls = getattr(importlib.import_module(module), name)
        assert cls.actuation == POLICY_ACTUATION[kind]
    # A SAC policy whose config.json claims position actuation is refused: N m are no radians
    # (a true torque policy is simulated and its joint path streamed: test_replay.py).
    fakes = Fakes()
    relabelled = saved(tmp_path, "sac_says_position", "legible_sac", actuation="position")
    with pytest.raises(UserError, match=r"'actuation' field says 'position'.*joint torques"):
        run_rollout(real(relabelled, yes=True), make_api=fakes)
    with pytest.raises(UserError, match="'actuation' field says 'position'"):
        run_rollout(RolloutConfig(policy=relabelled, max_seconds=0.2))  # in simulation too
    bc_says_torque = saved(tmp_path, "bc_says_torque", "legible_mlp", actuation="torque")
    with pytest.raises(UserError, match="'actuation' field says 'torque'"):
        policy_actuation(bc_says_torque)
    assert fakes.made == []  # nothing was connected
    # Loaded in memory, the class decides too; a config changed after loading is refused.
    policy = load_policy(str(sac))
    assert str(loaded_actuation(policy)) == "torque"
    policy.config.actuation = "position"
    with pytest.raises(ValueError, match="outputs torque commands"):
        loaded_actuation(policy)
    with pytest.raises(ValueError, match="only 'torque'"):
        load_policy(str(relabelled))


def test_a_non_finite_action_stops_the_run_and_the_arm_holds_still(tmp_path):
    from legible_il.policies.mlp import LegibleMLPConfig, LegibleMLPPolicy

    broken = LegibleMLPPolicy(LegibleMLPConfig(hidden=(8,), device="cpu"))
    broken.step_mean[1] = float("inf")  # joint 2's target: +inf (clipped, its upper limit)
    broken.save_pretrained(tmp_path / "broken")
    fakes = Fakes()
    cfg = real(tmp_path / "broken", yes=True, max_seconds=1.0, dataset=tmp_path / "runs")
    with pytest.raises(UserError, match=r"non-finite action at step 0.*holds its position"):
        run_rollout(cfg, make_api=fakes)
    fake = fakes.fake
    targets = np.array([q for _, q in fake.servo_calls])
    assert len(targets) > 0 and np.isfinite(targets).all()
    # Held where it stood (home, where the run starts), not sent towards joint 2's limit.
    np.testing.assert_allclose(targets, np.tile(HOME_QPOS, (len(targets), 1)), atol=1e-6)
    assert fake.mode == 0  # left in position mode, as after any run
    assert not (tmp_path / "runs" / "data").exists()  # the stopped run was not saved
    # Before any clipping, wherever commands are clipped (eval's batched loop too).
    from legible_il.arm.xarm6 import Actuation
    from legible_il.policies.rollout import NonFiniteActionError, clip_command

    with pytest.raises(NonFiniteActionError):
        clip_command(np.array([0.0, np.inf, 0.0, 0.0, 0.0, 0.0]), Actuation.POSITION)
    # A torque policy's NaN in simulation: stopped too (no torque beyond gravity compensation).
    from legible_il.policies.sac import LegibleSACConfig, LegibleSACPolicy

    sac = LegibleSACPolicy(LegibleSACConfig(hidden=(8,), device="cpu"))
    with torch.no_grad():
        sac.mu.bias[0] = float("nan")
    sac.save_pretrained(tmp_path / "nan_sac")
    with pytest.raises(UserError, match="non-finite action at step 0"):
        run_rollout(RolloutConfig(policy=tmp_path / "nan_sac", max_seconds=0.2))


def test_the_real_arm_needs_the_objects_positions(policy_dir):
    cfg = RolloutConfig(policy=policy_dir, robot="xarm6", robot_ip="192.0.2.1", yes=True)
    with pytest.raises(UserError, match="--goal"):
        run_rollout(cfg, make_api=Fakes())


@pytest.mark.parametrize(
    ("goal", "distractor", "message"),
    [
        ((5.0, 5.0, 5.0), DISTRACTOR, "the goal .* out of reach"),
        (GOAL, (0.45, 0.1, -0.2), "the distractor .* below the table"),
        ((float("nan"),) * 3, DISTRACTOR, "the goal .* not a finite point"),
        (GOAL, GOAL, "the goal and the distractor are 0.000 m apart: keep them at least 0.12"),
    ],
)
def test_objects_no_scene_could_hold_are_refused_before_anything_moves(
    policy_dir, goal, distractor, message
):
    for robot in ("sim", "xarm6"):
        fakes = Fakes()
        cfg = RolloutConfig(
            policy=policy_dir, robot=robot, robot_ip="192.0.2.1", goal=goal,
            distractor=distractor, yes=True,
        )  # fmt: skip
        with pytest.raises(UserError, match=f"--goal / --distractor: {message}"):
            run_rollout(cfg, make_api=fakes)
        assert fakes.made == []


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


def _arm_that(fault: str, emulator: EmulatedArm) -> str:
    """The address of an arm with ``fault``: unreachable, a standing error, or an X8 arm."""
    if fault == "unreachable":
        return "127.0.0.254"  # nothing listens there
    if fault == "error":
        emulator.call("error", code=22)
    else:
        emulator.reset(arm_type=8)
    return emulator.ip


OBJECTS = ["--goal", "0.45", "0.1", "0.05", "--distractor", "0.45", "-0.1", "0.05"]


@pytest.mark.parametrize(
    ("fault", "message"),
    [
        ("unreachable", "cannot reach the xArm at '127.0.0.254'"),
        ("error", "the xArm reports error 22 (Self-Collision"),
        ("x8", "xArm type 8: joint 3 runs the other way"),
    ],
)
def test_a_real_arm_that_cannot_be_driven_is_one_line_and_exit_2(
    fault, message, policy_dir, emulator, capsys
):
    from legible_il.cli import main

    arm = ["--robot", "xarm6", "--robot-ip", _arm_that(fault, emulator)]
    rc = main(["rollout", *arm, "--policy", str(policy_dir), *OBJECTS, "--yes"])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and err[-1].startswith(f"legible-il: error: {message}"), err


def test_the_record_command_reports_a_refused_arm_in_one_line(emulator, capsys, tmp_path):
    from legible_il.cli import main

    arm = ["--robot", "xarm6", "--robot-ip", _arm_that("x8", emulator)]
    port = ["--port", "0", "--no-video", "--no-realtime"]
    assert main(["record", *arm, "--dataset", str(tmp_path / "d"), *port]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith("legible-il: error: xArm type 8: joint 3 runs the other way"), err
    assert not (tmp_path / "d").exists()  # nothing was recorded, nothing was left


def test_a_policy_that_cannot_be_loaded_is_one_line_before_anything_moves(
    policy_dir, tmp_path, capsys
):
    import shutil

    from legible_il.cli import main

    broken = tmp_path / "broken"
    shutil.copytree(policy_dir, broken)
    weights = broken / "model.safetensors"
    weights.write_bytes(weights.read_bytes()[:100])  # a truncated download
    fakes = Fakes()
    with pytest.raises(UserError, match=r"--policy .*broken: cannot load it"):
        run_rollout(real(broken, yes=True), make_api=fakes)
    assert fakes.made == []
    assert main(["rollout", "--policy", str(broken), "--max-seconds", "0.2"]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and "cannot load it" in err.strip().splitlines()[-1]


def test_rollout_prints_pure_json_on_stdout(policy_dir):
    out = subprocess.run(
        [sys.executable, "-m", "legible_il.cli", "rollout", "--policy", str(policy_dir),
         "--max-seconds", "0.2"],
        capture_output=True, text=True, timeout=300, env={**os.environ, "MUJOCO_GL": "egl"},
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["robot"] == "sim"  # LeRobot's "Loading weights" went to stderr
    assert "Loading weights from local directory" in out.stderr


def test_rollout_into_a_video_dataset_names_no_flag_it_lacks(policy_dir, demos_video, tmp_path):
    import shutil

    from legible_il.deploy.rollout import RolloutConfig as Config

    videos = tmp_path / "videos"
    shutil.copytree(demos_video, videos)
    with pytest.raises(UserError, match="another schema") as err:
        run_rollout(Config(policy=policy_dir, max_seconds=0.2, dataset=videos))
    assert "--video" not in str(err.value).replace("--no-video", "")
    assert "rollout never does, so give rollout a new folder" in str(err.value)
