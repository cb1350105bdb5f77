"""Cues that would give the goal away, on hand-made scenes and on the default sampler's."""

from __future__ import annotations

import numpy as np
import pytest

from legible_il.eval.cues import farther_guess_score, render_brightness_cue, scene_cues
from legible_il.task.sampling import TaskConfig, sample_scene
from legible_il.task.simulation import Simulation
from legible_il.task.viewpoint import Viewpoint

TOP, SIDE = Viewpoint.top(), Viewpoint.side()


def test_cues_of_hand_made_scenes() -> None:
    near, far = np.array([0.4, 0.1, 0.05]), np.array([0.55, -0.1, 0.05])
    cues = scene_cues([(far, near, TOP), (far, near, SIDE), (near, far, SIDE)])
    assert cues["goal_farther"] == pytest.approx(2 / 3)
    # From the side the image's right is +x (farther): the far goal is right, not left.
    assert cues["goal_left_in_image"] == pytest.approx(1 / 3)
    # Objects on the table are level in the side view: left out of "higher".
    assert cues["goal_higher_in_image"] in (0.0, 1.0)


def test_the_farther_object_guesser_scores_eq3_where_it_is_right() -> None:
    near, far = np.array([0.4, 0.1, 0.05]), np.array([0.55, -0.1, 0.05])
    score = farther_guess_score([far, near], [near, far], [2.0, 2.0], 0.25)
    assert score == pytest.approx((2.0 - 0.25) / 2.0 / 2)


def test_the_default_scenes_are_not_brighter_on_the_goal_side() -> None:
    sim = Simulation.build()
    scenes = [sample_scene(TaskConfig(), TOP, 500 + k) for k in range(300)]
    share = render_brightness_cue(sim, [(s.goal, s.distractor, TOP) for s in scenes])
    sim.close()
    assert share is not None and abs(share - 0.5) <= 0.1
