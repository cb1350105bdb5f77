"""Tests of legible_il.legibility.results: the rows of eval.json and the cross-view drop."""

from __future__ import annotations

import pytest

from legible_il.eval.report import write_report
from legible_il.legibility.results import EpisodeScore, cross_view_drops, summarise


def episode(
    success: bool, score: float, guess: int = 0, observer: str = "top", query: str = "top"
) -> EpisodeScore:
    return EpisodeScore(
        query=query,
        observer=observer,
        success=success,
        time_to_goal=0.5 if success else None,
        observer_score=score,
        dragan_legibility=0.5,
        min_clearance=0.1,
        posterior=[0.5] * 50,
        path2d=[[0.0, 0.0], [1.0, 0.0]],
        distractor2d=[0.5, 0.5],
        t_pause=None if guess < 0 else 0.4,
        guess=guess,
        t_video=1.0,
    )


def test_a_rollout_that_never_arrives_is_left_out_of_the_arrived_score(tmp_path) -> None:
    # Two arrive at 0.4 and 0.6; one hovers over the goal, never arriving, and looks sure.
    group = [episode(True, 0.4), episode(True, 0.6), episode(False, 0.98)]
    row = summarise(group, "top", "top")
    assert row["success_rate"] == pytest.approx(2 / 3)
    assert row["observer_score"]["mean"] == pytest.approx((0.4 + 0.6 + 0.98) / 3)
    assert row["observer_score_arrived"]["mean"] == pytest.approx(0.5)
    assert row["time_to_goal_s"]["mean"] == pytest.approx(0.5)
    none = summarise([episode(False, 0.98)], "top", "top")
    assert none["observer_score_arrived"] == {"mean": None, "sem": None}
    result = {
        "source": {"kind": "demonstrator"},
        "episodes_per_condition": 3,
        "seed": 0,
        "observer": {"beta": 20.0, "threshold": 0.8, "reaction_time": 0.0},
        "conditions": [row],
    }
    write_report(result, tmp_path / "report.md")
    text = (tmp_path / "report.md").read_text()
    assert "0.500 ± 0.100" in text  # the arrived column
    assert "under 90% of episodes: told top (67%)" in text
    assert "threshold 0.8" in text


def test_guesses_and_pauses_are_counted() -> None:
    group = [episode(True, 0.5, 0), episode(True, 0.0, 1), episode(True, 0.0, -1)]
    row = summarise(group, "top", "top")
    assert row["correct_guess_rate"] == pytest.approx(1 / 3)
    assert row["no_pause_rate"] == pytest.approx(1 / 3)
    assert row["t_pause_s"]["mean"] == pytest.approx(0.4)  # over the two that paused


def test_the_cross_view_drop_uses_arrived_episodes_and_flags_low_success() -> None:
    def rows(query: str, other: str, success: list[bool], same: float, mismatched: float):
        watched = [episode(ok, same, query=query, observer=query) for ok in success]
        # An episode that never arrives scores high from the other view (hovering): ignored.
        seen = [
            episode(ok, mismatched if ok else 0.99, query=query, observer=other) for ok in success
        ]
        return [summarise(watched, query, query), summarise(seen, query, other)]

    result = {
        "conditions": rows("top", "side", [True] * 10, 0.5, 0.25)
        + rows("side", "top", [True] * 8 + [False] * 2, 0.4, 0.4)
    }
    drops = {d["query"]: d for d in cross_view_drops(result)}
    assert drops["top"]["drop"] == pytest.approx(0.5)
    assert drops["top"]["comparable"]
    assert drops["side"]["drop"] == pytest.approx(0.0)  # not the 0.99 of the hovering run
    assert not drops["side"]["comparable"]  # 80% success
