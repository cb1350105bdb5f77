"""The SAC actor runs where a BC policy runs: rollout() and legible-il eval, in torque mode."""

import numpy as np
import pytest

from legible_il.arm.xarm6 import Actuation
from legible_il.eval.evaluate import EvalConfig, evaluate
from legible_il.policies.rollout import load_policy, policy_actuation, rollout
from legible_il.rl.config import RLTrainConfig
from legible_il.rl.export import export_policy
from legible_il.rl.train import build_model, make_vec_env
from legible_il.robots.sim import XArm6Sim, XArm6SimConfig
from legible_il.task.env import LegibleReachEnv
from legible_il.task.sampling import TaskConfig, sample_scene
from legible_il.task.viewpoint import Viewpoint


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    """A run folder as rl train leaves it (only the policy/ matters to eval)."""
    root = tmp_path_factory.mktemp("rl")
    cfg = RLTrainConfig(
        output=root, algo="sac", offsets=False, n_envs=2, hidden=(16, 16), learning_starts=100
    )
    env = make_vec_env(cfg, 0)
    model = build_model(cfg, env)
    model.learn(300)
    env.close()
    export_policy(model, root / "policy")
    return root, model


def test_rollout_drives_the_torque_robot_as_the_training_env_did(run_dir, tmp_path):
    root, model = run_dir
    policy = load_policy(str(root / "policy"))
    assert policy_actuation(policy) is Actuation.TORQUE
    scene = sample_scene(TaskConfig(), Viewpoint.side(), 5)
    robot = XArm6Sim(XArm6SimConfig(actuation="torque", calibration_dir=tmp_path))
    robot.connect()
    try:
        run = rollout(policy, robot, scene, max_seconds=1.0, stop_at_goal=False)
    finally:
        robot.disconnect()
    env = LegibleReachEnv(actuation="torque")
    obs, _ = env.reset(options={"scene": scene})
    path = [env.sim.ee_pos]
    for _ in range(30):
        action, _ = model.predict(obs, deterministic=True)
        obs, *_ = env.step(action)
        path.append(env.sim.ee_pos)
    env.close()
    np.testing.assert_allclose(run.ee_path, np.array(path), atol=1e-4)
    assert np.linalg.norm(run.ee_path[-1] - run.ee_path[0]) > 1e-3  # the arm moved


def test_rollout_refuses_a_robot_in_the_other_actuation(run_dir, tmp_path):
    policy = load_policy(str(run_dir[0] / "policy"))
    robot = XArm6Sim(XArm6SimConfig(actuation="position", calibration_dir=tmp_path))
    robot.connect()
    try:
        with pytest.raises(ValueError, match="torque commands"):
            rollout(policy, robot, sample_scene(TaskConfig(), Viewpoint.top(), 1))
    finally:
        robot.disconnect()


def test_eval_takes_the_run_folder_like_a_bc_run(run_dir, tmp_path):
    root, _ = run_dir
    result = evaluate(
        EvalConfig(
            output=tmp_path / "ev", policy=str(root), episodes=2, cross_view=True, progress=False
        )
    )
    assert result["source"]["kind"] == "policy"
    pairs = {(c["query_viewpoint"], c["observer_viewpoint"]) for c in result["conditions"]}
    assert pairs == {("top", "top"), ("top", "side"), ("side", "side"), ("side", "top")}
    assert all(c["n"] == 2 for c in result["conditions"])
    assert (tmp_path / "ev" / "eval.json").is_file()
