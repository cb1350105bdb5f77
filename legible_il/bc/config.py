"""The config of ``legible-il train``: light (the command line parses it at once; nothing here
imports torch or LeRobot)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Literal

__all__ = ["TrainConfig"]


@dataclass(frozen=True)
class TrainConfig:
    """Train the behaviour-cloning MLP on legible demonstrations."""

    dataset: str
    """Dataset folder (a LeRobotDataset recorded by legible-il), or a Hub repo id
    (user/name), pulled on demand into $HF_LEROBOT_HOME/REPO_ID."""
    output: Path
    """Run folder: the policy (safetensors + config.json), train_log.jsonl, loss.png."""
    steps: int = 1000
    """Optimiser steps."""
    batch_size: int = 256
    """Frames per step (per process under accelerate)."""
    lr: float = 1e-3
    """Adam learning rate."""
    hidden: tuple[int, ...] = (256, 256)
    """Hidden layer widths."""
    joint_noise: float = 0.0
    """Std of the noise, rad, on the joint positions of jittered copies of the training
    frames, which keep the recorded action so the policy learns to steer back onto the
    demonstrations (legible_il.policies.augment); 0 trains on the frames as recorded."""
    noise_copies: int = 4
    """Jittered copies of each training frame, with --joint-noise above 0."""
    val_episodes: int = 6
    """Whole episodes held out for validation."""
    seed: int = 0
    """Seed of the split, the initial weights and the batches."""
    device: Literal["auto", "cpu", "cuda"] = "auto"
    """Where to train; auto takes a GPU when there is one."""
    log_every: int = 25
    """Steps between log lines (with a validation loss)."""
    overwrite: bool = False
    """Replace a previous run in the output folder."""
    progress: bool = True
    """Show a progress bar."""
