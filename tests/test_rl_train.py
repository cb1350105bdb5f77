"""A short SAC run end to end: it completes, resumes where it stopped, repeats with its seed."""

import csv
import json
from pathlib import Path

import pytest
from helpers.rl import tiny
from safetensors.torch import load_file

from legible_il.errors import UserError
from legible_il.rl.checkpoints import latest_checkpoint
from legible_il.rl.config import ShapingFlags
from legible_il.rl.train import train, update_schedule


def rows(path):
    with path.open(newline="") as f:
        return list(csv.DictReader(f))


def test_short_run_writes_its_outputs_and_resumes_from_its_checkpoint(tmp_path):
    out = tmp_path / "run"
    first = train(tiny(out))
    assert first["steps"] == 600 and first["resumed_from"] == 0
    for name in ("progress.csv", "episodes.csv", "learning_curve.png", "train_config.json"):
        assert (out / name).is_file(), name
    assert list((out / "tensorboard").glob("events.out.tfevents.*"))
    assert (out / "policy" / "model.safetensors").is_file()
    assert json.loads((out / "policy" / "config.json").read_text())["type"] == "legible_sac"
    ckpt = latest_checkpoint(out)
    assert ckpt is not None and ckpt.name == "sac_000000600.zip"
    # Episodes of 180 steps, 2 envs: 600 steps (300 per env) finish one per env, at step 360.
    eps = rows(out / "episodes.csv")
    assert [int(r["step"]) for r in eps] == [360, 360] and {r["viewpoint"] for r in eps} <= {
        "top",
        "side",
    }
    assert [int(r["step"]) for r in rows(out / "progress.csv")] == [200, 400, 600]

    second = train(tiny(out, steps=1000))
    assert second["resumed_from"] == 600 and second["steps"] == 1000
    steps = [int(r["step"]) for r in rows(out / "progress.csv")]
    assert steps == [200, 400, 600, 800, 1000]  # the log continues, the step count too
    assert latest_checkpoint(out).name == "sac_000001000.zip"  # type: ignore[union-attr]
    # Only the two newest checkpoints (and their replay buffers) are kept.
    assert len(list((out / "checkpoints").glob("*.zip"))) == 2
    assert len(list((out / "checkpoints").glob("*.buffer.pkl"))) == 2


class Killed(Exception):
    """Stands for a kill -9 in the middle of a checkpoint's save."""


def test_a_kill_mid_save_leaves_the_previous_checkpoint_the_one_resumed(tmp_path, monkeypatch):
    from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm

    out = tmp_path / "run"
    train(tiny(out))  # checkpoints at 300 and 600
    saved = OffPolicyAlgorithm.save_replay_buffer

    def dies_halfway(self, path):
        Path(path).write_bytes(b"\x80\x04\x95")  # what a killed pickle write leaves
        raise Killed

    monkeypatch.setattr(OffPolicyAlgorithm, "save_replay_buffer", dies_halfway)
    with pytest.raises(Killed):
        train(tiny(out, steps=1000))  # dies saving the checkpoint at 900
    assert latest_checkpoint(out).name == "sac_000000600.zip"  # type: ignore[union-attr]
    monkeypatch.setattr(OffPolicyAlgorithm, "save_replay_buffer", saved)
    again = train(tiny(out, steps=1000))
    assert again["resumed_from"] == 600 and again["steps"] == 1000
    assert sorted(p.name for p in (out / "checkpoints").iterdir()) == [
        "sac_000000900.buffer.pkl",
        "sac_000000900.zip",
        "sac_000001000.buffer.pkl",
        "sac_000001000.zip",
    ]  # the half-written files of the kill are gone


def test_same_seed_same_weights_on_cpu(tmp_path):
    a = train(tiny(tmp_path / "a", steps=500, checkpoint_every=1000))
    b = train(tiny(tmp_path / "b", steps=500, checkpoint_every=1000))
    c = train(tiny(tmp_path / "c", steps=500, checkpoint_every=1000, seed=1))
    wa, wb, wc = (load_file(f"{r['policy']}/model.safetensors") for r in (a, b, c))
    assert wa.keys() == wb.keys()
    assert all((wa[k] == wb[k]).all() for k in wa)
    assert any((wa[k] != wc[k]).any() for k in wa if k != "action_scale")
    assert rows(tmp_path / "a" / "episodes.csv") == rows(tmp_path / "b" / "episodes.csv")


def test_update_schedule():
    assert update_schedule(4, 0.5) == (1, 2)
    assert update_schedule(1, 0.5) == (2, 1)
    assert update_schedule(1, 1.0) == (1, 1)
    assert update_schedule(2, 0.25) == (2, 1)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"steps": 0}, "--steps 0"),
        ({"n_envs": 0}, "--n-envs 0"),
        ({"updates_per_step": 0.0}, "--updates-per-step"),
        ({"viewpoints": ()}, "at least one viewpoint"),
        ({"viewpoints": ("top", "top+side")}, "--viewpoints top\\+side: rl train draws one"),
        ({"hidden": ()}, "--hidden"),
        ({"gamma": 1.5}, "--gamma"),
        ({"viewpoints": ("random",), "hold_out_grid": (0.0, 30.0)}, "--hold-out-grid"),
        (
            {"viewpoints": ("random",), "view_region": "0:10,0:10", "hold_out_grid": (5, 5)},
            "--view-region / --hold-out-grid",
        ),
    ],
)
def test_bad_input(tmp_path, change, message):
    with pytest.raises(UserError, match=message):
        train(tiny(tmp_path / "x", **change))


def test_output_with_checkpoints_refused_without_resume_or_with_other_settings(tmp_path):
    out = tmp_path / "run"
    train(tiny(out, steps=300))
    with pytest.raises(UserError, match="holds checkpoints"):
        train(tiny(out, steps=600, resume=False))
    with pytest.raises(UserError, match="trained with shaping"):
        train(tiny(out, steps=600, shaping=ShapingFlags()))
    # Another preset (the default one has changed before): the message names the run's.
    with pytest.raises(UserError, match=r"it was --reward paper"):
        train(tiny(out, steps=600, reward="observer"))
    # A run saved before a setting existed (here the speed cost) resumes: the new setting is
    # taken at its default there, and a non-default value is still refused.
    saved = out / "train_config.json"
    cfg = json.loads(saved.read_text())
    del cfg["shaping"]["speed_cost"], cfg["shaping"]["speed_limit"]
    saved.write_text(json.dumps(cfg))
    with pytest.raises(UserError, match="trained with shaping"):
        train(tiny(out, steps=600, shaping=ShapingFlags(reach3d=1, success_bonus=10, speed_cost=1)))
    assert train(tiny(out, steps=600))["resumed_from"] == 300


def test_learning_curve_pools_random_views_by_elevation(tmp_path):
    import numpy as np

    from legible_il.rl.callbacks import EPISODE_FIELDS
    from legible_il.rl.curve import plot_learning_curve

    rng = np.random.default_rng(0)
    path = tmp_path / "episodes.csv"
    with path.open("w", newline="") as f:
        writer = csv.DictWriter(f, EPISODE_FIELDS)
        writer.writeheader()
        for i in range(120):
            view = "top" if i % 3 == 0 else f"{rng.uniform(-180, 180):.2f},{rng.uniform(0, 89):.2f}"
            writer.writerow(
                {"step": 100 * i, "viewpoint": view, "reward": -1.0, "length": 90, "success": i % 2}
            )
    final = plot_learning_curve(path, tmp_path / "curve.png")["final_success_rate"]
    assert "top" in final and len(final) <= 4  # top, and at most three elevation bands
    assert all(k == "top" or k.startswith("random, elevation") for k in final)
