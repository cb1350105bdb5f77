"""The legible-reach task as LeRobot's evaluator makes and reads it."""

from typing import Any, cast

import gymnasium as gym
import numpy as np
import pytest
from lerobot.envs.factory import make_env, make_env_config
from lerobot.envs.utils import env_to_policy_features, preprocess_observation

from legible_il.plugins import ENV_TYPE, register_env
from legible_il.plugins.env import LegibleReachEnvConfig
from legible_il.task.env import LegibleReachEnv
from legible_il.task.sampling import Scene
from legible_il.task.viewpoint import Viewpoint


def _config(**kwargs) -> LegibleReachEnvConfig:
    register_env()
    cfg = make_env_config(ENV_TYPE, observation_width=32, observation_height=24, **kwargs)
    assert isinstance(cfg, LegibleReachEnvConfig)
    return cfg


def test_registered_explicitly_with_lerobot():
    assert register_env() == [ENV_TYPE] == register_env()  # idempotent
    cfg = _config()
    assert isinstance(cfg, LegibleReachEnvConfig) and cfg.type == ENV_TYPE


def test_lerobot_observation_is_the_dataset_features():
    cfg = _config(viewpoints=["side"])
    envs = make_env(cfg, n_envs=2)
    vec = envs[ENV_TYPE][0]
    assert isinstance(vec, gym.vector.SyncVectorEnv)
    try:
        obs, _ = vec.reset(seed=[3, 4])  # pyright: ignore[reportArgumentType] (a seed per env)
        batch = preprocess_observation(obs)
        shapes = {k: tuple(v.shape) for k, v in batch.items()}
        assert shapes == {
            "observation.state": (2, 12),
            "observation.environment_state": (2, 9),
            "observation.ee_pos": (2, 3),
            "observation.goal": (2, 3),
            "observation.distractor": (2, 3),
            "observation.viewpoint": (2, 3),
        }
        # What the policy features say the environment gives, it gives.
        features = env_to_policy_features(cfg)
        assert {k: tuple(f.shape) for k, f in features.items() if k != "action"} == {
            k: s[1:] for k, s in shapes.items()
        }
        env_state = batch["observation.environment_state"].numpy()
        np.testing.assert_allclose(env_state[:, 6:], [[0.0, -1.0, 0.0]] * 2, atol=1e-6)
        np.testing.assert_allclose(env_state[:, :3], batch["observation.goal"].numpy())
        assert vec.call("task_description")[0].startswith("Reach the goal legibly")
        assert vec.call("_max_episode_steps")[0] == cfg.episode_length
        frames = vec.call("render")
        assert frames[0].shape == (24, 32, 3)
    finally:
        vec.close()


def test_lerobots_async_copies_are_the_same_environment_in_processes_of_their_own():
    """What lerobot-eval makes by default for --eval.batch_size above 1: each copy built in a
    forkserver's child, which finds the environment by itself (test_lerobot_commands runs
    lerobot-eval synchronously, to keep its time down)."""
    cfg = _config(viewpoints=["side"], episode_length=4)
    sync = make_env(cfg, n_envs=2)[ENV_TYPE][0]
    copies = make_env(cfg, n_envs=2, use_async_envs=True)[ENV_TYPE][0]
    assert isinstance(copies, gym.vector.AsyncVectorEnv)
    try:
        seeds = [3, 4]
        here, _ = sync.reset(seed=seeds)  # pyright: ignore[reportArgumentType]
        there, _ = copies.reset(seed=seeds)  # pyright: ignore[reportArgumentType]
        action = np.tile(sync.single_action_space.sample(), (2, 1))
        sync_trunc = async_trunc = None
        for _ in range(4):
            for key in ("agent_pos", "environment_state"):
                np.testing.assert_allclose(there[key], here[key], atol=1e-6)
            here, _, _, sync_trunc, _ = sync.step(action)
            there, _, _, async_trunc, _ = copies.step(action)
        assert async_trunc is not None and sync_trunc is not None
        assert list(async_trunc) == list(sync_trunc) == [True, True]  # episode_length
        assert copies.call("render")[0].shape == (24, 32, 3)
    finally:
        sync.close()
        copies.close()


def test_same_motion_as_the_flat_environment():
    scene = Scene(
        goal=np.array([0.5, 0.1, 0.05]),
        distractor=np.array([0.45, -0.1, 0.05]),
        viewpoint=Viewpoint.top(),
    )
    lerobot_env = _config(viewpoints=["top"]).make_one()
    flat = LegibleReachEnv(actuation="position", viewpoints=["top"], episode_seconds=8.0)
    obs, _ = lerobot_env.reset(seed=0, options={"scene": scene, "lerobot_new_rollout": True})
    flat_obs, _ = flat.reset(seed=0, options={"scene": scene})
    target = np.array([0.2, 0.3, -0.4, 0.0, 0.2, 0.0], dtype=np.float32)
    for _ in range(5):
        obs, *_ = lerobot_env.step(target)
        flat_obs, *_ = flat.step(target)
    np.testing.assert_allclose(obs["agent_pos"], flat_obs[:12])
    np.testing.assert_allclose(obs["ee_pos"], flat_obs[12:15])
    lerobot_env.close()
    flat.close()


def test_torque_actions_are_in_newton_metres():
    env = _config(actuation="torque").make_one()
    env.reset(seed=0)
    env.step(np.array([25.0, -50.0, 0.0, 0.0, 0.0, 20.0], dtype=np.float32))
    np.testing.assert_allclose(
        cast(Any, env.unwrapped).sim.data.ctrl, [25.0, -50.0, 0, 0, 0, 20.0], rtol=1e-5
    )
    env.close()
    with pytest.raises(ValueError, match="actuation"):
        _config(actuation="velocity")
