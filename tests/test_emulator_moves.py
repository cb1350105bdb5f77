"""A position-mode joint move: every joint arrives together, within the speed and the
acceleration asked, on the trapezoid's timetable."""

import numpy as np
import pytest

from legible_il.emulator.moves import JointMove

DT = 0.004


def _run(move: JointMove) -> np.ndarray:
    path = [move.start.copy()]
    done = False
    while not done:
        q, done = move.advance(DT)
        path.append(q)
        assert len(path) < 100_000
    return np.array(path)


@pytest.mark.parametrize(
    ("distance", "speed", "acc", "seconds"),
    [(1.0, 0.5, 1.0, 1.0 / 0.5 + 0.5 / 1.0), (0.1, 1.0, 1.0, 2 * np.sqrt(0.1))],
    ids=["trapezoid", "triangle"],
)
def test_a_move_keeps_its_limits_and_arrives_on_time(distance, speed, acc, seconds):
    start = np.zeros(6)
    goal = np.array([distance, -distance / 2, 0, 0, distance / 4, 0])
    path = _run(JointMove(start, goal, speed, acc))
    np.testing.assert_allclose(path[-1], goal)
    assert (len(path) - 1) * DT == pytest.approx(seconds, abs=DT)
    velocity = np.diff(path, axis=0) / DT
    assert np.abs(velocity).max() <= speed + 1e-9
    assert np.abs(np.diff(velocity, axis=0) / DT).max() <= acc * 1.01 + 1e-6
    # In step: every joint is the same share of the way at every cycle.
    share = path[:, 0] / distance
    np.testing.assert_allclose(path[:, 1], -share * distance / 2, atol=1e-12)


def test_a_move_to_where_the_arm_is_is_done_at_once():
    q = np.full(6, 0.2)
    got, done = JointMove(q, q.copy(), 1.0, 1.0).advance(DT)
    assert done and np.array_equal(got, q)
