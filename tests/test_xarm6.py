"""The xArm6 model on real MuJoCo: limits, gravity compensation and servos."""

import math
import xml.etree.ElementTree as ET

import mujoco
import numpy as np
import pytest

from legible_il.arm.xarm6 import (
    EE_SITE,
    EFFORT_LIMITS,
    HOME_QPOS,
    JOINT_LIMITS,
    JOINT_NAMES,
    URDF,
    Actuation,
    xarm6_spec,
)


@pytest.fixture(scope="module")
def position_model():
    return xarm6_spec(Actuation.POSITION).compile()


def test_limits_match_ufactory(position_model):
    m = position_model
    deg = np.degrees(JOINT_LIMITS)
    # The xArm6's published ranges: J1, J4, J6 +-360, J2 -118..120, J3 -225..11, J5 -97..180.
    np.testing.assert_allclose(
        deg, [[-360, 360], [-118, 120], [-225, 11], [-360, 360], [-97, 180], [-360, 360]], atol=0.01
    )
    urdf = ET.parse(URDF).getroot()
    for i, name in enumerate(JOINT_NAMES):
        j = m.joint(name)
        np.testing.assert_allclose(j.range, JOINT_LIMITS[i])
        assert m.jnt_limited[j.id]
        limit = urdf.find(f"joint[@name='{name}']/limit")
        assert limit is not None
        assert float(limit.get("effort", "nan")) == EFFORT_LIMITS[i]
        np.testing.assert_allclose(
            [float(limit.get("lower", "nan")), float(limit.get("upper", "nan"))],
            JOINT_LIMITS[i],
            atol=1e-3,
        )
        a = m.actuator(name)
        np.testing.assert_allclose(a.forcerange, [-EFFORT_LIMITS[i], EFFORT_LIMITS[i]])
        np.testing.assert_allclose(a.ctrlrange, JOINT_LIMITS[i])


def test_torque_model_limits():
    m = xarm6_spec(Actuation.TORQUE).compile()
    for i, name in enumerate(JOINT_NAMES):
        np.testing.assert_allclose(
            m.actuator(name).ctrlrange, [-EFFORT_LIMITS[i], EFFORT_LIMITS[i]]
        )
        # A DC motor's torque-speed curve: the torque falls to nothing at 180 deg/s.
        assert m.actuator(name).biastype == mujoco.mjtBias.mjBIAS_AFFINE
        np.testing.assert_allclose(
            m.actuator(name).biasprm[:3], [0.0, 0.0, -EFFORT_LIMITS[i] / np.pi]
        )


def test_home_pose_is_the_real_arms(position_model):
    d = mujoco.MjData(position_model)
    d.qpos[:] = HOME_QPOS
    mujoco.mj_forward(position_model, d)
    # UFACTORY gives the xArm6 flange at (207, 0, 112) mm at zero joints, pointing down.
    np.testing.assert_allclose(d.site(EE_SITE).xpos, [0.207, 0.0, 0.112], atol=1e-4)
    assert d.site(EE_SITE).xmat.reshape(3, 3)[2, 2] == pytest.approx(-1, abs=1e-4)
    assert d.ncon == 0  # no self-contact at home


def test_collision_geometry_is_split_into_convex_parts(position_model):
    m = position_model
    hulls = [m.geom(i).name for i in range(m.ngeom) if m.geom_contype[i]]
    assert sum(name.startswith("link2_collision") for name in hulls) == 3


POSE = np.array([0.5, 0.4, -0.9, 0.3, 0.8, -0.2])


def _run(model, qpos, ctrl, seconds):
    d = mujoco.MjData(model)
    d.qpos[:] = qpos
    d.ctrl[:] = ctrl
    for _ in range(round(seconds / model.opt.timestep)):
        mujoco.mj_step(model, d)
    return d


def test_gravity_compensation_holds_the_arm_under_zero_torque():
    held = _run(xarm6_spec(Actuation.TORQUE).compile(), POSE, 0, 1.0)
    assert np.abs(held.qpos - POSE).max() < 1e-3
    assert np.abs(held.qvel).max() < 1e-3
    fallen = _run(xarm6_spec(Actuation.TORQUE, gravity_compensation=False).compile(), POSE, 0, 1.0)
    assert np.abs(fallen.qpos - POSE).max() > 0.1  # without it, the same arm falls


def test_position_servos_reach_targets(position_model):
    target = POSE + np.array([0.3, -0.2, 0.3, 0.4, -0.3, 0.5])
    d = _run(position_model, POSE, target, 2.0)
    assert np.abs(d.qpos - target).max() < math.radians(0.5)
    assert np.abs(d.qvel).max() < 0.05
