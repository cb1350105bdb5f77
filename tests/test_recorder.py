"""The durable recorder on real LeRobotDataset files."""

import hashlib
import json

import numpy as np
import pytest
from lerobot.datasets.lerobot_dataset import LeRobotDataset

from legible_il.datasets.recorder import Recorder, RecorderConfig
from legible_il.datasets.schema import EpisodeInfo, Source
from legible_il.errors import UserError
from legible_il.task.viewpoint import Viewpoint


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
