from dataclasses import replace

import numpy as np
import pytest

from legible_il.errors import UserError
from legible_il.eval.cues import scene_cues
from legible_il.task.sampling import (
    Region,
    TaskConfig,
    ambiguous_for,
    goal_is_farther,
    is_ambiguous,
    sample_scene,
    straight_belief,
)
from legible_il.task.viewpoint import Viewpoint

VIEWS = [Viewpoint.top(), Viewpoint.side(), Viewpoint(-45, 45)]
BETWEEN = TaskConfig(sampler="between")


@pytest.mark.parametrize("vp", VIEWS, ids=str)
def test_default_scenes_fool_a_straight_reach_whichever_object_is_the_goal(vp):
    cfg = TaskConfig()
    for seed in range(40):
        s = sample_scene(cfg, vp, seed)
        for p, region in ((s.goal, cfg.goal_region), (s.distractor, cfg.distractor_region)):
            assert region.x[0] <= p[0] <= region.x[1] and region.y[0] <= p[1] <= region.y[1]
        for g, d in ((s.goal, s.distractor), (s.distractor, s.goal)):
            assert straight_belief(cfg.start, g, d, vp, 0.6, 20.0)[0] < 0.6
        assert ambiguous_for(cfg, s.goal, s.distractor, vp)
        assert np.linalg.norm(vp.project(s.goal - s.distractor)) >= cfg.min_separation


@pytest.mark.parametrize("vp", VIEWS, ids=str)
def test_no_simple_cue_predicts_the_goal_of_the_default_scenes(vp):
    """Over 1,000 scenes: the goal is the farther object, the left one, the higher one in
    the observer's image, each in 50% +- 5% of them (the earlier sampler: 100% farther)."""
    scenes = [sample_scene(TaskConfig(), vp, 10_000 + k) for k in range(1000)]
    cues = scene_cues([(s.goal, s.distractor, vp) for s in scenes])
    for name, share in cues.items():
        assert share is None or abs(share - 0.5) <= 0.05, name


def test_the_earlier_sampler_is_kept_by_name_and_always_puts_the_goal_farther():
    for vp in VIEWS:
        for seed in range(30):
            s = sample_scene(BETWEEN, vp, seed)
            assert goal_is_farther(s.goal, s.distractor)
            assert ambiguous_for(BETWEEN, s.goal, s.distractor, vp)


def test_an_unknown_sampler_is_named():
    with pytest.raises(UserError, match=r"task\.sampler = 'nearest'"):
        sample_scene(TaskConfig(sampler="nearest"), Viewpoint.top(), 0)  # type: ignore[arg-type]


@pytest.mark.parametrize("vp", VIEWS, ids=str)
def test_between_scenes_are_ambiguous_inside_regions_and_apart(vp):
    cfg = BETWEEN
    for seed in range(40):
        s = sample_scene(cfg, vp, seed)
        for p, region in ((s.goal, cfg.goal_region), (s.distractor, cfg.distractor_region)):
            assert region.x[0] <= p[0] <= region.x[1] and region.y[0] <= p[1] <= region.y[1]
            assert p[2] == cfg.object_height
        assert is_ambiguous(cfg.start, s.goal, s.distractor, vp, cfg.ambiguity_radius)
        assert np.linalg.norm(vp.project(s.goal - s.distractor)) >= cfg.min_separation
        assert s.viewpoint == vp and s.seed == seed


def test_same_seed_same_scene_other_seed_other_scene():
    a, b = (sample_scene(TaskConfig(), Viewpoint.top(), 7) for _ in range(2))
    np.testing.assert_array_equal(a.objects, b.objects)
    c = sample_scene(TaskConfig(), Viewpoint.top(), 8)
    assert not np.allclose(a.objects, c.objects)


def test_ambiguity_is_per_viewpoint():
    start, goal = np.array([0.2, 0, 0.1]), np.array([0.55, 0.0, 0.05])
    # Beside the path in the table plane, but on the line seen from the side.
    distractor = np.array([0.4, 0.15, 0.05])
    assert is_ambiguous(start, goal, distractor, Viewpoint.side(), 0.08)
    assert not is_ambiguous(start, goal, distractor, Viewpoint.top(), 0.08)


def test_non_ambiguous_sampling_when_asked():
    cfg = replace(BETWEEN, ambiguous_only=False)
    found = [
        is_ambiguous(cfg.start, s.goal, s.distractor, Viewpoint.top(), cfg.ambiguity_radius)
        for s in (sample_scene(cfg, Viewpoint.top(), k) for k in range(60))
    ]
    assert not all(found)


def test_regions_too_small_for_both_objects_are_refused():
    tiny = Region(x=(0.5, 0.52), y=(0.0, 0.02))
    for sampler in ("balanced", "between"):
        cfg = TaskConfig(goal_region=tiny, distractor_region=tiny, max_tries=200, sampler=sampler)
        with pytest.raises(UserError, match=r"cannot hold .* widen the regions"):
            sample_scene(cfg, Viewpoint.top(), 0)


def test_bad_region_is_named():
    cfg = TaskConfig(goal_region=Region(x=(0.6, 0.4)))
    with pytest.raises(UserError, match=r"goal_region\.x"):
        sample_scene(cfg, Viewpoint.top(), 0)
