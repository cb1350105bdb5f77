"""The end of a sweep (legible_il.sweep.summary): its ranking criterion, summary.json's rows
and per-variant means, summary.md's tables and curves.png, from finished trials' records as
run_trial writes them (made here by hand: no training)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from legible_il.sweep.spec import EvalSpec, SweepSpec
from legible_il.sweep.summary import CRITERION, rank_key, write_summary

VIEWS = ("top", "side")


def _spec(seeds: tuple[int, ...] = (0, 1)) -> SweepSpec:
    return SweepSpec(
        path=Path("spec.yaml"),
        base={},
        variants=(("bonus10", {"success_bonus": 10.0}), ("bonus30", {"success_bonus": 30.0})),
        seeds=seeds,
        eval=EvalSpec(episodes=4, cross_view=True, viewpoints=VIEWS),
    )


def _record(
    variant: str,
    seed: int,
    success: tuple[float, float],
    fair: tuple[float, float] | None,
    drop: float | None = 0.25,
    wall_s: float = 120.0,
) -> dict[str, Any]:
    ev: dict[str, Any] = {
        "episodes": 4,
        "success": dict(zip(VIEWS, success, strict=True)),
        "observer_score_arrived": {"top": 0.5, "side": 0.7},
        "cross_view_drop": {"top->side": drop, "side->top": 0.1},
        "seconds": 3.0,
    }
    if fair is not None:
        ev["pace_fair_score_arrived"] = dict(zip(VIEWS, fair, strict=True))
    return {
        "trial": f"{variant}__seed{seed}",
        "variant": variant,
        "seed": seed,
        "settings": {"success_bonus": 10.0 if variant == "bonus10" else 30.0},
        "run": f"trials/{variant}__seed{seed}",
        "training": {"steps": 240, "resumed_from": 0, "wall_s": 100.0, "success": {"top": 0.5}},
        "eval": ev,
        "wall_s": wall_s,
        "curve": {"step": list(range(0, 600, 10)), "success": [i % 2 for i in range(60)]},
    }


def _row(worst: float | None, score: float | None) -> dict[str, Any]:
    return {"eval_success_min": worst, "pace_fair_score_arrived_mean": score}


def test_rank_key_puts_the_best_worst_view_first_then_the_best_score_and_missing_last() -> None:
    rows = {
        "best": _row(1.0, 0.2),
        "tie_better_score": _row(0.5, 0.9),
        "tie_worse_score": _row(0.5, 0.1),
        "tie_no_score": _row(0.5, None),
        "none_succeeded": _row(0.0, 0.0),
        "no_eval": _row(None, None),
    }
    assert sorted(rows, key=lambda k: rank_key(rows[k])) == list(rows)
    assert "worst view's eval success" in CRITERION


def test_the_summary_ranks_trials_and_averages_each_variant_over_its_seeds(
    tmp_path: Path,
) -> None:
    records = [
        _record("bonus10", 0, (0.5, 0.25), (0.6, 0.4)),
        _record("bonus10", 1, (0.75, 0.5), (0.8, 0.2), drop=0.75, wall_s=60.0),
        _record("bonus30", 0, (1.0, 0.75), (0.1, 0.1)),
        _record("bonus30", 1, (1.0, 0.75), (0.9, 0.9)),
    ]
    summary = write_summary(tmp_path, _spec(), records)
    assert summary == json.loads((tmp_path / "summary.json").read_text())
    assert summary["criterion"] == CRITERION and summary["viewpoints"] == list(VIEWS)
    assert summary["varied"] == ["success_bonus"]
    assert summary["eval"] == {"episodes": 4, "cross_view": True}
    assert (summary["trials_total"], summary["trials_done"]) == (4, 4)
    # Trials: worst view first (0.75 beats 0.5 and 0.25), the score breaks the tie.
    assert [r["trial"] for r in summary["trials"]] == [
        "bonus30__seed1",
        "bonus30__seed0",
        "bonus10__seed1",
        "bonus10__seed0",
    ]
    first = summary["trials"][0]
    assert first["eval_success"] == {"top": 1.0, "side": 0.75} and first["eval_success_min"] == 0.75
    assert first["pace_fair_score_arrived_mean"] == pytest.approx(0.9)
    assert first["observer_score_arrived_mean"] == pytest.approx(0.6)
    assert first["training_success"] == {"top": 0.5, "side": None}  # side not logged
    # Variants: means over their seeds, ranked the same way.
    bonus30, bonus10 = summary["variants"]
    assert (bonus30["variant"], bonus30["seeds"]) == ("bonus30", [0, 1])
    assert bonus10["eval_success"] == {"top": 0.625, "side": 0.375}
    assert bonus10["eval_success_min"] == pytest.approx(0.375)
    assert bonus10["cross_view_drop"] == {"side->top": pytest.approx(0.1), "top->side": 0.5}
    assert bonus10["wall_s"] == 90.0 and bonus10["settings"] == {"success_bonus": 10.0}


def test_the_markdown_shows_percentages_drops_and_wall_time_per_variant_and_trial(
    tmp_path: Path,
) -> None:
    records = [
        _record("bonus10", 0, (0.5, 0.25), (0.6, 0.4), drop=None),
        _record("bonus30", 0, (1.0, 0.75), (0.9, 0.9), wall_s=90.0),
    ]
    write_summary(tmp_path, _spec(seeds=(0, 1)), records)
    text = (tmp_path / "summary.md").read_text()
    assert "2 of 4 trials finished." in text  # two seeds asked for, one done per variant
    assert "`eval --cross-view --episodes 4`" in text
    assert f"Sorted by {CRITERION}." in text
    lines = text.splitlines()
    header = next(line for line in lines if line.startswith("| variant | seeds |"))
    assert "cross-view drop side→top / top→side" in header
    assert "| bonus30 | 0 | 30.0 | 50% / n/a | 100% / 75% | 0.90 / 0.90 | 0.50 / 0.70 |" in text
    assert "-10% / -25% | 1.5 min |" in text  # a drop of 0.25 is -25%
    assert "| bonus10 | 0 | 10.0 |" in text and "-10% / n/a | 2.0 min |" in text
    assert text.index("## Mean over seeds, per variant") < text.index("## Every trial")
    assert (tmp_path / "curves.png").read_bytes().startswith(b"\x89PNG")


def test_a_trial_recorded_before_the_pace_fair_score_ranks_last_and_shows_n_a(
    tmp_path: Path,
) -> None:
    records = [
        _record("bonus10", 0, (1.0, 1.0), None),  # the best success, but no pace-fair score
        _record("bonus30", 0, (1.0, 1.0), (0.2, 0.2)),
    ]
    summary = write_summary(tmp_path, _spec(seeds=(0,)), records)
    assert [r["trial"] for r in summary["trials"]] == ["bonus30__seed0", "bonus10__seed0"]
    old = summary["trials"][1]
    assert old["pace_fair_score_arrived"] == {"top": None, "side": None}
    assert old["pace_fair_score_arrived_mean"] is None
    assert (
        "| bonus10 | 0 | 10.0 | 50% / n/a | 100% / 100% | n/a / n/a |"
        in (tmp_path / "summary.md").read_text()
    )


def test_no_finished_trial_yet_still_writes_the_three_files(tmp_path: Path) -> None:
    summary = write_summary(tmp_path, _spec(), [])
    assert summary["trials"] == [] and summary["variants"] == []
    assert "0 of 4 trials finished." in (tmp_path / "summary.md").read_text()
    assert (tmp_path / "curves.png").is_file()


def test_a_trial_with_an_empty_curve_is_left_out_of_the_plot_only(tmp_path: Path) -> None:
    record = _record("bonus10", 0, (0.5, 0.5), (0.5, 0.5))
    record["curve"] = {"step": [], "success": []}
    summary = write_summary(tmp_path, _spec(seeds=(0,)), [record])
    assert summary["trials_done"] == 1 and (tmp_path / "curves.png").is_file()
