"""legible-il generate, end to end: real simulation, real LeRobotDataset files, real kill -9."""

import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from lerobot.datasets.lerobot_dataset import LeRobotDataset

from legible_il.datasets.config import GenerateConfig
from legible_il.datasets.generate import episode_plan, generate
from legible_il.errors import UserError
from legible_il.task.views import ViewsConfig


def frame_at(ds: LeRobotDataset, i: int) -> dict:
    """One frame as a dict (LeRobotDataset.__getitem__ is typed dict | list[dict])."""
    item = ds[i]
    assert isinstance(item, dict)
    return item


def test_generate_records_demonstrations_that_reload(tmp_path):
    root = tmp_path / "demos"
    out = generate(
        GenerateConfig(
            dataset=root,
            episodes=4,
            views=ViewsConfig.parse(("top", "side")),
            video=True,
            width=64,
            height=48,
            progress=False,
        )
    )
    assert out["episodes_total"] == 4 and out["success_rate"] == 1.0
    ds = LeRobotDataset("local/demos", root=root)
    assert ds.num_episodes == 4 and ds.fps == 30
    assert ds.num_frames == out["frames_added"]
    assert ds.meta.episodes is not None
    tasks = [frame_at(ds, int(i))["task"] for i in ds.meta.episodes["dataset_from_index"]]
    assert ["top" in t for t in tasks] == [True, False, True, False]  # round robin
    frame = frame_at(ds, ds.num_frames - 1)
    assert tuple(frame["observation.images.observer"].shape) == (3, 48, 64)
    assert bool(frame["episode.success"]) and int(frame["episode.source"]) == 0
    # The last recorded state is at the goal: the demonstration really reached it.
    ee = frame["observation.ee_pos"].numpy()
    assert np.linalg.norm(ee - frame["observation.goal"].numpy()) < 0.03


def test_scene_sequence_is_seeded_and_resumes():
    views = ["top", "side"]
    assert episode_plan(3, 5, views) == episode_plan(3, 5, views)
    assert episode_plan(3, 5, views)[1] != episode_plan(3, 6, views)[1]
    assert episode_plan(3, 5, views)[1] != episode_plan(4, 5, views)[1]


def _total_episodes(root) -> int:
    try:
        return json.loads((root / "meta" / "info.json").read_text())["total_episodes"]
    except (OSError, ValueError, KeyError):
        return 0


def test_kill_9_midway_keeps_every_saved_episode_and_resume_appends(tmp_path):
    root = tmp_path / "demos"
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "legible_il.cli",
            "generate",
            "--dataset",
            str(root),
            "--episodes",
            "50",
            "--no-video",
            "--no-progress",
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        env={**os.environ, "MUJOCO_GL": "egl"},
    )
    try:
        deadline = time.monotonic() + 120
        while _total_episodes(root) < 3:
            assert proc.poll() is None, proc.stderr.read() if proc.stderr else ""
            assert time.monotonic() < deadline, "generate saved no episodes in time"
            time.sleep(0.02)
        time.sleep(0.13)  # land somewhere inside a later episode or save
        saved = _total_episodes(root)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == -signal.SIGKILL
    ds = LeRobotDataset("local/demos", root=root)  # stock LeRobot, no repair step
    assert ds.num_episodes >= saved >= 3
    indices = ds.hf_dataset["episode_index"]
    assert sorted(set(int(i) for i in indices)) == list(range(ds.num_episodes))
    before = ds.num_episodes

    out = generate(GenerateConfig(dataset=root, episodes=2, video=False, progress=False))
    assert out["episodes_total"] == before + 2
    again = LeRobotDataset("local/demos", root=root)
    assert again.num_episodes == before + 2
    assert int(frame_at(again, again.num_frames - 1)["episode_index"]) == before + 1


def test_generate_refuses_bad_targets_and_overwrites_nothing(tmp_path):
    junk = tmp_path / "junk"
    junk.mkdir()
    (junk / "thesis.tex").write_text("precious")
    with pytest.raises(UserError, match="not a LeRobot dataset"):
        generate(GenerateConfig(dataset=junk, episodes=1, video=False, progress=False))
    assert (junk / "thesis.tex").read_text() == "precious" and len(list(junk.iterdir())) == 1
    with pytest.raises(UserError, match="--episodes 0"):
        generate(GenerateConfig(dataset=tmp_path / "x", episodes=0))
    with pytest.raises(UserError, match="--viewpoints: give at least one"):
        generate(GenerateConfig(dataset=tmp_path / "x", views=ViewsConfig(viewpoints=())))


def test_generate_cli_error_has_no_traceback(tmp_path):
    junk = tmp_path / "junk"
    junk.mkdir()
    (junk / "a.txt").write_text("x")
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "legible_il.cli",
            "generate",
            "--dataset",
            str(junk),
            "--episodes",
            "1",
            "--no-video",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.returncode == 2
    assert "not a LeRobot dataset" in out.stderr and "Traceback" not in out.stderr


def _episode_views(root) -> list[tuple[float, float]]:
    import pyarrow.parquet as pq

    table = pq.read_table(
        sorted((root / "data").glob("*/*.parquet")), columns=["episode_index", "episode.viewpoint"]
    )
    first: dict[int, tuple[float, float]] = {}
    for e, (az, el) in zip(
        table["episode_index"].to_pylist(), table["episode.viewpoint"].to_pylist(), strict=True
    ):
        first.setdefault(e, (round(az, 4), round(el, 4)))
    return [first[e] for e in sorted(first)]


def test_random_views_resume_the_same_sequence(tmp_path):
    from legible_il.task.viewpoint import Viewpoint
    from legible_il.task.viewregion import ViewRegion, nearest_angle

    settings = {
        "views": ViewsConfig.parse(("random", "side"), "-180:180,10:80", (90.0, 35.0)),
        "seed": 4,
        "video": False,
        "progress": False,
    }
    whole = tmp_path / "whole"
    generate(GenerateConfig(dataset=whole, episodes=5, **settings))
    parts = tmp_path / "parts"
    generate(GenerateConfig(dataset=parts, episodes=2, **settings))
    out = generate(GenerateConfig(dataset=parts, episodes=3, **settings))  # resumed
    assert out["episodes_total"] == 5 and out["success_rate"] == 1.0
    views = _episode_views(whole)
    assert _episode_views(parts) == views
    # Episodes 0, 2, 4 drew a view from the region; 1 and 3 are the side view, as asked.
    assert views[1] == views[3] == (-90.0, 0.0)
    drawn = [Viewpoint.recorded(*views[i]) for i in (0, 2, 4)]
    assert len(set(drawn)) == 3
    region = ViewRegion.parse("-180:180,10:80")
    held = region.grid(90, 35)
    for v in drawn:
        assert region.contains(v) and nearest_angle(v, held) >= 10.0
    # The same draws as episode_plan gives (what a resumed run recomputes).
    plan = [
        episode_plan(4, i, ["random", Viewpoint.side()], region.holding_out(held, 10.0))[0]
        for i in range(5)
    ]
    assert [(v.azimuth, v.elevation) for v in plan] == views


@pytest.mark.parametrize(("sig", "code", "said"), [
    (signal.SIGINT, 130, "legible-il: interrupted"),
    (signal.SIGTERM, 143, "legible-il: interrupted (SIGTERM); what was saved is kept"),
])  # fmt: skip
def test_ctrl_c_and_sigterm_mid_run_finalise_the_dataset_and_say_so(tmp_path, sig, code, said):
    """Both signals end generate alike: one line, the dataset finalised with every saved
    episode, no work copy or lock left behind (SIGTERM used to kill it mid-write)."""
    root = tmp_path / "demos"
    proc = subprocess.Popen(
        [sys.executable, "-m", "legible_il.cli", "generate", "--dataset", str(root),
         "--episodes", "50", "--no-video", "--no-progress"],
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
        env={**os.environ, "MUJOCO_GL": "egl"},
    )  # fmt: skip
    try:
        deadline = time.monotonic() + 120
        while _total_episodes(root) < 2:
            assert proc.poll() is None, proc.stderr.read() if proc.stderr else ""
            assert time.monotonic() < deadline, "generate saved no episodes in time"
            time.sleep(0.02)
        saved = _total_episodes(root)
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == code, err
    assert err.strip().splitlines()[-1] == said and "Traceback" not in err
    ds = LeRobotDataset("local/demos", root=root)
    assert ds.num_episodes >= saved
    assert sorted(p.name for p in tmp_path.iterdir()) == ["demos"]  # no work copy, no lock
