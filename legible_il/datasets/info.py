"""What a legible-il dataset folder holds, per viewpoint and per source, with the legibility
of its demonstrations: ``legible-il dataset info`` (:mod:`legible_il.hub.info`, which also
takes repo ids) prints it, and the Hub dataset card states it.

Each episode is scored from the viewpoint it was recorded for, by the function every command
uses (:func:`legible_il.legibility.episode.score_episode`: its clip, start to arrival plus 0.5 s, at
the dataset's fps, watched by the automatic observer), so the numbers are those of
``legible-il eval --dataset``. Reads parquet with pyarrow: no torch.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from legible_il.datasets.schema import Source
from legible_il.datasets.validate import require_sound
from legible_il.errors import UserError
from legible_il.legibility.episode import score_episode
from legible_il.legibility.motion import motion_stats
from legible_il.legibility.observer import DEFAULT_OBSERVER, ObserverConfig
from legible_il.legibility.results import EpisodeScore, summarise
from legible_il.task.viewpoint import Viewpoint

__all__ = ["dataset_summary"]

_COLUMNS = (
    "episode_index",
    "observation.ee_pos",
    "observation.goal",
    "observation.distractor",
    "episode.viewpoint",
    "episode.source",
    "episode.success",
    "observation.state",
)


def _flat(table: Any, name: str, n: int) -> np.ndarray:
    col = table.column(name).combine_chunks()
    values = col.flatten() if hasattr(col, "flatten") else col
    return np.asarray(values.to_numpy(zero_copy_only=False), dtype=float).reshape(n, -1)


def dataset_summary(
    root: Path, legibility: bool = True, observer: ObserverConfig = DEFAULT_OBSERVER
) -> dict[str, Any]:
    """Counts per viewpoint and per source, fps, features, size and (optionally) legibility.

    ``per_viewpoint[view]["legibility"]`` holds the numbers of an ``eval`` condition (the
    observer score over the episodes that arrive and over all, right guesses, t_pause, Dragan
    legibility, clearance, time to goal); ``observer`` the observer's parameters.
    """
    import pyarrow.parquet as pq

    info_path = root / "meta" / "info.json"
    if not root.exists():
        raise UserError(f"{root}: does not exist; give a dataset folder or a Hub repo id")
    if not info_path.is_file():
        raise UserError(f"{root}: not a LeRobot dataset (no meta/info.json)")
    require_sound(root, "dataset")
    info = json.loads(info_path.read_text())
    files = sorted((root / "data").glob("*/*.parquet"))
    try:
        table = pq.read_table(files, columns=list(_COLUMNS))
    except Exception as err:  # pyarrow raises several kinds for bad or foreign files
        raise UserError(
            f"{root}: cannot read the legible-il columns ({err}); run legible-il dataset "
            "validate on it"
        ) from None
    n = table.num_rows
    ep = np.asarray(table.column("episode_index").to_numpy(), dtype=np.int64)
    cols = {c: _flat(table, c, n) for c in _COLUMNS[1:]}
    fps = float(info["fps"])
    per_view: dict[str, dict[str, Any]] = {}
    per_source: dict[str, dict[str, int]] = {}
    scores: dict[str, list[EpisodeScore]] = {}
    dt = 1.0 / fps
    for e in np.unique(ep).tolist():
        rows = ep == e
        az, el = cols["episode.viewpoint"][rows][0]
        view = Viewpoint.recorded(az, el)
        key = str(view)
        src_value = int(cols["episode.source"][rows][0, 0])
        known = {s.value for s in Source}
        source = Source(src_value).name.lower() if src_value in known else str(src_value)
        v = per_view.setdefault(key, {"episodes": 0, "frames": 0, "successes": 0})
        v["episodes"] += 1
        v["frames"] += int(rows.sum())
        v["successes"] += int(bool(cols["episode.success"][rows][-1, 0]))
        s = per_source.setdefault(source, {"episodes": 0, "frames": 0})
        s["episodes"] += 1
        s["frames"] += int(rows.sum())
        if legibility:
            r = score_episode(
                cols["observation.ee_pos"][rows],
                cols["observation.goal"][rows][0],
                cols["observation.distractor"][rows][0],
                view,
                dt,
                observer,
            )
            motion = motion_stats(
                cols["observation.ee_pos"][rows], cols["observation.state"][rows][:, :6], dt
            )
            scores.setdefault(key, []).append(EpisodeScore.of(view, view, r, motion))
    for key, v in per_view.items():
        v["success_rate"] = round(v.pop("successes") / v["episodes"], 4)
        if legibility:
            row = summarise(scores[key], key, key)
            v["legibility"] = {
                name: _rounded(val)
                for name, val in row.items()
                if name not in ("query_viewpoint", "observer_viewpoint", "n", "success_rate")
            }
    # huggingface_hub's local-dir cache of a pulled copy is not part of the dataset.
    all_files = [
        p for p in root.rglob("*") if p.is_file() and p.relative_to(root).parts[0] != ".cache"
    ]
    return {
        "path": str(root),
        "codebase_version": info.get("codebase_version"),
        "robot_type": info.get("robot_type"),
        "fps": info["fps"],
        "episodes": len(np.unique(ep)),
        "frames": int(n),
        "per_viewpoint": dict(sorted(per_view.items())),
        "per_source": dict(sorted(per_source.items())),
        "features": {
            k: {"dtype": f["dtype"], "shape": list(f["shape"])} for k, f in info["features"].items()
        },
        "video": any(f["dtype"] == "video" for f in info["features"].values()),
        "files": len(all_files),
        "size_bytes": int(sum(p.stat().st_size for p in all_files)),
        "tasks": int(info.get("total_tasks", 0)),
        **({"observer": observer.to_dict()} if legibility else {}),
    }


def _rounded(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _rounded(v) for k, v in value.items()}
    return round(value, 4) if isinstance(value, float) else value
