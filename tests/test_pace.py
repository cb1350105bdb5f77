"""The pace-fair score on hand-made paths whose answers are known."""

from __future__ import annotations

import numpy as np
import pytest

from legible_il.demonstrator.planner import PlannerConfig
from legible_il.legibility.clip import HOLD_AFTER_ARRIVAL
from legible_il.legibility.episode import score_episode
from legible_il.legibility.pace import DEFAULT_PACE, Pace, retime

START = np.array([0.2, 0.0, 0.1])
GOAL = np.array([0.55, 0.1, 0.05])
DISTRACTOR = np.array([0.4, 0.07, 0.05])
DT = 1 / 30


def _timed(waypoints: np.ndarray, seconds: float, hold: float = 0.5) -> np.ndarray:
    """The polyline through ``waypoints`` at constant speed over ``seconds``, held ``hold`` s
    at its end, sampled every DT."""
    seg = np.linalg.norm(np.diff(waypoints, axis=0), axis=1)
    arc = np.concatenate([[0.0], np.cumsum(seg)])
    s = np.linspace(0.0, arc[-1], max(2, round(seconds / DT) + 1))
    path = np.stack([np.interp(s, arc, waypoints[:, d]) for d in range(3)], axis=1)
    return np.concatenate([path, np.repeat(path[-1:], round(hold / DT), axis=0)])


def _arc(bulge: float) -> np.ndarray:
    """A path bowing ``bulge`` m sideways (along -y, away from the distractor) and up."""
    u = np.linspace(0.0, 1.0, 60)[:, None]
    side = np.sin(np.pi * u) * bulge * np.array([0.0, -1.0, 0.6])
    return START + u * (GOAL - START) + side


@pytest.mark.parametrize("view", ["top", "side", "-45,30"])
def test_the_same_path_at_half_one_and_four_times_speed_scores_the_same(view: str) -> None:
    path = _arc(0.1)
    results = [
        score_episode(_timed(path, 2.0 / speed), GOAL, DISTRACTOR, view, DT)
        for speed in (0.5, 1, 4)
    ]
    fair = [r.pace_fair_score for r in results]
    assert max(fair) - min(fair) <= 0.01
    assert len({r.pace_fair_guess for r in results}) == 1
    assert min(fair) > 0.2  # a legible path, guessed right


def test_a_pause_on_the_way_changes_eq3_and_not_the_pace_fair_score() -> None:
    path = _timed(_arc(0.1), 2.0)
    stalled = np.concatenate([path[:20], np.repeat(path[20:21], 45, axis=0), path[20:]])
    a = score_episode(path, GOAL, DISTRACTOR, "side", DT)
    b = score_episode(stalled, GOAL, DISTRACTOR, "side", DT)
    assert abs(a.pace_fair_score - b.pace_fair_score) <= 0.01


def test_a_path_that_misleads_then_corrects_guesses_the_distractor_and_scores_zero() -> None:
    # Straight at a distractor off to one side until 1 cm from it, then on to the goal.
    aside = np.array([0.45, -0.15, 0.05])
    waypoints = np.array([START, aside + np.array([0, 0, 0.01]), GOAL])
    for seconds in (0.5, 2.0, 6.0):
        r = score_episode(_timed(waypoints, seconds), GOAL, aside, "top", DT)
        assert r.pace_fair_guess == 1
        assert r.pace_fair_score == 0.0


def test_a_straight_reach_past_a_distractor_beyond_the_goal_is_never_guessed() -> None:
    # The distractor on the far side of the goal, on the same line: heading for one is
    # heading for the other until the arm stops.
    beyond = GOAL + (GOAL - START) / np.linalg.norm(GOAL - START) * 0.15
    for seconds in (0.3, 2.0):
        r = score_episode(_timed(np.array([START, GOAL]), seconds), GOAL, beyond, "top", DT)
        assert r.pace_fair_guess == -1 and r.pace_fair_score == 0.0


def test_retime_plays_the_path_at_the_reference_pace_and_cuts_it_like_a_clip() -> None:
    fast = _timed(np.array([START, GOAL]), 0.3, hold=0.0)
    out = retime(fast, GOAL, DT)
    assert np.allclose(out[0], START)
    speed = np.linalg.norm(np.diff(out, axis=0), axis=1) / DEFAULT_PACE.dt
    assert speed.max() == pytest.approx(DEFAULT_PACE.peak_speed, rel=0.02)
    # One minimum-jerk movement to the goal, watched until arrival plus the hold.
    length = float(np.linalg.norm(GOAL - START))
    assert DEFAULT_PACE.duration(length) == pytest.approx(1.875 * length / 0.25)
    arrival = int(np.flatnonzero(np.linalg.norm(out - GOAL, axis=1) <= 0.03)[0])
    assert len(out) == arrival + 1 + round(HOLD_AFTER_ARRIVAL / DEFAULT_PACE.dt)
    # A path that never moves is the start, held: nothing to guess.
    still = retime(np.repeat(START[None], 10, axis=0), GOAL, DT)
    assert np.allclose(still, START)


def test_retime_refuses_what_is_no_path() -> None:
    with pytest.raises(ValueError, match="T >= 2"):
        retime(START[None], GOAL, DT)
    with pytest.raises(ValueError, match="dt > 0"):
        retime(np.stack([START, GOAL]), GOAL, 0.0)


def test_the_reference_pace_is_the_scripted_demonstrators() -> None:
    planner = PlannerConfig()
    assert Pace().peak_speed == planner.max_speed
    assert Pace().min_duration == planner.min_duration
