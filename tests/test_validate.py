"""legible-il dataset validate on real datasets, whole and corrupted by hand."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from legible_il.datasets.validate import ValidateConfig, find_faults, validate


def _corrupt_truncate(root: Path) -> str:
    path = root / "data" / "chunk-000" / "file-001.parquet"
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])
    return "data/chunk-000/file-001.parquet"


def _corrupt_missing_video(root: Path) -> str:
    rel = "videos/observation.images.observer/chunk-000/file-000.mp4"
    (root / rel).unlink()
    return rel


def _corrupt_episode_gap(root: Path) -> str:
    # Episode 1 gone from the data and the episode metadata: indices 0, 2 remain of 0..2.
    (root / "data" / "chunk-000" / "file-001.parquet").unlink()
    (root / "meta" / "episodes" / "chunk-000" / "file-001.parquet").unlink()
    return "meta/episodes"


def _corrupt_video_frames(root: Path) -> str:
    # Episode 0's video swapped for episode 1's, which has another frame count.
    folder = root / "videos" / "observation.images.observer" / "chunk-000"
    shutil.copy(folder / "file-001.mp4", folder / "file-000.mp4")
    return "videos/observation.images.observer/chunk-000/file-000.mp4"


def _corrupt_stats(root: Path) -> str:
    stats = json.loads((root / "meta" / "stats.json").read_text())
    del stats["action"]
    (root / "meta" / "stats.json").write_text(json.dumps(stats))
    return "meta/stats.json"


def _corrupt_schema(root: Path) -> str:
    info = json.loads((root / "meta" / "info.json").read_text())
    info["features"]["observation.goal"]["shape"] = [2]
    (root / "meta" / "info.json").write_text(json.dumps(info))
    return "meta/info.json"


def _rewrite_column(root: Path, name: str, change) -> None:
    import pyarrow as pa
    import pyarrow.parquet as pq

    path = root / "data" / "chunk-000" / "file-001.parquet"
    table = pq.read_table(path)
    values = np.stack(table.column(name).to_numpy(zero_copy_only=False)).astype(np.float32)
    change(values)
    column = pa.array(list(values), type=table.schema.field(name).type)
    pq.write_table(table.set_column(table.schema.get_field_index(name), name, column), path)


def _corrupt_environment_state(root: Path) -> str:
    def swap(v):  # distractor before goal: the wrong order
        v[:, :6] = np.concatenate([v[:, 3:6], v[:, :3]], axis=1)

    _rewrite_column(root, "observation.environment_state", swap)
    return "data"


def _corrupt_scene(root: Path) -> str:
    def move(v):  # the goal jumps halfway through episode 1
        v[len(v) // 2 :, 0] += 0.1

    _rewrite_column(root, "observation.goal", move)
    return "episode 1"


def _corrupt_nan_action(root: Path) -> str:
    def nan(v):  # a NaN that passed unseen into training and scoring
        v[3, 0] = np.nan

    _rewrite_column(root, "action", nan)
    return "data"


def _corrupt_infinite_state(root: Path) -> str:
    def inf(v):
        v[-1, 2] = np.inf

    _rewrite_column(root, "observation.state", inf)
    return "data"


def _corrupt_truncate_episodes(root: Path) -> str:
    path = root / "meta" / "episodes" / "chunk-000" / "file-001.parquet"
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])
    return "meta/episodes/chunk-000/file-001.parquet"


def _corrupt_half_stats(root: Path) -> str:
    path = root / "meta" / "stats.json"
    path.write_text(path.read_text()[: len(path.read_text()) // 2])
    return "meta/stats.json"


def _corrupt_totals(root: Path) -> str:
    info = json.loads((root / "meta" / "info.json").read_text())
    info["total_frames"] += 7
    (root / "meta" / "info.json").write_text(json.dumps(info))
    return "data"


CORRUPTIONS = [
    (_corrupt_truncate, "data-file"),
    (_corrupt_missing_video, "video-missing"),
    (_corrupt_episode_gap, "episode-index"),
    (_corrupt_video_frames, "video-frames"),
    (_corrupt_stats, "stats"),
    (_corrupt_schema, "schema"),
    (_corrupt_environment_state, "environment-state"),
    (_corrupt_scene, "scene"),
    (_corrupt_nan_action, "values"),
    (_corrupt_infinite_state, "values"),
    (_corrupt_truncate_episodes, "episodes-file"),
    (_corrupt_half_stats, "stats"),
    (_corrupt_totals, "row-count"),
]


@pytest.fixture(scope="module")
def three_with_video(demos_video, tmp_path_factory):
    """demos_video plus a third episode: an index gap in the middle is possible."""
    from legible_il.datasets.generate import GenerateConfig, generate

    root = tmp_path_factory.mktemp("validate") / "three"
    shutil.copytree(demos_video, root)
    generate(GenerateConfig(dataset=root, episodes=1, width=64, height=48, progress=False))
    return root


def test_sound_datasets_have_no_faults(three_with_video, demos_60):
    assert find_faults(three_with_video) == []
    assert validate(ValidateConfig(dataset=demos_60))["ok"] is True


@pytest.mark.parametrize(
    ("corrupt", "kind"), CORRUPTIONS, ids=[c.__name__[9:] for c, _ in CORRUPTIONS]
)
def test_each_corruption_is_named_and_exits_non_zero(three_with_video, tmp_path, corrupt, kind):
    root = tmp_path / "ds"
    shutil.copytree(three_with_video, root)
    where = corrupt(root)
    faults = find_faults(root)
    assert any(f.kind == kind and f.where == where for f in faults), faults
    out = subprocess.run(
        [sys.executable, "-m", "legible_il.cli", "dataset", "validate", str(root)],
        capture_output=True,
        text=True,
        timeout=120,
        env={**os.environ},
    )
    assert out.returncode == 2
    assert f"{kind} ({where})" in out.stderr and "Traceback" not in out.stderr
    report = json.loads(out.stdout)
    assert not report["ok"] and {"kind": kind, "where": where} in [
        {"kind": f["kind"], "where": f["where"]} for f in report["faults"]
    ]


# The corruptions that reached train, info and eval --dataset as a traceback or silently.
REACHED_COMMANDS = [
    (c, k)
    for c, k in CORRUPTIONS
    if c
    in (
        _corrupt_truncate,
        _corrupt_truncate_episodes,
        _corrupt_half_stats,
        _corrupt_missing_video,
        _corrupt_totals,
        _corrupt_stats,
        _corrupt_nan_action,
    )
]


@pytest.mark.parametrize(
    ("corrupt", "kind"), REACHED_COMMANDS, ids=[c.__name__[9:] for c, _ in REACHED_COMMANDS]
)
def test_every_command_that_reads_a_dataset_refuses_a_broken_one_in_one_line(
    three_with_video, tmp_path, corrupt, kind
):
    """Caused: truncated parquet files and a half stats.json gave tracebacks in train, info
    and eval --dataset; a deleted video, wrong totals and broken stats passed silently."""
    from legible_il.bc.train import TrainConfig, train
    from legible_il.errors import UserError
    from legible_il.eval.evaluate import EvalConfig, evaluate
    from legible_il.hub.info import InfoConfig, dataset_info

    root = tmp_path / "ds"
    shutil.copytree(three_with_video, root)
    corrupt(root)
    said = rf"is broken: .*; legible-il dataset validate {root} lists every fault"
    out = tmp_path / "out"
    with pytest.raises(UserError, match=said):
        train(TrainConfig(dataset=str(root), output=out, steps=5, val_episodes=1, progress=False))
    with pytest.raises(UserError, match=said):
        dataset_info(InfoConfig(dataset=str(root)))
    with pytest.raises(UserError, match=said):
        evaluate(EvalConfig(dataset=str(root), output=out, episodes=1, progress=False))
    assert not out.exists()


def test_non_finite_values_name_the_feature_and_the_episode(three_with_video, tmp_path):
    root = tmp_path / "ds"
    shutil.copytree(three_with_video, root)
    _corrupt_nan_action(root)
    (fault,) = [f for f in find_faults(root) if f.kind == "values"]
    assert fault.message == (
        "action: 1 frame(s) hold NaN or infinite values, in episode(s) 1 "
        "(first: episode 1, frame 3)"
    )


def test_gap_names_the_missing_episode(three_with_video, tmp_path):
    root = tmp_path / "ds"
    shutil.copytree(three_with_video, root)
    _corrupt_episode_gap(root)
    messages = [f.message for f in find_faults(root) if f.kind == "episode-index"]
    assert messages and all("missing [1]" in m for m in messages)


def _rewrite_parquet(path: Path, column: str, change) -> None:
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pq.read_table(path)
    values = [change(v) for v in table.column(column).to_pylist()]
    i = table.column_names.index(column)
    table = table.set_column(i, column, pa.array(values, type=table.schema.field(column).type))
    pq.write_table(table, path)


def _corrupt_tasks_missing(root: Path) -> str:
    (root / "meta" / "tasks.parquet").unlink()
    return "meta/tasks.parquet"


def _corrupt_tasks_lost_one(root: Path) -> str:
    import pyarrow.parquet as pq

    path = root / "meta" / "tasks.parquet"
    pq.write_table(pq.read_table(path).slice(0, 1), path)  # the side view's task is gone
    return "meta/tasks.parquet"


def _corrupt_dataset_index(root: Path) -> str:
    path = root / "meta" / "episodes" / "chunk-000" / "file-001.parquet"
    _rewrite_parquet(path, "dataset_from_index", lambda v: v + 3)
    return "episode 1"


def _corrupt_from_timestamp(root: Path) -> str:
    path = root / "meta" / "episodes" / "chunk-000" / "file-002.parquet"
    _rewrite_parquet(path, "videos/observation.images.observer/from_timestamp", lambda v: 0.5)
    return "episode 2"


def _corrupt_data_path(root: Path) -> str:
    info = json.loads((root / "meta" / "info.json").read_text())
    info["data_path"] = "../elsewhere/chunk-{chunk_index:03d}/file-{file_index:03d}.parquet"
    (root / "meta" / "info.json").write_text(json.dumps(info))
    return "meta/info.json"


def _corrupt_video_path(root: Path) -> str:
    info = json.loads((root / "meta" / "info.json").read_text())
    info["video_path"] = "/tmp/{video_key}/chunk-{chunk_index:03d}/file-{file_index:03d}.mp4"
    (root / "meta" / "info.json").write_text(json.dumps(info))
    return "meta/info.json"


DEEPER = [
    (_corrupt_tasks_missing, "tasks"),
    (_corrupt_tasks_lost_one, "tasks"),
    (_corrupt_dataset_index, "dataset-index"),
    (_corrupt_from_timestamp, "video-timestamps"),
    (_corrupt_data_path, "paths"),
    (_corrupt_video_path, "paths"),
]


@pytest.mark.parametrize(("corrupt", "kind"), DEEPER, ids=[c.__name__[9:] for c, _ in DEEPER])
def test_tasks_episode_ranges_timestamps_and_path_templates_are_checked(
    three_with_video, tmp_path, corrupt, kind
):
    root = tmp_path / "ds"
    shutil.copytree(three_with_video, root)
    where = corrupt(root)
    faults = find_faults(root)
    assert any(f.kind == kind and f.where == where for f in faults), faults


def test_a_template_outside_the_dataset_is_refused_by_the_recorder_too(three_with_video, tmp_path):
    from legible_il.datasets.recorder import Recorder, RecorderConfig
    from legible_il.errors import UserError

    root = tmp_path / "ds"
    shutil.copytree(three_with_video, root)
    _corrupt_data_path(root)
    with pytest.raises(UserError, match=r"data_path .* climbs out of the dataset"):
        Recorder(RecorderConfig(root=root, image_size=(48, 64))).open()
    assert not (tmp_path / "elsewhere").exists()


def test_not_a_dataset(tmp_path):
    faults = find_faults(tmp_path)
    assert [(f.kind, f.where) for f in faults] == [("info", "meta/info.json")]


def test_validating_while_a_recorder_writes_reads_one_version(tmp_path):
    """Caused: ``generate`` publishes an episode by swapping the dataset folder; validation
    read info.json and the data files at different moments, so a sound dataset being written
    was reported broken ("N rows, info.json says M frames") in most runs."""
    import time

    root = tmp_path / "demos"
    command = ["generate", "--dataset", str(root), "--episodes", "400", "--no-video"]
    writer = subprocess.Popen(
        [sys.executable, "-m", "legible_il.cli", *command, "--no-progress"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + 120
        while not (root / "meta" / "info.json").exists():
            assert writer.poll() is None, writer.communicate()[1]
            assert time.monotonic() < deadline, "generate saved nothing in 120 s"
            time.sleep(0.05)
        seen: set[int] = set()
        runs = 0
        while len(seen) < 4 and time.monotonic() < deadline:
            faults = find_faults(root)
            assert faults == [], faults
            runs += 1
            seen.add(json.loads((root / "meta" / "info.json").read_text())["total_episodes"])
        assert len(seen) >= 4, f"{runs} validations saw only {sorted(seen)}"
    finally:
        writer.terminate()
        writer.wait(timeout=60)
