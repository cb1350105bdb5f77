import numpy as np

from legible_il.arm.xarm6 import JOINT_LIMITS
from legible_il.demonstrator.ik import IKConfig, IKFollower


def test_ik_reaches_a_target_pointing_down():
    ik = IKFollower()
    target = np.array([0.45, -0.15, 0.08])
    q = ik.qpos
    for _ in range(90):
        q = ik.step(target, 1 / 30)
    assert np.linalg.norm(ik.ee_pos - target) < 2e-3
    assert ((q >= JOINT_LIMITS[:, 0]) & (q <= JOINT_LIMITS[:, 1])).all()


def test_ik_respects_the_joint_speed_cap():
    cfg = IKConfig(max_joint_speed=0.5)
    ik = IKFollower(cfg)
    q0 = ik.qpos
    q1 = ik.step([0.2, 0.4, 0.3], 1 / 30)  # far away: the cap must bind
    assert np.abs(q1 - q0).max() <= 0.5 / 30 + 1e-6


def test_ik_never_aims_below_the_table():
    ik = IKFollower(IKConfig(min_height=0.04))
    for _ in range(120):
        ik.step([0.4, 0.0, -0.2], 1 / 30)
    assert ik.ee_pos[2] > 0.035
