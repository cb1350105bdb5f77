"""``legible-il dataset info``: the summary of a dataset folder or a Hub repo (pulled first).

The summary itself is :func:`legible_il.datasets.info.dataset_summary`; this module adds the
command's options and the repo-id resolution, so the datasets layer never imports the Hub's.
"""

from __future__ import annotations

from typing import Any

from legible_il.datasets.info import dataset_summary
from legible_il.hub.config import InfoConfig
from legible_il.hub.resolve import resolve_dataset
from legible_il.legibility.observer import load_observer

__all__ = ["InfoConfig", "dataset_info"]


def dataset_info(cfg: InfoConfig) -> dict[str, Any]:
    """The summary of the dataset at ``cfg.dataset`` (a folder, or a repo id pulled first)."""
    observer = load_observer(cfg.observer)
    root = resolve_dataset(cfg.dataset, revision=cfg.revision, progress=cfg.progress)
    summary = dataset_summary(root, legibility=cfg.legibility, observer=observer)
    if str(root) != str(cfg.dataset):
        summary["repo_id"] = cfg.dataset
    return summary
