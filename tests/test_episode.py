"""Tests of legible_il.legibility.episode: one episode scores the same from every command.

The recordings are hand-made motions written through legible-il's own recorder into real
LeRobot datasets, then scored by ``score`` (a .npy file), ``eval --dataset`` and
``dataset info``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from legible_il.datasets.info import dataset_summary
from legible_il.eval.evaluate import EvalConfig, evaluate
from legible_il.eval.score import ScoreConfig, score
from legible_il.legibility.episode import score_episode
from legible_il.legibility.metrics import score_trajectories
from legible_il.legibility.observer import ObserverConfig
from legible_il.task.viewpoint import Viewpoint

TOP = Viewpoint.top()
START = np.array([0.2, 0.0, 0.15])
GOAL = np.array([0.45, 0.1, 0.05])
DISTRACTOR = np.array([0.45, -0.12, 0.05])


def motion(t: np.ndarray, duration: float = 2.0) -> np.ndarray:
    """A reach that swerves to the goal's side, as a function of time (s); then it holds."""
    s = np.clip(t / duration, 0.0, 1.0)[:, None]
    s = 10 * s**3 - 15 * s**4 + 6 * s**5
    bulge = np.sin(np.pi * s) * np.array([0.0, 0.08, 0.03])
    return START + s * (GOAL - START) + bulge


def write_dataset(root: Path, fps: int, episodes: list[tuple[np.ndarray, Viewpoint]]) -> Path:
    from legible_il.datasets.recorder import Recorder, RecorderConfig
    from legible_il.datasets.schema import (
        ENVIRONMENT_STATE,
        EpisodeInfo,
        Source,
        as_point,
        environment_state,
    )

    with Recorder(RecorderConfig(root=root, fps=fps)) as rec:
        for path, vp in episodes:
            rec.start_episode(EpisodeInfo(vp, as_point(GOAL), as_point(DISTRACTOR), Source.HUMAN))
            for p in path:
                values = {
                    "observation.state": np.zeros(12, np.float32),
                    "observation.ee_pos": p.astype(np.float32),
                    "observation.goal": GOAL.astype(np.float32),
                    "observation.distractor": DISTRACTOR.astype(np.float32),
                    "observation.viewpoint": np.asarray(vp.encoding(), np.float32),
                    "action": np.zeros(6, np.float32),
                }
                rec.add_frame_values({**values, ENVIRONMENT_STATE: environment_state(values)})
            rec.save_episode(success=True)
    return root


def eval_dataset(root: Path, out: Path, views: tuple[str, ...] = ("top",)) -> dict:
    return evaluate(
        EvalConfig(
            output=out,
            dataset=str(root),
            viewpoints=tuple(map(Viewpoint.parse, views)),
            progress=False,
        )
    )


def test_a_long_hold_at_the_goal_scores_the_same_in_score_eval_and_info(tmp_path) -> None:
    fps = 30
    held = motion(np.arange(0, 8.0, 1 / fps))  # a 2 s reach, then 6 s standing on the goal
    npy = tmp_path / "held.npy"
    np.save(npy, held.astype(np.float32))
    root = write_dataset(tmp_path / "ds", fps, [(held, TOP)])

    by_score = score(ScoreConfig(npy, tuple(GOAL), tuple(DISTRACTOR), (TOP,)))["viewpoints"]
    by_eval = eval_dataset(root, tmp_path / "eval")["conditions"][0]
    by_info = dataset_summary(root)["per_viewpoint"]["top"]["legibility"]

    one = by_score["top"]
    assert one["arrived"] and one["t_video"] == pytest.approx(one["time_to_goal"] + 0.5)
    assert by_eval["observer_score_arrived"]["mean"] == pytest.approx(one["observer_score"])
    assert by_info["observer_score_arrived"]["mean"] == pytest.approx(
        one["observer_score"], abs=1e-4
    )
    assert by_eval["t_pause_s"]["mean"] == pytest.approx(one["t_pause"])
    assert by_info["t_pause_s"]["mean"] == pytest.approx(one["t_pause"], abs=1e-4)
    # The hold does not count: the same reach ending 0.5 s after arrival scores the same,
    # and scoring the whole file (the old `score`) would have scored higher.
    short = held[: round((one["time_to_goal"] + 0.5) * fps) + 1]
    assert score_episode(short, GOAL, DISTRACTOR, TOP, 1 / fps).observer_score == pytest.approx(
        one["observer_score"], abs=1e-6
    )
    whole = score_trajectories(held, np.stack([GOAL, DISTRACTOR]), TOP, 1 / fps)
    assert float(whole["observer_score"]) > one["observer_score"] + 0.2


def test_a_15_fps_dataset_pauses_when_the_30_fps_one_does(tmp_path) -> None:
    results = {}
    for fps in (15, 30):
        path = motion(np.arange(0, 3.0, 1 / fps))
        root = write_dataset(tmp_path / f"ds{fps}", fps, [(path, TOP)])
        results[fps] = eval_dataset(root, tmp_path / f"eval{fps}")["conditions"][0]
        info = dataset_summary(root)["per_viewpoint"]["top"]["legibility"]
        assert info["t_pause_s"]["mean"] == pytest.approx(
            results[fps]["t_pause_s"]["mean"], abs=1e-4
        )
    t15, t30 = (results[f]["t_pause_s"]["mean"] for f in (15, 30))
    assert t30 > 0.2
    assert t15 == pytest.approx(t30, abs=1 / 15)  # within one frame of the coarser clock
    # Arrival is found to a frame, the 0.5 s hold to half a frame: 1.5 frames at 15 fps.
    for key, tolerance in (("observer_score_arrived", 0.05), ("t_video_s", 0.1)):
        assert results[15][key]["mean"] == pytest.approx(results[30][key]["mean"], abs=tolerance)


def test_a_dataset_recorded_at_an_oblique_view_is_found_by_that_view(tmp_path) -> None:
    oblique = Viewpoint.parse("-45,32.7")
    assert float(np.float32(32.7)) != 32.7  # what the dataset stores is not the float asked for
    path = motion(np.arange(0, 3.0, 1 / 30))
    root = write_dataset(tmp_path / "ds", 30, [(path, oblique), (path, TOP)])
    result = eval_dataset(root, tmp_path / "eval", views=("-45,32.7",))
    (cond,) = result["conditions"]
    assert (cond["query_viewpoint"], cond["n"]) == ("-45,32.7", 1)
    assert cond["observer_score_arrived"]["mean"] == pytest.approx(
        score_episode(path, GOAL, DISTRACTOR, oblique, 1 / 30).observer_score, abs=1e-4
    )
    assert sorted(dataset_summary(root)["per_viewpoint"]) == ["-45,32.7", "top"]


def test_every_result_names_its_observer(tmp_path) -> None:
    path = motion(np.arange(0, 3.0, 1 / 30))
    npy = tmp_path / "p.npy"
    np.save(npy, path)
    custom = tmp_path / "observer.json"
    custom.write_text('{"beta": 25, "threshold": 0.9, "reaction_time": 0.25}')
    expected = ObserverConfig(beta=25, threshold=0.9, reaction_time=0.25).to_dict()
    out = score(ScoreConfig(npy, tuple(GOAL), tuple(DISTRACTOR), (TOP,), observer=custom))
    assert out["observer"] == expected
    root = write_dataset(tmp_path / "ds", 30, [(path, TOP)])
    ev = evaluate(
        EvalConfig(output=tmp_path / "e", dataset=str(root), observer=custom, progress=False)
    )
    assert ev["observer"] == expected
    assert "reaction time 0.25 s" in (tmp_path / "e" / "report.md").read_text()
    # The custom observer changes the verdict: it pauses later than the default one.
    default = score(ScoreConfig(npy, tuple(GOAL), tuple(DISTRACTOR), (TOP,)))
    assert out["viewpoints"]["top"]["t_pause"] > default["viewpoints"]["top"]["t_pause"]
