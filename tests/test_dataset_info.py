"""legible-il dataset info on real datasets, local and pulled from FakeHub."""

import pytest
from helpers.fake_hub import FakeHub, point_client_at

from legible_il.errors import UserError
from legible_il.hub.info import InfoConfig, dataset_info

# huggingface_hub's LFS upload hands httpx a file object (its way, not ours to change).
pytestmark = pytest.mark.filterwarnings("ignore:Use 'content=<...>':DeprecationWarning")


def test_counts_and_legibility_match_eval(demos_60, tmp_path):
    from legible_il.eval.evaluate import EvalConfig, evaluate

    info = dataset_info(InfoConfig(dataset=str(demos_60)))
    assert info["episodes"] == 60 and info["fps"] == 30 and not info["video"]
    views = info["per_viewpoint"]
    assert set(views) == {"top", "side"}
    assert views["top"]["episodes"] == views["side"]["episodes"] == 30
    assert views["top"]["frames"] + views["side"]["frames"] == info["frames"]
    assert info["per_source"] == {"scripted": {"episodes": 60, "frames": info["frames"]}}
    assert info["features"]["observation.state"] == {"dtype": "float32", "shape": [12]}
    assert info["size_bytes"] > 100_000 and info["files"] > 100
    # Scored as eval --dataset scores the same episodes.
    ev = evaluate(
        EvalConfig(dataset=str(demos_60), output=tmp_path / "ev", episodes=30, progress=False)
    )
    assert info["observer"] == ev["observer"]
    for cond in ev["conditions"]:
        mine = views[cond["query_viewpoint"]]["legibility"]
        for key in ("observer_score_arrived", "observer_score", "t_pause_s", "t_video_s"):
            assert mine[key]["mean"] == pytest.approx(cond[key]["mean"], abs=1e-4), key
        assert mine["correct_guess_rate"] == pytest.approx(cond["correct_guess_rate"], abs=1e-4)
        assert views[cond["query_viewpoint"]]["success_rate"] == cond["success_rate"]


def test_info_of_a_repo_id_pulls_it(demos_video, tmp_path, monkeypatch):
    from legible_il.hub.dataset import DatasetPushConfig, push_dataset

    hub = FakeHub({"tok": "alice"}).start()
    try:
        point_client_at(hub, monkeypatch, "tok", tmp_path / "home")
        push_dataset(DatasetPushConfig(dataset=demos_video, repo_id="alice/v", progress=False))
        info = dataset_info(InfoConfig(dataset="alice/v", legibility=False, progress=False))
    finally:
        hub.stop()
    assert info["repo_id"] == "alice/v" and info["path"] == str(tmp_path / "home" / "alice" / "v")
    assert info["video"] and info["episodes"] == 2
    assert "legibility" not in info["per_viewpoint"]["top"]


def test_a_folder_that_is_no_dataset(tmp_path):
    with pytest.raises(UserError, match="not a LeRobot dataset"):
        dataset_info(InfoConfig(dataset=str(tmp_path)))
    with pytest.raises(UserError, match="does not exist"):
        dataset_info(InfoConfig(dataset=str(tmp_path / "a" / "b" / "c")))


def test_a_dataset_holding_nan_is_refused_naming_where(demos_with_nan):
    with pytest.raises(
        UserError,
        match=r"is broken: values in .*/data: observation\.state: 1 frame\(s\) hold NaN or "
        r"infinite values, in episode\(s\) 5 \(first: episode 5, frame 3\)",
    ):
        dataset_info(InfoConfig(dataset=str(demos_with_nan)))
