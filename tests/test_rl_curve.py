"""The RL learning curve (legible_il.rl.curve) from a small episodes.csv: the final success
rate per viewpoint over the last episodes, random views pooled by elevation band, the plot
written (matplotlib's Agg backend)."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from legible_il.rl.curve import plot_learning_curve

FIELDS = ("step", "viewpoint", "reward", "length", "success")  # as train writes them
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _episodes(path: Path, rows: list[tuple[int, str, float, int]]) -> Path:
    """episodes.csv with (step, viewpoint, reward, success) per episode."""
    with path.open("w", newline="") as f:
        writer = csv.DictWriter(f, FIELDS)
        writer.writeheader()
        for step, view, reward, success in rows:
            writer.writerow(
                {
                    "step": step,
                    "viewpoint": view,
                    "reward": reward,
                    "length": 90,
                    "success": success,
                }
            )
    return path


def test_without_episodes_the_plot_is_empty_and_no_rate_is_given(tmp_path: Path) -> None:
    png = tmp_path / "deep" / "curve.png"  # its folder is made
    out = plot_learning_curve(tmp_path / "episodes.csv", png)
    assert out == {"learning_curve": str(png), "final_success_rate": {}}
    assert png.read_bytes().startswith(PNG_MAGIC)


def test_the_final_rate_is_over_each_views_last_window_of_episodes(tmp_path: Path) -> None:
    rows = []
    for i in range(10):
        rows.append((100 * i, "top", -1.0, int(i >= 6)))  # the last 4 succeed
        rows.append((100 * i + 50, "side", -2.0, int(i % 2 == 0)))
    path = _episodes(tmp_path / "episodes.csv", rows)
    out = plot_learning_curve(path, tmp_path / "curve.png", window=4)
    assert out["final_success_rate"] == {"top": 1.0, "side": 0.5}
    # A window longer than the run: every episode counts.
    out = plot_learning_curve(path, tmp_path / "curve.png", window=50)
    assert out["final_success_rate"] == pytest.approx({"top": 0.4, "side": 0.5})
    assert (tmp_path / "curve.png").read_bytes().startswith(PNG_MAGIC)


def test_up_to_six_views_keep_a_curve_each_even_random_ones(tmp_path: Path) -> None:
    views = ["top", "side", "10,20", "-45,30", "100,70", "5,89"]
    rows = [(10 * i, views[i % 6], 0.0, 1) for i in range(12)]
    out = plot_learning_curve(_episodes(tmp_path / "e.csv", rows), tmp_path / "c.png")
    assert sorted(out["final_success_rate"]) == sorted(views)


def test_many_rare_views_are_pooled_by_elevation_band_and_recurring_ones_kept(
    tmp_path: Path,
) -> None:
    """40 episodes of top (a recurring view keeps its curve) and 60 of 60 different random
    views: bands [0, 30], (30, 60], (60, 90] by elevation, edges in the lower band; a rare
    label that is no viewpoint goes to 'other'."""
    rows = [(1000 + i, "top", 0.0, 1) for i in range(40)]
    elevations = [0.0, 15.0, 30.0] * 7 + [30.5, 45.0, 60.0] * 7 + [60.5, 75.0, 90.0] * 6
    for i, el in enumerate(elevations):
        # bands of 21, 21 and 18 episodes: success only in the middle band
        rows.append((2 * i, f"{i * 6 - 180},{el}", 0.0, int(30 < el <= 60)))
    rows.append((5, "front", 0.0, 1))  # not a viewpoint (an older run's label, say)
    out = plot_learning_curve(_episodes(tmp_path / "e.csv", rows), tmp_path / "c.png")
    assert out["final_success_rate"] == {
        "top": 1.0,
        "random, elevation 0-30": 0.0,
        "random, elevation 30-60": 1.0,
        "random, elevation 60-90": 0.0,
        "other": 1.0,
    }


def test_a_pooled_band_is_in_step_order_so_its_last_episodes_are_the_latest(
    tmp_path: Path,
) -> None:
    """Rows reach the file per env, out of step order: the band's final rate is over its
    latest episodes by step, not its last rows."""
    rows = [(10_000 + i, "top", 0.0, 0) for i in range(200)]
    for i in range(8):  # 8 rare views, late steps first in the file, all of them succeed
        rows.append((900 - i, f"{i},{10 + i}", 0.0, 1))
    for i in range(8):  # 8 rare views at early steps, after them in the file: all fail
        rows.append((i, f"{i + 20},{10 + i}", 0.0, 0))
    out = plot_learning_curve(_episodes(tmp_path / "e.csv", rows), tmp_path / "c.png", window=8)
    assert out["final_success_rate"]["random, elevation 0-30"] == 1.0
    assert out["final_success_rate"]["top"] == 0.0
