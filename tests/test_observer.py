"""Tests of legible_il.legibility.observer: the online observer that pauses and guesses (Eq. 3).

Every trajectory is hand-made with a known answer; the expected pause comes from the
posterior (legibility.goal_posterior), never from the code under test.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from numpy.typing import NDArray

from legible_il.errors import UserError
from legible_il.legibility.metrics import goal_posterior, observer_score
from legible_il.legibility.observer import DEFAULT_OBSERVER, ObserverConfig, load_observer, watch
from legible_il.task.viewpoint import Viewpoint

TOP = Viewpoint.top()
DT = 1.0 / 30.0
# Two objects side by side, neither on the way to the other, the start between them.
START = np.array([0.2, 0.0, 0.15])
GOAL = np.array([0.45, 0.1, 0.05])
DISTRACTOR = np.array([0.45, -0.1, 0.05])
GOALS = np.stack([GOAL, DISTRACTOR])
ASIDE = START + np.array([0.05, 0.1, 0.0])  # a step towards the goal's side
INSTANT = ObserverConfig(reaction_time=0.0)
"""The default observer without its reaction time: the pauses below are computed by hand."""


def line(a: NDArray[np.float64], b: NDArray[np.float64], n: int) -> NDArray[np.float64]:
    return np.linspace(a, b, n, dtype=np.float64)


def first_sure(path: NDArray[np.float64], threshold: float) -> tuple[int, int]:
    """(sample, object) where the posterior first reaches the threshold, from the posterior."""
    post = goal_posterior(path, GOALS, TOP)
    for i, row in enumerate(post):
        if row.max() >= threshold:
            return i, int(row.argmax())
    return -1, -1


def test_a_path_that_misleads_then_corrects_is_guessed_wrong_and_scores_zero() -> None:
    # Heads for the distractor until the observer is sure of it, then turns to the goal.
    out = line(START, START + 0.8 * (DISTRACTOR - START), 40)
    post = goal_posterior(out, GOALS, TOP)
    assert post[-1, 1] > 0.9  # sure of the distractor before the turn
    path = np.concatenate([out, line(out[-1], GOAL, 40)[1:]])
    assert goal_posterior(path, GOALS, TOP)[-1, 0] > 0.95  # it ends sure of the goal
    obs = observer_score(path, GOALS, TOP, DT, observer=INSTANT)
    i, which = first_sure(path, 0.8)
    assert which == 1
    assert int(obs.guess) == 1
    assert float(obs.t_pause) == pytest.approx(i * DT)
    assert float(obs.score) == 0.0


def test_a_path_that_is_never_sure_scores_zero_with_no_guess() -> None:
    # Straight ahead between the two objects: equally far from both all the way.
    path = line(START, np.array([0.45, 0.0, 0.05]), 60)
    obs = observer_score(path, GOALS, TOP, DT, observer=INSTANT)
    assert float(obs.score) == 0.0
    assert int(obs.guess) == -1
    assert math.isnan(float(obs.t_pause))


def test_a_motionless_path_is_never_sure_at_any_valid_threshold() -> None:
    # Ties are no belief: the uniform prior never counts as sure (today's bug scored 1.0).
    still = np.repeat(START[None], 30, axis=0)
    for threshold in (0.51, 0.8, 1.0):
        obs = observer_score(still, GOALS, TOP, DT, observer=ObserverConfig(threshold=threshold))
        assert (float(obs.score), int(obs.guess)) == (0.0, -1)


def test_an_early_committing_path_away_from_the_distractor_scores_high() -> None:
    # Sideways towards the goal's side first, then in: clearly not the distractor, early.
    path = np.concatenate([line(START, ASIDE, 20), line(ASIDE, GOAL, 41)[1:]])
    obs = observer_score(path, GOALS, TOP, DT, observer=INSTANT)
    i, which = first_sure(path, 0.8)
    assert (int(obs.guess), which) == (0, 0)
    assert float(obs.score) == pytest.approx((len(path) - 1 - i) / (len(path) - 1))
    assert float(obs.score) > 0.7


def test_the_pause_is_the_first_sure_sample_not_the_settled_one() -> None:
    # Sure of the goal early, then wavering back under the threshold, then sure again:
    # a person pauses the first time (no hindsight).
    a = line(START, START + np.array([0.05, 0.12, 0.0]), 25)
    b = line(a[-1], np.array([0.3, 0.0, 0.1]), 20)[1:]
    c = line(b[-1], GOAL, 30)[1:]
    path = np.concatenate([a, b, c])
    post = goal_posterior(path, GOALS, TOP)[:, 0]
    first = int(np.argmax(post >= 0.8))
    assert (post[first:] < 0.8).any()  # it dropped again after the first moment
    obs = observer_score(path, GOALS, TOP, DT, observer=INSTANT)
    assert float(obs.t_pause) == pytest.approx(first * DT)
    assert int(obs.guess) == 0


def test_reaction_time_delays_the_pause_and_a_press_after_the_end_is_none() -> None:
    path = np.concatenate([line(START, ASIDE, 20), line(ASIDE, GOAL, 41)[1:]])
    base = observer_score(path, GOALS, TOP, DT, observer=INSTANT)
    slow = observer_score(path, GOALS, TOP, DT, observer=ObserverConfig(reaction_time=0.4))
    assert float(slow.t_pause) == pytest.approx(float(base.t_pause) + 0.4)
    t_video = (len(path) - 1) * DT
    assert float(slow.score) == pytest.approx((t_video - float(slow.t_pause)) / t_video)
    late = observer_score(path, GOALS, TOP, DT, observer=ObserverConfig(reaction_time=t_video))
    assert (float(late.score), int(late.guess)) == (0.0, -1)


@pytest.mark.parametrize(("k", "threshold"), [(2, 0.5), (2, 0.3), (3, 1 / 3)])
def test_a_threshold_at_or_below_chance_is_refused(k: int, threshold: float) -> None:
    with pytest.raises(ValueError, match=rf"with {k} objects it must lie in"):
        ObserverConfig(threshold=threshold).validate(k)
    goals = np.concatenate([GOALS, [[0.5, 0.3, 0.05]]])[:k]
    with pytest.raises(ValueError, match="threshold"):
        observer_score(
            line(START, GOAL, 10), goals, TOP, DT, observer=ObserverConfig(threshold=threshold)
        )


def test_bad_parameters_are_refused_by_name() -> None:
    for field, value, match in [
        ("beta", 0.0, "beta is 0.0; it must be > 0"),
        ("beta", math.inf, "beta is inf; it must be a finite number"),
        ("threshold", 1.2, "threshold is 1.2"),
        ("reaction_time", -0.1, "reaction_time is -0.1; it must be >= 0"),
    ]:
        with pytest.raises(ValueError, match=match):
            ObserverConfig(**{field: value}).validate()


def test_watch_is_vectorised_over_clips() -> None:
    rng = np.random.default_rng(3)
    paths = START + np.cumsum(rng.normal(0, 0.015, (8, 50, 3)), axis=1)
    post = goal_posterior(paths, GOALS, TOP).transpose(0, 2, 1)
    batch = watch(post, DT, DEFAULT_OBSERVER)
    for i in range(8):
        one = watch(post[i : i + 1], DT, DEFAULT_OBSERVER)
        assert float(one.score[0]) == float(batch.score[i])
        assert int(one.guess[0]) == int(batch.guess[i])


def test_load_observer_reads_a_file_and_refuses_bad_ones(tmp_path) -> None:
    assert load_observer(None) == DEFAULT_OBSERVER
    good = tmp_path / "observer.json"
    good.write_text(json.dumps({"beta": 12.5, "threshold": 0.7, "reaction_time": 0.3}))
    assert load_observer(good) == ObserverConfig(beta=12.5, threshold=0.7, reaction_time=0.3)
    # An eval.json (or a study fit output) holding an "observer" object is read as it is.
    nested = tmp_path / "eval.json"
    nested.write_text(json.dumps({"observer": {"threshold": 0.9}, "conditions": []}))
    assert load_observer(nested) == ObserverConfig(threshold=0.9)
    cases = [
        ("missing.json", None, "no such file"),
        ("bad.json", "{", "cannot read it as JSON"),
        ("list.json", "[1, 2]", "holds list, not a JSON object"),
        ("extra.json", '{"beta": 20, "gamma": 1}', "unknown field"),
        ("low.json", '{"threshold": 0.5}', "threshold is 0.5; with 2 objects"),
        ("text.json", '{"beta": "high"}', "beta is 'high', not a number"),
    ]
    for name, text, match in cases:
        path = tmp_path / name
        if text is not None:
            path.write_text(text)
        with pytest.raises(UserError, match=match) as err:
            load_observer(path)
        assert str(path) in str(err.value)
