import numpy as np
import pytest

from legible_il.arm.xarm6 import JOINT_LIMITS, Actuation
from legible_il.task.simulation import Simulation, SimulationConfig, check_joint_targets
from legible_il.task.viewpoint import Viewpoint


@pytest.fixture(scope="module")
def sim():
    s = Simulation.build()
    yield s
    s.close()


def test_control_rate_keeps_exact_time(sim):
    sim.reset()
    for _ in range(30):
        sim.step(sim.qpos)
    assert sim.time == pytest.approx(1.0, abs=1e-9)  # 30 Hz: 16 or 17 steps, exact on average
    fast = Simulation.build(SimulationConfig(control_hz=100))
    for _ in range(10):
        fast.step(fast.qpos)
    assert fast.time == pytest.approx(0.1, abs=1e-9)


def test_deterministic(sim):
    target = np.array([0.4, 0.3, -0.7, 0.2, 0.5, 0.1])
    runs = []
    for _ in range(2):
        sim.reset()
        for _ in range(20):
            sim.step(target)
        runs.append((sim.qpos, sim.qvel, sim.ee_pos))
    for a, b in zip(*runs, strict=True):
        np.testing.assert_array_equal(a, b)


def test_targets_outside_joint_limits_are_refused_with_the_range(sim):
    q = np.zeros(6)
    q[2] = 0.5  # joint3's upper limit is 0.19 rad
    with pytest.raises(
        ValueError, match=r"joint3 position target 0\.5000 rad .*\[-3\.9270, 0\.1920\]"
    ):
        sim.step(q)
    with pytest.raises(ValueError, match="joint1 position target is nan"):
        sim.step([np.nan, 0, 0, 0, 0, 0])
    with pytest.raises(ValueError, match="expected 6 joint values"):
        sim.step([0, 0, 0])
    with pytest.raises(ValueError, match=r"joint6 torque 25\.0000 N m"):
        check_joint_targets([0, 0, 0, 0, 0, 25], Actuation.TORQUE)
    assert check_joint_targets(JOINT_LIMITS[:, 1], Actuation.POSITION).shape == (6,)


def test_bad_control_rate_is_refused():
    with pytest.raises(ValueError, match="control_hz"):
        Simulation.build(SimulationConfig(control_hz=1000))


def test_objects_survive_reset(sim):
    sim.set_objects([0.5, 0.1, 0.05], [0.4, -0.1, 0.05])
    sim.reset()
    np.testing.assert_allclose(sim.goal, [0.5, 0.1, 0.05])
    np.testing.assert_allclose(sim.distractor, [0.4, -0.1, 0.05])


def _arm_mask(image, background):
    return np.abs(image.astype(int) - background.astype(int)).sum(axis=2) > 30


def test_render_shows_the_arm_from_each_view(sim):
    sim.reset()
    sim.set_objects([0.5, 0.15, 0.05], [0.4, -0.1, 0.05])
    images = {}
    for vp in (Viewpoint.top(), Viewpoint.side(), Viewpoint(-45, 30)):
        img = sim.render(vp, 160, 120)
        assert img.shape == (120, 160, 3) and img.dtype == np.uint8
        assert img.std() > 10  # not a blank frame
        images[str(vp)] = img
    # The arm is drawn: moving it changes the picture where it stands.
    sim.reset([1.2, 0.0, 0.0, 0.0, 0.0, 0.0])
    moved = sim.render(Viewpoint.top(), 160, 120)
    changed = _arm_mask(moved, images["top"]).mean()
    assert 0.01 < changed < 0.5
    assert not np.array_equal(images["top"], images["side"])
