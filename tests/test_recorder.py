"""The durable recorder on real LeRobotDataset files, and its faults caused for real: a full
file system, a second writer, a merged dataset resumed, a crash inside the fallback swap."""

import hashlib
import json
import os
import signal
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from helpers.renames import no_exchange
from lerobot.datasets.lerobot_dataset import LeRobotDataset

from legible_il import durable
from legible_il.datasets.recorder import Recorder, RecorderConfig, SaveError
from legible_il.datasets.schema import EpisodeInfo, Source
from legible_il.datasets.validate import find_faults
from legible_il.errors import UserError
from legible_il.task.viewpoint import Viewpoint

_MUTABLE = {"meta/info.json", "meta/stats.json", "meta/tasks.parquet"}


def frame_at(ds: LeRobotDataset, i: int) -> dict:
    """One frame as a dict (LeRobotDataset.__getitem__ is typed dict | list[dict])."""
    item = ds[i]
    assert isinstance(item, dict)
    return item


def _obs(t: float) -> dict:
    q = {f"joint{i}.pos": 0.01 * i * t for i in range(1, 7)}
    v = {f"joint{i}.vel": 0.0 for i in range(1, 7)}
    return q | v | {"ee.x": 0.2 + t, "ee.y": 0.0, "ee.z": 0.1}


def _record(rec: Recorder, view: Viewpoint, frames: int, success=True, seed=0, save=True):
    rec.start_episode(EpisodeInfo(view, (0.5, 0.1, 0.05), (0.4, 0.0, 0.05), Source.SCRIPTED, seed))
    for k in range(frames):
        obs = _obs(k / 30)
        action = {f"joint{i}.pos": obs[f"joint{i}.pos"] for i in range(1, 7)}
        image = None
        if "observation.images.observer" in rec.features:
            image = np.full((48, 64, 3), (7 * k) % 255, dtype=np.uint8)
        rec.add_frame(obs, action, image)
    return rec.save_episode(success) if save else None


def _digest(root):
    return {
        str(p.relative_to(root)): hashlib.md5(p.read_bytes()).hexdigest()
        for p in sorted(root.rglob("*"))
        if p.is_file()
    }


def test_dataset_reloads_with_stock_lerobot_and_keeps_episode_facts(tmp_path):
    root = tmp_path / "demos"
    with Recorder(RecorderConfig(root=root)) as rec:
        assert _record(rec, Viewpoint.top(), 20, success=True, seed=11) == 0
        assert _record(rec, Viewpoint.side(), 25, success=False, seed=12) == 1
        assert rec.num_episodes == 2
    assert not (tmp_path / ".demos.legible-il").exists()  # a clean close leaves nothing behind
    ds = LeRobotDataset("local/demos", root=root)
    assert (ds.num_episodes, ds.num_frames, ds.fps) == (2, 45, 30)
    first, last = frame_at(ds, 0), frame_at(ds, 44)
    assert "top view" in first["task"] and "side view" in last["task"]
    assert bool(first["episode.success"]) and not bool(last["episode.success"])
    assert int(last["episode.scene_seed"]) == 12
    assert last["episode.viewpoint"].tolist() == [-90.0, 0.0]
    np.testing.assert_allclose(first["observation.viewpoint"].numpy(), [0, 0, 1], atol=1e-6)
    assert ds.meta.stats is not None and "observation.state" in ds.meta.stats


def test_every_saved_episode_is_published_at_once(tmp_path):
    root = tmp_path / "demos"
    rec = Recorder(RecorderConfig(root=root))
    rec.open()
    _record(rec, Viewpoint.top(), 10)
    # Not closed: the folder already is a finalised dataset with the episode.
    assert LeRobotDataset("local/demos", root=root).num_episodes == 1
    before = _digest(root)
    _record(rec, Viewpoint.side(), 12)
    after = _digest(root)
    # Earlier files are never rewritten (hard-linked snapshots rely on it) except metadata.
    changed = {k for k in before if before[k] != after.get(k)}
    assert changed <= {"meta/info.json", "meta/stats.json", "meta/tasks.parquet"}
    assert len(after) > len(before)
    assert LeRobotDataset("local/demos", root=root).num_episodes == 2
    # A dropped process (no close) leaves the hidden work folder; the next open cleans it.
    del rec
    assert (tmp_path / ".demos.legible-il").exists()
    with Recorder(RecorderConfig(root=root)) as again:
        assert again.num_episodes == 2


def test_resume_appends_and_discard_writes_nothing(tmp_path):
    root = tmp_path / "demos"
    with Recorder(RecorderConfig(root=root)) as rec:
        _record(rec, Viewpoint.top(), 10)
    snapshot = _digest(root)
    with Recorder(RecorderConfig(root=root)) as rec:
        assert rec.num_episodes == 1
        assert sum(rec.episodes_per_task.values()) == 1
        _record(rec, Viewpoint.side(), 10, save=False)
        rec.discard_episode()
        assert _digest(root) == snapshot
        assert _record(rec, Viewpoint.side(), 15) == 1
    ds = LeRobotDataset("local/demos", root=root)
    assert ds.num_episodes == 2 and ds.num_frames == 25
    assert frame_at(ds, 24)["episode_index"].item() == 1 and frame_at(ds, 24)["index"].item() == 24


def test_video_is_recorded_and_decodes(tmp_path):
    root = tmp_path / "demos"
    with Recorder(RecorderConfig(root=root, image_size=(48, 64))) as rec:
        _record(rec, Viewpoint.top(), 12)
        _record(rec, Viewpoint.side(), 9)
    ds = LeRobotDataset("local/demos", root=root)
    frame = frame_at(ds, 15)["observation.images.observer"]
    assert tuple(frame.shape) == (3, 48, 64)
    # Frame 3 of episode 1 was filled with 21: the video holds the right frames.
    assert abs(float(frame.mean()) * 255 - 21) < 6


@pytest.mark.parametrize("junk", ["file", "folder"])
def test_refuses_a_path_that_is_not_a_dataset_and_touches_nothing(tmp_path, junk):
    root = tmp_path / "demos"
    if junk == "file":
        root.write_text("not a dataset")
        match = "is a file"
    else:
        root.mkdir()
        (root / "notes.txt").write_text("mine")
        match = "not a LeRobot dataset"
    before = _digest(tmp_path)
    with pytest.raises(UserError, match=match):
        Recorder(RecorderConfig(root=root)).open()
    assert _digest(tmp_path) == before


def test_refuses_a_dataset_of_another_schema(tmp_path):
    root = tmp_path / "demos"
    with Recorder(RecorderConfig(root=root, image_size=(48, 64))) as rec:
        _record(rec, Viewpoint.top(), 10)
    before = _digest(root)
    with pytest.raises(UserError, match=r"another schema.*lacks feature|another schema.*video"):
        Recorder(RecorderConfig(root=root)).open()
    with pytest.raises(UserError, match="fps is 30, this recording is at 15"):
        Recorder(RecorderConfig(root=root, fps=15, image_size=(48, 64))).open()
    info = json.loads((root / "meta" / "info.json").read_text())
    info["features"]["observation.state"]["shape"] = [9]
    (root / "meta" / "info.json").write_text(json.dumps(info))
    with pytest.raises(UserError, match=r"'observation.state' has shape \(9,\)"):
        Recorder(RecorderConfig(root=root, image_size=(48, 64))).open()
    assert {k for k, v in _digest(root).items() if before.get(k) != v} == {"meta/info.json"}


def _inode(path) -> tuple[int, int]:
    st = os.stat(path)
    return st.st_dev, st.st_ino


def _episodes_at(root) -> int:
    """How many episodes the dataset folder holds right now (0 while there is none)."""
    try:
        return json.loads((root / "meta" / "info.json").read_text())["total_episodes"]
    except FileNotFoundError:
        return 0


def test_every_file_and_folder_is_fsynced_before_the_swap_and_the_parent_after(
    tmp_path, monkeypatch
):
    """Each fsync is logged with how many episodes the dataset folder held as it ran: every
    file and folder published by save k was fsynced while it held fewer (before the swap),
    and the parent while it held k (after)."""
    root = tmp_path / "demos"
    events: list[tuple[tuple[int, int], int]] = []
    fsync = os.fsync

    def logged(fd: int) -> None:
        fsync(fd)
        st = os.fstat(fd)
        events.append(((st.st_dev, st.st_ino), _episodes_at(root)))

    monkeypatch.setattr(os, "fsync", logged)
    with Recorder(RecorderConfig(root=root, image_size=(48, 64))) as rec:
        for k, view in enumerate((Viewpoint.top(), Viewpoint.side(), Viewpoint.top()), 1):
            _record(rec, view, 8 + k)
            # The whole published tree: the folder itself, its folders, every file (video
            # included) through the inode its hard links share with the work copy.
            tree = {_inode(p): p for p in [root, *root.rglob("*")]}
            before = {ino for ino, held in events if held < k}
            after = {ino for ino, held in events if held == k}
            missing = sorted(str(p.relative_to(root)) for i, p in tree.items() if i not in before)
            assert not missing, f"save {k}: not fsynced before the swap: {missing}"
            assert _inode(tmp_path) in after, f"save {k}: the parent was not fsynced after"
    monkeypatch.undo()
    assert LeRobotDataset("local/demos", root=root).num_episodes == 3


def test_a_full_disk_fails_one_save_and_the_next_records_once_space_is_back(small_filesystem):
    fs = small_filesystem
    root = fs.path / "demos"
    with Recorder(RecorderConfig(root=root)) as rec:
        _record(rec, Viewpoint.top(), 30)
        _record(rec, Viewpoint.side(), 30)
        before = _digest(root)
        fs.fill()
        for _ in range(2):  # and again while the disk is still full
            with pytest.raises(
                SaveError,
                match=r"episode 2 was not saved: .*No space left on device.* keeps the 2 "
                r"episode\(s\) saved before, intact; free some space",
            ):
                _record(rec, Viewpoint.top(), 30, seed=7)
            assert rec.num_episodes == 2
        assert _digest(root) == before and find_faults(root) == []
        fs.free()
        assert _record(rec, Viewpoint.side(), 25, seed=8) == 2  # LeRobot's writer was reset
        assert _record(rec, Viewpoint.top(), 20, seed=9) == 3
        assert rec.num_episodes == 4
    after = _digest(root)
    assert {k for k, v in before.items() if after.get(k) != v} <= _MUTABLE
    assert find_faults(root) == []
    ds = LeRobotDataset("local/demos", root=root)
    assert (ds.num_episodes, ds.num_frames) == (4, 105)
    seeds = ds.hf_dataset["episode.scene_seed"]
    assert [int(seeds[i]) for i in (59, 60, 85)] == [0, 8, 9]


def test_a_disk_filling_up_under_the_video_encoder_is_told_as_a_full_disk(
    small_filesystem, monkeypatch
):
    """Caused: room left for the episode's data but not its video. LeRobot's encoder thread
    hands its ENOSPC on as a RuntimeError with the message only, which was raised as it
    came (a traceback from ``generate``, exit 1); it is the same full disk as any other.

    The disk fills the moment LeRobot has written the episode's data, so the encoder's
    thread is the one to meet it, writing the frames it still holds. (Filled before the
    episode, the encoder thread, when it ran ahead, took the last bytes first, and the
    data's write was the one refused.)"""
    from lerobot.datasets.dataset_writer import DatasetWriter

    fs = small_filesystem
    root = fs.path / "demos"
    rng = np.random.default_rng(0)  # noise: a video too big for what is left
    data_saved = DatasetWriter._save_episode_data
    fill_after_data = False

    def save_data_then_fill(self, episode_buffer):
        out = data_saved(self, episode_buffer)
        if fill_after_data:
            fs.fill()
        return out

    monkeypatch.setattr(DatasetWriter, "_save_episode_data", save_data_then_fill)
    with Recorder(RecorderConfig(root=root, image_size=(240, 320))) as rec:

        def record(seed: int) -> int:
            rec.start_episode(
                EpisodeInfo(
                    Viewpoint.top(), (0.5, 0.1, 0.05), (0.4, 0.0, 0.05), Source.SCRIPTED, seed
                )
            )
            for k in range(30):
                obs = _obs(k / 30)
                action = {f"joint{i}.pos": obs[f"joint{i}.pos"] for i in range(1, 7)}
                rec.add_frame(obs, action, rng.integers(0, 255, (240, 320, 3), dtype=np.uint8))
            return rec.save_episode(True)

        assert record(0) == 0
        before = _digest(root)
        fill_after_data = True
        with pytest.raises(
            SaveError,
            match=r"episode 1 was not saved: No space left on device \(.*\.mp4\)\. The dataset "
            r".* keeps the 1 episode\(s\) saved before, intact; free some space",
        ):
            record(1)
        fill_after_data = False
        assert rec.num_episodes == 1 and _digest(root) == before and find_faults(root) == []
        fs.free()
        assert record(2) == 1
    assert find_faults(root) == []
    assert LeRobotDataset("local/demos", root=root).num_episodes == 2


def test_an_encoder_slower_than_the_recording_drops_no_frame(tmp_path, monkeypatch):
    """Caused: the encoder thread starved (CI load) while the episode's frames were fed. With
    LeRobot's default queue (30 frames, 0.1 s to wait) a frame was dropped, and the video
    was a frame short of its rows (121 frames for 122), a dataset validate refuses."""
    import time

    from lerobot.datasets import compute_stats

    real = compute_stats.auto_downsample_height_width

    def slow(image):  # the encoder thread's per-frame work, made slower than 0.1 s
        time.sleep(0.12)
        return real(image)

    # The encoder thread imports it from compute_stats as it starts each episode.
    monkeypatch.setattr(compute_stats, "auto_downsample_height_width", slow)
    root = tmp_path / "demos"
    with Recorder(RecorderConfig(root=root, image_size=(48, 64))) as rec:
        _record(rec, Viewpoint.top(), 40)
    assert find_faults(root) == []
    ds = LeRobotDataset("local/demos", root=root)
    assert ds.num_frames == 40
    video = root / "videos" / "observation.images.observer" / "chunk-000" / "file-000.mp4"
    import av

    with av.open(str(video)) as container:
        assert sum(1 for _ in container.decode(video=0)) == 40


def test_resuming_a_merged_dataset_never_rewrites_its_files(tmp_path):
    """aggregate_datasets writes 100 MB shards: resumed as they are, LeRobot would reopen
    (truncate) the shard of the previous episode, which the dataset folder shares."""
    from lerobot.datasets.aggregate import aggregate_datasets

    for name, frames in (("a", (10, 12)), ("b", (9,))):
        with Recorder(RecorderConfig(root=tmp_path / name)) as rec:
            for n in frames:
                _record(rec, Viewpoint.top(), n)
    merged = tmp_path / "merged"
    aggregate_datasets(
        ["local/a", "local/b"], "local/merged", [tmp_path / "a", tmp_path / "b"], merged
    )
    assert json.loads((merged / "meta" / "info.json").read_text())["data_files_size_in_mb"] > 1
    before = _digest(merged)
    with Recorder(RecorderConfig(root=merged)) as rec:
        assert rec.num_episodes == 3
        _record(rec, Viewpoint.side(), 11, seed=21)
        first = _digest(merged)
        _record(rec, Viewpoint.side(), 13, seed=22)
        second = _digest(merged)
    for old, new in ((before, first), (first, second)):
        assert {k for k, v in old.items() if new.get(k) != v} <= _MUTABLE
    assert find_faults(merged) == []
    ds = LeRobotDataset("local/merged", root=merged)
    assert (ds.num_episodes, ds.num_frames) == (5, 55)
    seeds = ds.hf_dataset["episode.scene_seed"]
    assert [int(seeds[i]) for i in (30, 31, 42)] == [0, 21, 22]


def test_resume_refuses_a_dataset_whose_next_files_exist(tmp_path):
    root = tmp_path / "demos"
    with Recorder(RecorderConfig(root=root)) as rec:
        _record(rec, Viewpoint.top(), 10)
    data = root / "data" / "chunk-000"
    (data / "file-001.parquet").write_bytes((data / "file-000.parquet").read_bytes())
    before = _digest(tmp_path)
    with pytest.raises(UserError, match=r"file-001.parquet lies beyond the last episode"):
        Recorder(RecorderConfig(root=root)).open()
    assert _digest(tmp_path) == before


def test_a_second_writer_is_refused_naming_the_first(tmp_path):
    """The first writer is the panel's kind (a recorder process); the second an in-process
    recorder, then ``generate`` (rollout --dataset opens the same Recorder)."""
    from test_process_recorder import _frames

    from legible_il.datasets.generate import GenerateConfig, generate
    from legible_il.datasets.process_recorder import ProcessRecorder

    root = tmp_path / "demos"
    with ProcessRecorder(RecorderConfig(root=root)) as first:
        _frames(first, Viewpoint.top(), 10)
        first.save_episode(success=True)
        held = (
            # The pid and command line of this process (a pytest-xdist worker's is python -c).
            rf"being recorded by another writer \(pid {os.getpid()}: .*python.* \(through "
            r"its recorder process, pid \d+\)\); nothing was written"
        )
        with pytest.raises(UserError, match=held):
            Recorder(RecorderConfig(root=root)).open()
        with pytest.raises(UserError, match=held):  # what `legible-il generate` prints
            generate(GenerateConfig(dataset=root, episodes=1, video=False, progress=False))
        _frames(first, Viewpoint.side(), 12)  # the first writer never noticed
        first.save_episode(success=True)
    assert find_faults(root) == []
    assert LeRobotDataset("local/demos", root=root).num_episodes == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == ["demos"]  # lock file gone too
    with Recorder(RecorderConfig(root=root)) as rec:  # free again
        assert rec.num_episodes == 2


def test_a_symlink_to_a_dataset_is_the_dataset_for_its_lock_and_its_episodes(tmp_path):
    """Caused: through a symlink the lock was another file (a second writer was let in and
    the two diverged), and a save replaced the link with a folder of its own."""
    real, link = tmp_path / "realdata", tmp_path / "linkdata"
    with Recorder(RecorderConfig(root=real)) as rec:
        _record(rec, Viewpoint.top(), 10)
    link.symlink_to(real.name)
    with Recorder(RecorderConfig(root=real)) as first:
        with pytest.raises(UserError, match=r"being recorded by another writer"):
            Recorder(RecorderConfig(root=link)).open()
        _record(first, Viewpoint.side(), 10)
    with Recorder(RecorderConfig(root=link)) as rec:
        assert rec.num_episodes == 2
        _record(rec, Viewpoint.top(), 12)
    assert link.is_symlink() and link.resolve() == real.resolve()
    assert find_faults(real) == []
    assert LeRobotDataset("local/realdata", root=real).num_episodes == 3
    assert sorted(p.name for p in tmp_path.iterdir()) == ["linkdata", "realdata"]


def test_without_rename_exchange_every_moment_has_a_whole_copy(tmp_path, monkeypatch):
    """The fallback swap, forced: after every rename, the dataset folder or the copy set
    aside is a whole dataset; at the end nothing is left aside."""
    root = tmp_path / "demos"
    aside = tmp_path / ".demos.legible-il" / "previous"
    rename = os.rename
    seen = []

    def checked(a, b):
        rename(a, b)
        seen.append(os.path.lexists(aside))
        assert (root / "meta" / "info.json").is_file() or (aside / "meta" / "info.json").is_file()

    monkeypatch.setattr(durable, "exchange", no_exchange)
    monkeypatch.setattr(os, "rename", checked)
    with Recorder(RecorderConfig(root=root)) as rec:
        for k in range(3):
            _record(rec, Viewpoint.top(), 10 + k)
            assert not aside.exists()
            assert LeRobotDataset("local/demos", root=root).num_episodes == k + 1
    assert any(seen)  # the fallback ran
    assert find_faults(root) == []


_CRASH_IN_FALLBACK = """
import os, signal, sys
from pathlib import Path
sys.path.insert(0, {tests!r})
from test_recorder import _record
from legible_il.datasets import recorder as recorder_module
from legible_il.datasets.recorder import Recorder, RecorderConfig
from legible_il.task.viewpoint import Viewpoint

root = Path({root!r})
rec = Recorder(RecorderConfig(root=root))
rec.open()
_record(rec, Viewpoint.top(), 10)
_record(rec, Viewpoint.side(), 11)


def no_exchange(a, b):
    raise OSError(22, "RENAME_EXCHANGE is not supported here")


for module in (recorder_module, getattr(recorder_module, "durable", None)):
    for name in ("_exchange", "exchange"):
        if module is not None and hasattr(module, name):
            setattr(module, name, no_exchange)
rename = os.rename


def rename_then_die(a, b):
    rename(a, b)
    if Path(a) == root:  # the dataset folder moved aside, the new one not yet in
        os.kill(os.getpid(), signal.SIGKILL)


os.rename = rename_then_die
_record(rec, Viewpoint.top(), 12)
"""


def test_a_crash_inside_the_fallback_swap_is_recovered_on_the_next_open(tmp_path):
    root = tmp_path / "demos"
    script = tmp_path / "crash.py"
    tests = os.path.dirname(__file__)
    script.write_text(textwrap.dedent(_CRASH_IN_FALLBACK.format(tests=tests, root=str(root))))
    proc = subprocess.run([sys.executable, str(script)], capture_output=True, timeout=300)
    assert proc.returncode == -signal.SIGKILL, proc.stderr.decode()[-2000:]
    assert not root.exists()  # killed between the two renames
    root.mkdir()  # and recreated empty, as a `mkdir -p` in a script does
    with Recorder(RecorderConfig(root=root)) as rec:
        assert rec.num_episodes == 2  # the copy set aside was put back, not deleted
        _record(rec, Viewpoint.top(), 13)
    assert find_faults(root) == []
    ds = LeRobotDataset("local/demos", root=root)
    assert (ds.num_episodes, ds.num_frames) == (3, 34)


def test_a_mount_point_is_refused_before_anything_is_written(small_filesystem):
    with pytest.raises(UserError, match=r"is a mount point.*record into a folder inside it"):
        Recorder(RecorderConfig(root=small_filesystem.path)).open()
    assert list(small_filesystem.path.iterdir()) == []


def test_ctrl_c_while_a_background_save_runs_waits_for_it_then_closes_whole(tmp_path, monkeypatch):
    """Caused: SIGINT reaches the main thread while it waits for a background save (the
    save made slow). ``Thread.join`` would let the interrupt through at once, reporting the
    writer finished while it still wrote, and closing then raced the save (an empty dataset
    folder, or a process hung at exit). The interrupt is held until the save has ended."""
    import threading
    import time

    root = tmp_path / "demos"
    real_fsync_tree = durable.fsync_tree
    ended: list[float] = []

    def slow_fsync_tree(*args, **kwargs):
        time.sleep(2.0)
        real_fsync_tree(*args, **kwargs)
        ended.append(time.monotonic())

    rec = Recorder(RecorderConfig(root=root))
    rec.open()
    _record(rec, Viewpoint.top(), 10)  # one saved the usual way
    monkeypatch.setattr(durable, "fsync_tree", slow_fsync_tree)
    rec.start_episode(
        EpisodeInfo(Viewpoint.side(), (0.5, 0.1, 0.05), (0.4, 0.0, 0.05), Source.SCRIPTED, 1)
    )
    for k in range(12):
        obs = _obs(k / 30)
        rec.add_frame(obs, {f"joint{i}.pos": obs[f"joint{i}.pos"] for i in range(1, 7)}, None)
    rec.save_episode(True, wait=False)
    main = threading.main_thread().ident
    assert main is not None
    threading.Timer(0.5, signal.pthread_kill, (main, signal.SIGINT)).start()
    with pytest.raises(KeyboardInterrupt):
        rec.wait()
    interrupted = time.monotonic()
    assert ended and ended[0] <= interrupted  # raised only once the save had ended
    rec.close()
    assert LeRobotDataset("local/demos", root=root).num_episodes == 2
    assert find_faults(root) == []
    assert not (tmp_path / ".demos.legible-il").exists()
