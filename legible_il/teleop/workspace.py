"""Where the flange target may go, and the nearest reachable target to a wish."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["SHOULDER", "Workspace", "clamp_target"]

SHOULDER = np.array([0.0, 0.0, 0.267])
"""Joint 2's axis (the shoulder) of the xArm6, m."""


@dataclass(frozen=True)
class Workspace:
    """Where the flange target may go: the reach of the xArm6 with the flange pointing down,
    kept off its own base and above the table."""

    max_reach: float = 0.62
    """Farthest target from the shoulder (joint 2's axis), m."""
    min_radius: float = 0.15
    """Nearest target to the base's vertical axis, m (closer, the arm folds into itself)."""
    z: tuple[float, float] = (0.035, 0.55)
    """Target height range above the table, m (the IK lifts below the lower bound too)."""
    max_speed: float = 0.4
    """Fastest the flange target moves, m/s: a gizmo dragged far away is approached, not
    jumped to."""
    object_x: tuple[float, float] = (0.2, 0.7)
    """Range of x where the goal and the distractor may be dragged, m."""
    object_y: tuple[float, float] = (-0.45, 0.45)
    """Range of y where the goal and the distractor may be dragged, m."""


def clamp_target(p: ArrayLike, ws: Workspace) -> tuple[NDArray[np.float64], str | None]:
    """The nearest reachable target to ``p``, and why it was moved (None when it was not)."""
    q = np.array(p, dtype=float).reshape(3)
    if not np.isfinite(q).all():
        return SHOULDER + np.array([0.3, 0.0, -0.1]), "target was not a finite point"
    why = []
    lo, hi = ws.z
    if not lo <= q[2] <= hi:
        why.append(f"height {q[2]:.2f} m outside [{lo:.3f}, {hi:.2f}] m")
        q[2] = min(max(q[2], lo), hi)
    radial = math.hypot(q[0], q[1])
    if radial < ws.min_radius:
        why.append(f"{radial:.2f} m from the base's axis, nearer than {ws.min_radius:.2f} m")
        direction = np.array([1.0, 0.0]) if radial < 1e-9 else q[:2] / radial
        q[:2] = direction * ws.min_radius
    reach = float(np.linalg.norm(q - SHOULDER))
    if reach > ws.max_reach + 1e-9:  # a point scaled onto the reach may land 1e-16 beyond it
        why.append(f"{reach:.2f} m from the shoulder, beyond the arm's {ws.max_reach:.2f} m")
        q = SHOULDER + (q - SHOULDER) * (ws.max_reach / reach)
        q[2] = max(q[2], lo)
    return q, ("; ".join(why) if why else None)
