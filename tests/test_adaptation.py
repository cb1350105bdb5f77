"""The adaptation measure on hand-made paths with known answers, and through eval: zero for
a source that ignores the viewpoint, centimetres for the demonstrator."""

import numpy as np
import pytest

from legible_il.eval.adaptation import adaptation, path_distance, resample
from legible_il.task.viewpoint import Viewpoint


def _line(n: int) -> np.ndarray:
    s = np.linspace(0.0, 1.0, n)
    return np.stack([0.3 + 0.2 * s, 0.1 * s, 0.1 + 0 * s], axis=1)


def test_the_same_path_at_another_pace_is_no_distance_and_a_shift_is_its_size():
    slow, fast = _line(200), _line(9)
    eased = _line(200)[(np.linspace(0, 1, 200) ** 2 * 199).astype(int)]  # the same, re-timed
    assert path_distance(slow, fast) == pytest.approx(0.0, abs=1e-9)
    assert path_distance(slow, eased) == pytest.approx(0.0, abs=2e-3)
    assert path_distance(slow, slow + np.array([0.0, 0.0, 0.01])) == pytest.approx(0.01)
    still = np.repeat(_line(2)[:1], 5, axis=0)
    assert resample(still).shape == (50, 3) and path_distance(still, still) == 0.0


def test_a_rise_shows_from_the_side_and_not_from_the_top():
    flat = _line(50)
    risen = flat + np.array([0.0, 0.0, 0.03])  # the same reach 3 cm higher
    out = adaptation([(flat, risen), (flat, flat)], Viewpoint.top(), Viewpoint.side())
    assert out["told"] == ["top", "side"] and out["scenes"] == 2
    assert out["path_distance_m"] == {"mean": 0.015, "sem": 0.015}
    assert out["image_distance_m"]["top"]["mean"] < 1e-9  # looking down: a rise is invisible
    assert out["image_distance_m"]["side"]["mean"] == pytest.approx(0.015)


def test_eval_reports_no_adaptation_for_the_straight_line_and_some_for_the_demonstrator(
    tmp_path,
):
    from legible_il.eval.evaluate import EvalConfig, evaluate

    common = {"episodes": 3, "cross_view": True, "progress": False}
    straight = evaluate(EvalConfig(output=tmp_path / "s", baseline="straight", **common))
    demo = evaluate(EvalConfig(output=tmp_path / "d", demonstrator=True, **common))
    (blind,) = straight["adaptation"]
    (aware,) = demo["adaptation"]
    assert blind["scenes"] == aware["scenes"] == 6  # each view's 3 scenes, told both
    assert blind["path_distance_m"]["mean"] == 0.0
    assert aware["path_distance_m"]["mean"] > 0.02  # it rises for the side, swerves for the top
    assert "## Adaptation" in (tmp_path / "d" / "report.md").read_text()
    without = evaluate(
        EvalConfig(output=tmp_path / "n", demonstrator=True, adaptation=False, **common)
    )
    assert "adaptation" not in without
