"""LeRobot's own commands on legible-il's parts, through their entry points in subprocesses:
the plugins are found as a LeRobot user installs them (``register_third_party_plugins``).

Kept small for CI: tiny models, a few steps, two short episodes.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

BIN = Path(sys.executable).parent


def _run(args: list[str], home: Path, timeout: float = 900) -> subprocess.CompletedProcess:
    env = {
        **os.environ,
        "HF_HUB_OFFLINE": "1",
        "HF_LEROBOT_HOME": str(home),  # LeRobot's calibration folders land here too
        "OMP_NUM_THREADS": "1",  # small models: one thread each beside other jobs
    }
    out = subprocess.run(
        args, capture_output=True, text=True, timeout=timeout, env=env, stdin=subprocess.DEVNULL
    )
    assert out.returncode == 0, f"{args[0]} failed:\n{out.stdout[-3000:]}\n{out.stderr[-6000:]}"
    return out


@pytest.fixture(scope="module")
def home(tmp_path_factory):
    return tmp_path_factory.mktemp("lerobot_home")


@pytest.fixture(scope="module")
def demos4(tmp_path_factory):
    """4 scripted demonstrations, no video, in the current layout."""
    from legible_il.datasets.generate import GenerateConfig, generate

    root = tmp_path_factory.mktemp("demos4") / "demos4"
    generate(GenerateConfig(dataset=root, episodes=4, video=False, progress=False))
    return root


def test_lerobot_finds_every_plugin_and_importing_legible_il_registers_none():
    code = """
import json
from lerobot.configs.policies import PreTrainedConfig
from lerobot.envs.configs import EnvConfig
from lerobot.robots.config import RobotConfig
from lerobot.teleoperators.config import TeleoperatorConfig
import legible_il
registries = (RobotConfig, TeleoperatorConfig, PreTrainedConfig, EnvConfig)
before = [sorted(c for c in r.get_known_choices() if c.startswith("legible")) for r in registries]
from lerobot.utils.import_utils import register_third_party_plugins
register_third_party_plugins()
after = [sorted(c for c in r.get_known_choices() if c.startswith("legible")) for r in registries]
print(json.dumps([before, after]))
"""
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=180, check=True
    )
    before, after = json.loads(out.stdout.strip().splitlines()[-1])
    assert before == [[], [], [], []]
    assert after == [
        ["legible_il_xarm6_real", "legible_il_xarm6_sim"],
        ["legible_il_scripted"],
        ["legible_mlp", "legible_sac"],
        ["legible_il_reach"],
    ]


def test_lerobot_record_scripted_episodes_validate_and_migrate(home, tmp_path):
    from legible_il.datasets.migrate import MigrateConfig, migrate
    from legible_il.datasets.validate import ValidateConfig, validate

    root = tmp_path / "recorded"
    _run(
        [
            str(BIN / "lerobot-record"),
            "--robot.type=legible_il_xarm6_sim",
            "--robot.auto_scene=true",
            "--robot.cameras={observer: {viewpoint: scene, width: 64, height: 48}}",
            "--teleop.type=legible_il_scripted",
            "--dataset.repo_id=local/recorded",
            f"--dataset.root={root}",
            "--dataset.num_episodes=2",
            "--dataset.episode_time_s=3",
            "--dataset.reset_time_s=0.2",
            "--dataset.single_task=Reach the goal legibly",
            "--dataset.push_to_hub=false",
            "--play_sounds=false",
        ],
        home,
    )
    out = subprocess.run(
        [str(BIN / "legible-il"), "dataset", "validate", str(root)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.returncode == 0, out.stdout + out.stderr
    report = json.loads(out.stdout)
    assert report["ok"] and report["layout"] == "lerobot-record" and "migrate" in report["note"]

    import pyarrow.parquet as pq

    data = pq.read_table(sorted((root / "data").glob("*/*.parquet")))
    state = np.stack(data.column("observation.state").to_numpy(zero_copy_only=False))
    ep = data.column("episode_index").to_numpy()
    firsts = [state[ep == e][0] for e in (0, 1)]
    # Each episode starts at home in a scene of its own: top first, then side (round robin).
    assert all(np.abs(f[:6]).max() < 1e-6 for f in firsts)
    assert not np.allclose(firsts[0][15:18], firsts[1][15:18])
    assert [float(f[25]) for f in firsts] == [90.0, 0.0]
    # The demonstrator drove the arm (how far depends on how fast LeRobot's wall-clock loop
    # ran: on a loaded machine an episode holds fewer control steps).
    moved = [float(np.abs(state[ep == e][:, :6]).max()) for e in (0, 1)]
    assert min(moved) > 1e-3, (moved, np.bincount(ep))

    migrated = tmp_path / "migrated"
    summary = migrate(MigrateConfig(root, migrated, demonstrator="scripted", progress=False))
    assert summary["episodes"] == 2 and summary["video"]
    after = validate(ValidateConfig(dataset=migrated))
    assert after["ok"] and after["layout"] == "legible-il", after


def test_lerobot_train_act_and_legible_il_eval_of_the_checkpoint(demos4, home, tmp_path):
    out = tmp_path / "act"
    _run(
        [
            str(BIN / "lerobot-train"),
            "--dataset.repo_id=local/demos4",
            f"--dataset.root={demos4}",
            "--policy.type=act",
            "--policy.device=cpu",
            "--policy.push_to_hub=false",
            "--policy.dim_model=32",
            "--policy.n_heads=2",
            "--policy.dim_feedforward=64",
            "--policy.n_encoder_layers=1",
            "--policy.use_vae=false",
            "--policy.chunk_size=5",
            "--policy.n_action_steps=5",
            "--steps=3",
            "--batch_size=4",
            "--num_workers=0",
            "--save_freq=3",
            "--log_freq=1",
            "--wandb.enable=false",
            f"--output_dir={out}",
        ],
        home,
    )
    policy = out / "checkpoints" / "last" / "pretrained_model"
    assert (policy / "model.safetensors").is_file() and (
        policy / "policy_preprocessor.json"
    ).is_file()
    config = json.loads((policy / "config.json").read_text())
    assert config["type"] == "act" and "observation.environment_state" in config["input_features"]

    evaluated = tmp_path / "eval"
    _run(
        [
            str(BIN / "legible-il"),
            "eval",
            "--policy",
            str(out),
            "--output",
            str(evaluated),
            "--viewpoints",
            "top",
            "--episodes",
            "2",
            "--max-seconds",
            "1",
            "--no-progress",
        ],
        home,
    )
    result = json.loads((evaluated / "eval.json").read_text())
    assert result["source"]["type"] == "act"
    [condition] = result["conditions"]
    assert condition["query_viewpoint"] == "top" and condition["n"] == 2


def test_lerobot_train_legible_mlp_fits_its_statistics(demos4, home, tmp_path):
    from safetensors.torch import load_file

    out = tmp_path / "mlp"
    _run(
        [
            str(BIN / "lerobot-train"),
            "--dataset.repo_id=local/demos4",
            f"--dataset.root={demos4}",
            "--policy.type=legible_mlp",
            "--policy.device=cpu",
            "--steps=2",
            "--batch_size=8",
            "--num_workers=0",
            "--save_freq=2",
            "--wandb.enable=false",
            f"--output_dir={out}",
        ],
        home,
    )
    weights = load_file(out / "checkpoints" / "last" / "pretrained_model" / "model.safetensors")
    # Normalised with the dataset's statistics, not the placeholders (0 and 1).
    assert weights["input_std"].min() < 0.999 and weights["step_std"].max() < 0.1


def test_lerobot_eval_runs_legible_mlp_in_the_legible_reach_env(demos4, home, tmp_path):
    from legible_il.bc.train import TrainConfig, train

    run = tmp_path / "bc"
    train(TrainConfig(dataset=str(demos4), output=run, steps=20, val_episodes=1, progress=False))
    out = tmp_path / "lerobot_eval"
    _run(
        [
            str(BIN / "lerobot-eval"),
            f"--policy.path={run / 'policy'}",
            "--policy.device=cpu",
            "--env.type=legible_il_reach",
            "--env.episode_length=20",
            "--env.observation_width=64",
            "--env.observation_height=48",
            "--eval.n_episodes=2",
            "--eval.batch_size=2",
            # Both copies in this process: LeRobot's default forkserver children cost 20 to
            # 30 s more on a loaded machine; test_plugin_env checks them in-process.
            "--eval.use_async_envs=false",
            f"--output_dir={out}",
        ],
        home,
    )
    info = json.loads((out / "eval_info.json").read_text())
    assert info["overall"]["n_episodes"] == 2
    assert len(info["overall"]["video_paths"]) == 2
    assert all(Path(p).stat().st_size > 0 for p in info["overall"]["video_paths"])


def test_lerobot_dataset_viz_opens_a_legible_il_dataset(demos4, home, tmp_path):
    # Headless: --save 1 writes the Rerun recording instead of opening a viewer.
    _run(
        [
            str(BIN / "lerobot-dataset-viz"),
            "--repo-id",
            "local/demos4",
            "--root",
            str(demos4),
            "--episode-index",
            "1",
            "--save",
            "1",
            "--output-dir",
            str(tmp_path),
            "--num-workers",
            "0",
        ],
        home,
    )
    [recording] = tmp_path.glob("*.rrd")
    assert recording.stat().st_size > 1000
