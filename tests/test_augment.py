"""Joint-noise augmentation on real demonstrations and the real xArm6 kinematics."""

import mujoco
import numpy as np
import pytest

from legible_il.arm.xarm6 import EE_SITE, JOINT_LIMITS, xarm6_spec
from legible_il.policies.augment import jitter_joints
from legible_il.policies.data import load_demonstrations

KEYS = ("observation.state", "observation.ee_pos", "observation.goal", "action")


def flange(q: np.ndarray) -> np.ndarray:
    model = xarm6_spec().compile()
    data = mujoco.MjData(model)
    out = []
    for qi in q:
        data.qpos[:6] = qi
        mujoco.mj_forward(model, data)
        out.append(data.site_xpos[model.site(EE_SITE).id].copy())
    return np.array(out)


@pytest.fixture(scope="module")
def columns(demos_60):
    cols = load_demonstrations(demos_60, KEYS).columns
    return {k: v[:400] for k, v in cols.items()}


def test_copies_jitter_the_joints_and_keep_the_action(columns):
    out = jitter_joints(columns, sigma=0.02, copies=3, seed=1)
    n = len(columns["action"])
    assert all(v.shape == (3 * n, columns[k].shape[1]) for k, v in out.items())
    tiled = {k: np.tile(v, (3, 1)) for k, v in columns.items()}
    # The label and the scene stay the demonstration's; velocities are kept.
    np.testing.assert_array_equal(out["action"], tiled["action"])
    np.testing.assert_array_equal(out["observation.goal"], tiled["observation.goal"])
    np.testing.assert_array_equal(
        out["observation.state"][:, 6:], tiled["observation.state"][:, 6:]
    )
    noise = out["observation.state"][:, :6] - tiled["observation.state"][:, :6]
    assert 0.018 < noise.std() < 0.022 and abs(noise.mean()) < 0.002
    assert not np.array_equal(noise[:n], noise[n : 2 * n])  # each copy its own draw
    limits = np.asarray(JOINT_LIMITS)
    q = out["observation.state"][:, :6]
    assert (q >= limits[:, 0] - 1e-6).all() and (q <= limits[:, 1] + 1e-6).all()


def test_the_flange_moves_with_the_jittered_joints(columns):
    out = jitter_joints(columns, sigma=0.05, copies=1, seed=2)
    q0 = columns["observation.state"][:, :6].astype(float)
    q1 = out["observation.state"][:, :6].astype(float)
    expected = columns["observation.ee_pos"] + flange(q1) - flange(q0)
    np.testing.assert_allclose(out["observation.ee_pos"], expected, atol=1e-5)
    moved = np.linalg.norm(out["observation.ee_pos"] - columns["observation.ee_pos"], axis=1)
    assert np.median(moved) > 0.005  # 0.05 rad moves the flange by centimetres


def test_no_noise_gives_exact_copies_and_bad_values_are_refused(columns):
    out = jitter_joints(columns, sigma=0.0, copies=2)
    for k, v in columns.items():
        np.testing.assert_allclose(out[k], np.tile(v, (2, 1)), atol=1e-6)
    with pytest.raises(ValueError, match="must not be negative"):
        jitter_joints(columns, sigma=-0.1, copies=2)
