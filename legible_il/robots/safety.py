"""Safety limits applied in code to every joint target before it is sent to a real arm, and the
faults that stop it, described with the xArm SDK's own codes and meanings.

:class:`SafetyFilter` turns a wanted joint target into the one that may be sent this control
period: clamped inside the joint limits (with a margin), limited in step to a maximum joint
speed, and checked with forward kinematics of the MuJoCo model: the flange must stay in a
workspace box and every link above the table. A step that would leave the safe set is cut
short at its boundary (found by bisection along the step).
"""

from __future__ import annotations

import contextlib
import math
import sys
from dataclasses import dataclass
from enum import StrEnum

import mujoco
import numpy as np
from numpy.typing import ArrayLike, NDArray

# The SDK prints its version on import; stdout is for our JSON results.
with contextlib.redirect_stdout(sys.stderr):
    from xarm.core.config.x_code import ControllerErrorCodeMap, ControllerWarnCodeMap
    from xarm.x3.code import APIState

from legible_il.arm.xarm6 import EE_SITE, JOINT_LIMITS, xarm6_spec

__all__ = [
    "Fault",
    "FaultKind",
    "SafetyConfig",
    "SafetyFilter",
    "api_code_meaning",
    "error_meaning",
    "warning_meaning",
]

# Bodies whose origins must stay above the table (the base and link1 are bolted to it; the
# flange, link6, is held by the box).
_CHECKED_BODIES = ("link3", "link4", "link5")


@dataclass(frozen=True)
class SafetyConfig:
    """Limits on what is sent to the real arm."""

    max_joint_speed: float = math.radians(30.0)
    """Fastest any joint is commanded to move, rad/s (the xArm allows 3.14; low by default)."""
    joint_margin: float = math.radians(1.0)
    """Targets are kept this far inside the SDK's joint limits, rad."""
    box_min: tuple[float, float, float] = (0.0, -0.6, 0.03)
    """Lower corner of the box the flange centre must stay in, m (world frame: base on the
    table, x forward); its z is the flange's clearance above the table."""
    box_max: tuple[float, float, float] = (0.8, 0.6, 0.8)
    """Upper corner of the flange's box, m."""
    link_clearance: float = 0.05
    """Height above the table that the origins of links 3 to 5 (elbow, wrist) keep, m."""

    def validate(self) -> None:
        if not 0 < self.max_joint_speed <= math.pi:
            raise ValueError(
                f"max_joint_speed = {math.degrees(self.max_joint_speed):.1f} deg/s: it must lie "
                "in (0, 180] deg/s (the xArm's joint speed cap)"
            )
        lo, hi = np.asarray(self.box_min), np.asarray(self.box_max)
        if not (lo < hi).all():
            raise ValueError(f"box_min {self.box_min} must lie below box_max {self.box_max}")


class FaultKind(StrEnum):
    ERROR = "controller error"
    WARNING = "controller warning"
    API = "SDK call failed"
    DISCONNECTED = "connection lost"
    REPORTS = "reports lost"
    DEADLINE = "missed control deadline"
    EMERGENCY_STOP = "emergency stop"


@dataclass(frozen=True)
class Fault:
    """Why the arm was stopped."""

    kind: FaultKind
    code: int | None
    """The SDK's code (controller error or warning code, or the API return code)."""
    meaning: str
    """The SDK's description of the code, or what happened."""

    def __str__(self) -> str:
        code = "" if self.code is None else f" {self.code}"
        return f"{self.kind}{code}: {self.meaning}"


def _meaning(table: dict, code: int) -> str:
    info = table.get(code, table["other"])["en"]
    desc = info["desc"].strip()
    return f"{info['title']}. {desc}" if desc else info["title"]


def error_meaning(code: int) -> str:
    """The SDK's title and advice for controller error ``code``."""
    return _meaning(ControllerErrorCodeMap, code)


def warning_meaning(code: int) -> str:
    """The SDK's title for controller warning ``code``."""
    return _meaning(ControllerWarnCodeMap, code)


def api_code_meaning(code: int) -> str:
    """The name of an SDK return code (``xarm.x3.code.APIState``)."""
    names = [k for k, v in vars(APIState).items() if not k.startswith("_") and v == code]
    return names[0].lower().replace("_", " ") if names else "unknown code"


class SafetyFilter:
    """Joint limits, speed limit and workspace checks by forward kinematics; one per thread
    (it owns a MuJoCo ``MjData``)."""

    def __init__(
        self,
        cfg: SafetyConfig,
        model: mujoco.MjModel | None = None,
        joint_limits: ArrayLike = JOINT_LIMITS,
    ) -> None:
        cfg.validate()
        self.cfg = cfg
        self.model = model if model is not None else xarm6_spec().compile()
        self.data = mujoco.MjData(self.model)
        limits = np.asarray(joint_limits, dtype=float)
        self.lo = limits[:, 0] + cfg.joint_margin
        self.hi = limits[:, 1] - cfg.joint_margin
        self._ee = self.model.site(EE_SITE).id
        self._bodies = [self.model.body(b).id for b in _CHECKED_BODIES]
        self._box_lo = np.asarray(cfg.box_min)
        self._box_hi = np.asarray(cfg.box_max)

    def ee_pos(self, q: ArrayLike) -> NDArray[np.float64]:
        """The flange centre at joint positions ``q`` (forward kinematics)."""
        self.data.qpos[:6] = np.asarray(q, dtype=float)
        mujoco.mj_kinematics(self.model, self.data)
        return self.data.site_xpos[self._ee].copy()

    def violation(self, q: ArrayLike) -> tuple[float, str | None]:
        """How far (m) pose ``q`` lies outside the safe set, and why; (0, None) inside it."""
        ee = self.ee_pos(q)
        worst, why = 0.0, None
        below, above = self._box_lo - ee, ee - self._box_hi
        for axis, name in enumerate("xyz"):
            if below[axis] > worst:
                worst = float(below[axis])
                why = f"flange {name} {ee[axis]:.3f} m below the workspace's {self._box_lo[axis]}"
            if above[axis] > worst:
                worst = float(above[axis])
                why = f"flange {name} {ee[axis]:.3f} m above the workspace's {self._box_hi[axis]}"
        for body in self._bodies:
            z = float(self.data.xpos[body][2])
            if self.cfg.link_clearance - z > worst:
                worst = self.cfg.link_clearance - z
                name = self.model.body(body).name
                why = f"{name} at {z:.3f} m, below the table clearance {self.cfg.link_clearance}"
        return worst, why

    def limit(
        self, wanted: ArrayLike, current: ArrayLike, dt: float
    ) -> tuple[NDArray[np.float64], str | None]:
        """The target to send this period, moving from ``current`` towards ``wanted`` for
        ``dt`` s, and why it differs from ``wanted`` (None when it does not)."""
        q_from = np.asarray(current, dtype=float)
        q = np.asarray(wanted, dtype=float)
        notes = []
        if not np.isfinite(q).all():
            return q_from.copy(), "target is not finite: holding"
        clamped = np.clip(q, self.lo, self.hi)
        if (clamped != q).any():
            notes.append("clamped to the joint limits")
        max_step = self.cfg.max_joint_speed * dt
        step = np.clip(clamped - q_from, -max_step, max_step)
        if (step != clamped - q_from).any():
            notes.append("speed limited")
        q_step = q_from + step
        bad, why = self.violation(q_step)
        if bad > 0:
            bad_from, _ = self.violation(q_from)
            if bad_from > 0:  # already outside (started there): only moves back in are allowed
                if bad >= bad_from:
                    return q_from.copy(), f"{why}: holding (only moves back inside are allowed)"
            else:
                # Bisection for the farthest safe point of the step.
                lo, hi = 0.0, 1.0
                for _ in range(12):
                    mid = 0.5 * (lo + hi)
                    if self.violation(q_from + mid * step)[0] > 0:
                        hi = mid
                    else:
                        lo = mid
                q_step = q_from + lo * step
            notes.append(f"stopped at the workspace boundary ({why})")
        return q_step, ("; ".join(notes) if notes else None)
