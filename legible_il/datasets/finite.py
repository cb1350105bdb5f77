"""Non-finite values (NaN, infinity) in a dataset's numeric columns, found before they are used.

A NaN in one frame trains a network to NaN, scores an episode as NaN (which JSON cannot
hold) and passes unseen through any mean. ``dataset validate`` reports it as a fault, and so
``train``, ``eval --dataset`` and ``dataset info`` refuse the dataset before they start
(:func:`legible_il.datasets.validate.require_sound`). Light: numpy only.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

__all__ = ["non_finite"]


def non_finite(columns: Mapping[str, np.ndarray], episode_index: np.ndarray) -> dict[str, str]:
    """For each column holding a NaN or an infinity, where: the episodes and the first frame.

    ``columns`` maps a feature to an (N, ...) array, ``episode_index`` is (N,)."""
    found: dict[str, str] = {}
    episode_index = np.asarray(episode_index)
    for name, values in columns.items():
        values = np.asarray(values)
        if not np.issubdtype(values.dtype, np.floating) or len(values) == 0:
            continue  # (0, -1) is no shape numpy can make; no frames hold nothing bad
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
