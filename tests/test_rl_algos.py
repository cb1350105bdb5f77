"""Every --algo trains on the real task, resumes, and exports the legible_sac policy whose
action is the algorithm's own deterministic one (CrossQ's batch renormalisation folded in)."""

import json
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest
from helpers.rl import tiny
from test_rl_export import _batch

from legible_il.arm.xarm6 import EFFORT_LIMITS
from legible_il.errors import UserError
from legible_il.policies.rollout import load_policy
from legible_il.rl.algos import ALGOS, actor_layers
from legible_il.rl.config import RLExportConfig, RLTrainConfig
from legible_il.rl.export import export_policy, export_run
from legible_il.rl.train import build_model, make_vec_env, train

JAX_ALGOS = [a for a in ALGOS if a != "sac"]


@pytest.fixture(scope="module", params=JAX_ALGOS)
def model(request, tmp_path_factory):
    cfg = RLTrainConfig(
        output=tmp_path_factory.mktemp("m"),
        algo=request.param,
        offsets=False,  # the observation _batch() gives the exported policy
        n_envs=2,
        hidden=(16, 8),
        learning_starts=100,
    )
    env = make_vec_env(cfg, 0)
    m = build_model(cfg, env)
    m.learn(300)  # some updates (CrossQ's running statistics move off their start too)
    env.close()
    return m


def test_the_algorithm_is_the_one_asked_for(model):
    import sbx

    assert isinstance(model, (sbx.SAC, sbx.CrossQ))
    layers, (mu_w, _) = actor_layers(model)
    assert [w.shape for w, _ in layers] == [(16, 24), (8, 16)] and mu_w.shape == (6, 8)


def test_exported_actor_matches_the_deterministic_action(model, tmp_path):
    policy = load_policy(str(export_policy(model, tmp_path / "policy")))
    obs = np.random.default_rng(0).normal(0, 0.5, (64, 24)).astype(np.float32)
    expected, _ = model.predict(obs, deterministic=True)
    torques = policy.select_action(_batch(obs)).numpy()
    np.testing.assert_allclose(torques, expected * EFFORT_LIMITS, rtol=1e-4, atol=1e-3)
    assert np.abs(expected).max() > 0.01 and np.abs(expected).max() < 0.999
    if hasattr(model.policy.actor_state, "batch_stats"):
        # CrossQ: what was folded in are running statistics that training moved.
        stats = model.policy.actor_state.batch_stats["BatchRenorm_0"]
        assert np.abs(np.asarray(stats["mean"])).max() > 1e-3


def test_train_resumes_and_export_reads_the_algorithm_from_the_run(tmp_path):
    """CrossQ: its checkpoint holds batch statistics as well (sbx's SAC saves the same way)."""
    algo = "crossq"
    cfg = tiny(
        tmp_path / "run",
        algo=algo,
        steps=200,
        n_envs=1,
        learning_starts=50,
        checkpoint_every=100,
        log_every=100,
        episode_seconds=1.0,
    )
    first = train(cfg)
    assert first["steps"] == 200 and first["resumed_from"] == 0
    assert json.loads((cfg.output / "train_config.json").read_text())["algo"] == algo
    again = train(replace(cfg, steps=300))
    assert again["resumed_from"] == 200 and again["steps"] == 300
    with pytest.raises(UserError, match="was trained with algo"):
        train(replace(cfg, steps=400, algo="sac"))
    policy = load_policy(str(export_run(RLExportConfig(run=cfg.output, output=tmp_path / "p"))))
    assert policy.config.hidden == (16, 16)


def test_without_sbx_the_jax_algorithms_say_how_to_install_it():
    code = (
        "import sys; sys.modules['sbx'] = None\n"
        "from legible_il.rl.algos import algo_class\n"
        "algo_class('crossq')\n"
    )
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert res.returncode != 0 and "uv sync --locked" in res.stderr


def test_an_unknown_algorithm_is_refused_before_any_work(tmp_path):
    from legible_il.rl.train import check_config

    with pytest.raises(UserError, match="--algo ppo: choose one of sac, sac-jax, crossq"):
        check_config(RLTrainConfig(output=tmp_path / "run", algo="ppo"))  # type: ignore[arg-type]
    assert not (tmp_path / "run").exists()
