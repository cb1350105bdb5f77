"""Tests of legible_il.legibility.metrics: posteriors, legibility, the observer and geometry."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest
from numpy.typing import NDArray

from legible_il.legibility import metrics as leg
from legible_il.legibility.metrics import (
    DEFAULT_BETA,
    ObserverConfig,
    dragan_legibility,
    goal_posterior,
    height_profile,
    height_range,
    min_clearance,
    observer_score,
    path_length,
    score_trajectories,
    time_to_goal,
)
from legible_il.task.viewpoint import Viewpoint

TOP = Viewpoint.top()
SIDE = Viewpoint.side()
DT = 1.0 / 30.0

# The scene: both objects on the table at the same height, the distractor half way between
# the start and the goal, and the start at that height too. Start, distractor and goal are
# collinear in every view, so a straight reach is exactly as ambiguous from the top as from
# the side, and only a detour that the observer can see disambiguates it.
START = np.array([0.2, 0.0, 0.05])
GOAL = np.array([0.5, 0.0, 0.05])
DISTRACTOR = np.array([0.35, 0.0, 0.05])
GOALS = np.stack([GOAL, DISTRACTOR])


def reach(
    end: NDArray[np.float64] = GOAL,
    detour: tuple[float, float, float] = (0.0, 0.0, 0.0),
    start: NDArray[np.float64] = START,
    n: int = 91,
) -> NDArray[np.float64]:
    """A minimum-jerk reach from ``start`` to ``end`` bulging by ``detour`` half way, (n, 3)."""
    tau = np.linspace(0.0, 1.0, n)
    s = (10 * tau**3 - 15 * tau**4 + 6 * tau**5)[:, None]
    return start + s * (end - start) + np.sin(np.pi * s) * np.asarray(detour)


# A second scene: the objects side by side, neither on the way to the other. (In the one above
# the observer cannot tell a stop at the distractor from a pass on the way to the goal: the
# posterior at a point depends only on that point, and the distractor lies on the way.)
LEFT = np.array([0.45, 0.1, 0.05])
RIGHT = np.array([0.45, -0.1, 0.05])
LR_START = np.array([0.2, 0.0, 0.15])
LR_GOALS = np.stack([LEFT, RIGHT])

STRAIGHT = reach()
ARC_UP = reach(detour=(0.0, 0.0, 0.1))  # over the distractor: seen from the side only
CURVE_Y = reach(detour=(0.0, 0.1, 0.0))  # around it on the table: seen from the top only


# -- reference implementation, one trajectory, plain Python -----------------------------------


def reference_posterior(
    path: NDArray[np.float64], goals: NDArray[np.float64], vp: Viewpoint, beta: float, prior
) -> list[list[float]]:
    """Dragan's formula term by term, including the path cost that the module cancels."""
    p2 = vp.project(path).tolist()
    g2 = vp.project(goals).tolist()
    out = []
    length = 0.0
    for t, q in enumerate(p2):
        if t:
            length += math.dist(p2[t - 1], q)
        w = [
            math.exp(-beta * length - beta * math.dist(q, g))
            / math.exp(-beta * math.dist(p2[0], g))
            * pr
            for g, pr in zip(g2, prior, strict=True)
        ]
        out.append([x / sum(w) for x in w])
    return out


# -- the posterior -----------------------------------------------------------------------------


def test_posterior_matches_dragan_formula_term_by_term() -> None:
    rng = np.random.default_rng(1)
    path = START + np.cumsum(rng.normal(0, 0.01, (12, 3)), axis=0)
    goals = rng.uniform(0.0, 0.5, (3, 3))
    prior = [0.2, 0.5, 0.3]
    vp = Viewpoint.parse("-30,40")
    got = goal_posterior(path, goals, vp, beta=15.0, prior=prior)
    np.testing.assert_allclose(got, reference_posterior(path, goals, vp, 15.0, prior), rtol=1e-12)


@pytest.mark.parametrize("prior", [None, [0.3, 0.7], [1.0, 3.0]])
def test_posterior_sums_to_one_and_starts_at_prior(prior: list[float] | None) -> None:
    post = goal_posterior(np.stack([STRAIGHT, ARC_UP, CURVE_Y]), GOALS, TOP, prior=prior)
    assert post.shape == (3, 91, 2)
    np.testing.assert_allclose(post.sum(axis=-1), 1.0, rtol=0, atol=1e-12)
    expected = np.array([0.5, 0.5]) if prior is None else np.array(prior) / np.sum(prior)
    # Exactly the prior: the observer has seen nothing yet.
    assert (post[:, 0, :] == expected).all()


def test_posterior_moves_towards_the_goal_reached() -> None:
    post = goal_posterior(reach(GOAL), GOALS, SIDE)
    # Straight along the line through both, the observer cannot tell them apart at first;
    # beyond the distractor only the goal explains the motion.
    np.testing.assert_allclose(post[:20, :], 0.5, atol=1e-12)
    assert post[-1, 0] > 0.95
    # Stopping at a distractor that lies on the way to the goal stays ambiguous.
    assert goal_posterior(reach(DISTRACTOR), GOALS, TOP)[-1, 1] == pytest.approx(0.5)
    lr = goal_posterior(
        np.stack([reach(LEFT, start=LR_START), reach(RIGHT, start=LR_START)]), LR_GOALS, TOP
    )
    assert lr[0, -1, 0] > 0.95
    assert lr[1, -1, 1] > 0.95
    assert (np.diff(lr[0, :, 0]) >= -1e-12).all()  # heading straight there: never less sure


def test_posterior_does_not_overflow_for_huge_beta_or_scale() -> None:
    post = goal_posterior(np.stack([STRAIGHT, CURVE_Y]) * 1e4, GOALS * 1e4, TOP, beta=1e6)
    assert np.isfinite(post).all()
    np.testing.assert_allclose(post.sum(axis=-1), 1.0, atol=1e-12)
    assert post[1, -1, 0] == pytest.approx(1.0)


def test_zero_prior_goal_is_never_believed() -> None:
    post = goal_posterior(reach(DISTRACTOR), GOALS, TOP, prior=[1.0, 0.0])
    np.testing.assert_array_equal(post[:, 1], 0.0)
    np.testing.assert_array_equal(post[:, 0], 1.0)


# -- legibility and the observer, from a viewpoint ----------------------------------------------


def test_swerving_away_beats_passing_over_the_distractor() -> None:
    for detour in [(0.0, 0.1, 0.0), (0.0, -0.1, 0.0)]:  # either side of the line
        swerve = reach(detour=detour)
        straight_leg, swerve_leg = dragan_legibility(np.stack([STRAIGHT, swerve]), GOALS, TOP)
        assert swerve_leg > straight_leg + 0.03
        obs = observer_score(np.stack([STRAIGHT, swerve]), GOALS, TOP, DT)
        assert obs.score[1] > obs.score[0] > 0.0
        assert obs.t_pause[1] < obs.t_pause[0]
        np.testing.assert_array_equal(obs.guess, [0, 0])


def test_straight_reach_is_equally_ambiguous_from_top_and_side() -> None:
    np.testing.assert_allclose(
        goal_posterior(STRAIGHT, GOALS, TOP), goal_posterior(STRAIGHT, GOALS, SIDE), atol=1e-12
    )


def test_arc_over_distractor_is_legible_from_the_side_not_the_top() -> None:
    side = score_trajectories(ARC_UP, GOALS, SIDE, DT)
    top = score_trajectories(ARC_UP, GOALS, TOP, DT)
    assert side["dragan_legibility"] > top["dragan_legibility"] + 0.03
    assert side["observer_score"] > top["observer_score"]
    # From the top the arc is invisible: it looks exactly like the straight reach.
    assert top["dragan_legibility"] == pytest.approx(float(dragan_legibility(STRAIGHT, GOALS, TOP)))
    assert side["min_clearance"] == pytest.approx(0.1, abs=1e-3)
    assert top["min_clearance"] == pytest.approx(0.0, abs=1e-12)


def test_curve_on_the_table_is_legible_from_the_top_not_the_side() -> None:
    top = score_trajectories(CURVE_Y, GOALS, TOP, DT)
    side = score_trajectories(CURVE_Y, GOALS, SIDE, DT)
    assert top["dragan_legibility"] > side["dragan_legibility"] + 0.03
    assert top["observer_score"] > side["observer_score"]
    assert side["dragan_legibility"] == pytest.approx(
        float(dragan_legibility(STRAIGHT, GOALS, SIDE))
    )


@pytest.mark.parametrize("start_z", [0.05, 0.15])
def test_view_dependence_holds_for_a_raised_start(start_z: float) -> None:
    start = np.array([0.2, 0.0, start_z])
    arc = reach(detour=(0.0, 0.0, 0.1), start=start)
    curve = reach(detour=(0.0, 0.1, 0.0), start=start)
    top = dragan_legibility(np.stack([arc, curve]), GOALS, TOP)
    side = dragan_legibility(np.stack([arc, curve]), GOALS, SIDE)
    assert side[0] > top[0]
    assert top[1] > side[1]


def test_legibility_is_the_time_weighted_integral() -> None:
    post = goal_posterior(CURVE_Y, GOALS, TOP)[:, 0]
    t = np.arange(len(post)) * DT
    f = t[-1] - t
    expected = np.trapezoid(post * f, t) / np.trapezoid(f, t)
    assert float(dragan_legibility(CURVE_Y, GOALS, TOP)) == pytest.approx(expected, rel=1e-12)
    # Two samples: only the first (the prior) carries weight.
    assert float(dragan_legibility(STRAIGHT[[0, -1]], GOALS, TOP, prior=[0.7, 0.3])) == (
        pytest.approx(0.7)
    )


# -- geometry ----------------------------------------------------------------------------------


def test_geometric_measures() -> None:
    tri = np.array([[0.0, 0.0, 0.0], [0.3, 0.0, 0.0], [0.3, 0.4, 0.0], [0.3, 0.4, 0.12]])
    assert float(path_length(tri)) == pytest.approx(0.3 + 0.4 + 0.12)
    # Two samples only: the segment between them still passes 5 cm from the distractor.
    seg = np.array([[0.0, -1.0, 0.3], [0.0, 1.0, 0.3]])
    goals = np.array([[1.0, 1.0, 0.0], [0.05, 0.0, 0.0]])
    assert float(min_clearance(seg, goals, TOP)) == pytest.approx(0.05)
    assert float(min_clearance(seg, goals, SIDE)) == pytest.approx(math.hypot(0.05, 0.3))
    # Nearest of several distractors; a path sitting still (zero-length segments) is fine.
    still = np.repeat(np.array([[0.0, 0.0, 0.0]]), 5, axis=0)
    three = np.array([[1.0, 0.0, 0.0], [0.0, 0.4, 0.0], [0.0, -0.2, 0.0]])
    assert float(min_clearance(still, three, TOP)) == pytest.approx(0.2)


def test_time_to_goal() -> None:
    line = np.linspace([0.0, 0.0, 0.1], [0.3, 0.0, 0.1], 31)  # 1 cm per 0.1 s sample
    goals = np.array([[0.3, 0.0, 0.1], [0.0, 0.3, 0.1]])
    assert float(time_to_goal(line, goals, 0.1, radius=0.035)) == pytest.approx(2.7)
    assert float(time_to_goal(line, goals, 0.1, radius=0.5)) == 0.0
    assert math.isnan(float(time_to_goal(line[:20], goals, 0.1)))


def test_height_profile_and_range() -> None:
    np.testing.assert_array_equal(height_profile(ARC_UP), ARC_UP[:, 2])
    lo, hi = height_range(np.stack([STRAIGHT, ARC_UP]))
    np.testing.assert_allclose(lo, [0.05, 0.05])
    np.testing.assert_allclose(hi, [0.05, 0.15], atol=1e-4)


# -- batches -----------------------------------------------------------------------------------


def test_vectorised_equals_per_trajectory() -> None:
    rng = np.random.default_rng(7)
    b, n, k = 6, 40, 3
    paths = START + np.cumsum(rng.normal(0, 0.02, (b, n, 3)), axis=1)
    goals = rng.uniform(0.0, 0.5, (b, k, 3))
    goals[:, 0] = paths[:, -1] + 0.01  # some reach their goal, so time_to_goal is defined
    prior = rng.uniform(0.1, 1.0, (b, k))
    vp = Viewpoint.parse("-60,35")
    observer = ObserverConfig(beta=30.0, threshold=0.6)
    batch = score_trajectories(paths, goals, vp, DT, prior=prior, observer=observer)
    for i in range(b):
        one = score_trajectories(paths[i], goals[i], vp, DT, prior=prior[i], observer=observer)
        assert one.keys() == batch.keys()
        for key, value in one.items():
            assert value.shape == batch[key].shape[1:], key
            np.testing.assert_allclose(value, batch[key][i], rtol=1e-12, err_msg=key)
    # The single functions agree with the one-pass function.
    np.testing.assert_allclose(
        goal_posterior(paths, goals, vp, beta=30.0, prior=prior), batch["posterior"]
    )
    np.testing.assert_allclose(
        dragan_legibility(paths, goals, vp, beta=30.0, prior=prior), batch["dragan_legibility"]
    )
    obs = observer_score(paths, goals, vp, DT, observer=observer, prior=prior)
    np.testing.assert_allclose(obs.score, batch["observer_score"])
    np.testing.assert_array_equal(obs.guess, batch["guess"])
    np.testing.assert_allclose(min_clearance(paths, goals, vp), batch["min_clearance"])
    np.testing.assert_allclose(path_length(paths), batch["path_length"])
    np.testing.assert_allclose(time_to_goal(paths, goals, DT), batch["time_to_goal"])


def test_shared_goals_and_shared_path_broadcast() -> None:
    paths = np.stack([STRAIGHT, ARC_UP, CURVE_Y])
    shared = dragan_legibility(paths, GOALS, TOP)
    per = dragan_legibility(paths, np.broadcast_to(GOALS, (3, 2, 3)), TOP)
    np.testing.assert_array_equal(shared, per)
    # One path against several goal sets: the goal and distractor swapped.
    swapped = dragan_legibility(CURVE_Y, np.stack([GOALS, GOALS[::-1]]), TOP)
    assert swapped.shape == (2,)
    assert swapped[0] + swapped[1] == pytest.approx(1.0)


def test_scoring_a_large_batch_is_vectorised() -> None:
    """The batch shapes come out right (speed itself is benchmarks/bench_legibility.py's)."""
    rng = np.random.default_rng(0)
    tau = np.linspace(0.0, 1.0, 300)[None, :, None]
    paths = START + tau * (GOAL - START) + np.sin(np.pi * tau) * rng.normal(0, 0.1, (1000, 1, 3))
    out = score_trajectories(paths, GOALS, TOP, DT)
    assert out["posterior"].shape == (1000, 300, 2)
    assert out["observer_score"].shape == (1000,)
    one = score_trajectories(paths[17], GOALS, TOP, DT)
    assert float(one["dragan_legibility"]) == pytest.approx(float(out["dragan_legibility"][17]))


def test_module_is_pure_numpy() -> None:
    code = (
        "import sys, legible_il.legibility, legible_il.legibility.metrics, legible_il.eval.score\n"
        "import legible_il.legibility.observer, legible_il.legibility.clip\n"
        "import legible_il.legibility.episode\n"
        "heavy = {'torch', 'mujoco', 'lerobot', 'matplotlib'} & set(sys.modules)\n"
        "assert not heavy, heavy"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


# -- validation --------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("paths", "goals", "match"),
    [
        (np.zeros((10, 2)), GOALS, r"paths has shape \(10, 2\); expected shape \(T, 3\)"),
        (np.zeros(3), GOALS, r"paths has shape \(3,\)"),
        (np.zeros((2, 2, 10, 3)), GOALS, r"paths has shape \(2, 2, 10, 3\)"),
        (np.zeros((1, 3)), GOALS, r"only 1 sample.*at least 2"),
        (np.zeros((4, 0, 3)), GOALS, r"only 0 sample"),
        (np.full((5, 3), np.nan), GOALS, r"paths has 15 NaN or infinite value\(s\)"),
        (np.array([[0, 0, 0], [0, np.inf, 0]]), GOALS, r"paths .* index \(1, 1\)"),
        ([["a", "b", "c"], ["d", "e", "f"]], GOALS, r"paths could not be read as numbers"),
        (STRAIGHT, GOALS[:1], r"goals has shape \(1, 3\): only 1 goal"),
        (STRAIGHT, np.zeros((2, 2)), r"goals has shape \(2, 2\); expected shape \(K, 3\)"),
        (STRAIGHT, np.array([[0, 0, 0], [np.nan, 0, 0]]), r"goals has 1 NaN"),
        (np.zeros((3, 5, 3)), np.zeros((4, 2, 3)), r"paths has 3 trajectories .* goals has 4"),
    ],
)
def test_bad_inputs_raise_value_error_naming_them(paths, goals, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        score_trajectories(paths, goals, TOP, DT)
    with pytest.raises(ValueError, match=match):
        goal_posterior(paths, goals, TOP)


def test_bad_parameters_raise_value_error() -> None:
    with pytest.raises(ValueError, match="dt must be a finite number > 0, got 0"):
        observer_score(STRAIGHT, GOALS, TOP, 0)
    with pytest.raises(ValueError, match="dt must be a finite number > 0, got nan"):
        time_to_goal(STRAIGHT, GOALS, math.nan)
    with pytest.raises(ValueError, match="beta must be a finite number > 0"):
        goal_posterior(STRAIGHT, GOALS, TOP, beta=-1.0)
    with pytest.raises(ValueError, match=r"threshold is 1.5; with 2 objects it must lie in"):
        observer_score(STRAIGHT, GOALS, TOP, DT, observer=ObserverConfig(threshold=1.5))
    with pytest.raises(ValueError, match="radius must be a finite number > 0"):
        time_to_goal(STRAIGHT, GOALS, DT, radius=0.0)
    with pytest.raises(ValueError, match=r"prior has shape \(3,\); expected shape \(2,\)"):
        goal_posterior(STRAIGHT, GOALS, TOP, prior=[1, 1, 1])
    with pytest.raises(ValueError, match=r"prior .* is invalid"):
        goal_posterior(STRAIGHT, GOALS, TOP, prior=[0.5, -0.1])
    with pytest.raises(ValueError, match=r"prior .* is invalid"):
        goal_posterior(STRAIGHT, GOALS, TOP, prior=[0.0, 0.0])


def test_defaults_are_documented_values() -> None:
    assert DEFAULT_BETA == 20.0
    assert ObserverConfig(beta=20.0, threshold=0.8, reaction_time=0.25) == leg.DEFAULT_OBSERVER
    assert leg.DEFAULT_GOAL_RADIUS == 0.03
    # The default beta moves the posterior clearly over a 40 cm reach to one of two goals
    # 20 cm apart: about 0.7 half way, near certainty at the end.
    goals = np.array([[0.4, 0.1, 0.0], [0.4, -0.1, 0.0]])
    post = goal_posterior(np.linspace([0.0, 0.0, 0.0], goals[0], 21), goals, TOP)[:, 0]
    assert 0.65 < post[10] < 0.8
    assert post[-1] > 0.97


def test_viewpoint_may_be_given_as_text() -> None:
    np.testing.assert_array_equal(
        dragan_legibility(CURVE_Y, GOALS, "top"), dragan_legibility(CURVE_Y, GOALS, TOP)
    )
    assert float(min_clearance(ARC_UP, GOALS, "-90,0")) == float(min_clearance(ARC_UP, GOALS, SIDE))
    with pytest.raises(ValueError, match="unknown viewpoint 'front'"):
        goal_posterior(CURVE_Y, GOALS, "front")
