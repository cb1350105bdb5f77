"""Tests of legible_il.legibility.clip: the one clip definition every command watches."""

from __future__ import annotations

import numpy as np
import pytest

from legible_il.legibility.clip import ARRIVAL_RADIUS, HOLD_AFTER_ARRIVAL, clip_of

GOAL = np.array([0.45, 0.1, 0.05])
START = np.array([0.2, 0.0, 0.15])


def approach(n: int) -> np.ndarray:
    """n samples from the start to the goal, the last one on it."""
    return np.linspace(START, GOAL, n)


def test_the_clip_ends_half_a_second_after_arrival_whatever_the_recording_holds() -> None:
    dt = 1 / 30
    reach = approach(61)
    arrival = int(np.argmax(np.linalg.norm(reach - GOAL, axis=1) <= ARRIVAL_RADIUS))
    for hold_s in (0.5, 3.0, 20.0):
        recorded = np.concatenate([reach, np.repeat(GOAL[None], round(hold_s / dt), axis=0)])
        clip = clip_of(recorded, GOAL, dt)
        assert clip.arrival == arrival
        assert clip.n_samples == arrival + 1 + 15
        assert clip.t_video == pytest.approx(arrival * dt + HOLD_AFTER_ARRIVAL)
        assert clip.time_to_goal == pytest.approx(arrival * dt)
        np.testing.assert_array_equal(clip.take(recorded), recorded[: clip.n_samples])


def test_a_recording_that_stops_at_arrival_is_held_at_its_last_sample() -> None:
    reach = approach(40)
    clip = clip_of(reach, GOAL, 1 / 30)
    assert clip.n_recorded == len(reach) < clip.n_samples
    assert clip.arrival is not None
    taken = clip.take(reach)
    assert len(taken) == clip.n_samples
    np.testing.assert_array_equal(
        taken[len(reach) :], np.repeat(reach[-1:], 15 + 1 + clip.arrival - len(reach), axis=0)
    )
    # Per-sample arrays of any width (joints) are cut and held alike.
    joints = np.arange(len(reach) * 6, dtype=float).reshape(-1, 6)
    assert clip.take(joints).shape == (clip.n_samples, 6)


def test_a_reach_that_never_arrives_is_watched_in_full() -> None:
    short = np.linspace(START, START + 0.5 * (GOAL - START), 240)
    clip = clip_of(short, GOAL, 1 / 30)
    assert not clip.arrived
    assert clip.n_samples == clip.n_recorded == 240
    assert clip.time_to_goal is None
    assert clip.t_video == pytest.approx(239 / 30)


def test_the_hold_is_in_seconds_at_any_rate() -> None:
    for fps in (10, 15, 30, 60):
        reach = np.concatenate([approach(3 * fps), np.repeat(GOAL[None], 5 * fps, axis=0)])
        clip = clip_of(reach, GOAL, 1 / fps)
        assert clip.time_to_goal is not None
        assert clip.t_video - clip.time_to_goal == pytest.approx(
            HOLD_AFTER_ARRIVAL, abs=0.5 / fps + 1e-9
        )


def test_bad_input_is_refused() -> None:
    with pytest.raises(ValueError, match=r"T >= 2"):
        clip_of(np.zeros((1, 3)), GOAL, 0.1)
    with pytest.raises(ValueError, match=r"dt > 0"):
        clip_of(approach(5), GOAL, 0.0)
