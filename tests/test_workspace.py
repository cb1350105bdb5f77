"""Where the flange target may go (legible_il.teleop.workspace): the nearest reachable target
to a wish, and why it was moved."""

from __future__ import annotations

import math

import numpy as np
import pytest

from legible_il.teleop.workspace import Workspace, clamp_target

SHOULDER = np.array([0.0, 0.0, 0.267])


def _reachable(p: np.ndarray, ws: Workspace, eps: float = 1e-9) -> bool:
    return bool(
        ws.z[0] - eps <= p[2] <= ws.z[1] + eps
        and math.hypot(p[0], p[1]) >= ws.min_radius - eps
        and np.linalg.norm(p - SHOULDER) <= ws.max_reach + eps
    )


def test_clamp_keeps_reachable_targets_and_reports_the_rest() -> None:
    ws = Workspace()
    inside = np.array([0.4, 0.1, 0.15])
    p, why = clamp_target(inside, ws)
    np.testing.assert_array_equal(p, inside)
    assert why is None

    far, why = clamp_target([2.0, 0.0, 0.1], ws)
    assert why is not None and "beyond" in why
    assert np.linalg.norm(far - SHOULDER) == pytest.approx(ws.max_reach)

    low, why = clamp_target([0.4, 0.0, -0.3], ws)
    assert why is not None and "height" in why and low[2] == ws.z[0]

    near, why = clamp_target([0.0, 0.0, 0.2], ws)
    assert why is not None and np.hypot(near[0], near[1]) == pytest.approx(ws.min_radius)

    nan, why = clamp_target([np.nan, 0.0, 0.1], ws)
    assert why is not None and np.isfinite(nan).all()


def test_the_shoulder_is_the_xarm6s_joint_2() -> None:
    from legible_il.teleop.workspace import SHOULDER as MODULE_SHOULDER

    np.testing.assert_array_equal(MODULE_SHOULDER, SHOULDER)


def test_the_wish_is_not_changed_in_place() -> None:
    wish = np.array([2.0, 0.0, -1.0])
    clamp_target(wish, Workspace())
    np.testing.assert_array_equal(wish, [2.0, 0.0, -1.0])


def test_a_target_too_high_comes_down_to_the_top_of_the_range() -> None:
    p, why = clamp_target([0.3, 0.0, 0.9], Workspace())
    assert p[2] == 0.55 and p[:2].tolist() == [0.3, 0.0]
    assert why == "height 0.90 m outside [0.035, 0.55] m"


def test_a_target_on_the_bases_axis_goes_out_along_x() -> None:
    p, why = clamp_target([0.0, 0.0, 0.3], Workspace())
    np.testing.assert_allclose(p, [0.15, 0.0, 0.3])
    assert why == "0.00 m from the base's axis, nearer than 0.15 m"
    # Off the axis, it is pushed out along its own direction.
    p, _ = clamp_target([-0.03, 0.04, 0.3], Workspace())
    np.testing.assert_allclose(p[:2], [-0.09, 0.12])


def test_every_reason_is_told_when_several_apply() -> None:
    p, why = clamp_target([0.0, 0.0, -0.5], Workspace())
    assert why is not None
    assert why.split("; ") == [
        "height -0.50 m outside [0.035, 0.55] m",
        "0.00 m from the base's axis, nearer than 0.15 m",
    ]
    p, why = clamp_target([1.5, 1.5, 1.0], Workspace())
    assert why is not None and len(why.split("; ")) == 2 and "beyond the arm's 0.62 m" in why
    assert _reachable(p, Workspace())


def test_any_wish_lands_in_the_workspace_and_a_landed_one_stays_put() -> None:
    """Random wishes all over (and beyond) the table: each result is reachable, is left where
    it is when wished again, and a wish already reachable is kept as it is."""
    ws = Workspace()
    rng = np.random.default_rng(7)
    for wish in rng.uniform([-1.5, -1.5, -0.5], [1.5, 1.5, 1.5], size=(2000, 3)):
        p, why = clamp_target(wish, ws)
        assert _reachable(p, ws), (wish, p)
        again, why_again = clamp_target(p, ws)
        np.testing.assert_allclose(again, p, atol=1e-12)
        # (Within float rounding of the reach: a point scaled onto it may land 1e-16 beyond.)
        assert why_again is None or why_again.endswith("beyond the arm's 0.62 m"), why_again
        if why is None:
            np.testing.assert_array_equal(p, wish)


def test_a_target_clamped_onto_the_reach_is_not_moved_again() -> None:
    ws = Workspace()
    p, why = clamp_target([-1.0193638984264664, 0.33761881281909245, -0.41211598407723327], ws)
    assert why is not None and "beyond" in why
    assert clamp_target(p, ws)[1] is None


def test_a_target_that_is_no_finite_point_goes_to_a_reachable_one() -> None:
    for bad in ([np.nan, 0.0, 0.1], [0.3, np.inf, 0.1], [0.3, 0.0, -np.inf]):
        p, why = clamp_target(bad, Workspace())
        assert why == "target was not a finite point"
        assert clamp_target(p, Workspace())[1] is None


def test_a_target_needs_three_coordinates() -> None:
    with pytest.raises(ValueError):
        clamp_target([0.3, 0.0], Workspace())
    p, why = clamp_target([[0.4, 0.1, 0.15]], Workspace())  # a (1, 3) row is a point
    assert p.shape == (3,) and why is None


def test_another_workspace_is_honoured() -> None:
    ws = Workspace(max_reach=0.4, min_radius=0.2, z=(0.1, 0.3))
    p, why = clamp_target([0.6, 0.0, 0.05], ws)
    assert why is not None and "height" in why and "beyond the arm's 0.40 m" in why
    assert _reachable(p, ws)
