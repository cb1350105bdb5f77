"""The offsets the SAC networks may see: computed alike in training (NumPy) and in the
exported policy (torch), so the legible_sac policy acts as the trained actor did."""

from dataclasses import replace

import numpy as np
import torch
from helpers.rl import tiny
from test_rl_export import _batch

from legible_il.arm.xarm6 import EFFORT_LIMITS
from legible_il.policies.rollout import load_policy
from legible_il.rl.config import RLExportConfig
from legible_il.rl.export import export_policy, export_run
from legible_il.rl.train import build_model, make_env, make_vec_env, train
from legible_il.task.env import LegibleReachEnv
from legible_il.task.observation import OffsetObservation, offsets


def test_offsets_are_goal_and_distractor_minus_the_flange_in_decimetres():
    obs = np.zeros(24, np.float32)
    obs[12:15] = (0.40, 0.00, 0.20)  # flange
    obs[15:18] = (0.42, 0.10, 0.05)  # goal
    obs[18:21] = (0.30, -0.10, 0.05)  # distractor
    goal, distractor = offsets(obs)
    np.testing.assert_allclose(goal, [0.2, 1.0, -1.5], atol=1e-6)
    np.testing.assert_allclose(distractor, [-1.0, -1.0, -1.5], atol=1e-6)
    as_torch = torch.cat(offsets(torch.from_numpy(obs[None])), -1)[0].numpy()
    np.testing.assert_allclose(as_torch, np.concatenate([goal, distractor]), atol=1e-6)


def test_the_wrapped_environment_sees_the_observation_then_its_offsets():
    raw = LegibleReachEnv()
    wrapped = OffsetObservation(LegibleReachEnv())
    assert wrapped.observation_space.shape == (30,)
    a, _ = raw.reset(seed=3)
    b, _ = wrapped.reset(seed=3)
    np.testing.assert_array_equal(b[:24], a)
    np.testing.assert_allclose(b[24:27], (a[15:18] - a[12:15]) * 10, atol=1e-6)
    step = np.full(6, 0.2, np.float32)
    a, *_ = raw.step(step)
    b, *_ = wrapped.step(step)
    np.testing.assert_allclose(b[27:], (a[18:21] - a[12:15]) * 10, atol=1e-6)
    raw.close()
    wrapped.close()


def test_make_env_adds_them_only_when_asked(tmp_path):
    plain = make_env(tiny(tmp_path, offsets=False))
    with_offsets = make_env(tiny(tmp_path, offsets=True))
    assert plain.observation_space.shape == (24,)
    assert with_offsets.observation_space.shape == (30,)
    plain.close()
    with_offsets.close()


def test_exported_policy_reads_24_features_and_acts_as_the_actor_on_30(tmp_path):
    cfg = tiny(tmp_path / "m", offsets=True, learning_starts=100)
    env = make_vec_env(cfg, 0)
    model = build_model(cfg, env)
    model.learn(300)
    env.close()
    policy = load_policy(str(export_policy(model, tmp_path / "policy")))
    assert policy.config.offsets and policy.config.input_size == 30
    obs = np.random.default_rng(0).normal(0, 0.5, (64, 24)).astype(np.float32)
    seen = np.concatenate([obs, *offsets(obs)], -1)
    expected, _ = model.predict(seen, deterministic=True)
    torques = policy.select_action(_batch(obs)).numpy()
    np.testing.assert_allclose(torques, expected * EFFORT_LIMITS, rtol=1e-5, atol=1e-4)
    # Read without its offsets, the same actor would act otherwise: they matter.
    blind = model.predict(np.concatenate([obs, np.zeros((64, 6), np.float32)], -1), True)[0]
    assert np.abs(blind - expected).max() > 1e-3


def test_a_run_with_offsets_exports_and_re_exports_a_policy_that_reads_them(tmp_path):
    cfg = tiny(tmp_path / "run", offsets=True, steps=300)
    train(cfg)
    assert load_policy(str(cfg.output / "policy")).config.offsets
    again = export_run(RLExportConfig(run=cfg.output, output=tmp_path / "again"))
    assert load_policy(str(again)).config.offsets
    plain = tiny(tmp_path / "plain", offsets=False, steps=300)
    train(replace(plain))
    assert not load_policy(str(plain.output / "policy")).config.offsets
