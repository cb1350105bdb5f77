"""A durable recorder of legible demonstrations into a LeRobotDataset v3.0.

LeRobot's writer keeps its parquet files open, without footers, until ``finalize()``; a crash
before then loses the whole dataset. This recorder makes every saved episode durable while
still writing through LeRobot's own API:

- LeRobot writes into a private *work* copy of the dataset (a hidden sibling folder), with
  file-size limits that make every episode start new data, metadata and video files (a
  resumed dataset is given the same limits first, so no existing file is ever reopened).
- After each ``save_episode`` the open parquet writers are closed, so the work copy is a
  complete, loadable dataset again.
- That state is *published*: a snapshot folder is assembled from hard links (data, videos and
  episode metadata are never rewritten once closed) plus copies of the few files LeRobot
  rewrites (``meta/info.json``, ``meta/stats.json``, ``meta/tasks.parquet``), fsynced file by
  file and folder by folder, and swapped with the dataset folder in one atomic
  ``renameat2(RENAME_EXCHANGE)``, after which the parent folder is fsynced
  (:mod:`legible_il.durable`).
- One writer at a time: the session holds an exclusive lock beside the dataset
  (:mod:`legible_il.datasets.writer_lock`); a second writer is refused, naming the first.
- A save that fails (a full disk) publishes nothing; the work copy and LeRobot's writer are
  rebuilt from the dataset folder, so the next episode records normally once space is back.

So the dataset folder is, at every instant, a finalised dataset holding every episode saved so
far, and "saved" means it survives a ``kill -9`` or a power cut. An episode in progress lives
in memory until it is saved, so discarding one touches nothing on disk.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import shutil
import threading
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from legible_il import durable
from legible_il.datasets.layout import template_faults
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
from legible_il.datasets.writer_lock import WriterLock
from legible_il.errors import UserError

if TYPE_CHECKING:
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

__all__ = ["Recorder", "RecorderConfig", "SaveError"]

# Below any real file: LeRobot then starts new files for every episode, so no closed file is
# ever appended to (which hard-linked snapshots rely on).
_TINY_FILE_MB: Any = 1e-6
_SHARD = re.compile(r"chunk-(\d+)/file-(\d+)\.\w+$")


class SaveError(UserError):
    """An episode could not be saved (a full disk, a failing drive): nothing of it was
    published, and the dataset keeps every episode saved before."""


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


def _is_dataset(path: Path) -> bool:
    return (path / "meta" / "info.json").is_file()


_NEVER_DROP = 0
"""LeRobot's encoder queue without a bound (``queue.Queue(maxsize=0)``). With one, a frame
that finds it full for 0.1 s is dropped with a warning, and the episode's video is a frame
short of its data (caused under load in CI; ``validate`` then refuses the dataset). The
frames are fed from the episode already held in memory, by the background writer, so the
queue holds at most copies of frames not yet encoded."""

_ERRNO_IN_TEXT = re.compile(r"\[errno (\d+)\] ([^:\]]+?)(?:: '([^']*)')?\s*$", re.IGNORECASE)


def os_error_in(err: BaseException) -> OSError | None:
    """The operating-system failure behind ``err``, if there is one: ``err`` itself, its
    cause or context, or the text of one. LeRobot's video encoder thread passes its
    ``OSError`` on as a ``RuntimeError`` holding only the message ("Encoder thread for ...
    failed: [Errno 28] No space left on device: '...mp4'"), so a full disk would otherwise
    read as a crash."""
    seen: set[int] = set()
    current: BaseException | None = err
    while current is not None and id(current) not in seen:
        seen.add(id(current))
        if isinstance(current, OSError):
            return current
        match = _ERRNO_IN_TEXT.search(str(current))
        if match is not None:
            return OSError(int(match.group(1)), match.group(2).strip(), match.group(3))
        current = current.__cause__ or current.__context__
    return None


def _abandon(ds: LeRobotDataset) -> None:
    """Stop a LeRobot writer left mid-save, so that nothing it holds (an encoder thread, a
    buffered metadata row, an open parquet file) is ever written later, not even by its
    finaliser at garbage collection."""
    writer = ds.writer
    if writer is not None:
        with contextlib.suppress(Exception):
            writer.cancel_pending_videos()
        with contextlib.suppress(Exception):
            writer.close_writer()
        writer._finalized = True
    meta = ds.meta
    with contextlib.suppress(Exception):
        meta._metadata_buffer.clear()
        if meta._pq_writer is not None:
            meta._pq_writer.close()
        meta._pq_writer = None
    meta._finalized = True
    ds._is_finalized = True


class Recorder:
    """Records episodes; ``open()`` does the I/O, ``close()`` finishes (use it as a context)."""

    def __init__(self, cfg: RecorderConfig) -> None:
        self.cfg = cfg
        # The folder a symlink points at, and the lock and scratch beside it: through a
        # link the lock would be another file (two writers at once), and publishing would
        # swap the link itself for a folder (the dataset split in two).
        self.root = Path(os.path.realpath(cfg.root))
        self.repo_id = cfg.repo_id or f"local/{self.root.name}"
        self.features = dataset_features(cfg.image_size, cfg.observers)
        self._hidden = self.root.parent / f".{self.root.name}.legible-il"
        self._work = self._hidden / "work"
        self._snapshot = self._hidden / "snapshot"
        self._aside = self._hidden / "previous"  # the fallback swap's previous copy
        self._lock = WriterLock(self.root)
        self._ds: LeRobotDataset | None = None
        self._opened = False
        self._episode: _Episode | None = None
        self._published = 0
        self._counts: Counter[str] = Counter()
        self._synced: set[tuple[int, int]] = set()
        self._broken: BaseException | None = None
        # Video frames go straight to an encoder thread (no PNG round trip).
        self._streaming = cfg.image_size is not None
        self._writer: threading.Thread | None = None
        self._writer_done = threading.Event()
        """Set by the background writer as its save ends, however it ends."""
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
        if root.is_dir() and os.path.ismount(root):
            raise UserError(
                f"{root} is a mount point: the recorder publishes each episode by swapping "
                "the dataset folder for a new one, which a mount point cannot be; record "
                f"into a folder inside it (for example {root / 'demos'})"
            )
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
        bad_paths = template_faults(info)
        if bad_paths:
            raise UserError(
                f"{info_path}: {bad_paths[0]}; nothing was written (recording would write "
                "outside the dataset)"
            )
        problems = features_mismatch(info.get("features", {}), self.features)
        if info.get("fps") != self.cfg.fps:
            problems.insert(0, f"fps is {info.get('fps')}, this recording is at {self.cfg.fps}")
        if problems:
            video = OBSERVER_IMAGE in info.get("features", {})
            hint = (
                " (it holds the observer video: generate and record add it unless --no-video;"
                " rollout never does, so give rollout a new folder)"
                if video
                else ""
            )
            if OBSERVERS in info.get("features", {}) and not self.cfg.observers:
                hint += " (recorded for observer sets: give one in --viewpoints, e.g. top+side)"
            raise UserError(
                f"{root} is a dataset of another schema; nothing was written. It "
                + "; ".join(problems[:6])
                + f". Record into a new folder, or match its settings{hint}."
            )
        return True

    def open(self) -> None:
        """Take the dataset's writer lock, then create the dataset or resume the one at
        ``root``; refused (UserError) while another writer holds it."""
        if self._opened:
            raise RuntimeError("recorder is already open")
        self._lock.acquire()  # before anything is touched: the holder's files are its own
        ours = False  # whether the hidden folder holds only this session's scratch
        try:
            self._recover()
            resume = self._check_existing()
            ours = True
            if self._hidden.exists():  # left by a crash; the dataset folder is the truth
                shutil.rmtree(self._hidden)
            durable.make_dirs(self._hidden)
            self._load(resume)
        except BaseException:
            if self._ds is not None:
                _abandon(self._ds)
                self._ds = None
            if ours:
                shutil.rmtree(self._hidden, ignore_errors=True)
            self._lock.release()
            raise
        self._opened = True

    def _recover(self) -> None:
        """A crash inside the fallback swap (no renameat2) may have left the dataset aside."""
        try:
            outcome = durable.recover_swap(self.root, self._aside, _is_dataset)
        except FileExistsError:
            raise UserError(
                f"{self.root} holds files that are not a dataset, and {self._aside} holds the "
                "dataset as an interrupted save left it; nothing was changed: move "
                f"{self.root} away, and the next recording puts the dataset back"
            ) from None
        if outcome == "restored":
            durable.fsync_dir(self.root.parent)

    def _load(self, resume: bool) -> None:
        """LeRobot's writer on a fresh work copy: of the dataset folder, or a new dataset."""
        from lerobot.datasets.lerobot_dataset import LeRobotDataset

        self._synced.clear()
        if resume:
            _mirror(self.root, self._work)
            ds = LeRobotDataset.resume(
                self.repo_id,
                root=self._work,
                streaming_encoding=self._streaming,
                encoder_queue_maxsize=_NEVER_DROP,
            )
            self._ds = ds
            self._check_next_files(ds)
            if (
                ds.meta.data_files_size_in_mb != _TINY_FILE_MB
                or ds.meta.video_files_size_in_mb != _TINY_FILE_MB
            ):
                # A dataset merged or written by another tool (aggregate_datasets writes
                # 100 MB shards): LeRobot would append the next episode to the file of the
                # one before, rewriting a file the dataset folder shares. From here on every
                # episode gets files of its own; existing files are left as they are. Only
                # the work copy's info.json (a copy) is changed, published with the episode.
                ds.meta.update_chunk_settings(
                    data_files_size_in_mb=_TINY_FILE_MB, video_files_size_in_mb=_TINY_FILE_MB
                )
            self._published = int(ds.meta.total_episodes)
            self._counts = Counter()
            episodes = ds.meta.episodes
            if episodes is not None:
                for tasks in episodes["tasks"]:
                    self._counts.update(tasks)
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
                encoder_queue_maxsize=_NEVER_DROP,
            )
            self._published = 0
            self._counts = Counter()

    def _check_next_files(self, ds: LeRobotDataset) -> None:
        """Refuse a dataset where the files LeRobot would write next already exist: it would
        truncate them (a dataset whose last episode is not in its last files)."""
        from lerobot.datasets.utils import update_chunk_file_indices

        episodes = ds.meta.episodes
        if episodes is None or len(episodes) == 0:
            return
        last = episodes[-1]
        groups = [("data/chunk_index", "data/file_index", "data")]
        groups.append(("meta/episodes/chunk_index", "meta/episodes/file_index", "meta/episodes"))
        groups += [
            (f"videos/{k}/chunk_index", f"videos/{k}/file_index", f"videos/{k}")
            for k in ds.meta.video_keys
        ]
        for chunk_key, file_key, folder in groups:
            if chunk_key not in last:
                continue
            nxt = update_chunk_file_indices(
                int(last[chunk_key]), int(last[file_key]), ds.meta.chunks_size
            )
            for path in (self._work / folder).glob("chunk-*/file-*"):
                m = _SHARD.search(path.as_posix())
                if m and (int(m[1]), int(m[2])) >= nxt:
                    rel = path.relative_to(self._work)
                    raise UserError(
                        f"{self.root / rel} lies beyond the last episode's files, where the "
                        "next episode would be written; nothing was written. Check the "
                        f"dataset (legible-il dataset validate {self.root}) or record into "
                        "a new folder"
                    )

    def close(self) -> None:
        """Finish the recording (waiting for a save in flight); an unsaved episode is
        discarded. Every saved episode is already in the dataset folder."""
        self._episode = None
        if not self._opened:
            return
        failed: SaveError | None = None
        try:
            try:
                self.wait()
            except SaveError as err:  # raised below, once everything is closed
                failed = err
            if self._ds is not None:
                if self._broken is None:
                    self._ds.finalize()
                else:
                    _abandon(self._ds)
            shutil.rmtree(self._hidden, ignore_errors=True)
        finally:
            self._ds = None
            self._opened = False
            self._lock.release()
        if failed is not None:
            raise failed

    # -- episodes ----------------------------------------------------------------------

    @property
    def num_episodes(self) -> int:
        """Episodes saved in the dataset."""
        return self._published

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
        if not self._opened:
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

        With ``wait`` (the default) the episode is durable when this returns; a failure
        (a full disk) raises SaveError and leaves the dataset as it was. Without, it is
        written by a background thread while the caller records the next one (a scripted
        generator keeps both cores busy that way); :meth:`wait` or the next save waits for
        it, and raises its error.
        """
        if not self._opened or self._episode is None:
            raise RuntimeError("no episode in progress")
        episode, self._episode = self._episode, None
        if len(episode.frames) < 2:
            raise ValueError(f"an episode needs at least 2 frames, got {len(episode.frames)}")
        self.wait()
        index = self._published
        if wait:
            self._write(episode, success)
        else:
            self._writer_done.clear()
            self._writer = threading.Thread(
                target=self._write_in_background, args=(episode, success), daemon=True
            )
            self._writer.start()
        return index

    def wait(self) -> None:
        """Wait until every saved episode is durable; re-raises a background write's error.

        A Ctrl-C (or SIGTERM) while waiting is held until the save in flight has ended, then
        raised: ``Thread.join`` interrupted by one may report the thread finished while it
        still writes, and closing the dataset under a running save once left an empty
        dataset folder, or a process hung at exit."""
        interrupted: KeyboardInterrupt | None = None
        if self._writer is not None:
            while not self._writer_done.is_set():
                try:
                    self._writer_done.wait()
                except KeyboardInterrupt as err:  # the save finishes first
                    interrupted = err
            try:
                self._writer.join()  # its save has ended: it only returns now
            except KeyboardInterrupt as err:
                interrupted = err
            self._writer = None
        if interrupted is not None:
            raise interrupted
        if self._writer_error is not None:
            err, self._writer_error = self._writer_error, None
            raise err

    def _write_in_background(self, episode: _Episode, success: bool) -> None:
        try:
            self._write(episode, success)
        except BaseException as err:  # handed to the caller by wait()
            self._writer_error = err
        finally:
            self._writer_done.set()

    def _write(self, episode: _Episode, success: bool) -> None:
        from lerobot.utils.utils import SuppressProgressBars

        index = self._published
        task = task_string(episode.info.viewpoint, episode.info.observers)
        try:
            if self._broken is not None:  # an earlier save failed: start from the folder
                self._rebuild()
            ds = self._ds
            assert ds is not None and ds.writer is not None
            columns = episode_columns(episode.info, success)
            for frame in episode.frames:
                ds.add_frame({**frame, **columns, "task": task})
            with SuppressProgressBars():  # the datasets library's bars, one per episode
                ds.save_episode()
            # Give the closed files their footers now: the work copy is then complete.
            ds.writer.close_writer()
            ds.meta._close_writer()  # LeRobot 0.6 has no public flush of episode metadata
            published = self._publish()
        except BaseException as err:
            published = False
            self._fail(err)
            cause = os_error_in(err)
            if cause is None:
                raise
            raise SaveError(
                f"episode {index} was not saved: {cause.strerror or cause}"
                f"{f' ({cause.filename})' if cause.filename else ''}. The dataset {self.root} "
                f"keeps the {self._published} episode(s) saved before, intact; "
                + (
                    "free some space and record again"
                    if cause.errno in (28, 122)  # ENOSPC, EDQUOT
                    else "fix the cause and record again"
                )
            ) from err
        if published:
            self._published += 1
            self._counts[task] += 1

    def _fail(self, err: BaseException) -> None:
        """After a failed save: LeRobot's writer is half-way through it (its episode buffer
        consumed, counters moved on), and the work copy may hold part of the episode.
        Both are rebuilt from the dataset folder, now or, if that fails too (the disk still
        full), before the next save."""
        self._broken = err
        if self._ds is not None:
            _abandon(self._ds)
        with contextlib.suppress(Exception):
            self._rebuild()

    def _rebuild(self) -> None:
        if self._ds is not None and self._broken is not None:
            _abandon(self._ds)
        self._ds = None
        for folder in (self._work, self._snapshot):
            shutil.rmtree(folder, ignore_errors=True)
        self._load(resume=_is_dataset(self.root))
        self._broken = None

    def _publish(self) -> bool:
        """Make the dataset folder the work copy's state, durably, in one atomic swap.
        Returns True once swapped in; raises (having published nothing) before."""
        if os.path.lexists(self._snapshot):
            shutil.rmtree(self._snapshot)
        self._snapshot.mkdir()
        _mirror(self._work, self._snapshot)
        # Closed files are fsynced once (their hard links are never written again); the
        # rewritten metadata copies and every folder of the snapshot, each time.
        durable.fsync_tree(self._snapshot, self._synced, lambda rel: not _is_mutable(rel))
        if not self.root.exists():
            durable.make_dirs(self.root.parent)
        replaced = durable.swap_in(self._snapshot, self.root, self._aside)
        if replaced is not None:
            shutil.rmtree(replaced, ignore_errors=True)
        return True
