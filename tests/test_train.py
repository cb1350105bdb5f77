"""legible-il train on real generated demonstrations."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest
from lerobot.datasets.lerobot_dataset import LeRobotDataset

from legible_il.bc.train import TrainConfig, train
from legible_il.errors import UserError
from legible_il.policies.rollout import load_policy


def test_training_fits_and_writes_the_run(trained_policy):
    out, result = trained_policy
    assert result["final_train_loss"] < 0.2 and result["final_val_loss"] < 0.3
    log = [json.loads(line) for line in (out / "train_log.jsonl").read_text().splitlines()]
    assert log[-1]["step"] == 1000 and log[0]["train_loss"] > log[-1]["train_loss"]
    assert (out / "loss.png").stat().st_size > 1000
    assert (out / "policy" / "model.safetensors").is_file()
    assert len(result["val_episodes"]) == 6
    load_policy(str(out / "policy"))


def test_deterministic_under_a_seed(demos_60, tmp_path):
    runs = [
        train(
            TrainConfig(dataset=str(demos_60), output=tmp_path / f"r{k}", steps=60, progress=False)
        )
        for k in range(2)
    ]
    assert runs[0]["final_train_loss"] == runs[1]["final_train_loss"]
    other = train(
        TrainConfig(dataset=str(demos_60), output=tmp_path / "r2", steps=60, seed=1, progress=False)
    )
    assert other["final_train_loss"] != runs[0]["final_train_loss"]


def test_refuses_an_output_that_holds_another_run(trained_policy, demos_60):
    out, _ = trained_policy
    with pytest.raises(UserError, match=r"already holds another run.*--overwrite"):
        train(TrainConfig(dataset=str(demos_60), output=out, steps=5, progress=False))


def test_refuses_too_few_episodes_and_missing_features(demos_60, tmp_path):
    with pytest.raises(UserError, match=r"60 episode.*too few to hold out --val-episodes 60"):
        train(TrainConfig(dataset=str(demos_60), output=tmp_path / "a", val_episodes=60))
    other = tmp_path / "other"
    ds = LeRobotDataset.create(
        "local/other",
        fps=30,
        root=other,
        use_videos=False,
        features={
            "observation.state": {"dtype": "float32", "shape": (12,), "names": None},
            "action": {"dtype": "float32", "shape": (6,), "names": None},
        },
    )
    for _ in range(3):
        ds.add_frame(
            {
                "observation.state": np.zeros(12, np.float32),
                "action": np.zeros(6, np.float32),
                "task": "t",
            }
        )
    ds.save_episode()
    ds.finalize()
    with pytest.raises(
        UserError, match=r"lacks the features the policy needs: observation\.ee_pos"
    ):
        train(TrainConfig(dataset=str(other), output=tmp_path / "b"))
    with pytest.raises(UserError, match="does not exist"):
        train(TrainConfig(dataset=str(tmp_path / "nowhere"), output=tmp_path / "c"))


def test_a_nan_loss_stops_with_advice(demos_60, tmp_path):
    with pytest.raises(UserError, match=r"loss became nan at step \d+.*lower learning rate"):
        train(
            TrainConfig(
                dataset=str(demos_60), output=tmp_path / "n", steps=200, lr=1e30, progress=False
            )
        )


def test_two_process_accelerate_run_completes_and_loads(demos_60, tmp_path):
    out = tmp_path / "ddp"
    run = subprocess.run(
        [
            sys.executable,
            "-m",
            "accelerate.commands.launch",
            "--multi_gpu",
            "--num_processes",
            "2",
            "--num_machines",
            "1",
            "--mixed_precision",
            "no",
            "--dynamo_backend",
            "no",
            "-m",
            "legible_il.cli",
            "train",
            "--dataset",
            str(demos_60),
            "--output",
            str(out),
            "--steps",
            "40",
            "--no-progress",
        ],
        capture_output=True,
        text=True,
        timeout=300,
        env={**os.environ, "CUDA_VISIBLE_DEVICES": ""},
    )
    assert run.returncode == 0, run.stderr[-3000:]
    result = json.loads(run.stdout[run.stdout.index("{") :])
    assert result["processes"] == 2
    load_policy(str(out / "policy"))


def test_joint_noise_adds_jittered_copies_of_the_training_frames(demos_60, tmp_path):
    plain = train(
        TrainConfig(dataset=str(demos_60), output=tmp_path / "plain", steps=40, progress=False)
    )
    noisy = train(
        TrainConfig(
            dataset=str(demos_60),
            output=tmp_path / "noisy",
            steps=40,
            joint_noise=0.02,
            noise_copies=3,
            progress=False,
        )
    )
    assert plain["jittered_frames"] == 0
    assert noisy["jittered_frames"] == 3 * noisy["train_frames"]
    assert noisy["val_episodes"] == plain["val_episodes"]  # the same split, scored clean
    assert noisy["final_train_loss"] != plain["final_train_loss"]
    with pytest.raises(UserError, match="--joint-noise -1"):
        train(TrainConfig(dataset=str(demos_60), output=tmp_path / "bad", joint_noise=-1))


@pytest.mark.parametrize("held_out", [False, True], ids=["training-episode", "held-out-episode"])
def test_a_dataset_holding_nan_is_refused_before_training(
    demos_60, trained_policy, tmp_path, held_out
):
    """Caused: NaN in a held-out frame gave exit 0 and ``"final_val_loss": NaN`` (not JSON);
    in a training frame, advice to lower the learning rate."""
    import shutil

    from helpers.corrupt import put_nan

    held = trained_policy[1]["val_episodes"]  # the same seed holds out the same episodes
    episode = held[0] if held_out else next(e for e in range(60) if e not in held)
    root = tmp_path / "demos"
    shutil.copytree(demos_60, root)
    put_nan(root, "action", episode, 2)
    with pytest.raises(
        UserError,
        match=rf"--dataset {root} is broken: values in {root}/data: action: 1 frame\(s\) hold "
        rf"NaN or infinite values, in episode\(s\) {episode} \(first: episode {episode}, "
        rf"frame 2\); legible-il dataset validate {root} lists every fault",
    ):
        train(TrainConfig(dataset=str(root), output=tmp_path / "bc", steps=5, progress=False))
    assert not (tmp_path / "bc").exists()
