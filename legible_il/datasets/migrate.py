"""``legible-il dataset migrate``: a copy of an older dataset in the current legible-il layout.

Two kinds of source (:func:`legible_il.datasets.layout.dataset_layout`):

- a dataset of an older legible-il, without ``observation.environment_state``: the copy adds
  it (goal, distractor, viewpoint encoding); every other value is copied unchanged;
- a dataset recorded by LeRobot's ``lerobot-record`` with the simulated xArm6 (everything the
  robot observed in ``observation.state``): the copy splits it into legible-il's features and
  adds the per-episode ones (viewpoint, success; the scene seed is not recorded there: -1;
  who drove the arm is given with ``--demonstrator``), with one task per viewpoint.

The copy is written by the same durable recorder as every legible-il recording, so LeRobot
computes its metadata and statistics; the observer video, if any, is decoded and re-encoded.
The source is never modified, and a source with any other fault is refused.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np

from legible_il.datasets.config import MigrateConfig
from legible_il.datasets.layout import (
    LAYOUT_CURRENT,
    LAYOUT_LEROBOT_RECORD,
    LAYOUT_OLDER,
    dataset_layout,
)
from legible_il.datasets.recorder import Recorder, RecorderConfig
from legible_il.datasets.schema import (
    ENVIRONMENT_STATE,
    OBSERVER_IMAGE,
    EpisodeInfo,
    Source,
    as_point,
    environment_state,
)
from legible_il.datasets.validate import find_faults
from legible_il.errors import UserError
from legible_il.task.reward import success as reached
from legible_il.task.sampling import TaskConfig
from legible_il.task.viewpoint import Viewpoint

__all__ = ["MigrateConfig", "migrate"]


def _columns(table: Any, name: str) -> np.ndarray:
    col = table.column(name).combine_chunks()
    flat = col.flatten() if hasattr(col, "flatten") else col  # (1,) features are scalars
    values = np.asarray(flat.to_numpy(zero_copy_only=False), dtype=np.float64)
    return values.reshape(len(col), -1)


def _episode_frames(root: Path, info: dict[str, Any], key: str, episodes: Any) -> Any:
    """A function giving episode ``e``'s video frames (T, H, W, 3) uint8, decoded with PyAV."""
    import av

    template = info.get(
        "video_path", "videos/{video_key}/chunk-{chunk_index:03d}/file-{file_index:03d}.mp4"
    )
    cols = [f"videos/{key}/{c}" for c in ("chunk_index", "file_index", "from_timestamp")]
    rows = {r["episode_index"]: r for r in episodes.select(["episode_index", *cols]).to_pylist()}
    fps = float(info["fps"])

    def frames(e: int, n: int) -> np.ndarray:
        r = rows[e]
        path = root / template.format(video_key=key, chunk_index=r[cols[0]], file_index=r[cols[1]])
        first = round(float(r[cols[2]]) * fps)
        out = []
        with av.open(str(path)) as container:
            for k, frame in enumerate(container.decode(video=0)):
                if k >= first + n:
                    break
                if k >= first:
                    out.append(frame.to_ndarray(format="rgb24"))
        if len(out) != n:
            raise UserError(f"{path}: {len(out)} frames for episode {e}, its data has {n} rows")
        return np.stack(out)

    return frames


def migrate(cfg: MigrateConfig) -> dict[str, Any]:
    """Write the migrated copy; returns a summary (layouts, episodes, frames, seconds)."""
    import json

    import pyarrow.parquet as pq
    from tqdm import tqdm

    src, out = Path(cfg.source), Path(cfg.output)
    if not (src / "meta" / "info.json").is_file():
        raise UserError(f"{src}: not a LeRobot dataset (no meta/info.json)")
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        raise UserError(f"{out} exists and is not an empty folder; nothing was written")
    info = json.loads((src / "meta" / "info.json").read_text())
    layout = dataset_layout(info["features"])
    if layout == LAYOUT_CURRENT:
        raise UserError(f"{src} is already in the current legible-il layout; nothing to migrate")
    if layout is None:
        raise UserError(
            f"{src} is neither a legible-il dataset nor one lerobot-record recorded with the "
            "simulated xArm6 and --robot.auto_scene=true; nothing was written"
        )
    faults = [f for f in find_faults(src) if f.kind != "migrate"]
    if faults:
        named = "; ".join(f"{f.kind} ({f.where}): {f.message}" for f in faults[:4])
        raise UserError(f"{src} has faults, fix them first (legible-il dataset validate): {named}")
    if layout == LAYOUT_LEROBOT_RECORD and cfg.demonstrator is None:
        raise UserError(
            f"{src} was recorded by lerobot-record, which does not store who drove the arm: "
            "give --demonstrator scripted, human or policy"
        )

    files = sorted((src / "data").glob("*/*.parquet"))
    data = pq.read_table(files)
    episodes = pq.read_table(sorted((src / "meta" / "episodes").glob("*/*.parquet")))
    ep = np.asarray(data.column("episode_index").to_numpy(), dtype=np.int64)
    order = np.lexsort((np.asarray(data.column("frame_index").to_numpy()), ep))
    image = info["features"].get(OBSERVER_IMAGE)
    size = (int(image["shape"][0]), int(image["shape"][1])) if image else None
    video = _episode_frames(src, info, OBSERVER_IMAGE, episodes) if image else None
    task = TaskConfig()
    state = _columns(data, "observation.state")[order]
    action = _columns(data, "action")[order].astype(np.float32)
    ep = ep[order]
    if layout == LAYOUT_OLDER:
        cols = {
            k: _columns(data, k)[order]
            for k in (
                "observation.ee_pos",
                "observation.goal",
                "observation.distractor",
                "observation.viewpoint",
                "episode.viewpoint",
                "episode.scene_seed",
                "episode.success",
                "episode.source",
            )
        }
    else:
        cols = {
            "observation.ee_pos": state[:, 12:15],
            "observation.goal": state[:, 15:18],
            "observation.distractor": state[:, 18:21],
            "observation.viewpoint": state[:, 21:24],
            "episode.viewpoint": state[:, 24:26],
        }
        state = state[:, :12]

    t0 = time.perf_counter()
    recorder = Recorder(
        RecorderConfig(
            root=out,
            fps=int(info["fps"]),
            image_size=size,
            robot_type=str(info.get("robot_type") or "legible_il_xarm6_sim"),
        )
    )
    n_frames = 0
    with recorder:
        for e in tqdm(np.unique(ep).tolist(), desc="migrate", unit="ep", disable=not cfg.progress):
            rows = np.flatnonzero(ep == e)
            first = rows[0]
            viewpoint = Viewpoint.recorded(*cols["episode.viewpoint"][first])
            goal = cols["observation.goal"][first]
            distractor = cols["observation.distractor"][first]
            if layout == LAYOUT_OLDER:
                source = Source(int(cols["episode.source"][first][0]))
                seed = int(cols["episode.scene_seed"][first][0])
                ok = bool(cols["episode.success"][first][0])
            else:
                source = Source[str(cfg.demonstrator).upper()]
                seed = -1
                ok = any(
                    reached(p, goal, task.success_radius) for p in cols["observation.ee_pos"][rows]
                )
            recorder.start_episode(
                EpisodeInfo(viewpoint, as_point(goal), as_point(distractor), source, seed)
            )
            images = video(e, len(rows)) if video is not None else None
            for k, r in enumerate(rows):
                frame: dict[str, np.ndarray] = {
                    "observation.state": state[r].astype(np.float32),
                    "action": action[r],
                }
                for key in (
                    "observation.ee_pos",
                    "observation.goal",
                    "observation.distractor",
                    "observation.viewpoint",
                ):
                    frame[key] = cols[key][r].astype(np.float32)
                frame[ENVIRONMENT_STATE] = environment_state(frame)
                if images is not None:
                    frame[OBSERVER_IMAGE] = images[k]
                recorder.add_frame_values(frame)
            recorder.save_episode(success=ok)
            n_frames += len(rows)
        total = recorder.num_episodes
    return {
        "source": str(src),
        "source_layout": layout,
        "output": str(out),
        "episodes": total,
        "frames": n_frames,
        "video": size is not None,
        "seconds": round(time.perf_counter() - t0, 2),
    }
