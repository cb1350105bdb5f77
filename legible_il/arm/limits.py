"""The xArm6's speed limits: one definition that whatever moves the arm obeys.

The figures are UFACTORY's, as the xArm Python SDK (xarm-python-sdk 1.18,
``xarm/x3/xarm.py``, ``__get_joint_motion_params`` and ``__get_tcp_motion_params``) caps
every motion it sends: joint speed pi rad/s (180 deg/s) per joint, joint acceleration
20 rad/s^2, tool (TCP) speed 1000 mm/s, tool acceleration 50 000 mm/s^2; the xArm6
datasheet gives the same 180 deg/s per joint and 1 m/s at the tool, and the SDK's servo mode
caps joint speed at 180 deg/s.

How each mover obeys them:

- **the simulation, torque actuation**: each joint motor has a DC motor's linear torque-speed
  curve (``torque = command - effort_limit * speed / joint_speed``, within the effort
  limit): at full command a joint settles at its speed limit, the way back-EMF stops a real
  drive; the tool's speed is held by the drives' speed supervision
  (``Simulation._supervise``);
- **the simulation, position actuation**: servo targets move toward each command at no more
  than the joint and tool speeds (:meth:`ArmLimits.limit_step`), the way the xArm's servo
  mode follows a target, so the scripted demonstrator, BC rollouts and the panel obey them;
- **the emulator and the real arm**: the emulator follows servo targets at the joint speed;
  the real-arm safety layer's cap (``SafetyConfig.max_joint_speed``, 30 deg/s by default,
  at most 180) is checked against these by ``tests/test_limits.py``.

``eval`` measures every episode against them (:mod:`legible_il.legibility.motion`). Pure NumPy.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["SAMPLED_TOLERANCE", "XARM6_LIMITS", "ArmLimits"]

SAMPLED_TOLERANCE = 1.03
"""How far over a limit a speed read from recorded samples may be before it counts as over:
30 Hz samples of the 500 Hz physics lie 32 or 34 ms apart (16 or 17 steps), so a speed read
at the nominal 1/30 s can be 2% over the true one, and the speed supervision holds the
flange's speed to within a step's change of its Jacobian (under 1%)."""


@dataclass(frozen=True)
class ArmLimits:
    """How fast the arm may move (UFACTORY's xArm6 figures by default)."""

    joint_speed: tuple[float, ...] = (math.pi,) * 6
    """Per joint, rad/s (180 deg/s)."""
    tool_speed: float = 1.0
    """Flange (TCP) speed, m/s."""
    joint_accel: float = 20.0
    """Per joint, rad/s^2 (the SDK's cap; documented, reached only through the effort limits
    in torque actuation)."""
    tool_accel: float = 50.0
    """Flange acceleration, m/s^2 (the SDK's cap; documented, not enforced)."""
    margin: float = 0.95
    """Share of each speed limit a position servo's target moves at, so that the servo's lag
    cannot carry the joint over the limit."""

    @property
    def joint_speed_array(self) -> NDArray[np.float64]:
        return np.asarray(self.joint_speed, dtype=np.float64)

    def limit_step(
        self, current: ArrayLike, wanted: ArrayLike, dt: float, jacobian: ArrayLike
    ) -> NDArray[np.float64]:
        """The servo target one control period ``dt`` after ``current`` on the way to
        ``wanted``: the step scaled down, all joints together (the direction is kept), until
        no joint moves faster than ``margin`` times its speed limit and the flange (through
        the (3, 6) position ``jacobian``) no faster than ``margin`` times the tool speed."""
        q0 = np.asarray(current, dtype=np.float64)
        step = np.asarray(wanted, dtype=np.float64) - q0
        joint = np.abs(step) / (self.margin * self.joint_speed_array * dt)
        scale = min(1.0, 1.0 / max(float(joint.max()), 1e-12))
        tool = float(np.linalg.norm(np.asarray(jacobian) @ step)) / (
            self.margin * self.tool_speed * dt
        )
        scale = min(scale, 1.0 / max(tool, 1e-12))
        return q0 + step * scale


XARM6_LIMITS = ArmLimits()
"""The limits every simulated, emulated and real xArm6 in legible-il obeys."""
