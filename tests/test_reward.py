import math

import numpy as np
import pytest

from legible_il.task.reward import (
    DOWN_ORIENTATION,
    RewardConfig,
    g,
    legibility_reward,
    rotation_error,
    success,
)
from legible_il.task.viewpoint import Viewpoint

GOAL = np.array([0.55, 0.10, 0.05])
DISTRACTOR = np.array([0.40, 0.0, 0.05])


def rot_x(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]]) @ DOWN_ORIENTATION


def test_g_is_eq_2():
    assert g(0.05, 0.08) == -1.0 and g(0.08, 0.08) == -1.0 and g(0.09, 0.08) == 0.0


def test_goal_term_is_projected_distance():
    cfg = RewardConfig(alpha1=2.0)
    ee = GOAL + np.array([0.0, 0.0, 0.3])  # straight above the goal
    top = legibility_reward(ee, DOWN_ORIENTATION, GOAL, DISTRACTOR, Viewpoint.top(), cfg)
    side = legibility_reward(ee, DOWN_ORIENTATION, GOAL, DISTRACTOR, Viewpoint.side(), cfg)
    assert top.d_goal == pytest.approx(0.0) and top.goal == pytest.approx(0.0)
    assert side.d_goal == pytest.approx(0.3) and side.goal == pytest.approx(-0.6)
    ee = GOAL + np.array([0.0, 0.2, 0.0])  # beside the goal, in depth for the side observer
    side = legibility_reward(ee, DOWN_ORIENTATION, GOAL, DISTRACTOR, Viewpoint.side(), cfg)
    assert side.d_goal == pytest.approx(0.0)


def test_distractor_term_fires_inside_the_projected_region_only():
    cfg = RewardConfig(alpha2=3.0, beta1=0.08)
    over = DISTRACTOR + np.array([0.0, 0.0, 0.2])  # 20 cm above it
    top = legibility_reward(over, DOWN_ORIENTATION, GOAL, DISTRACTOR, Viewpoint.top(), cfg)
    side = legibility_reward(over, DOWN_ORIENTATION, GOAL, DISTRACTOR, Viewpoint.side(), cfg)
    assert top.distractor == -3.0  # from the top it is right over the distractor
    assert side.distractor == 0.0  # from the side it is clearly above it


def test_rotation_term():
    cfg = RewardConfig(alpha3=0.5)
    ee = np.array([0.3, 0.0, 0.2])
    r0 = legibility_reward(ee, DOWN_ORIENTATION, GOAL, DISTRACTOR, Viewpoint.top(), cfg)
    r1 = legibility_reward(ee, rot_x(0.4), GOAL, DISTRACTOR, Viewpoint.top(), cfg)
    assert r0.rotation == pytest.approx(0.0, abs=1e-9)
    assert r1.e_rot == pytest.approx(0.4) and r1.rotation == pytest.approx(-0.2)
    assert rotation_error(rot_x(math.pi)) == pytest.approx(math.pi)


def test_height_term():
    cfg = RewardConfig(alpha4=2.0, beta2=0.03)
    low = legibility_reward(
        [0.3, 0.2, 0.02], DOWN_ORIENTATION, GOAL, DISTRACTOR, Viewpoint.top(), cfg
    )
    high = legibility_reward(
        [0.3, 0.2, 0.04], DOWN_ORIENTATION, GOAL, DISTRACTOR, Viewpoint.top(), cfg
    )
    assert low.height == -2.0 and high.height == 0.0


def test_reward_is_the_sum_of_eq_1():
    cfg = RewardConfig(alpha1=1.5, alpha2=0.7, alpha3=0.3, alpha4=0.9)
    ee = DISTRACTOR + np.array([0.01, 0.0, -0.03])
    t = legibility_reward(ee, rot_x(0.2), GOAL, DISTRACTOR, Viewpoint(-60, 30), cfg)
    expected = (
        -1.5 * t.d_goal
        + 0.7 * g(t.d_distract, cfg.beta1)
        - 0.3 * t.e_rot
        + 0.9 * g(ee[2], cfg.beta2)
    )
    assert t.reward == pytest.approx(expected)
    assert t.distractor == -0.7 and t.height == -0.9


def test_success_is_3d():
    assert success(GOAL + np.array([0.0, 0.0, 0.029]), GOAL)
    assert not success(GOAL + np.array([0.0, 0.0, 0.031]), GOAL)
    assert not success(
        GOAL + np.array([0.0, 0.0, 0.2]), GOAL
    )  # above it: fine from the top, not a reach
