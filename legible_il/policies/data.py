"""The fast input path: a state-only dataset's columns, read once into memory.

A state-only policy must not decode video per sample: the needed columns are read from the
dataset's parquet files with pyarrow into arrays, and training batches from memory.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from legible_il.datasets.schema import dataset_features
from legible_il.datasets.validate import require_sound
from legible_il.errors import UserError

__all__ = ["Demonstrations", "load_demonstrations"]


@dataclass(frozen=True)
class Demonstrations:
    """Columns of a dataset, one row per frame."""

    root: Path
    columns: dict[str, np.ndarray]
    """Feature name to (N, dim) float32 array."""
    episode_index: np.ndarray
    """(N,) episode of each frame."""
    stats: dict[str, dict[str, np.ndarray]]
    """The dataset's own statistics (meta/stats.json), per feature."""
    fps: int

    @property
    def episodes(self) -> np.ndarray:
        return np.unique(self.episode_index)

    def __len__(self) -> int:
        return len(self.episode_index)


def _column(table: Any, name: str) -> np.ndarray:
    """A list-of-floats column as an (N, dim) array, without a Python loop over rows."""
    col = table.column(name).combine_chunks()
    values = col.flatten().to_numpy(zero_copy_only=False)
    return np.asarray(values, dtype=np.float32).reshape(len(col), -1)


def load_demonstrations(source: str | Path, keys: tuple[str, ...]) -> Demonstrations:
    """Read ``keys`` of the dataset at ``source`` (a local LeRobotDataset folder)."""
    import pyarrow.parquet as pq

    root = Path(source)
    if not (root / "meta" / "info.json").is_file():
        what = "does not exist" if not root.exists() else "is not a LeRobot dataset (no info.json)"
        raise UserError(
            f"--dataset {source}: {what}; give the folder of a dataset recorded with "
            "legible-il generate or legible-il record"
        )
    try:
        features = dict(json.loads((root / "meta" / "info.json").read_text())["features"])
    except (OSError, ValueError, KeyError, TypeError):
        features = {}  # an unreadable info.json is named by the checks below
    missing = [k for k in keys if features and k not in features]
    if missing:
        raise UserError(
            f"--dataset {source} lacks the features the policy needs: {', '.join(missing)} "
            f"(it has {', '.join(sorted(k for k in features if '.' in k))}); record it "
            f"with legible-il, whose schema is {', '.join(k for k in dataset_features())}"
        )
    require_sound(root, "--dataset")  # before LeRobot reads it: a broken file, named
    from lerobot.datasets.dataset_metadata import LeRobotDatasetMetadata

    meta = LeRobotDatasetMetadata(f"local/{root.name}", root=root)
    files = sorted((root / "data").glob("*/*.parquet"))
    table = pq.read_table(files, columns=[*keys, "episode_index"]) if files else None
    if table is None or table.num_rows == 0:
        raise UserError(f"--dataset {source} holds no frames")
    columns = {k: _column(table, k) for k in keys}
    episode = np.asarray(table.column("episode_index").to_numpy(), dtype=np.int64)
    all_stats = meta.stats or {}
    stats = {k: {s: np.asarray(v) for s, v in all_stats[k].items()} for k in keys if k in all_stats}
    return Demonstrations(
        root=root, columns=columns, episode_index=episode, stats=stats, fps=int(meta.fps)
    )
