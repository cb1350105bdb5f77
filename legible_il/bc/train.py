"""``legible-il train``: behaviour cloning of the ``legible_mlp`` policy on a demonstrations
dataset, single process or under ``accelerate launch`` (no hand-written distributed code)."""

from __future__ import annotations

import json
import math
import time
from dataclasses import asdict
from pathlib import Path
from typing import Any

from legible_il.bc.config import TrainConfig
from legible_il.errors import UserError
from legible_il.hub.resolve import resolve_dataset
from legible_il.outputs import check_output_folder
from legible_il.policies.augment import jitter_joints
from legible_il.policies.data import load_demonstrations
from legible_il.policies.mlp import (
    INPUT_KEYS,
    OPTIONAL_INPUT_KEYS,
    LegibleMLPConfig,
    LegibleMLPPolicy,
    default_input_features,
    make_legible_mlp_pre_post_processors,
)
from legible_il.task.viewpoint import Viewpoint

__all__ = ["TrainConfig", "train"]


def _check_output(cfg: TrainConfig) -> None:
    out = cfg.output
    check_output_folder(out, "--output")
    if out.is_dir() and any(out.iterdir()) and not cfg.overwrite:
        raise UserError(
            f"--output {out} already holds another run "
            f"({', '.join(sorted(p.name for p in out.iterdir())[:4])}); "
            "choose a new folder or pass --overwrite"
        )


def _validate(cfg: TrainConfig) -> None:
    for name in ("steps", "batch_size", "log_every"):
        if getattr(cfg, name) < 1:
            raise UserError(f"--{name.replace('_', '-')} {getattr(cfg, name)}: it must be >= 1")
    if not (cfg.lr > 0 and math.isfinite(cfg.lr)):
        raise UserError(f"--lr {cfg.lr}: it must be a positive number")
    if cfg.val_episodes < 1:
        raise UserError(f"--val-episodes {cfg.val_episodes}: hold out at least 1 episode")
    if not (cfg.joint_noise >= 0 and math.isfinite(cfg.joint_noise)):
        raise UserError(f"--joint-noise {cfg.joint_noise}: give a std in rad, 0 or more")
    if cfg.noise_copies < 1:
        raise UserError(f"--noise-copies {cfg.noise_copies}: give 1 or more copies")
    if not cfg.hidden or min(cfg.hidden) < 1:
        raise UserError(f"--hidden {cfg.hidden}: give one or more positive layer widths")
    _check_output(cfg)


def _plot(log: list[dict[str, Any]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 3.6), dpi=120)
    steps = [r["step"] for r in log]
    ax.plot(steps, [r["train_loss"] for r in log], label="train")
    ax.plot(steps, [r["val_loss"] for r in log], label="validation")
    ax.set_yscale("log")
    ax.set_xlabel("step")
    ax.set_ylabel("MSE (normalised)")
    ax.set_title("legible_mlp behaviour cloning")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def _optional_features(root: Path, optional: tuple[str, ...]) -> tuple[str, ...]:
    """The optional policy inputs the dataset at ``root`` records (from its info.json)."""
    try:
        feats = json.loads((root / "meta" / "info.json").read_text()).get("features", {})
    except (OSError, ValueError):
        return ()  # load_demonstrations names the problem
    return tuple(k for k in optional if k in feats)


def _training_views(demos: Any) -> list[list[float]]:
    """Every distinct (azimuth, elevation) of the dataset's episodes, degrees: what
    ``eval --viewpoint-grid`` marks as seen in training (validation episodes included: a
    view counts as shown if any episode of the dataset used it)."""
    import numpy as np

    first = np.unique(demos.episode_index, return_index=True)[1].tolist()
    pairs = [demos.columns["episode.viewpoint"][i] for i in first]
    if "episode.observers" in demos.columns:  # both observers of an observer-set episode
        pairs += [demos.columns["episode.observers"][i][j : j + 2] for i in first for j in (0, 2)]
    seen = {(v.azimuth, v.elevation) for v in (Viewpoint.recorded(*p) for p in pairs)}
    return [list(v) for v in sorted(seen)]


def train(cfg: TrainConfig) -> dict[str, Any]:
    """Train; write the run to ``cfg.output``; return the final losses and paths."""
    _validate(cfg)
    import numpy as np
    import torch
    from accelerate import Accelerator
    from accelerate.utils import set_seed
    from lerobot.configs.types import FeatureType, PolicyFeature
    from torch.utils.data import DataLoader, TensorDataset
    from tqdm import tqdm

    root = resolve_dataset(cfg.dataset, progress=cfg.progress)
    # A dataset recorded for observer sets trains a policy that reads their encoding too.
    optional = _optional_features(root, OPTIONAL_INPUT_KEYS)
    input_keys = (*INPUT_KEYS, *optional)
    keys = (*input_keys, "action")
    episode_views = ("episode.viewpoint", *_optional_features(root, ("episode.observers",)))
    demos = load_demonstrations(root, (*keys, *episode_views))
    episodes = demos.episodes
    if len(episodes) <= cfg.val_episodes:
        raise UserError(
            f"--dataset {cfg.dataset} has {len(episodes)} episode(s): too few to hold out "
            f"--val-episodes {cfg.val_episodes} and train on the rest; record more or lower it"
        )
    rng = np.random.default_rng(cfg.seed)
    val_set = set(rng.permutation(episodes)[: cfg.val_episodes].tolist())
    is_val = np.isin(demos.episode_index, list(val_set))

    cpu = cfg.device == "cpu" or (cfg.device == "auto" and not torch.cuda.is_available())
    if cfg.device == "cuda" and not torch.cuda.is_available():
        raise UserError("--device cuda: no CUDA device is available here; use auto or cpu")
    accelerator = Accelerator(cpu=cpu)
    if accelerator.device.type == "cpu":
        # A small MLP is fastest on one thread per process; more threads oversubscribe the
        # cores (measured: 3 ms a step on one thread, 99 ms on two beside another busy job).
        torch.set_num_threads(1)
    set_seed(cfg.seed)

    features = default_input_features()
    for k in optional:
        features[k] = PolicyFeature(FeatureType.ENV, (demos.columns[k].shape[1],))
    policy_cfg = LegibleMLPConfig(
        hidden=tuple(cfg.hidden), lr=cfg.lr, device="cpu", input_features=features
    )
    policy = LegibleMLPPolicy(policy_cfg)
    tensors = {k: torch.from_numpy(np.array(demos.columns[k])) for k in keys}
    # The dataset features are normalised with the dataset's stats; the relative positions
    # and the action step (not in the dataset) with the training frames' own.
    train_rows = torch.as_tensor(np.flatnonzero(~is_val))
    policy.fit_normalization(root, episodes=sorted(set(episodes.tolist()) - val_set))

    train_idx = train_rows
    val_batch = {k: v[torch.as_tensor(np.flatnonzero(is_val))] for k, v in tensors.items()}
    train_full = train_recorded = {k: v[train_idx] for k, v in tensors.items()}
    if cfg.joint_noise > 0:
        copies = jitter_joints(
            {k: v.numpy() for k, v in train_full.items()},
            cfg.joint_noise,
            cfg.noise_copies,
            seed=cfg.seed,
        )
        train_full = {k: torch.cat([v, torch.from_numpy(copies[k])]) for k, v in train_full.items()}
    loader = DataLoader(
        TensorDataset(*(train_full[k] for k in keys)),
        batch_size=min(cfg.batch_size, len(train_idx)),
        shuffle=True,
        drop_last=True,
        generator=torch.Generator().manual_seed(cfg.seed),
    )
    optimizer = torch.optim.Adam(policy.parameters(), lr=cfg.lr)
    # Cosine decay to zero: a short run ends on a settled fit instead of Adam's jitter.
    schedule = torch.optim.lr_scheduler.CosineAnnealingLR(optimizer, T_max=cfg.steps)
    # The schedule stays outside accelerate, which would step it once per process.
    policy, optimizer, loader = accelerator.prepare(policy, optimizer, loader)
    model = accelerator.unwrap_model(policy)
    device = accelerator.device

    def evaluate(batch: dict[str, torch.Tensor]) -> float:
        model.eval()
        with torch.no_grad():
            loss = model({k: v.to(device) for k, v in batch.items()})[0]
        model.train()
        return float(loss)

    cfg.output.mkdir(parents=True, exist_ok=True)
    log: list[dict[str, Any]] = []
    log_path = cfg.output / "train_log.jsonl"
    bar = tqdm(
        total=cfg.steps,
        desc="train",
        unit="step",
        disable=not (cfg.progress and accelerator.is_main_process),
    )
    t0 = time.perf_counter()
    step = 0
    running = 0.0
    with log_path.open("w") if accelerator.is_main_process else open("/dev/null", "w") as fh:
        while step < cfg.steps:
            for values in loader:
                batch = dict(zip(keys, values, strict=True))
                loss, _ = policy(batch)
                if not torch.isfinite(loss):
                    raise UserError(
                        f"the loss became {loss.item()} at step {step + 1}; training stopped. "
                        f"Try a lower learning rate (--lr {cfg.lr / 10:g})"
                    )
                optimizer.zero_grad()
                accelerator.backward(loss)
                accelerator.clip_grad_norm_(policy.parameters(), 10.0)
                optimizer.step()
                schedule.step()
                step += 1
                reduced = accelerator.reduce(loss.detach(), reduction="mean")
                running = float(torch.as_tensor(reduced).item())
                bar.update(1)
                bar.set_postfix(loss=f"{running:.4f}")
                if step % cfg.log_every == 0 or step == cfg.steps:
                    row = {
                        "step": step,
                        "train_loss": running,
                        "val_loss": evaluate(val_batch),
                        "seconds": round(time.perf_counter() - t0, 3),
                    }
                    log.append(row)
                    fh.write(json.dumps(row) + "\n")
                    fh.flush()
                if step >= cfg.steps:
                    break
    bar.close()
    seconds = time.perf_counter() - t0
    result: dict[str, Any] = {
        "output": str(cfg.output),
        "policy": str(cfg.output / "policy"),
        "steps": cfg.steps,
        "processes": accelerator.num_processes,
        "train_frames": len(train_idx),
        "jittered_frames": len(train_full[keys[0]]) - len(train_idx),
        "val_episodes": sorted(int(e) for e in val_set),
        "final_train_loss": evaluate(train_recorded),
        "final_val_loss": evaluate(val_batch),
        "seconds": round(seconds, 2),
    }
    accelerator.wait_for_everyone()
    if accelerator.is_main_process:
        model.save_pretrained(cfg.output / "policy")
        # LeRobot's policy folder holds its processors too (lerobot-eval loads them).
        for pipeline in make_legible_mlp_pre_post_processors(model.config):
            pipeline.save_pretrained(cfg.output / "policy")
        _plot(log, cfg.output / "loss.png")
        summary = {
            **result,
            "config": {**asdict(cfg), "output": str(cfg.output)},
            "dataset": str(cfg.dataset),
            "dataset_path": str(root),
            "training_views": _training_views(demos),
        }
        (cfg.output / "train_summary.json").write_text(json.dumps(summary, indent=2))
    accelerator.wait_for_everyone()
    return result
