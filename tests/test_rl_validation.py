"""Validation during training: the deterministic policy on fixed scenes of each view, the best
one exported as it is found, and training stopped at the success bar."""

import csv
import json
from dataclasses import replace

import numpy as np
import pytest
from helpers.rl import home_scene, tiny

from legible_il.errors import UserError
from legible_il.policies.rollout import load_policy
from legible_il.rl.export import export_policy
from legible_il.rl.train import build_model, make_env, make_vec_env, train
from legible_il.rl.validation import Validation, run_scenes, validation_scenes
from legible_il.task.sampling import TaskConfig, sample_scene
from legible_il.task.viewpoint import Viewpoint


def test_the_scenes_are_fixed_per_view_and_none_of_evals(tmp_path):
    cfg = tiny(tmp_path)
    scenes = validation_scenes(cfg, 5)
    assert list(scenes) == ["top", "side"] and all(len(s) == 5 for s in scenes.values())
    again = validation_scenes(cfg, 5)
    for view in scenes:
        for a, b in zip(scenes[view], again[view], strict=True):
            np.testing.assert_array_equal(a.goal, b.goal)
        assert all(str(s.viewpoint) == view for s in scenes[view])
    # legible-il eval's held-out scenes (seed 2024) are other scenes.
    task = TaskConfig()
    for view in scenes:
        held_out = [
            sample_scene(
                task,
                Viewpoint.parse(view),
                int(np.random.SeedSequence([2024, 7, k]).generate_state(1)[0]),
            ).goal
            for k in range(30)
        ]
        assert not any(np.allclose(s.goal, g) for s in scenes[view] for g in held_out)
    other_seed = validation_scenes(replace(cfg, seed=1), 5)
    assert not np.allclose(other_seed["top"][0].goal, scenes["top"][0].goal)


def test_random_views_are_spread_over_the_runs_region(tmp_path):
    cfg = tiny(tmp_path, viewpoints=("random",), view_region="10:40,20:50")
    views = [s.viewpoint for s in validation_scenes(cfg, 3, region_views=8)["random"]]
    assert len({str(v) for v in views}) == 8
    assert all(10 <= v.azimuth <= 40 and 20 <= v.elevation <= 50 for v in views)
    # By default a region gets validate_region_views scenes, named views validate_episodes.
    mixed_cfg = tiny(
        tmp_path, viewpoints=("random", "top"), view_region="10:40,20:50", validate_region_views=12
    )
    mixed = validation_scenes(mixed_cfg, 3)
    assert len(mixed["random"]) == 12 and len(mixed["top"]) == 3


def test_run_scenes_counts_what_the_policy_reaches(tmp_path):
    cfg = tiny(tmp_path)
    envs = [make_env(cfg) for _ in range(2)]
    reached, far = home_scene("top"), validation_scenes(cfg, 1)["top"][0]

    def still(obs):  # no torque: the arm sags and never gets to a far goal
        return np.zeros((len(obs), 6), np.float32)

    successes, steps = run_scenes(still, envs, [reached, far, far])  # two, then one
    assert successes == [True, False, False] and steps == [1, 180, 180]
    for env in envs:
        env.close()


def test_training_stops_at_the_bar_and_exports_the_policy_that_met_it(tmp_path):
    cfg = tiny(tmp_path / "run", validate_every=100, stop_at=1.0, validate_episodes=2)
    env = make_vec_env(cfg, 0)
    model = build_model(cfg, env)
    scenes = {v: [home_scene(v)] * 2 for v in ("top", "side")}
    validation = Validation(cfg, lambda m, f: export_policy(m, f), make_env, scenes=scenes)
    cfg.output.mkdir(parents=True)
    model.learn(600, callback=validation)
    env.close()
    assert validation.reached == 100 and model.num_timesteps == 100
    record = json.loads((cfg.output / "policy" / "validation.json").read_text())
    assert record == {"step": 100, "worst": 1.0, "mean": 1.0, "views": {"top": 1.0, "side": 1.0}}
    load_policy(str(cfg.output / "policy"))


def test_a_run_validates_keeps_the_best_policy_and_resumes(tmp_path):
    cfg = tiny(
        tmp_path / "run", steps=400, validate_every=200, validate_episodes=2, episode_seconds=1.0
    )
    out = train(cfg)
    with (cfg.output / "validation.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert [(r["step"], r["view"]) for r in rows] == [
        ("200", "top"),
        ("200", "side"),
        ("400", "top"),
        ("400", "side"),
    ]
    assert all(r["episodes"] == "2" for r in rows)
    chosen = json.loads((cfg.output / "policy" / "validation.json").read_text())
    assert out["validation"]["policy"] == chosen and out["validation"]["stopped_at_bar"] is None
    # Untrained, no view is reached: ties keep the later policy.
    assert chosen["step"] == 400 and chosen["worst"] == 0.0
    again = train(replace(cfg, steps=600))
    assert again["resumed_from"] == 400
    with (cfg.output / "validation.csv").open() as f:
        assert [r["step"] for r in csv.DictReader(f)][-2:] == ["600", "600"]
    # Resumed without validation, the last actor is exported, and no record claims it.
    last = train(replace(cfg, steps=700, validate_every=0, stop_at=None))
    assert "validation" not in last and not (cfg.output / "policy" / "validation.json").exists()


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"stop_at": 0.9, "validate_every": 0}, "--stop-at 0.9 needs validation.*--stop-at None"),
        ({"stop_at": 1.5, "validate_every": 100}, r"--stop-at 1.5: give a success rate"),
        ({"validate_every": -1}, "--validate-every -1"),
        ({"validate_episodes": 0, "validate_every": 100}, "--validate-episodes 0"),
        ({"validate_region_views": 0}, "--validate-region-views 0"),
    ],
)
def test_bad_validation_settings_are_refused_before_any_work(tmp_path, change, message):
    cfg = tiny(tmp_path / "run", **change)
    with pytest.raises(UserError, match=message):
        train(cfg)
    assert not cfg.output.exists()
