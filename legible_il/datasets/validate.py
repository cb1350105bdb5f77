"""``legible-il dataset validate``: check a legible-il LeRobotDataset on disk, naming every fault.

Checked: ``meta/info.json`` and the legible-il schema; the ``data_path`` and ``video_path``
templates naming files inside the dataset (relative, no ``..``: a pulled dataset's templates
decide where recording into it writes); every data and episode-metadata parquet file
readable (a truncated file has no footer); episode indices 0..N-1 without gaps, in the data
and the metadata alike; each episode's ``dataset_from_index``/``dataset_to_index`` contiguous
and matching its data rows; frame indices 0..len-1 and the global index contiguous; rows per
episode as the metadata says; every video file present and readable, with as many frames as
the episode has data rows, and each episode's ``from_timestamp``/``to_timestamp`` in it
contiguous and as long as the episode; ``meta/tasks.parquet`` readable, its task indices
0..T-1 as ``total_tasks`` says, holding every task the data and the episodes name;
``meta/stats.json`` holding mean, std, min and max of every feature; one scene per episode
(goal, distractor and viewpoint constant over its frames) and ``observation.environment_state``
equal to the goal, the distractor and the viewpoint encoding. Reads parquet with pyarrow and
videos with PyAV: no torch.

The three layouts told apart (``layout`` in the report) are
:mod:`legible_il.datasets.layout`'s; the videos' checks are
:mod:`legible_il.datasets.video_checks`'s.
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from legible_il.arm.xarm6 import JOINT_NAMES
from legible_il.datasets.config import ValidateConfig
from legible_il.datasets.fault import Fault
from legible_il.datasets.finite import non_finite
from legible_il.datasets.layout import (
    LAYOUT_CURRENT,
    LAYOUT_LEROBOT_RECORD,
    LAYOUT_OLDER,
    LEROBOT_COLUMNS,
    dataset_layout,
    lerobot_record_state_names,
    template_faults,
)
from legible_il.datasets.schema import (
    ENVIRONMENT_STATE,
    ENVIRONMENT_STATE_PARTS,
    OBSERVER_IMAGE,
    OBSERVERS,
    dataset_features,
    features_mismatch,
)
from legible_il.datasets.video_checks import check_videos
from legible_il.errors import UserError

__all__ = ["Fault", "ValidateConfig", "find_faults", "require_sound", "validate"]

_HOME_TOLERANCE = 1e-3
"""rad: an automatic scene starts with the arm exactly at home."""


def _read_parquet(root: Path, pattern: str, kind: str, faults: list[Fault]) -> Any:
    """All the files matching ``pattern`` as one table; a fault for each unreadable file."""
    from concurrent.futures import ThreadPoolExecutor

    import pyarrow as pa
    import pyarrow.parquet as pq

    def read(path: Path) -> Any:
        try:
            return pq.read_table(path)
        except (pa.ArrowInvalid, OSError) as err:
            return err

    paths = sorted(root.glob(pattern))
    # pyarrow reads without the interpreter lock: a few files at once take a third of the
    # time of one after the other (every train, eval --dataset and info runs this first).
    with ThreadPoolExecutor(max_workers=4) as pool:
        read_back = list(pool.map(read, paths))
    tables = []
    for path, table in zip(paths, read_back, strict=True):
        if isinstance(table, BaseException):
            rel = str(path.relative_to(root))
            faults.append(Fault(kind, rel, f"unreadable, truncated or corrupt ({table})"))
        else:
            tables.append(table)
    if not tables:
        return None
    try:
        return pa.concat_tables(tables, promote_options="permissive")
    except (pa.ArrowInvalid, pa.ArrowTypeError) as err:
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


def _check_info(root: Path, faults: list[Fault]) -> dict[str, Any] | None:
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
    layout = dataset_layout(feats)
    if layout == LAYOUT_LEROBOT_RECORD:
        _check_lerobot_record_features(feats, faults)
        return info
    # A dataset recorded for observer sets has their two features besides the usual ones.
    expected = dataset_features(size, observers=OBSERVERS in feats)  # type: ignore[arg-type]
    if layout == LAYOUT_OLDER:
        faults.append(
            Fault(
                "migrate",
                "meta/info.json",
                f"a dataset of an older legible-il, without {ENVIRONMENT_STATE!r} (the task "
                "as LeRobot's stock policies read it): `legible-il dataset migrate SRC DST` "
                "writes a copy in the current layout",
            )
        )
        expected.pop(ENVIRONMENT_STATE)
    for problem in features_mismatch(feats, expected):  # type: ignore[arg-type]
        faults.append(Fault("schema", "meta/info.json", problem))
    for problem in template_faults(info):
        faults.append(Fault("paths", "meta/info.json", problem))
    return info


def _check_lerobot_record_features(feats: dict[str, Any], faults: list[Fault]) -> None:
    state = feats["observation.state"]
    n = len(lerobot_record_state_names())
    if state.get("dtype") != "float32" or tuple(state.get("shape", ())) != (n,):
        faults.append(
            Fault("schema", "meta/info.json", f"'observation.state' is not float32 of shape ({n},)")
        )
    action = feats.get("action", {})
    names = [f"{j}.pos" for j in JOINT_NAMES]
    if list(action.get("names") or []) != names or tuple(action.get("shape", ())) != (6,):
        faults.append(
            Fault(
                "schema",
                "meta/info.json",
                f"'action' is not the joint position targets {names} (a torque recording?)",
            )
        )


_READ_ATTEMPTS = 20


def find_faults(root: Path) -> list[Fault]:
    """Every fault of the dataset at ``root`` (empty when it is sound), read from one
    version of it.

    A recorder publishes each episode by swapping a new dataset folder in at ``root``, so a
    read of info.json and then the data files may straddle a swap. The folder read is held
    open while it is read (its inode number cannot be reused then), and the read counts only
    if ``root`` is still that folder afterwards; otherwise it is read again."""
    for _ in range(_READ_ATTEMPTS):
        try:
            fd = os.open(root, os.O_RDONLY | os.O_DIRECTORY)
        except OSError:  # gone, or not a folder: reported as it is
            return _find_faults_once(root)
        try:
            try:
                faults = _find_faults_once(root)
            except Exception:
                if _still(fd, root):
                    raise
                continue
            if _still(fd, root):
                return faults
        finally:
            os.close(fd)
    raise UserError(
        f"{root} was replaced {_READ_ATTEMPTS} times while it was being checked: a recorder "
        "is saving into it; check it again once the recording has stopped"
    )


def require_sound(root: Path, option: str) -> None:
    """Refuse the dataset at ``root`` (given as ``option``, e.g. ``--dataset``) with one line
    if it has a fault: every command that reads a dataset checks what ``validate`` checks
    first, so that a broken file is named instead of failing deep inside (a pyarrow
    traceback) or passing silently (a deleted video, wrong totals, NaN)."""
    # An older layout is sound, only older: migrating is advice here, not a refusal.
    faults = [f for f in find_faults(root) if f.kind != "migrate"]
    if not faults:
        return
    first = faults[0]
    place = root / first.where if (root / first.where).exists() else first.where
    more = f" (and {len(faults) - 1} more fault(s))" if len(faults) > 1 else ""
    raise UserError(
        f"{option} {root} is broken: {first.kind} in {place}: {first.message}{more}; "
        f"legible-il dataset validate {root} lists every fault"
    )


def _still(fd: int, root: Path) -> bool:
    """Whether ``root`` is still the folder open at ``fd``."""
    try:
        now = os.stat(root)
    except OSError:
        return False
    held = os.fstat(fd)
    return (now.st_dev, now.st_ino) == (held.st_dev, held.st_ino)


def _find_faults_once(root: Path) -> list[Fault]:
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

    if episodes is not None:
        _check_dataset_index(episodes, faults)

    if data is not None:
        names = data.column_names
        absent = [c for c in LEROBOT_COLUMNS if c not in names]
        if absent:
            faults.append(Fault("schema", "data", f"data files lack columns {absent}"))
        else:
            _check_rows(data, lengths, n_episodes, info, faults)
            if episodes is not None:
                _check_rows_in_ranges(data, episodes, faults)
            _check_scenes(data, dataset_layout(info["features"]), faults)
            _check_finite(data, info, faults)

    if episodes is not None:
        for key, spec in info["features"].items():
            if spec.get("dtype") == "video":
                check_videos(root, info, episodes, key, fps, lengths, faults)
    _check_tasks(root, info, data, episodes, faults)
    _check_stats(root, info, faults)
    return faults


def _check_dataset_index(episodes: Any, faults: list[Fault]) -> None:
    """Episode k's rows are [dataset_from_index, dataset_to_index): contiguous from 0, as long
    as the episode (LeRobot reads an episode's frames by these two numbers alone)."""
    cols = ("episode_index", "length", "dataset_from_index", "dataset_to_index")
    if any(c not in episodes.column_names for c in cols):
        missing = [c for c in cols if c not in episodes.column_names]
        faults.append(Fault("dataset-index", "meta/episodes", f"no columns {missing}"))
        return
    rows = sorted(episodes.select(list(cols)).to_pylist(), key=lambda r: r["episode_index"])
    expected_from = 0
    for r in rows:
        start, stop = r["dataset_from_index"], r["dataset_to_index"]
        where = f"episode {r['episode_index']}"
        if start != expected_from:
            faults.append(
                Fault(
                    "dataset-index",
                    where,
                    f"dataset_from_index is {start}, the episode before ends at {expected_from}",
                )
            )
        if stop - start != r["length"]:
            faults.append(
                Fault(
                    "dataset-index",
                    where,
                    f"dataset_to_index - dataset_from_index is {stop - start}, its length is "
                    f"{r['length']}",
                )
            )
        expected_from = stop


def _check_rows_in_ranges(data: Any, episodes: Any, faults: list[Fault]) -> None:
    """Every data row's global index lies in its episode's [from, to) range."""
    if "dataset_from_index" not in episodes.column_names:
        return
    ep = np.asarray(data.column("episode_index").to_numpy(), dtype=np.int64)
    index = np.asarray(data.column("index").to_numpy(), dtype=np.int64)
    ranges = {
        r["episode_index"]: (r["dataset_from_index"], r["dataset_to_index"])
        for r in episodes.select(
            ["episode_index", "dataset_from_index", "dataset_to_index"]
        ).to_pylist()
    }
    for e, (start, stop) in sorted(ranges.items()):
        rows = index[ep == e]
        if len(rows) and (rows.min() < start or rows.max() >= stop):
            faults.append(
                Fault(
                    "dataset-index",
                    f"episode {e}",
                    f"its data rows have index {rows.min()}..{rows.max()}, outside "
                    f"[{start}, {stop}) (dataset_from_index, dataset_to_index)",
                )
            )


def _check_tasks(
    root: Path, info: dict[str, Any], data: Any, episodes: Any, faults: list[Fault]
) -> None:
    """meta/tasks.parquet: readable, indices 0..T-1 (T = total_tasks), every task used."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    rel = "meta/tasks.parquet"
    path = root / rel
    n_tasks = info.get("total_tasks")
    if not path.is_file():
        if n_tasks:
            faults.append(Fault("tasks", rel, f"missing; info.json says {n_tasks} task(s)"))
        return
    try:
        table = pq.read_table(path)
    except (pa.ArrowInvalid, OSError) as err:
        faults.append(Fault("tasks", rel, f"unreadable, truncated or corrupt ({err})"))
        return
    if "task_index" not in table.column_names or "task" not in table.column_names:
        faults.append(Fault("tasks", rel, f"columns {table.column_names}, not task, task_index"))
        return
    indices = table.column("task_index").to_pylist()
    names = table.column("task").to_pylist()
    if sorted(indices) != list(range(len(indices))):
        faults.append(Fault("tasks", rel, f"task indices {sorted(indices)[:10]} are not 0..T-1"))
    if n_tasks is not None and len(indices) != int(n_tasks):
        faults.append(Fault("tasks", rel, f"{len(indices)} task(s), info.json says {n_tasks}"))
    if data is not None and "task_index" in data.column_names:
        used = set(np.unique(np.asarray(data.column("task_index").to_numpy())).tolist())
        unknown = sorted(used - set(indices))
        if unknown:
            faults.append(Fault("tasks", rel, f"lacks task indices {unknown} the data uses"))
    if episodes is not None and "tasks" in episodes.column_names:
        named = {t for ts in episodes.column("tasks").to_pylist() for t in (ts or [])}
        absent = sorted(named - set(names))
        if absent:
            faults.append(Fault("tasks", rel, f"lacks tasks the episodes name: {absent[:3]}"))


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


def _check_finite(data: Any, info: dict[str, Any], faults: list[Fault]) -> None:
    """No NaN or infinity in a float feature: one would train, score and average as NaN."""
    names = [
        name
        for name, spec in info["features"].items()
        if str(spec.get("dtype", "")).startswith("float") and name in data.column_names
    ]
    episodes = np.asarray(data.column("episode_index").to_numpy(), dtype=np.int64)
    found = non_finite({name: _columns(data, name) for name in names}, episodes)
    for name, where in found.items():
        faults.append(Fault("values", "data", f"{name}: {where}"))


def _columns(data: Any, name: str) -> np.ndarray:
    col = data.column(name).combine_chunks()
    flat = col.flatten() if hasattr(col, "flatten") else col  # (1,) features are scalars
    values = np.asarray(flat.to_numpy(zero_copy_only=False), dtype=np.float64)
    return values.reshape(len(col), -1)


def _check_scenes(data: Any, layout: str | None, faults: list[Fault]) -> None:
    """One scene per episode; the environment state is what it is made of; a lerobot-record
    episode starts at home (else the robot did not start a scene between two episodes)."""
    names = data.column_names
    if layout == LAYOUT_LEROBOT_RECORD and "observation.state" in names:
        state = _columns(data, "observation.state")
        if state.shape[1] != len(lerobot_record_state_names()):
            return
        scene, joints = state[:, 15:], state[:, :6]
    elif layout in (LAYOUT_CURRENT, LAYOUT_OLDER) and all(
        k in names for k in ENVIRONMENT_STATE_PARTS
    ):
        scene = np.concatenate([_columns(data, k) for k in ENVIRONMENT_STATE_PARTS], axis=1)
        joints = None
        if ENVIRONMENT_STATE in names:
            env = _columns(data, ENVIRONMENT_STATE)
            if env.shape != scene.shape or not np.allclose(env, scene, atol=1e-6):
                faults.append(
                    Fault(
                        "environment-state",
                        "data",
                        f"{ENVIRONMENT_STATE!r} is not {' + '.join(ENVIRONMENT_STATE_PARTS)}, "
                        "in that order",
                    )
                )
    else:
        return
    ep = np.asarray(data.column("episode_index").to_numpy(), dtype=np.int64)
    frame = np.asarray(data.column("frame_index").to_numpy(), dtype=np.int64)
    for e in np.unique(ep).tolist():
        rows = np.flatnonzero(ep == e)
        rows = rows[np.argsort(frame[rows], kind="stable")]
        changed = np.flatnonzero(np.any(np.abs(scene[rows] - scene[rows[0]]) > 1e-6, axis=1))
        if len(changed):
            faults.append(
                Fault(
                    "scene",
                    f"episode {e}",
                    f"the goal, distractor or viewpoint changes at frame {int(changed[0])}: "
                    "an episode holds one scene",
                )
            )
        if joints is None:
            continue
        away = np.abs(joints[rows]).max(axis=1) > _HOME_TOLERANCE
        if away[0]:
            faults.append(
                Fault(
                    "scene",
                    f"episode {e}",
                    "does not start at the home pose: the simulated arm started no scene "
                    "before it (it starts one when LeRobot's recording loop announces an "
                    "episode, 'Recording episode N' at log level INFO: record with "
                    "lerobot-record, or call XArm6Sim.start_scene in a loop of one's own)",
                )
            )
        back = np.flatnonzero(~away & (np.cumsum(away) > 0))
        if len(back):
            faults.append(
                Fault(
                    "scene",
                    f"episode {e}",
                    f"the arm is back at the home pose at frame {int(back[0])}: the arm "
                    "was sent home mid-episode",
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
        if key in LEROBOT_COLUMNS or spec.get("dtype") in ("string",):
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
    report: dict[str, Any] = {
        "dataset": str(root),
        "ok": not faults,
        "layout": _layout_of(root),
        "faults": [asdict(f) for f in faults],
    }
    if report["layout"] == LAYOUT_LEROBOT_RECORD:
        report["note"] = (
            "recorded by lerobot-record: legible-il train and eval --dataset, and LeRobot's "
            "stock ACT and Diffusion, need the legible-il layout: legible-il dataset migrate "
            f"{root} DST --demonstrator scripted (or human)"
        )
    return report


def _layout_of(root: Path) -> str | None:
    try:
        return dataset_layout(json.loads((root / "meta" / "info.json").read_text())["features"])
    except (OSError, ValueError, KeyError, TypeError):
        return None
