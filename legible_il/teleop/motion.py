"""Where the arm is told to go, tick by tick: the flange target and joint jogs.

The operator sets a *desired* flange target (clamped into the workspace); each tick the
*target* approaches it at the workspace's speed cap and the IK follows the target. A joint
jog instead moves one joint at the IK's joint speed cap, then holds the jogged pose until the
next drag. Control thread only.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

from legible_il.arm.xarm6 import JOINT_LIMITS
from legible_il.demonstrator.ik import IKFollower
from legible_il.teleop.workspace import Workspace, clamp_target

__all__ = ["Motion"]


class Motion:
    """The flange target, the jog and the hold; ``gizmo`` is the target's 3D handle (its
    ``position`` is set to where the arm goes), ``say`` tells the operator."""

    def __init__(
        self,
        ik: IKFollower,
        gizmo: Any,
        workspace: Workspace,
        dt: float,
        say: Callable[[str], None],
    ) -> None:
        self.ik = ik
        self.gizmo = gizmo
        self.workspace = workspace
        self.dt = dt
        self._say = say
        self.target = ik.ee_pos
        """The flange target this tick (the IK's)."""
        self.desired = self.target.copy()
        """Where the operator wants the flange (the target approaches it)."""
        self.hold_q: NDArray[np.float64] | None = None
        """Joints held still (after a jog, or when the driving tab left)."""
        self.jog_q: NDArray[np.float64] | None = None
        """Joints a jog is moving to."""
        self.clamp_note: str | None = None
        """Why the current target was moved into the workspace, if it was."""

    def restart(self, q: NDArray[np.float64], hold: bool = False) -> None:
        """Restart the IK and the target at joints ``q`` (held there if ``hold``): nothing
        jumps, and a drag afterwards starts from there."""
        self.hold_q = q if hold else None
        self.jog_q = None
        self.ik.reset(q)
        self.target = self.ik.ee_pos
        self.desired = self.target.copy()
        self.gizmo.position = self.target

    def set_target(self, position: NDArray[np.float64], snap: bool = False) -> None:
        """Move the desired flange target (clamped into the workspace; ``snap``: the gizmo
        goes where the arm will go)."""
        self.hold_q = self.jog_q = None
        self._set_desired(position, snap)

    def snap_back(self) -> None:
        """Put the gizmo back on the desired target (a watcher dragged it; a hold stays)."""
        self._set_desired(self.desired, snap=True)

    def _set_desired(self, position: NDArray[np.float64], snap: bool) -> None:
        clamped, why = clamp_target(position, self.workspace)
        self.desired = clamped
        self.clamp_note = why
        if why is not None:
            self._say(f"target out of reach, clamped: {why}")
        if snap:
            self.gizmo.position = clamped

    def jog(self, joint: int, angle: float) -> None:
        """Move one joint to ``angle`` (rad, kept within its limits) at the IK's speed cap, then
        hold there; the flange target follows, so a drag afterwards starts from there."""
        lo, hi = JOINT_LIMITS[joint]
        q = self.jog_q.copy() if self.jog_q is not None else self.ik.qpos
        q[joint] = min(max(angle, lo), hi)
        self.hold_q = None
        self.jog_q = q

    @property
    def jogging(self) -> bool:
        return self.jog_q is not None

    def step(self) -> NDArray[np.float64]:
        """This tick's joint command."""
        if self.hold_q is not None:
            return self.hold_q
        if self.jog_q is not None:
            return self._jog_step(self.jog_q)
        step = self.desired - self.target
        dist = float(np.linalg.norm(step))
        limit = self.workspace.max_speed * self.dt
        self.target = self.target + (step if dist <= limit else step * (limit / dist))
        return self.ik.step(self.target, self.dt)

    def _jog_step(self, goal: NDArray[np.float64]) -> NDArray[np.float64]:
        q = self.ik.qpos
        step = goal - q
        limit = self.ik.cfg.max_joint_speed * self.dt
        q = q + np.clip(step, -limit, limit)
        self.ik.reset(q)
        self.target = self.ik.ee_pos
        self.desired = self.target.copy()
        self.gizmo.position = self.target
        if np.abs(goal - q).max() < 1e-6:
            # Hold the jogged pose until the next drag: the IK would otherwise turn the flange
            # back down and undo a wrist jog.
            self.jog_q = None
            self.hold_q = q
        return q
