import numpy as np
import pytest

from legible_il.demonstrator.planner import PlannerConfig, plan_legible_path
from legible_il.legibility.metrics import dragan_legibility
from legible_il.task.sampling import TaskConfig, sample_scene
from legible_il.task.viewpoint import Viewpoint

START = np.array([0.207, 0.0, 0.112])


def _scene(view: str, seed: int = 0):
    """The paper's kind of scene, the distractor on the way to the goal (the earlier
    sampler): where rising over it or curving around it is what legibility asks."""
    vp = Viewpoint.parse(view)
    return vp, sample_scene(TaskConfig(sampler="between"), vp, seed)


def _straight(path):
    t = np.linspace(0, 1, len(path))[:, None]
    return START + t * (path[-1] - START)


def test_side_view_rises_over_the_distractor():
    vp, scene = _scene("side")
    path = plan_legible_path(START, scene.goal, scene.distractor, vp)
    assert abs(path.normal[2]) > 0.9 and abs(path.normal[1]) < 1e-9  # a vertical bump
    assert path.positions[:, 2].max() > START[2] + 0.03
    # y (the side observer's depth) moves monotonically from start to goal: no detour in it.
    dy = np.diff(path.positions[:, 1]) * np.sign(scene.goal[1] - START[1])
    assert (dy >= -1e-12).all()


def test_top_view_curves_in_the_table_plane():
    vp, scene = _scene("top")
    path = plan_legible_path(START, scene.goal, scene.distractor, vp)
    assert abs(path.normal[2]) < 1e-9  # the bump lies in the table plane
    assert path.positions[:, 2].max() <= START[2] + 1e-9  # it never rises
    lateral = np.abs(path.positions - _straight(path.positions))[:, :2].max()
    assert lateral > 0.03


def test_oblique_view_bumps_in_between():
    vp, scene = _scene("-90,45")
    path = plan_legible_path(START, scene.goal, scene.distractor, vp)
    assert 0.3 < abs(path.normal[2]) < 0.9 and 0.3 < abs(path.normal[1]) < 0.9


@pytest.mark.parametrize("view", ["top", "side", "-45,30"])
def test_planned_paths_are_more_legible_than_straight_and_keep_constraints(view):
    cfg = PlannerConfig()
    for seed in range(5):
        vp, scene = _scene(view, seed)
        path = plan_legible_path(START, scene.goal, scene.distractor, vp, cfg=cfg)
        goals = np.stack([scene.goal, scene.distractor])
        straight = _straight(path.positions)
        assert float(dragan_legibility(path.positions, goals, vp)) > float(
            dragan_legibility(straight, goals, vp)
        )
        np.testing.assert_allclose(path.positions[-1], scene.goal)
        speed = np.linalg.norm(np.diff(path.positions, axis=0), axis=1) / path.dt
        assert speed.max() <= cfg.max_speed * 1.02
        near_goal = np.linalg.norm(path.positions - scene.goal, axis=1) <= cfg.approach_height
        assert (path.positions[~near_goal, 2] >= cfg.min_height - 1e-9).all()
        assert path.clearance >= cfg.clearance or path.amplitude == max(cfg.amplitudes)


def test_degenerate_request_is_refused():
    with pytest.raises(ValueError, match="coincide"):
        plan_legible_path(START, START + np.array([0, 0, 0.1]), [0.4, 0, 0.05], Viewpoint.top())
