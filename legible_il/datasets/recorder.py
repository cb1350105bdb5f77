"""A durable recorder of legible demonstrations into a LeRobotDataset v3.0.

LeRobot's writer keeps its parquet files open, without footers, until ``finalize()``; a crash
before then loses the whole dataset. This recorder makes every saved episode durable while
still writing through LeRobot's own API:

- LeRobot writes into a private *work* copy of the dataset (a hidden sibling folder), with
  file-size limits that make every episode start new data, metadata and video files.
- After each ``save_episode`` the open parquet writers are closed, so the work copy is a
  complete, loadable dataset again.
- That state is *published*: a snapshot folder is assembled from hard links (data, videos and
  episode metadata are never rewritten once closed) plus copies of the few files LeRobot
  rewrites (``meta/info.json``, ``meta/stats.json``, ``meta/tasks.parquet``), and swapped with
  the dataset folder in one atomic ``renameat2(RENAME_EXCHANGE)``.

So the dataset folder is, at every instant, a finalised dataset holding every episode saved so
far; a ``kill -9`` at any point loses at most the episode being recorded. An episode in progress
lives in memory until it is saved, so discarding one touches nothing on disk.
"""

from __future__ import annotations

import ctypes
import errno
import json
import os
import shutil
import threading
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from legible_il.datasets.schema import (
    DEFAULT_FPS,
    OBSERVER_IMAGE,
    OBSERVERS,
    EpisodeInfo,
    dataset_features,
    episode_columns,
    features_mismatch,
    frame_values,
    task_string,
)
from legible_il.errors import UserError

if TYPE_CHECKING:
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

__all__ = ["Recorder", "RecorderConfig"]

# Below any real file: LeRobot then starts new files for every episode, so no closed file is
# ever appended to (which hard-linked snapshots rely on).
_TINY_FILE_MB: Any = 1e-6
_AT_FDCWD = -100
_RENAME_EXCHANGE = 2


@dataclass(frozen=True)
class RecorderConfig:
    """Where and how episodes are recorded."""

    root: Path
    """Dataset folder. Created if missing; an existing legible-il dataset is resumed."""
    fps: int = DEFAULT_FPS
    """Frames per second of the recording."""
    image_size: tuple[int, int] | None = None
    """(height, width) of the observer video, or None for no video."""
    robot_type: str = "legible_il_xarm6_sim"
    """Robot type written to the dataset's metadata."""
    repo_id: str | None = None
    """LeRobot repo id; ``local/<folder name>`` by default."""
    observers: bool = False
    """Record the observer-set features (every episode's info must name its observers)."""


@dataclass
class _Episode:
    info: EpisodeInfo
    frames: list[dict[str, np.ndarray]]


def _exchange(a: Path, b: Path) -> None:
    """Atomically swap two folders (Linux renameat2); raises OSError where unsupported."""
    libc = ctypes.CDLL(None, use_errno=True)
    fn = getattr(libc, "renameat2", None)
    if fn is None:
        raise OSError(errno.ENOSYS, "renameat2 is not available")
    if fn(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE) != 0:
        err = ctypes.get_errno()
        raise OSError(err, os.strerror(err))


def _is_mutable(rel: Path) -> bool:
    """Files LeRobot rewrites in place: everything in meta/ except the episode shards."""
    return rel.parts[0] == "meta" and (len(rel.parts) < 2 or rel.parts[1] != "episodes")


def _mirror(src: Path, dst: Path) -> None:
    """``dst`` becomes a copy of the dataset in ``src``: hard links, and real copies of the
    files LeRobot rewrites (so rewriting one copy never changes the other)."""
    for path in src.rglob("*"):
        rel = path.relative_to(src)
        if rel.parts[0] == "images" or path.is_dir():  # LeRobot's scratch frames
            continue
        target = dst / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        if _is_mutable(rel):
            shutil.copy2(path, target)
        else:
            try:
                os.link(path, target)
            except OSError:  # a file system without hard links
                shutil.copy2(path, target)


class Recorder:
    """Records episodes; ``open()`` does the I/O, ``close()`` finishes (use it as a context)."""

    def __init__(self, cfg: RecorderConfig) -> None:
        self.cfg = cfg
        self.root = Path(cfg.root)
        self.repo_id = cfg.repo_id or f"local/{self.root.name}"
        self.features = dataset_features(cfg.image_size, cfg.observers)
        self._hidden = self.root.parent / f".{self.root.name}.legible-il"
        self._work = self._hidden / "work"
        self._snapshot = self._hidden / "snapshot"
        self._ds: LeRobotDataset | None = None
        self._episode: _Episode | None = None
        self._counts: Counter[str] = Counter()
        # Video frames go straight to an encoder thread (no PNG round trip).
        self._streaming = cfg.image_size is not None
        self._writer: threading.Thread | None = None
        self._writer_error: BaseException | None = None

    # -- life cycle --------------------------------------------------------------------

    def __enter__(self) -> Recorder:
        self.open()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _check_existing(self) -> bool:
        """Whether ``root`` holds a dataset to resume; refuses anything else, touching nothing."""
        root = self.root
        if root.exists() and not root.is_dir():
            raise UserError(f"dataset path {root} is a file; give a folder (new or a dataset)")
        if not root.exists() or not any(root.iterdir()):
            return False
        info_path = root / "meta" / "info.json"
        if not info_path.is_file():
            raise UserError(
                f"{root} holds files but is not a LeRobot dataset (no meta/info.json); "
                "nothing was written: choose a new folder or an existing legible-il dataset"
            )
        try:
            info = json.loads(info_path.read_text())
        except (OSError, json.JSONDecodeError) as err:
            raise UserError(
                f"{info_path} cannot be read as JSON ({err}); nothing was written"
            ) from None
        problems = features_mismatch(info.get("features", {}), self.features)
        if info.get("fps") != self.cfg.fps:
            problems.insert(0, f"fps is {info.get('fps')}, this recording is at {self.cfg.fps}")
        if problems:
            video = OBSERVER_IMAGE in info.get("features", {})
            hint = " (recorded with video: pass --video)" if video else ""
            if OBSERVERS in info.get("features", {}) and not self.cfg.observers:
                hint += " (recorded for observer sets: give one in --viewpoints, e.g. top+side)"
            raise UserError(
                f"{root} is a dataset of another schema; nothing was written. It "
                + "; ".join(problems[:6])
                + f". Record into a new folder, or match its settings{hint}."
            )
        return True

    def open(self) -> None:
        """Create the dataset, or resume the one at ``root``."""
        if self._ds is not None:
            raise RuntimeError("recorder is already open")
        previous = self._hidden / "previous"
        if not self.root.exists() and previous.is_dir():  # a crash mid-swap (no renameat2)
            os.rename(previous, self.root)
        resume = self._check_existing()
        from lerobot.datasets.lerobot_dataset import LeRobotDataset

        if self._hidden.exists():  # left by a crash; the dataset folder is the truth
            shutil.rmtree(self._hidden)
        self._hidden.mkdir(parents=True)
        if resume:
            _mirror(self.root, self._work)
            self._ds = LeRobotDataset.resume(
                self.repo_id, root=self._work, streaming_encoding=self._streaming
            )
            self._count_existing()
        else:
            self._ds = LeRobotDataset.create(
                self.repo_id,
                fps=self.cfg.fps,
                features=self.features,
                root=self._work,
                robot_type=self.cfg.robot_type,
                use_videos=True,
                data_files_size_in_mb=_TINY_FILE_MB,
                video_files_size_in_mb=_TINY_FILE_MB,
                metadata_buffer_size=1,
                streaming_encoding=self._streaming,
            )

    def _count_existing(self) -> None:
        assert self._ds is not None
        episodes = self._ds.meta.episodes
        if episodes is not None:
            for tasks in episodes["tasks"]:
                self._counts.update(tasks)

    def close(self) -> None:
        """Finish the recording (waiting for a save in flight); an unsaved episode is
        discarded."""
        self._episode = None
        if self._ds is None:
            return
        self.wait()
        self._ds.finalize()
        self._ds = None
        shutil.rmtree(self._hidden, ignore_errors=True)

    # -- episodes ----------------------------------------------------------------------

    @property
    def num_episodes(self) -> int:
        """Episodes saved in the dataset."""
        return 0 if self._ds is None else int(self._ds.meta.total_episodes)

    @property
    def episodes_per_task(self) -> dict[str, int]:
        """Saved episodes per task string (one task per viewpoint)."""
        return dict(self._counts)

    @property
    def recording(self) -> bool:
        return self._episode is not None

    @property
    def frames_in_episode(self) -> int:
        return 0 if self._episode is None else len(self._episode.frames)

    def start_episode(self, info: EpisodeInfo) -> None:
        """Begin an episode (in memory); a previous unsaved one is discarded."""
        if self._ds is None:
            raise RuntimeError("open() the recorder before recording")
        if bool(info.observers) != self.cfg.observers:
            raise ValueError(
                "this dataset records observer sets: name the episode's observers"
                if self.cfg.observers
                else "this dataset records one observer: leave the episode's observers empty"
            )
        self._episode = _Episode(info=info, frames=[])

    def add_frame(
        self, obs: dict[str, Any], action: dict[str, Any], image: np.ndarray | None = None
    ) -> None:
        """One frame: the observation the action was chosen on, the action, the observer view."""
        if self._episode is None:
            raise RuntimeError("start_episode() before add_frame()")
        frame = frame_values(obs, action, self._episode.info)
        if OBSERVER_IMAGE in self.features:
            if image is None:
                raise ValueError(f"this dataset records {OBSERVER_IMAGE}: pass the image")
            frame[OBSERVER_IMAGE] = image
        self._episode.frames.append(frame)

    def add_frame_values(self, frame: dict[str, np.ndarray]) -> None:
        """One frame already made by :func:`frame_values` (plus the observer image, if
        recorded): what :class:`ProcessRecorder` hands over after validating it."""
        if self._episode is None:
            raise RuntimeError("start_episode() before add_frame_values()")
        self._episode.frames.append(frame)

    def discard_episode(self) -> None:
        """Drop the episode in progress; nothing on disk changes."""
        self._episode = None

    def save_episode(self, success: bool, wait: bool = True) -> int:
        """Write the episode; returns its episode index.

        With ``wait`` (the default) the episode is durable when this returns. Without, it is
        written by a background thread while the caller records the next one (a scripted
        generator keeps both cores busy that way); :meth:`wait` or the next save waits for it.
        """
        if self._ds is None or self._episode is None:
            raise RuntimeError("no episode in progress")
        episode, self._episode = self._episode, None
        if len(episode.frames) < 2:
            raise ValueError(f"an episode needs at least 2 frames, got {len(episode.frames)}")
        self.wait()
        index = int(self._ds.meta.total_episodes)
        if wait:
            self._write(episode, success)
        else:
            self._writer = threading.Thread(
                target=self._write_in_background, args=(episode, success), daemon=True
            )
            self._writer.start()
        return index

    def wait(self) -> None:
        """Wait until every saved episode is durable; re-raises a background write's error."""
        if self._writer is not None:
            self._writer.join()
            self._writer = None
        if self._writer_error is not None:
            err, self._writer_error = self._writer_error, None
            raise err

    def _write_in_background(self, episode: _Episode, success: bool) -> None:
        try:
            self._write(episode, success)
        except BaseException as err:  # handed to the caller by wait()
            self._writer_error = err

    def _write(self, episode: _Episode, success: bool) -> None:
        from lerobot.utils.utils import SuppressProgressBars

        ds = self._ds
        assert ds is not None and ds.writer is not None
        task = task_string(episode.info.viewpoint, episode.info.observers)
        columns = episode_columns(episode.info, success)
        for frame in episode.frames:
            ds.add_frame({**frame, **columns, "task": task})
        with SuppressProgressBars():  # the datasets library's bars, one per episode
            ds.save_episode()
        # Give the closed files their footers now: the work copy is then complete.
        ds.writer.close_writer()
        ds.meta._close_writer()  # LeRobot 0.6 has no public flush of episode metadata
        self._publish()
        self._counts[task] += 1

    def _publish(self) -> None:
        """Make the dataset folder the work copy's state, in one atomic swap."""
        if self._snapshot.exists():
            shutil.rmtree(self._snapshot)
        self._snapshot.mkdir()
        _mirror(self._work, self._snapshot)
        if not self.root.exists():
            self.root.parent.mkdir(parents=True, exist_ok=True)
            os.rename(self._snapshot, self.root)
            return
        try:
            _exchange(self._snapshot, self.root)
        except OSError:
            # No atomic swap here: a moment without the folder, repaired by the next open.
            old = self._hidden / "previous"
            os.rename(self.root, old)
            os.rename(self._snapshot, self.root)
            self._snapshot = old
        shutil.rmtree(self._snapshot, ignore_errors=True)
        self._snapshot = self._hidden / "snapshot"
