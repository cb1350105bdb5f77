import numpy as np

from legible_il.datasets.schema import (
    ENVIRONMENT_STATE,
    ENVIRONMENT_STATE_NAMES,
    OBSERVER_IMAGE,
    EpisodeInfo,
    Source,
    dataset_features,
    episode_columns,
    features_mismatch,
    frame_values,
    task_string,
)
from legible_il.task.viewpoint import Viewpoint


def test_features_cover_state_scene_viewpoint_action_and_optional_video():
    feats = dataset_features()
    for key in (
        "observation.state",
        "observation.goal",
        "observation.distractor",
        "observation.viewpoint",
        "observation.environment_state",
        "action",
        "episode.success",
        "episode.source",
    ):
        assert key in feats
    assert OBSERVER_IMAGE not in feats
    video = dataset_features((48, 64))
    assert (
        video[OBSERVER_IMAGE]["shape"] == (48, 64, 3) and video[OBSERVER_IMAGE]["dtype"] == "video"
    )


def test_mismatch_names_each_difference():
    expected = dataset_features()
    other = {k: dict(v) for k, v in expected.items()}
    other["action"] = {**other["action"], "shape": [7]}
    del other["observation.goal"]
    other["observation.wrist"] = {"dtype": "float32", "shape": [1]}
    other["timestamp"] = {"dtype": "float32", "shape": [1]}
    problems = features_mismatch(other, expected)
    assert any("'action' has shape (7,)" in p for p in problems)
    assert any("lacks feature 'observation.goal'" in p for p in problems)
    assert any("observation.wrist" in p for p in problems)
    assert not any("timestamp" in p for p in problems)
    assert (
        features_mismatch(
            {k: {**v, "shape": list(v["shape"])} for k, v in expected.items()}, expected
        )
        == []
    )
    older = {k: v for k, v in expected.items() if k != ENVIRONMENT_STATE}
    [problem] = features_mismatch(older, expected)
    assert "lacks feature 'observation.environment_state'" in problem and "migrate" in problem


def test_task_names_the_viewpoint_and_frames_carry_the_scene():
    assert "top view" in task_string(Viewpoint.top())
    assert "azimuth -45" in task_string(Viewpoint(-45, 30))
    info = EpisodeInfo(Viewpoint.side(), (0.5, 0.1, 0.05), (0.4, 0.0, 0.05), Source.HUMAN, 7)
    obs = {f"joint{i}.pos": 0.1 * i for i in range(1, 7)} | {"ee.x": 0.2, "ee.y": 0.0, "ee.z": 0.1}
    action = {f"joint{i}.pos": 0.0 for i in range(1, 7)}
    frame = frame_values(obs, action, info)
    assert frame["observation.state"].shape == (12,)
    # The task as LeRobot's stock policies read it: goal, distractor, viewpoint encoding.
    assert ENVIRONMENT_STATE_NAMES[:4] == ["goal.x", "goal.y", "goal.z", "distractor.x"]
    assert ENVIRONMENT_STATE_NAMES[-1] == "to_observer.z"
    np.testing.assert_array_equal(
        frame[ENVIRONMENT_STATE],
        np.concatenate(
            [frame["observation.goal"], frame["observation.distractor"], info.viewpoint.encoding()]
        ),
    )
    np.testing.assert_allclose(frame[ENVIRONMENT_STATE][6:], [0.0, -1.0, 0.0], atol=1e-6)
    assert frame["observation.goal"].tolist() == [0.5, 0.10000000149011612, 0.05000000074505806]
    cols = episode_columns(info, success=True)
    assert cols["episode.source"][0] == 1 and cols["episode.success"][0]
    assert cols["episode.viewpoint"].tolist() == [-90.0, 0.0]
