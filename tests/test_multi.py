"""Several observers at once: the multi-observer score is the single scores it is made of; the
demonstrator plans for a set; a policy trained on observer sets is told one."""

import numpy as np
import pytest

from legible_il.datasets.generate import GenerateConfig, generate
from legible_il.demonstrator.planner import PlannerConfig, plan_legible_path
from legible_il.errors import UserError
from legible_il.eval.evaluate import EvalConfig, evaluate
from legible_il.eval.multi import score_observers
from legible_il.legibility.episode import score_episode
from legible_il.legibility.observer import ObserverConfig
from legible_il.task.sampling import TaskConfig, sample_scene_for_all
from legible_il.task.viewpoint import Viewpoint
from legible_il.task.views import TOP_AND_SIDE, ViewsConfig

START = np.array([0.207, 0.0, 0.112])
TOP, SIDE, OBLIQUE = Viewpoint.top(), Viewpoint.side(), Viewpoint(30, 40)


def test_a_multi_observer_score_is_the_per_observer_scores_it_is_made_of():
    views = [TOP, SIDE, OBLIQUE]
    scene = sample_scene_for_all(TaskConfig(), [TOP, SIDE], 3)
    for observer in (ObserverConfig(), ObserverConfig(beta=10.0, threshold=0.7)):
        for plan_for in ([TOP], [SIDE], [TOP, SIDE]):
            path = plan_legible_path(START, scene.goal, scene.distractor, plan_for).positions
            multi = score_observers(path, scene.goal, scene.distractor, views, 1 / 30, observer)
            single = [
                score_episode(path, scene.goal, scene.distractor, v, 1 / 30, observer)
                for v in views
            ]
            for mine, alone in zip(multi.per_observer, single, strict=True):
                assert mine.to_dict() == alone.to_dict()
                np.testing.assert_array_equal(mine.posterior, alone.posterior)
            assert multi.scores == tuple(r.observer_score for r in single)
            assert multi.pace_fair_scores == tuple(r.pace_fair_score for r in single)
            assert multi.mean == pytest.approx(np.mean(multi.scores))
            assert multi.min == min(multi.scores)
            d = multi.to_dict()
            assert d["per_observer"]["top"] == single[0].to_dict()
            assert d["scores"] == list(multi.scores)
    assert score_observers(path, scene.goal, scene.distractor, ["top"], 1 / 30).mean == (
        score_episode(path, scene.goal, scene.distractor, TOP, 1 / 30).observer_score
    )


def test_the_demonstrator_plans_for_both_observers_of_a_set():
    task = TaskConfig(sampler="between")  # the paper's scenes: the distractor on the way
    for seed in range(4):
        scene = sample_scene_for_all(task, [TOP, SIDE], seed)
        g, d = scene.goal, scene.distractor
        both = plan_legible_path(START, g, d, [TOP, SIDE])
        assert len(both.legibility_per_view) == 2
        assert both.legibility == pytest.approx(np.mean(both.legibility_per_view))
        # For the pair it bumps up (for the side observer) and sideways (for the top one).
        assert abs(both.normal[2]) > 0.2 and np.hypot(*both.normal[:2]) > 0.2
        for alone in (TOP, SIDE):
            single = plan_legible_path(START, g, d, alone)
            assert single.legibility_per_view == (pytest.approx(single.legibility),)
        # The worst-served observer does at least as well when the plan maximises the min.
        worst = plan_legible_path(START, g, d, [TOP, SIDE], cfg=PlannerConfig(combine="min"))
        assert min(worst.legibility_per_view) >= min(both.legibility_per_view) - 1e-9


def test_eval_reports_what_each_observer_gives_up(tmp_path):
    result = evaluate(
        EvalConfig(
            output=tmp_path / "ev",
            demonstrator=True,
            viewpoints=(TOP,),
            episodes=2,
            observer_sets=(TOP_AND_SIDE,),
            progress=False,
        )
    )
    (row,) = result["observer_sets"]
    assert row["observers"] == "top+side" and row["n"] == 2 and row["success_rate"] == 1.0
    assert set(row["per_observer"]) == {"top", "side"}
    for name, entry in row["per_observer"].items():
        mine = entry["for_the_set"]["mean"]
        alone = entry["for_this_observer_alone"]["mean"]
        if alone:
            assert entry["given_up"] == pytest.approx((alone - mine) / alone)
        else:  # nothing to give up (a scene this observer model cannot credit): no ratio
            assert entry["given_up"] is None
        assert set(entry["for_another_observer_alone"]) == {"top", "side"} - {name}
    assert row["min"]["mean"] <= row["mean"]["mean"]
    # The rows lead with the pace-fair score; Eq. 3 stands beside them, from the same clips.
    assert row["score"] == "pace_fair"
    eq3 = row["eq3"]
    assert set(eq3["per_observer"]) == {"top", "side"}
    assert eq3["min"]["mean"] <= eq3["mean"]["mean"]
    fair_top = row["per_observer"]["top"]["for_the_set"]["mean"]
    paper_top = eq3["per_observer"]["top"]["for_the_set"]["mean"]
    assert fair_top is not None and paper_top is not None
    report = (tmp_path / "ev" / "report.md").read_text()
    assert "## Observers watching together" in report and "| top+side | 2 | 100% | side |" in report
    assert f"{fair_top:.3f}" in report and f"({paper_top:.3f})" in report


def test_a_policy_trained_on_observer_sets_is_told_one(trained_policy, tmp_path):
    from legible_il.bc.train import TrainConfig, train
    from legible_il.policies.rollout import load_policy, reads_observers

    root = tmp_path / "sets"
    generate(
        GenerateConfig(
            dataset=root,
            episodes=6,
            views=ViewsConfig.parse(("top+side", "top", "side")),
            video=False,
            progress=False,
        )
    )
    run = tmp_path / "bc_sets"
    train(TrainConfig(dataset=str(root), output=run, steps=40, val_episodes=1, progress=False))
    policy = load_policy(str(run / "policy"))
    assert reads_observers(policy)
    assert tuple(policy.config.input_features["observation.observers"].shape) == (9,)
    result = evaluate(
        EvalConfig(
            output=tmp_path / "ev",
            policy=str(run),
            viewpoints=(TOP,),
            episodes=1,
            observer_sets=(TOP_AND_SIDE,),
            progress=False,
        )
    )
    assert result["observer_sets"][0]["n"] == 1
    # A policy that reads one viewpoint cannot be told a set.
    single, _ = trained_policy
    with pytest.raises(UserError, match="reads one viewpoint"):
        evaluate(
            EvalConfig(
                output=tmp_path / "ev2",
                policy=str(single),
                viewpoints=(TOP,),
                episodes=1,
                observer_sets=(TOP_AND_SIDE,),
                progress=False,
            )
        )
