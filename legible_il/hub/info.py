"""``legible-il dataset info``: the summary of a dataset folder or a Hub repo (pulled first).

The summary itself is :func:`legible_il.datasets.info.dataset_summary`; this module adds the
command's options and the repo-id resolution, so the datasets layer never imports the Hub's.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any

import tyro

__all__ = ["InfoConfig", "dataset_info"]


@dataclass(frozen=True)
class InfoConfig:
    """Describe a dataset: episodes and frames per viewpoint and source, legibility, size."""

    dataset: Annotated[str, tyro.conf.Positional]
    """Dataset folder, or a Hub repo id (``user/name``), pulled on demand."""
    revision: str | None = None
    """For a repo id: branch, tag or commit (default: LeRobot's newest compatible version)."""
    legibility: bool = True
    """Score each episode's legibility from its own viewpoint."""
    observer: Path | None = None
    """JSON file of the automatic observer's parameters (beta, threshold, reaction_time);
    default: the built-in observer."""
    progress: bool = True
    """Show download progress bars when pulling."""


def dataset_info(cfg: InfoConfig) -> dict[str, Any]:
    """The summary of the dataset at ``cfg.dataset`` (a folder, or a repo id pulled first)."""
    from legible_il.datasets.info import dataset_summary
    from legible_il.hub.resolve import resolve_dataset
    from legible_il.legibility.observer import load_observer

    observer = load_observer(cfg.observer)
    root = resolve_dataset(cfg.dataset, revision=cfg.revision, progress=cfg.progress)
    summary = dataset_summary(root, legibility=cfg.legibility, observer=observer)
    if str(root) != str(cfg.dataset):
        summary["repo_id"] = cfg.dataset
    return summary
