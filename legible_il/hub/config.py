"""The configs of ``legible-il dataset push|pull|info`` and ``legible-il policy push|pull``:
light (the command line parses them at once; nothing here imports huggingface_hub or
LeRobot)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Annotated

import tyro

from legible_il.legibility.flags import ObserverFileArg

__all__ = [
    "DatasetPullConfig",
    "DatasetPushConfig",
    "InfoConfig",
    "PolicyPullConfig",
    "PolicyPushConfig",
]


@dataclass(frozen=True)
class DatasetPushConfig:
    """Push a legible-il dataset to the Hugging Face Hub (LeRobot's push_to_hub, v3.0 tag)."""

    dataset: Annotated[Path, tyro.conf.Positional]
    """Dataset folder (validated first: a dataset with faults is not pushed)."""
    repo_id: Annotated[str, tyro.conf.Positional]
    """Hub repo id, ``user/name`` (HF_TOKEN or `hf auth login` must allow writing to it)."""
    private: bool = False
    """Create the repo private (an existing repo keeps its visibility)."""
    branch: str | None = None
    """Push to this branch (created if missing) instead of main. LeRobot then moves the
    v3.0 tag to it, so default pulls get this branch."""
    tags: tuple[str, ...] = ()
    """Extra tags for the dataset card (``LeRobot`` and ``legible-il`` are always there)."""
    license: str = "apache-2.0"
    """License identifier for the card."""
    videos: bool = True
    """Upload the videos too."""
    progress: bool = True
    """Show upload progress bars."""


@dataclass(frozen=True)
class DatasetPullConfig:
    """Pull a legible-il dataset from the Hugging Face Hub (LeRobot's version resolution)."""

    repo_id: Annotated[str, tyro.conf.Positional]
    """Hub repo id, ``user/name``."""
    path: Annotated[Path | None, tyro.conf.Positional] = None
    """Where to put it (default: $HF_LEROBOT_HOME/REPO_ID, where LeRobotDataset(REPO_ID)
    looks). Replaced atomically if it holds an earlier pull of the same repo."""
    revision: str | None = None
    """Branch, tag or commit; a version such as v3.0 goes through LeRobot's resolution.
    Default: the newest v3.x version tag this LeRobot can read."""
    progress: bool = True
    """Show download progress bars."""


@dataclass(frozen=True)
class InfoConfig:
    """Describe a dataset: episodes and frames per viewpoint and source, legibility, size."""

    dataset: Annotated[str, tyro.conf.Positional]
    """Dataset folder, or a Hub repo id (``user/name``), pulled on demand."""
    revision: str | None = None
    """For a repo id: branch, tag or commit (default: LeRobot's newest compatible version)."""
    legibility: bool = True
    """Score each episode's legibility from its own viewpoint."""
    observer: ObserverFileArg = None
    progress: bool = True
    """Show download progress bars when pulling."""


@dataclass(frozen=True)
class PolicyPushConfig:
    """Push a trained policy (a legible-il train or rl train run) to the Hugging Face Hub."""

    run: Annotated[Path, tyro.conf.Positional]
    """Run folder of legible-il train or rl train (or its policy/ folder)."""
    repo_id: Annotated[str, tyro.conf.Positional]
    """Hub repo id, ``user/name`` (a model repo)."""
    private: bool = False
    """Create the repo private (an existing repo keeps its visibility)."""
    branch: str | None = None
    """Push to this branch (created from main if missing) instead of main."""
    progress: bool = True
    """Show upload progress bars."""


@dataclass(frozen=True)
class PolicyPullConfig:
    """Pull a trained legible-il policy from the Hugging Face Hub."""

    repo_id: Annotated[str, tyro.conf.Positional]
    """Hub repo id, ``user/name``."""
    output: Annotated[Path | None, tyro.conf.Positional] = None
    """Folder to put it in (default: $HF_LEROBOT_HOME/policies/REPO_ID). Replaced atomically
    if it holds an earlier pull of the same repo."""
    revision: str | None = None
    """Branch, tag or commit (default main)."""
    progress: bool = True
    """Show download progress bars."""
