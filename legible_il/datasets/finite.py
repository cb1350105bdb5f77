"""Non-finite values (NaN, infinity) in a dataset's numeric columns, found before they are used.

A NaN in one frame trains a network to NaN, scores an episode as NaN (which JSON cannot
hold) and passes unseen through any mean. ``dataset validate`` reports it as a fault; ``train``,
``eval --dataset`` and ``dataset info`` refuse the dataset with the same words before they
start. Light: numpy only.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from legible_il.errors import UserError

__all__ = ["non_finite", "refuse_non_finite"]


def non_finite(columns: Mapping[str, np.ndarray], episode_index: np.ndarray) -> dict[str, str]:
    """For each column holding a NaN or an infinity, where: the episodes and the first frame.

    ``columns`` maps a feature to an (N, ...) array, ``episode_index`` is (N,)."""
    found: dict[str, str] = {}
    episode_index = np.asarray(episode_index)
    for name, values in columns.items():
        values = np.asarray(values)
        if not np.issubdtype(values.dtype, np.floating):
            continue
        bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
        if not bad.any():
            continue
        rows = np.flatnonzero(bad)
        episodes = np.unique(episode_index[rows]).tolist()
        first = int(rows[0])
        first_episode = int(episode_index[first])
        frame = first - int(np.flatnonzero(episode_index == first_episode)[0])
        shown = ", ".join(str(e) for e in episodes[:10]) + (" ..." if len(episodes) > 10 else "")
        found[name] = (
            f"{len(rows)} frame(s) hold NaN or infinite values, in episode(s) {shown} "
            f"(first: episode {first_episode}, frame {frame})"
        )
    return found


def refuse_non_finite(
    root: Path, columns: Mapping[str, np.ndarray], episode_index: np.ndarray, option: str
) -> None:
    """Raise a UserError naming every column of the dataset at ``root`` (given as ``option``)
    that holds non-finite values; nothing when all are finite."""
    found = non_finite(columns, episode_index)
    if not found:
        return
    lines = "; ".join(f"{name}: {where}" for name, where in found.items())
    raise UserError(
        f"{option} {root}: {lines}. The dataset's data files (under {root / 'data'}) are "
        f"broken there: see every fault with legible-il dataset validate {root}, then record "
        "those episodes again or remove them (lerobot-edit-dataset --operation.type "
        "delete_episodes)"
    )
