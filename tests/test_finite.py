"""Finding NaN and infinity in a dataset's numeric columns (legible_il.datasets.finite): which
feature, which episodes, and the first frame, counted from its episode's start."""

from __future__ import annotations

import numpy as np

from legible_il.datasets.finite import non_finite

# Three episodes of 4, 3 and 5 frames.
EPISODES = np.repeat([0, 1, 2], [4, 3, 5])


def test_finite_columns_report_nothing() -> None:
    columns = {"observation.state": np.zeros((12, 6)), "action": np.ones((12, 6), np.float32)}
    assert non_finite(columns, EPISODES) == {}


def test_a_nan_names_its_episode_and_its_frame_within_the_episode() -> None:
    state = np.zeros((12, 6))
    state[4 + 2, 5] = np.nan  # episode 1, frame 2
    assert non_finite({"observation.state": state}, EPISODES) == {
        "observation.state": (
            "1 frame(s) hold NaN or infinite values, in episode(s) 1 (first: episode 1, frame 2)"
        )
    }


def test_infinities_count_per_frame_and_the_first_is_the_earliest() -> None:
    action = np.zeros((12, 2), np.float32)
    action[10] = [np.inf, -np.inf]  # two values, one frame: episode 2, frame 3
    action[1, 0] = -np.inf  # episode 0, frame 1
    action[8, 1] = np.nan  # episode 2, frame 1
    assert non_finite({"action": action}, EPISODES)["action"] == (
        "3 frame(s) hold NaN or infinite values, in episode(s) 0, 2 (first: episode 0, frame 1)"
    )


def test_each_column_is_reported_on_its_own_and_only_float_columns_are_looked_at() -> None:
    clean = np.zeros(12)
    scalar = np.zeros(12, np.float16)
    scalar[0] = np.nan
    images = np.zeros((12, 2, 3, 3))
    images[11, 1, 2, 2] = np.inf  # any element of a frame counts: episode 2, frame 4
    found = non_finite(
        {"clean": clean, "reward": scalar, "image": images, "index": np.arange(12)}, EPISODES
    )
    assert set(found) == {"reward", "image"}
    assert found["reward"].endswith("(first: episode 0, frame 0)")
    assert found["image"].endswith("in episode(s) 2 (first: episode 2, frame 4)")


def test_episode_indices_need_not_start_at_zero_or_be_consecutive() -> None:
    episodes = np.repeat([7, 3, 12], [2, 2, 2])
    values = np.zeros(6)
    values[3] = values[4] = np.nan  # episode 3 frame 1, episode 12 frame 0
    assert non_finite({"v": values}, episodes)["v"] == (
        "2 frame(s) hold NaN or infinite values, in episode(s) 3, 12 (first: episode 3, frame 1)"
    )


def test_more_than_ten_episodes_are_cut_short() -> None:
    episodes = np.arange(15)
    values = np.full(15, np.nan)
    message = non_finite({"v": values}, episodes)["v"]
    assert "in episode(s) 0, 1, 2, 3, 4, 5, 6, 7, 8, 9 ... (first" in message
    assert message.startswith("15 frame(s)")


def test_plain_lists_are_taken_as_arrays() -> None:
    found = non_finite({"v": [0.0, float("nan")]}, [0, 0])  # type: ignore[dict-item]
    assert found["v"].endswith("(first: episode 0, frame 1)")


def test_empty_columns_report_nothing() -> None:
    empty = np.zeros(0, dtype=np.int64)
    assert non_finite({"action": np.zeros((0, 6)), "reward": np.zeros(0)}, empty) == {}
