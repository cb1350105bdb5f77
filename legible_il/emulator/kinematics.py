"""The emulated controller's kinematics as UFACTORY reports them: the joint range it picks by
serial number, the flange pose in its units and angle convention, and an orientation as an
axis-angle vector."""

from __future__ import annotations

import contextlib
import math
import sys

import numpy as np
from numpy.typing import NDArray

# The SDK prints its version on import; stdout is for our JSON results.
with contextlib.redirect_stdout(sys.stderr):
    from xarm.core.config.x_config import XCONF

__all__ = ["joint_limits", "rotation_vector", "tcp_pose"]


def joint_limits(sn: str, arm_type: int) -> NDArray[np.float64]:
    """(6, 2) joint range of the arm with serial number ``sn`` and device type ``arm_type``,
    picked as the SDK picks it (revision 1305 up to 8500 has tighter joints 2 and 3)."""
    device = arm_type
    if sn[2:6].isdigit() and 1305 <= int(sn[2:6]) < 8500:
        device = int(f"6{1305}")
    table = XCONF.Robot.JOINT_LIMITS[6]
    return np.array(table.get(device, table[XCONF.Robot.Type.XARM6_X4]), dtype=float)


def tcp_pose(pos: NDArray[np.float64], rot: NDArray[np.float64]) -> list[float]:
    """[x, y, z] in mm and [roll, pitch, yaw] in rad (fixed XYZ angles, UFACTORY's
    convention: R = Rz(yaw) Ry(pitch) Rx(roll)) of a frame in the base frame."""
    pitch = math.asin(max(-1.0, min(1.0, -rot[2, 0])))
    roll = math.atan2(rot[2, 1], rot[2, 2])
    yaw = math.atan2(rot[1, 0], rot[0, 0])
    return [*(float(v) * 1000.0 for v in pos), roll, pitch, yaw]


def rotation_vector(rot: NDArray[np.float64]) -> list[float]:
    """The axis-angle vector (axis times angle, rad) of rotation matrix ``rot``."""
    import mujoco

    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(rot, dtype=float).reshape(-1))
    if quat[0] < 0:
        quat = -quat
    sin = float(np.linalg.norm(quat[1:]))
    if sin < 1e-12:
        return [0.0, 0.0, 0.0]
    angle = 2.0 * math.atan2(sin, float(quat[0]))
    return [float(v) * angle / sin for v in quat[1:]]
