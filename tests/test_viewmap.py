"""eval --viewpoint-grid: one row and one map cell per grid view, the demonstrator on the same
scenes, the training views marked, real rollouts and a real PNG."""

import json

import pytest

from legible_il.errors import UserError
from legible_il.eval.evaluate import EvalConfig, evaluate
from legible_il.eval.viewmap import training_views, write_viewmap
from legible_il.task.viewpoint import Viewpoint
from legible_il.task.views import ViewsConfig

GRID = (180.0, 45.0)  # azimuths -180 and 0 at elevations 0 and 45, and the top view: 5 views
VIEWS = [(-180.0, 0.0), (0.0, 0.0), (-180.0, 45.0), (0.0, 45.0), (-90.0, 90.0)]


def test_grid_eval_writes_a_map_with_one_cell_per_view(trained_policy, tmp_path):
    run, _ = trained_policy
    demo = evaluate(
        EvalConfig(
            output=tmp_path / "demo",
            demonstrator=True,
            viewpoint_grid=GRID,
            episodes=1,
            progress=False,
        )
    )
    result = evaluate(
        EvalConfig(
            output=tmp_path / "bc",
            policy=str(run),
            viewpoint_grid=GRID,
            episodes=1,
            progress=False,
        )
    )
    rows = result["grid"]["views"]
    assert [(r["azimuth"], r["elevation"]) for r in rows] == VIEWS
    on_disk = json.loads((tmp_path / "bc" / "eval.json").read_text())
    assert len(on_disk["grid"]["views"]) == len(VIEWS)
    # The demonstrator ran on the very scenes the policy did: its rows are the reference.
    for row, ref in zip(rows, demo["conditions"], strict=True):
        assert row["reference"]["observer_score_arrived"] == ref["observer_score_arrived"]
        # The map compares pace-fair scores.
        key = "pace_fair_score_arrived"
        assert row["reference"][key] == ref[key]
        mine, theirs = row[key]["mean"], ref[key]["mean"]
        if mine is not None:  # one scene a view: the ratio on the same scene
            assert row["paired"]["episodes"] == 1
            if theirs:
                assert row["relative_score"] == pytest.approx(mine / theirs)
            else:  # a scene no motion makes this observer sure of: nothing to compare
                assert row["relative_score"] is None
    # Trained on top and side: only the top view of this grid is within 10 degrees of one.
    assert [r["trained"] for r in rows] == [False, False, False, False, True]
    assert rows[0]["nearest_training_view_deg"] == pytest.approx(90.0)
    summary = result["generalisation"]
    assert summary["held_out"]["views"] == 4 and summary["trained"]["views"] == 1
    assert "relative_score" in summary["held_out"]
    # The map: a PNG, and in each of its four panels one cell per grid view.
    assert (tmp_path / "bc" / "viewmap.png").stat().st_size > 20_000
    assert len((tmp_path / "bc" / "reference_runs.jsonl").read_text().splitlines()) == 5
    cells = write_viewmap(result, tmp_path / "again.png", training_views(run))
    assert len(cells) == 4 and set(cells.values()) == {len(VIEWS)}
    assert set(write_viewmap(demo, tmp_path / "demo.png").values()) == {len(VIEWS)}
    report = (tmp_path / "bc" / "report.md").read_text()
    assert "## Legibility map" in report and "| -180,45 |" in report

    # The same comparison from the demonstrator's saved map; a map of other scenes is refused.
    again = evaluate(
        EvalConfig(
            output=tmp_path / "bc2",
            policy=str(run),
            viewpoint_grid=GRID,
            episodes=1,
            reference=tmp_path / "demo",
            progress=False,
        )
    )
    assert again["grid"]["views"] == rows
    with pytest.raises(UserError, match="not the same scenes: seed"):
        evaluate(
            EvalConfig(
                output=tmp_path / "bc3",
                policy=str(run),
                viewpoint_grid=GRID,
                episodes=1,
                seed=3,
                reference=tmp_path / "demo",
                progress=False,
            )
        )


def test_the_straight_line_control_gets_a_map_beside_the_demonstrator(tmp_path):
    """The control that should lose, on the grid: each view's row compares it with the
    demonstrator on the very same scenes, from a saved map or run beside it."""
    demo = evaluate(
        EvalConfig(
            output=tmp_path / "demo",
            demonstrator=True,
            viewpoint_grid=GRID,
            episodes=1,
            progress=False,
        )
    )
    line = evaluate(
        EvalConfig(
            output=tmp_path / "line",
            baseline="straight",
            viewpoint_grid=GRID,
            episodes=1,
            reference=tmp_path / "demo",
            progress=False,
        )
    )
    assert line["source"] == {"kind": "baseline", "baseline": "straight"}
    rows = line["grid"]["views"]
    assert [(r["azimuth"], r["elevation"]) for r in rows] == VIEWS
    for row, ref in zip(rows, demo["conditions"], strict=True):
        assert row["reference"]["pace_fair_score_arrived"] == ref["pace_fair_score_arrived"]
        assert row["paired"]["episodes"] == 1
    pooled = line["generalisation"]["all"]  # a control has no training views
    assert pooled["relative_score"] < 1.0  # the straight line is less legible than the plan
    inline = evaluate(
        EvalConfig(
            output=tmp_path / "line2",
            baseline="straight",
            viewpoint_grid=GRID,
            episodes=1,
            progress=False,
        )
    )
    assert inline["grid"]["views"] == rows
    assert len((tmp_path / "line2" / "reference_runs.jsonl").read_text().splitlines()) == 5
    assert (tmp_path / "line" / "viewmap.png").stat().st_size > 20_000


def test_rl_runs_drawing_random_views_count_their_region_as_trained(tmp_path):
    from legible_il.rl.config import RLTrainConfig
    from legible_il.rl.train import _saved

    cfg = RLTrainConfig(
        output=tmp_path, views=ViewsConfig.parse(("random",), "-180:0,0:90", (90, 45))
    )
    (tmp_path / "train_config.json").write_text(json.dumps(_saved(cfg)))
    seen = training_views(tmp_path / "policy")
    assert seen is not None and "held out" in seen.description
    assert seen.nearest(Viewpoint(-135, 20)) < 5  # inside the region, between grid views
    assert seen.nearest(Viewpoint(-90, 45)) >= 10  # a held-out grid view
    assert seen.nearest(Viewpoint(90, 30)) > 25  # the other half of the circle


def test_bad_grid_requests(tmp_path):
    for cfg, message in (
        (EvalConfig(tmp_path, demonstrator=True, viewpoint_grid=(0, 30)), "positive"),
        (
            EvalConfig(tmp_path, demonstrator=True, viewpoint_grid=(45, 30), cross_view=True),
            "--cross-view",
        ),
        (EvalConfig(tmp_path, demonstrator=True, reference=tmp_path), "--viewpoint-grid"),
    ):
        with pytest.raises(UserError, match=message):
            evaluate(cfg)
