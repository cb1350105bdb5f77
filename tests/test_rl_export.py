"""The exported actor is SB3's deterministic SAC action, in safetensors, torques in N m."""

import json
import os

import numpy as np
import pytest
import torch

from legible_il.arm.xarm6 import EFFORT_LIMITS
from legible_il.errors import UserError
from legible_il.policies.rollout import load_policy
from legible_il.policies.sac import LegibleSACPolicy
from legible_il.rl.config import RLExportConfig, RLTrainConfig
from legible_il.rl.export import export_policy, export_run
from legible_il.rl.train import build_model, make_vec_env
from legible_il.task.observation import offsets


@pytest.fixture(scope="module")
def model(tmp_path_factory):
    cfg = RLTrainConfig(
        output=tmp_path_factory.mktemp("m"),
        algo="sac",
        offsets=False,
        n_envs=2,
        hidden=(16, 8),
        learning_starts=100,
    )
    env = make_vec_env(cfg, 0)
    m = build_model(cfg, env)
    m.learn(300)  # some updates, so the weights are not the initial ones
    env.close()
    return m


def _batch(obs: np.ndarray) -> dict[str, torch.Tensor]:
    o = torch.from_numpy(obs)
    return {
        "observation.state": o[:, :12],
        "observation.ee_pos": o[:, 12:15],
        "observation.goal": o[:, 15:18],
        "observation.distractor": o[:, 18:21],
        "observation.viewpoint": o[:, 21:24],
    }


def test_exported_actor_matches_sb3_deterministic_action(model, tmp_path):
    folder = export_policy(model, tmp_path / "policy")
    # The policy, and LeRobot's processor files beside it (lerobot-eval loads them): no pickle.
    assert sorted(p.name for p in folder.iterdir()) == [
        "config.json",
        "model.safetensors",
        "policy_postprocessor.json",
        "policy_preprocessor.json",
    ]
    config = json.loads((folder / "config.json").read_text())
    assert config["type"] == "legible_sac" and config["hidden"] == [16, 8]
    policy = load_policy(str(folder))
    assert isinstance(policy, LegibleSACPolicy)
    obs = np.random.default_rng(0).normal(0, 0.5, (64, 24)).astype(np.float32)
    expected, _ = model.predict(obs, deterministic=True)
    torques = policy.select_action(_batch(obs)).numpy()
    np.testing.assert_allclose(torques, expected * EFFORT_LIMITS, rtol=1e-5, atol=1e-4)
    assert np.abs(expected).max() > 0.01  # a real, non-zero action was compared


def test_fine_tuning_loss_is_zero_on_its_own_actions(model, tmp_path):
    policy = load_policy(str(export_policy(model, tmp_path / "p")))
    obs = np.random.default_rng(1).normal(0, 0.5, (8, 24)).astype(np.float32)
    batch = _batch(obs)
    batch["action"] = policy.select_action(batch)
    loss, _ = policy.forward(batch)
    assert float(loss.detach()) < 1e-10
    batch["action"] = batch["action"] + 1.0
    assert float(policy.forward(batch)[0].detach()) > 1e-4


def test_export_run_picks_the_newest_checkpoint(model, tmp_path):
    (tmp_path / "checkpoints").mkdir()
    for step in (100, 300):
        path = tmp_path / "checkpoints" / f"sac_{step:09d}.zip"
        model.save(path)
        path.with_suffix(".buffer.pkl").write_bytes(b"")
    folder = export_run(RLExportConfig(run=tmp_path))
    assert folder == tmp_path / "policy" and (folder / "model.safetensors").is_file()
    # The run's torque scale (train_config.json) sets the exported action scale.
    (tmp_path / "train_config.json").write_text(json.dumps({"torque_scale": 0.5}))
    policy = load_policy(str(export_run(RLExportConfig(run=tmp_path, output=tmp_path / "half"))))
    np.testing.assert_allclose(policy.action_scale.numpy(), 0.5 * EFFORT_LIMITS)
    with pytest.raises(UserError, match="no checkpoint there"):
        export_run(RLExportConfig(run=tmp_path / "empty"))
    (tmp_path / "bad.zip").write_text("not a zip")
    with pytest.raises(UserError, match="not a SAC checkpoint"):
        export_run(
            RLExportConfig(run=tmp_path, checkpoint=tmp_path / "bad.zip", output=tmp_path / "b")
        )


def test_cli_export_reports_a_missing_run_in_one_line(tmp_path, capsys):
    from legible_il.cli import main

    assert main(["rl", "export", "--run", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "no checkpoint there" in err[0], err


class _Payload:
    """What a hostile checkpoint can hold: unpickling it calls os.mkdir(marker)."""

    def __init__(self, marker: str) -> None:
        self.marker = marker

    def __reduce__(self):
        return (os.mkdir, (self.marker,))


def hostile_checkpoint(model, path, marker) -> None:
    """A real SB3 checkpoint with one more cloudpickled entry in its data: code that runs
    when the checkpoint is loaded (here, harmlessly, it makes a folder)."""
    import base64
    import pickle
    import zipfile

    clean = path.with_name("clean.zip")
    model.save(clean)
    with zipfile.ZipFile(clean) as src, zipfile.ZipFile(path, "w") as dst:
        for item in src.infolist():
            payload = src.read(item.filename)
            if item.filename == "data":
                data = json.loads(payload)
                blob = base64.b64encode(pickle.dumps(_Payload(str(marker)))).decode()
                data["payload"] = {":type:": "<class 'object'>", ":serialized:": blob}
                payload = json.dumps(data).encode()
            dst.writestr(item, payload)
    clean.unlink()


def test_a_checkpoint_outside_the_run_is_refused_unless_trusted(model, tmp_path):
    run = tmp_path / "run"
    (run / "checkpoints").mkdir(parents=True)
    model.save(run / "checkpoints" / "sac_000000300.zip")
    (run / "checkpoints" / "sac_000000300.buffer.pkl").write_bytes(b"")
    marker = tmp_path / "code-ran"
    hostile = tmp_path / "downloads" / "sac_best.zip"
    hostile.parent.mkdir()
    hostile_checkpoint(model, hostile, marker)
    # Beside the run, and through a link planted in it: refused, nothing of it executed.
    (run / "checkpoints" / "linked.zip").symlink_to(hostile)
    for ckpt in (hostile, run / "checkpoints" / "linked.zip"):
        with pytest.raises(UserError, match=r"outside the run folder.*executes code from the file"):
            export_run(RLExportConfig(run=run, checkpoint=ckpt, output=tmp_path / "p"))
    assert not marker.exists() and not (tmp_path / "p").exists()
    # Vouched for, it is loaded: and it does run its code, as the refusal said.
    export_run(RLExportConfig(run=run, checkpoint=hostile, output=tmp_path / "p",
                              trust_checkpoint=True))  # fmt: skip
    assert marker.is_dir() and (tmp_path / "p" / "model.safetensors").is_file()
    # The run's own checkpoints need no flag (resume and export stay as they were).
    assert export_run(RLExportConfig(run=run)) == run / "policy"


def test_export_refuses_to_overwrite_a_policy_unless_asked(model, tmp_path):
    (tmp_path / "checkpoints").mkdir()
    model.save(tmp_path / "checkpoints" / "sac_000000300.zip")
    (tmp_path / "checkpoints" / "sac_000000300.buffer.pkl").write_bytes(b"")
    first = export_run(RLExportConfig(run=tmp_path))  # as rl train leaves RUN/policy
    before = (first / "model.safetensors").read_bytes()
    with pytest.raises(UserError, match=r"already holds.*--overwrite"):
        export_run(RLExportConfig(run=tmp_path))
    assert (first / "model.safetensors").read_bytes() == before
    (tmp_path / "train_config.json").write_text(json.dumps({"torque_scale": 0.5}))
    export_run(RLExportConfig(run=tmp_path, overwrite=True))
    policy = load_policy(str(first))
    np.testing.assert_allclose(policy.action_scale.numpy(), 0.5 * EFFORT_LIMITS)


def test_a_viewpoint_blind_run_exports_a_policy_the_viewpoint_cannot_move(tmp_path):
    """--no-viewpoint-input: the networks saw zeros for the view, so the exported actor acts
    on zeros there exactly as in training, and the same for any viewpoint it is told."""
    from legible_il.rl.train import make_env
    from legible_il.task.observation import VIEWPOINT

    cfg = RLTrainConfig(
        output=tmp_path,
        algo="sac",
        n_envs=2,
        hidden=(16, 8),
        learning_starts=100,
        viewpoint_input=False,
    )
    env = make_env(cfg)
    seen, _ = env.reset(seed=0)
    assert not seen[VIEWPOINT].any()  # what the networks are shown
    env.close()
    vec = make_vec_env(cfg, 0)
    m = build_model(cfg, vec)
    m.learn(300)
    vec.close()
    policy = load_policy(str(export_policy(m, tmp_path / "policy", blind=True)))
    obs = np.random.default_rng(1).normal(0, 0.5, (32, 24)).astype(np.float32)
    blinded = obs.copy()
    blinded[:, VIEWPOINT] = 0.0
    trained, _ = m.predict(np.concatenate([blinded, *offsets(blinded)], -1), deterministic=True)
    top, side = obs.copy(), obs.copy()
    top[:, VIEWPOINT] = [0.0, 0.0, 1.0]
    side[:, VIEWPOINT] = [0.0, -1.0, 0.0]
    for told in (top, side, obs):
        torques = policy.select_action(_batch(told)).numpy()
        np.testing.assert_allclose(torques, trained * EFFORT_LIMITS, rtol=1e-5, atol=1e-4)
    # The seeing actor (the same weights, not zeroed) would have moved with the view.
    sighted = load_policy(str(export_policy(m, tmp_path / "sighted")))
    a = sighted.select_action(_batch(top)).numpy()
    b = sighted.select_action(_batch(side)).numpy()
    assert np.abs(a - b).max() > 1e-3
