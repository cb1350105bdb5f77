"""The emulator's kinematics in UFACTORY's units and conventions."""

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from legible_il.emulator.kinematics import joint_limits, rotation_vector, tcp_pose


def test_the_1305_revision_has_the_sdks_tighter_joints():
    usual = joint_limits("XI120012345678", 6)
    tighter = joint_limits("XI130512345678", 6)
    assert usual.shape == tighter.shape == (6, 2)
    assert np.array_equal(usual[[0, 3, 4, 5]], tighter[[0, 3, 4, 5]])
    narrower = (tighter[:, 1] - tighter[:, 0]) < (usual[:, 1] - usual[:, 0])
    assert narrower[1] and narrower[2]


@pytest.mark.parametrize("rpy", [(0.3, -0.4, 1.2), (math.pi, 0.0, 0.0), (-1.0, 1.2, -2.5)])
def test_the_pose_is_millimetres_and_ufactorys_fixed_xyz_angles(rpy):
    rot = Rotation.from_euler("xyz", rpy).as_matrix()  # extrinsic: Rz(yaw) Ry(pitch) Rx(roll)
    pose = tcp_pose(np.array([0.1, -0.2, 0.3]), rot)
    assert pose[:3] == pytest.approx([100.0, -200.0, 300.0])
    again = Rotation.from_euler("xyz", pose[3:]).as_matrix()
    np.testing.assert_allclose(again, rot, atol=1e-9)


def test_the_axis_angle_vector_is_the_axis_times_the_angle():
    for vec in ([0.0, 0.0, 1.0], [0.5, -0.2, 0.1], [0.0, 3.0, 0.0]):
        rot = Rotation.from_rotvec(vec).as_matrix()
        np.testing.assert_allclose(rotation_vector(rot), vec, atol=1e-9)
    assert rotation_vector(np.eye(3)) == [0.0, 0.0, 0.0]
