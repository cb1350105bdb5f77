"""``legible-il dataset validate``: check a legible-il LeRobotDataset on disk, naming every fault.

Checked: ``meta/info.json`` and the legible-il schema; every data and episode-metadata parquet
file readable (a truncated file has no footer); episode indices 0..N-1 without gaps, in the
data and the metadata alike; frame indices 0..len-1 and the global index contiguous; rows per
episode as the metadata says; every video file present and readable, with as many frames as
the episode has data rows; ``meta/stats.json`` holding mean, std, min and max of every
feature; task indices that exist. Reads parquet with pyarrow and videos with PyAV: no torch.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Annotated, Any

import numpy as np
import tyro

from legible_il.errors import UserError

__all__ = ["Fault", "ValidateConfig", "find_faults", "validate"]

_LEROBOT_COLUMNS = ("timestamp", "frame_index", "episode_index", "index", "task_index")


@dataclass(frozen=True)
class ValidateConfig:
    """Check a legible-il dataset: schema, indices, videos against data rows, stats."""

    dataset: Annotated[Path, tyro.conf.Positional]
    """Dataset folder (a LeRobotDataset v3.0)."""


@dataclass(frozen=True)
class Fault:
    """One thing wrong with a dataset."""

    kind: str
    """Which check failed: info, schema, data-file, episodes-file, episode-index, frame-index,
    index, row-count, video-missing, video-unreadable, video-frames, stats, tasks."""
    where: str
    """The file (relative to the dataset) or episode concerned."""
    message: str


def _read_parquet(root: Path, pattern: str, kind: str, faults: list[Fault]) -> Any:
    """All the files matching ``pattern`` as one table; a fault for each unreadable file."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    tables = []
    for path in sorted(root.glob(pattern)):
        rel = str(path.relative_to(root))
        try:
            tables.append(pq.read_table(path))
        except (pa.ArrowInvalid, OSError) as err:
            faults.append(Fault(kind, rel, f"unreadable, truncated or corrupt ({err})"))
    if not tables:
        return None
    try:
        return pa.concat_tables(tables, promote_options="default")
    except pa.ArrowInvalid as err:
        faults.append(Fault(kind, pattern, f"files have different columns ({err})"))
        return None


def _gaps(indices: np.ndarray, n: int) -> str:
    missing = sorted(set(range(n)) - set(indices.tolist()))
    extra = sorted(set(indices.tolist()) - set(range(n)))
    parts = []
    if missing:
        parts.append(f"missing {missing[:10]}{' ...' if len(missing) > 10 else ''}")
    if extra:
        parts.append(f"unexpected {extra[:10]}{' ...' if len(extra) > 10 else ''}")
    return ", ".join(parts)


def _video_frames(path: Path) -> int:
    """Frames in a video file: the container's count, or a decode when it has none."""
    import av

    container = av.open(str(path))
    try:
        stream = container.streams.video[0]
        if stream.frames:
            return int(stream.frames)
        return sum(1 for _ in container.decode(stream))
    finally:
        container.close()


def _check_info(root: Path, faults: list[Fault]) -> dict[str, Any] | None:
    from legible_il.datasets.schema import (
        OBSERVER_IMAGE,
        OBSERVERS,
        dataset_features,
        features_mismatch,
    )

    path = root / "meta" / "info.json"
    try:
        info = json.loads(path.read_text())
    except FileNotFoundError:
        faults.append(Fault("info", "meta/info.json", "missing: not a LeRobot dataset"))
        return None
    except (OSError, json.JSONDecodeError) as err:
        faults.append(Fault("info", "meta/info.json", f"unreadable ({err})"))
        return None
    missing = [
        k for k in ("codebase_version", "fps", "features", "total_episodes") if k not in info
    ]
    if missing:
        faults.append(Fault("info", "meta/info.json", f"lacks {', '.join(missing)}"))
        return None
    if not str(info["codebase_version"]).startswith("v3."):
        faults.append(
            Fault(
                "info",
                "meta/info.json",
                f"codebase_version {info['codebase_version']}: legible-il reads v3.x datasets",
            )
        )
    feats = info["features"]
    image = feats.get(OBSERVER_IMAGE)
    size = tuple(image["shape"][:2]) if image else None
    # A dataset recorded for observer sets has their two features besides the usual ones.
    expected = dataset_features(size, observers=OBSERVERS in feats)  # type: ignore[arg-type]
    for problem in features_mismatch(feats, expected):
        faults.append(Fault("schema", "meta/info.json", problem))
    return info


def find_faults(root: Path) -> list[Fault]:
    """Every fault of the dataset at ``root`` (empty when it is sound)."""
    faults: list[Fault] = []
    info = _check_info(root, faults)
    if info is None:
        return faults
    fps = float(info["fps"])
    n_episodes = int(info["total_episodes"])

    episodes = _read_parquet(root, "meta/episodes/*/*.parquet", "episodes-file", faults)
    data = _read_parquet(root, "data/*/*.parquet", "data-file", faults)
    if episodes is None and not any(f.kind == "episodes-file" for f in faults):
        faults.append(Fault("episodes-file", "meta/episodes", "no episode metadata files"))
    if data is None and not any(f.kind == "data-file" for f in faults):
        faults.append(Fault("data-file", "data", "no data files"))

    lengths: dict[int, int] = {}
    if episodes is not None:
        ep_meta = np.asarray(episodes.column("episode_index").to_numpy(), dtype=np.int64)
        lengths = dict(zip(ep_meta.tolist(), episodes.column("length").to_pylist(), strict=True))
        if len(np.unique(ep_meta)) != len(ep_meta):
            faults.append(Fault("episode-index", "meta/episodes", "an episode is listed twice"))
        gap = _gaps(ep_meta, n_episodes)
        if gap:
            faults.append(
                Fault(
                    "episode-index",
                    "meta/episodes",
                    f"episode indices are not 0..{n_episodes - 1} (info.json): {gap}",
                )
            )

    if data is not None:
        names = data.column_names
        absent = [c for c in _LEROBOT_COLUMNS if c not in names]
        if absent:
            faults.append(Fault("schema", "data", f"data files lack columns {absent}"))
        else:
            _check_rows(data, lengths, n_episodes, info, faults)

    if episodes is not None:
        for key, spec in info["features"].items():
            if spec.get("dtype") == "video":
                _check_videos(root, info, episodes, key, fps, lengths, faults)
    _check_stats(root, info, faults)
    return faults


def _check_rows(
    data: Any, lengths: dict[int, int], n_episodes: int, info: dict[str, Any], faults: list[Fault]
) -> None:
    ep = np.asarray(data.column("episode_index").to_numpy(), dtype=np.int64)
    frame = np.asarray(data.column("frame_index").to_numpy(), dtype=np.int64)
    index = np.asarray(data.column("index").to_numpy(), dtype=np.int64)
    task = np.asarray(data.column("task_index").to_numpy(), dtype=np.int64)
    gap = _gaps(np.unique(ep), n_episodes)
    if gap:
        faults.append(Fault("episode-index", "data", f"episode indices in the data rows: {gap}"))
    total = int(info.get("total_frames", len(index)))
    if len(index) != total:
        faults.append(
            Fault("row-count", "data", f"{len(index)} rows, info.json says {total} frames")
        )
    order = np.argsort(index, kind="stable")
    if not np.array_equal(index[order], np.arange(len(index))):
        faults.append(Fault("index", "data", f"global index is not 0..{len(index) - 1}"))
    for e in np.unique(ep).tolist():
        rows = np.flatnonzero(ep == e)
        frames = np.sort(frame[rows])
        if not np.array_equal(frames, np.arange(len(rows))):
            faults.append(
                Fault("frame-index", f"episode {e}", f"frame indices are not 0..{len(rows) - 1}")
            )
        if e in lengths and lengths[e] != len(rows):
            faults.append(
                Fault(
                    "row-count",
                    f"episode {e}",
                    f"{len(rows)} data rows, the episode metadata says {lengths[e]}",
                )
            )
    n_tasks = info.get("total_tasks")
    if n_tasks is not None and len(task) and (task.min() < 0 or task.max() >= int(n_tasks)):
        faults.append(
            Fault("tasks", "data", f"task_index outside 0..{int(n_tasks) - 1} (info.json)")
        )


def _check_videos(
    root: Path,
    info: dict[str, Any],
    episodes: Any,
    key: str,
    fps: float,
    lengths: dict[int, int],
    faults: list[Fault],
) -> None:
    cols = [f"videos/{key}/{c}" for c in ("chunk_index", "file_index", "to_timestamp")]
    if any(c not in episodes.column_names for c in cols):
        faults.append(Fault("video-missing", "meta/episodes", f"no video columns for {key}"))
        return
    template = info.get(
        "video_path", "videos/{video_key}/chunk-{chunk_index:03d}/file-{file_index:03d}.mp4"
    )
    rows = episodes.select(["episode_index", *cols]).to_pylist()
    by_file: dict[str, list[tuple[int, float]]] = {}
    for r in rows:
        rel = template.format(video_key=key, chunk_index=r[cols[0]], file_index=r[cols[1]])
        by_file.setdefault(rel, []).append((r["episode_index"], float(r[cols[2]])))
    for rel, eps in sorted(by_file.items()):
        path = root / rel
        if not path.is_file():
            which = ", ".join(str(e) for e, _ in eps)
            faults.append(Fault("video-missing", rel, f"missing (episode {which})"))
            continue
        try:
            frames = _video_frames(path)
        except Exception as err:  # PyAV raises many kinds for a damaged file
            faults.append(Fault("video-unreadable", rel, f"cannot be decoded ({err})"))
            continue
        expected = sum(lengths.get(e, 0) for e, _ in eps)
        if frames != expected:
            which = ", ".join(f"{e} ({lengths.get(e, '?')} rows)" for e, _ in eps)
            faults.append(
                Fault(
                    "video-frames",
                    rel,
                    f"{frames} frames, but its episode(s) {which} have {expected} data rows",
                )
            )
            continue
        end = max(t for _, t in eps)
        if abs(end * fps - frames) > 1:
            faults.append(
                Fault(
                    "video-frames",
                    rel,
                    f"{frames} frames at {fps:g} fps, the metadata ends at {end:.3f} s",
                )
            )


def _check_stats(root: Path, info: dict[str, Any], faults: list[Fault]) -> None:
    path = root / "meta" / "stats.json"
    try:
        stats = json.loads(path.read_text())
    except FileNotFoundError:
        faults.append(Fault("stats", "meta/stats.json", "missing"))
        return
    except (OSError, json.JSONDecodeError) as err:
        faults.append(Fault("stats", "meta/stats.json", f"unreadable ({err})"))
        return
    for key, spec in info["features"].items():
        if key in _LEROBOT_COLUMNS or spec.get("dtype") in ("string",):
            continue
        have = stats.get(key)
        if not isinstance(have, dict):
            faults.append(Fault("stats", "meta/stats.json", f"no statistics for {key!r}"))
            continue
        lack = [s for s in ("mean", "std", "min", "max") if s not in have]
        if lack:
            faults.append(Fault("stats", "meta/stats.json", f"{key!r} lacks {', '.join(lack)}"))
            continue
        if spec.get("dtype") != "video":
            dim = int(np.prod(spec["shape"]))
            size = np.asarray(have["mean"], dtype=float).size
            if size != dim:
                faults.append(
                    Fault("stats", "meta/stats.json", f"{key!r} mean has {size} values, not {dim}")
                )
            elif not np.all(np.isfinite(np.asarray(have["mean"], dtype=float))):
                faults.append(Fault("stats", "meta/stats.json", f"{key!r} mean is not finite"))


def validate(cfg: ValidateConfig) -> dict[str, Any]:
    """Check the dataset; the report lists every fault (``ok`` is False when any)."""
    root = Path(cfg.dataset)
    if not root.is_dir():
        raise UserError(f"{root}: no such folder; give a dataset folder")
    faults = find_faults(root)
    return {
        "dataset": str(root),
        "ok": not faults,
        "faults": [asdict(f) for f in faults],
    }
