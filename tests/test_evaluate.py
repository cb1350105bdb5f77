"""legible-il eval on real rollouts, real datasets and real plots."""

import json
import math
from dataclasses import replace

import numpy as np
import pytest

from legible_il.datasets.generate import GenerateConfig, generate
from legible_il.demonstrator.ik import IKFollower
from legible_il.demonstrator.planner import plan_legible_path
from legible_il.errors import UserError
from legible_il.eval.evaluate import EvalConfig, evaluate
from legible_il.legibility.episode import score_episode
from legible_il.legibility.results import cross_view_drops, read_runs
from legible_il.task.sampling import TaskConfig, sample_scene
from legible_il.task.simulation import Simulation
from legible_il.task.viewpoint import Viewpoint
from legible_il.task.views import TOP

STAT_KEYS = {"mean", "sem"}


def _check_schema(result: dict) -> None:
    for key in ("source", "episodes_per_condition", "seed", "conditions", "observer", "clip"):
        assert key in result
    assert set(result["observer"]) == {"beta", "threshold", "reaction_time"}
    for c in result["conditions"]:
        assert {
            "query_viewpoint",
            "observer_viewpoint",
            "n",
            "success_rate",
            "time_to_goal_s",
            "observer_score",
            "observer_score_arrived",
            "correct_guess_rate",
            "no_pause_rate",
            "t_pause_s",
            "t_video_s",
            "dragan_legibility",
            "min_clearance",
            "pace_fair_score",
            "pace_fair_score_arrived",
            "peak_tool_speed_m_s",
            "peak_joint_speed_deg_s",
            "over_limit",
        } <= set(c)
        for key in (
            "pace_fair_score",
            "pace_fair_score_arrived",
            "time_to_goal_s",
            "observer_score",
            "observer_score_arrived",
            "dragan_legibility",
            "min_clearance",
        ):
            assert set(c[key]) == STAT_KEYS
        assert 0 <= c["success_rate"] <= 1 and 0 <= c["observer_score"]["mean"] <= 1


def test_demonstrator_cross_view_table_shows_the_drop(tmp_path):
    cfg = EvalConfig(
        output=tmp_path / "ev",
        demonstrator=True,
        episodes=6,
        cross_view=True,
        video=True,
        progress=False,
    )
    result = evaluate(cfg)
    _check_schema(result)
    on_disk = json.loads((tmp_path / "ev" / "eval.json").read_text())  # strict JSON, no NaN
    assert on_disk["conditions"] == result["conditions"]
    assert len(result["conditions"]) == 4
    assert all(c["success_rate"] == 1.0 for c in result["conditions"])
    drops = cross_view_drops(result)
    assert len(drops) == 2
    for d in drops:  # told one view, watched from the other: markedly less legible
        assert d["drop"] > 0.05, d
    report = (tmp_path / "ev" / "report.md").read_text()
    assert "Cross-view drop" in report and "| top | side |" in report
    # Every episode's motion and scores are kept, for tools that show the same clips.
    runs = read_runs(tmp_path / "ev" / "runs.jsonl")
    assert len(runs) == 12 and all(set(r["scores"]) == {"top", "side"} for r in runs)
    for c in result["conditions"]:
        mine = [
            r["scores"][c["observer_viewpoint"]]["observer_score"]
            for r in runs
            if r["query"] == c["query_viewpoint"]
        ]
        assert np.mean(mine) == pytest.approx(c["observer_score"]["mean"])
    assert runs[0]["qpos"].shape[1] == 6 and runs[0]["origin"].startswith("scene seed")
    for name in (
        "paths.png",
        "posterior.png",
        "scores.png",
        "told_top_watched_side.mp4",
        "told_side_watched_side.mp4",
    ):
        assert (tmp_path / "ev" / name).stat().st_size > 2000, name


def test_same_seed_same_table(tmp_path):
    a, b = (
        evaluate(
            EvalConfig(
                output=tmp_path / k,
                demonstrator=True,
                episodes=3,
                viewpoints=(TOP,),
                progress=False,
            )
        )
        for k in ("a", "b")
    )
    assert a["conditions"] == b["conditions"]
    c = evaluate(
        EvalConfig(
            output=tmp_path / "c",
            demonstrator=True,
            episodes=3,
            viewpoints=(TOP,),
            seed=7,
            progress=False,
        )
    )
    assert c["conditions"] != a["conditions"]


def test_dataset_scoring_agrees_with_live_scoring_of_the_same_episodes(tmp_path):
    root = tmp_path / "demos"
    generate(
        GenerateConfig(dataset=root, episodes=4, video=False, action_noise=0.0, progress=False)
    )
    result = evaluate(
        EvalConfig(output=tmp_path / "ev", dataset=str(root), episodes=10, progress=False)
    )
    _check_schema(result)
    assert result["source"]["kind"] == "dataset"
    assert sum(c["n"] for c in result["conditions"]) == 4

    import pyarrow.parquet as pq

    table = pq.read_table(
        sorted((root / "data").glob("*/*.parquet")),
        columns=["episode_index", "episode.scene_seed", "episode.viewpoint"],
    )
    firsts = {}
    for e, seed, vp in zip(
        table["episode_index"].to_pylist(),
        table["episode.scene_seed"].to_pylist(),
        table["episode.viewpoint"].to_pylist(),
        strict=True,
    ):
        firsts.setdefault(e, (seed, vp))
    live = {"top": [], "side": []}
    sim = Simulation.build()
    ik = IKFollower(model=sim.model)
    for seed, (az, el) in firsts.values():
        view = Viewpoint(az, el)
        scene = sample_scene(TaskConfig(), view, seed)
        sim.reset(goal=scene.goal, distractor=scene.distractor)
        ik.reset(sim.qpos)
        plan = plan_legible_path(sim.ee_pos, scene.goal, scene.distractor, view)
        path = [sim.ee_pos]
        for target in plan.positions[1:]:
            sim.step(ik.step(target, 1 / 30))
            path.append(sim.ee_pos)
        r = score_episode(np.array(path), scene.goal, scene.distractor, view, 1 / 30)
        live[str(view)].append(r.observer_score)
    for c in result["conditions"]:
        expected = np.mean(live[c["query_viewpoint"]])
        assert math.isclose(c["observer_score_arrived"]["mean"], expected, abs_tol=0.03)


def test_trained_policy_is_less_legible_from_the_view_it_was_not_told(trained_policy, tmp_path):
    out, _ = trained_policy
    result = evaluate(
        EvalConfig(
            output=tmp_path / "ev", policy=str(out), episodes=8, cross_view=True, progress=False
        )
    )
    _check_schema(result)
    assert result["source"]["kind"] == "policy"
    assert min(c["success_rate"] for c in result["conditions"]) >= 0.75
    assert all(d["drop"] > 0.05 for d in cross_view_drops(result))
    # A BC rollout moves within the arm's limits.
    assert all(c["over_limit"] == 0 for c in result["conditions"])
    assert max(c["peak_joint_speed_deg_s"]["max"] for c in result["conditions"]) <= 180 * 1.03


def test_bad_input(tmp_path):
    other = tmp_path / "act"
    other.mkdir()
    (other / "config.json").write_text(json.dumps({"type": "act"}))
    unknown = tmp_path / "unknown"
    unknown.mkdir()
    (unknown / "config.json").write_text(json.dumps({"type": "nonesuch"}))
    cases = [
        (EvalConfig(output=tmp_path / "o", policy=str(other)), "cannot load its 'act' policy"),
        (
            EvalConfig(output=tmp_path / "o", policy=str(unknown)),
            "'nonesuch' policy: no installed LeRobot plugin provides it",
        ),
        (EvalConfig(output=tmp_path / "o", policy=str(tmp_path)), "no config.json"),
        (EvalConfig(output=tmp_path / "o", demonstrator=True, episodes=0), "--episodes 0"),
        (EvalConfig(output=tmp_path / "o"), "exactly one of"),
        (EvalConfig(output=tmp_path / "o", demonstrator=True, dataset="x"), "exactly one of"),
    ]
    for cfg, message in cases:
        with pytest.raises(UserError, match=message):
            evaluate(cfg)


def test_policy_with_other_input_features_is_refused(trained_policy, tmp_path):
    import shutil

    out, _ = trained_policy
    bent = tmp_path / "bent"
    shutil.copytree(out / "policy", bent)
    config = json.loads((bent / "config.json").read_text())
    config["input_features"]["observation.state"]["shape"] = [14]
    (bent / "config.json").write_text(json.dumps(config))
    with pytest.raises(UserError, match=r"--policy .*(cannot load its|does not provide)"):
        evaluate(EvalConfig(output=tmp_path / "o", policy=str(bent), episodes=1))


def test_the_straight_line_control_loses_to_the_demonstrator_on_the_pace_fair_score(tmp_path):
    """The control that should lose, on the default scenes, in every view: and at the arm's
    top speed it is faster than the demonstrator, which Eq. 3 may reward and the pace-fair
    score does not."""
    runs = {}
    for name, cfg in (
        ("demonstrator", EvalConfig(output=tmp_path / "demonstrator", demonstrator=True)),
        ("straight", EvalConfig(output=tmp_path / "straight", baseline="straight")),
        ("fast", EvalConfig(output=tmp_path / "fast", baseline="straight-fast")),
    ):
        runs[name] = evaluate(replace(cfg, episodes=10, seed=31, progress=False))
    assert runs["straight"]["source"] == {"kind": "baseline", "baseline": "straight"}
    for k, view in enumerate(("top", "side")):
        demo, line, fast = (runs[n]["conditions"][k] for n in ("demonstrator", "straight", "fast"))
        assert demo["query_viewpoint"] == line["query_viewpoint"] == view
        assert demo["success_rate"] == line["success_rate"] == 1.0
        fair = demo["pace_fair_score_arrived"]["mean"]
        assert line["pace_fair_score_arrived"]["mean"] < 0.85 * fair
        assert fast["pace_fair_score_arrived"]["mean"] < 0.85 * fair
        # The same straight path at either pace: the pace-fair score cannot tell them apart.
        assert math.isclose(
            fast["pace_fair_score_arrived"]["mean"],
            line["pace_fair_score_arrived"]["mean"],
            abs_tol=0.01,
        )
        assert fast["time_to_goal_s"]["mean"] < 0.5 * line["time_to_goal_s"]["mean"]
        # Every mover within the arm's limits, and the fast control near them.
        for c in (demo, line, fast):
            assert c["over_limit"] == 0
        assert fast["peak_tool_speed_m_s"]["max"] > 0.7
        assert demo["peak_tool_speed_m_s"]["max"] < 0.3
    report = (tmp_path / "fast" / "report.md").read_text()
    assert "Source: baseline straight-fast" in report and "pace-fair score, arrived" in report
    cues = runs["straight"]["cues"]["top"]
    assert 0 <= cues["goal_farther"] <= 1 and cues["farther_object_score"] is not None


def test_the_baseline_is_refused_with_another_source(tmp_path):
    with pytest.raises(UserError, match="exactly one of"):
        evaluate(EvalConfig(output=tmp_path / "o", demonstrator=True, baseline="straight"))


def test_eval_of_a_dataset_holding_nan_exits_2_and_writes_nothing(demos_with_nan, tmp_path, capsys):
    """Caused: ``ValueError: Out of range float values are not JSON compliant`` and a partial
    output folder. The command's own entry point, in this process: what a user's process
    prints and returns (test_cli runs that as a program of its own)."""
    from legible_il.cli import main

    out = tmp_path / "ev"
    args = ["eval", "--dataset", str(demos_with_nan), "--output", str(out), "--no-progress"]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    assert "observation.state: 1 frame(s) hold NaN or infinite values, in episode(s) 5" in err
    assert not out.exists()
