"""One fault of a dataset, as ``legible-il dataset validate`` reports it."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Fault"]


@dataclass(frozen=True)
class Fault:
    """One thing wrong with a dataset."""

    kind: str
    """Which check failed: info, schema, paths, data-file, episodes-file, episode-index,
    dataset-index, frame-index, index, row-count, values, video-missing, video-unreadable,
    video-frames, video-timestamps, stats, tasks."""
    where: str
    """The file (relative to the dataset) or episode concerned."""
    message: str
