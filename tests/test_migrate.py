"""legible-il dataset migrate: older legible-il datasets and lerobot-record ones, on real
LeRobot datasets written by LeRobot's own writer."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from legible_il.datasets.layout import (
    LAYOUT_CURRENT,
    LAYOUT_LEROBOT_RECORD,
    lerobot_record_state_names,
)
from legible_il.datasets.migrate import MigrateConfig, migrate
from legible_il.datasets.schema import ENVIRONMENT_STATE, OBSERVER_IMAGE
from legible_il.datasets.validate import ValidateConfig, find_faults, validate
from legible_il.errors import UserError


def _data(root: Path):
    return pq.read_table(sorted((root / "data").glob("*/*.parquet")))


def _column(table, name: str) -> np.ndarray:
    values = np.stack(table.column(name).to_numpy(zero_copy_only=False))
    return values.reshape(len(values), -1)


@pytest.fixture(scope="module")
def older(demos_video, tmp_path_factory):
    """demos_video as an older legible-il wrote it: the same recorder, without
    observation.environment_state."""
    from legible_il.datasets.migrate import _episode_frames
    from legible_il.datasets.recorder import Recorder, RecorderConfig
    from legible_il.datasets.schema import EpisodeInfo, Source, as_point
    from legible_il.task.viewpoint import Viewpoint

    root = tmp_path_factory.mktemp("older") / "older"
    info = json.loads((demos_video / "meta" / "info.json").read_text())
    episodes = pq.read_table(sorted((demos_video / "meta" / "episodes").glob("*/*.parquet")))
    frames_of = _episode_frames(demos_video, info, OBSERVER_IMAGE, episodes)
    data = _data(demos_video)
    ep = data.column("episode_index").to_numpy()
    keys = [
        "observation.state",
        "observation.ee_pos",
        "observation.goal",
        "observation.distractor",
        "observation.viewpoint",
        "action",
    ]
    cols = {k: _column(data, k) for k in [*keys, "episode.viewpoint", "episode.success"]}
    recorder = Recorder(RecorderConfig(root=root, image_size=(48, 64)))
    recorder.features.pop(ENVIRONMENT_STATE)
    with recorder:
        for e in (0, 1):
            rows = np.flatnonzero(ep == e)
            vp = Viewpoint.recorded(*cols["episode.viewpoint"][rows[0]])
            goal, distractor = (
                cols["observation.goal"][rows[0]],
                cols["observation.distractor"][rows[0]],
            )
            recorder.start_episode(
                EpisodeInfo(vp, as_point(goal), as_point(distractor), Source.SCRIPTED, 40 + e)
            )
            images = frames_of(e, len(rows))
            for k, r in enumerate(rows):
                frame = {key: cols[key][r].astype(np.float32) for key in keys}
                recorder.add_frame_values(frame | {OBSERVER_IMAGE: images[k]})
            recorder.save_episode(success=bool(cols["episode.success"][rows[0]][0]))
    return root


def test_an_older_dataset_is_named_with_the_fix(older, tmp_path):
    faults = find_faults(older)
    assert [(f.kind, f.where) for f in faults] == [("migrate", "meta/info.json")]
    assert "legible-il dataset migrate" in faults[0].message
    out = subprocess.run(
        [sys.executable, "-m", "legible_il.cli", "dataset", "validate", str(older)],
        capture_output=True,
        text=True,
        timeout=120,
        env={**os.environ},
    )
    assert out.returncode == 2 and "migrate (meta/info.json)" in out.stderr
    assert json.loads(out.stdout)["layout"] == "legible-il, older"
    # Recording more into it is refused, with the same fix named.
    from legible_il.datasets.recorder import Recorder, RecorderConfig

    with pytest.raises(UserError, match="legible-il dataset migrate"):
        Recorder(RecorderConfig(root=older, image_size=(48, 64))).open()


def test_migrating_an_older_dataset_adds_the_environment_state(older, demos_video, tmp_path):
    out = tmp_path / "migrated"
    summary = migrate(MigrateConfig(older, out, progress=False))
    assert summary["episodes"] == 2 and summary["video"]
    report = validate(ValidateConfig(dataset=out))
    assert report["ok"] and report["layout"] == LAYOUT_CURRENT, report
    before, after = _data(older), _data(out)
    for key in ("observation.state", "observation.goal", "action", "episode.scene_seed"):
        np.testing.assert_array_equal(_column(before, key), _column(after, key))
    env = _column(after, ENVIRONMENT_STATE)
    np.testing.assert_array_equal(
        env,
        np.concatenate(
            [_column(after, k) for k in ("observation.goal", "observation.distractor")]
            + [_column(after, "observation.viewpoint")],
            axis=1,
        ),
    )
    stats = json.loads((out / "meta" / "stats.json").read_text())
    assert len(stats[ENVIRONMENT_STATE]["mean"]) == 9
    # The copy is what today's recorder writes for the same episodes (video included).
    assert find_faults(demos_video) == []
    tasks = pq.read_table(out / "meta" / "tasks.parquet").to_pandas()
    assert len(tasks) == 2 and all("view" in t for t in tasks.index.astype(str))


def _lerobot_record_like(root: Path) -> Path:
    """A dataset in the layout lerobot-record writes for the auto-scene simulated arm."""
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    names = lerobot_record_state_names()
    features = {
        "observation.state": {"dtype": "float32", "shape": (len(names),), "names": names},
        "action": {
            "dtype": "float32",
            "shape": (6,),
            "names": [f"joint{i}.pos" for i in range(1, 7)],
        },
    }
    ds = LeRobotDataset.create(
        "local/rec", 30, root=root, features=features, robot_type="legible_il_xarm6_sim"
    )
    for goal, view in (((0.5, 0.1, 0.05), (-90.0, 90.0)), ((0.45, -0.1, 0.05), (-90.0, 0.0))):
        direction = (0.0, 0.0, 1.0) if view[1] == 90.0 else (0.0, -1.0, 0.0)
        for k in range(6):
            q = np.full(6, 0.02 * k)
            ee = np.asarray(goal) * k / 5
            state = [*q, *np.zeros(6), *ee, *goal, 0.4, 0.0, 0.05, *direction, *view]
            ds.add_frame(
                {
                    "observation.state": np.asarray(state, dtype=np.float32),
                    "action": q.astype(np.float32),
                    "task": "Reach the goal legibly",
                }
            )
        ds.save_episode()
    ds.finalize()
    return root


def test_migrating_a_lerobot_record_dataset_splits_its_state(tmp_path):
    src = _lerobot_record_like(tmp_path / "rec")
    assert validate(ValidateConfig(dataset=src))["layout"] == LAYOUT_LEROBOT_RECORD
    with pytest.raises(UserError, match="--demonstrator"):
        migrate(MigrateConfig(src, tmp_path / "a", progress=False))
    out = tmp_path / "b"
    migrate(MigrateConfig(src, out, demonstrator="human", progress=False))
    assert validate(ValidateConfig(dataset=out))["ok"]
    data = _data(out)
    assert _column(data, "observation.state").shape == (12, 12)
    np.testing.assert_allclose(_column(data, "observation.goal")[0], [0.5, 0.1, 0.05], atol=1e-6)
    np.testing.assert_array_equal(_column(data, "episode.viewpoint")[[0, 6]], [[-90, 90], [-90, 0]])
    assert _column(data, "episode.source").ravel().tolist() == [1] * 12  # human
    # Success: the flange came within 3 cm of the goal (its last frame is on it).
    assert _column(data, "episode.success").ravel().all()


def test_migrate_refuses_what_it_cannot_or_need_not_do(demos_video, older, tmp_path):
    with pytest.raises(UserError, match="already in the current"):
        migrate(MigrateConfig(demos_video, tmp_path / "x", progress=False))
    taken = tmp_path / "taken"
    taken.mkdir()
    (taken / "file").write_text("mine")
    with pytest.raises(UserError, match="not an empty folder"):
        migrate(MigrateConfig(older, taken, progress=False))
    assert (taken / "file").read_text() == "mine"
    with pytest.raises(UserError, match="not a LeRobot dataset"):
        migrate(MigrateConfig(tmp_path, tmp_path / "y", progress=False))
