"""Legible end-effector paths for an observer at a viewpoint (pure NumPy).

A candidate path leaves the straight start-to-goal line by a bump that lies in the observer's
image plane and points away from the distractor's projection:

    p(s) = start + s (goal - start) + A * sin(pi * s**k) * n,   s in [0, 1]

where ``n = n_u * right + n_v * up`` is the image-plane normal of the projected line, on the
side away from the distractor, lifted back into the world. Seen from the side (image x-z) the
bump is vertical: the arm rises over the distractor. Seen from the top (image x-y) it is
horizontal: the arm curves around the distractor in the table plane. An oblique viewpoint gets
a bump in between. Moving along the viewing direction would change nothing the observer sees,
so the bump never does.

Each candidate (amplitude ``A``, skew ``k``: below 1 the bump peaks early, where it matters
most for legibility) is timed by a minimum-jerk profile along its arc length under a speed
cap, scored with the observer model of :mod:`legible_il.legibility.metrics` (Dragan
legibility from that viewpoint), and the best one that keeps the constraints (height above
the table, clearance from the distractor in the projection, reach) wins, minus a small cost
per metre of detour.

For several observers watching together the candidates also bump along blends of their image
normals, and the legibility maximised is their mean (or minimum) over the observers.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from legible_il.legibility.metrics import DEFAULT_BETA, dragan_legibility
from legible_il.legibility.pace import DEFAULT_PACE, minimum_jerk
from legible_il.task.viewpoint import Viewpoint

__all__ = ["LegiblePath", "PlannerConfig", "plan_legible_path"]


@dataclass(frozen=True)
class PlannerConfig:
    """Constraints and search space of the legible path."""

    max_speed: float = DEFAULT_PACE.peak_speed
    """Peak end-effector speed, m/s (the minimum-jerk profile peaks at 1.875x its mean): the
    reference pace every path is re-timed to for the pace-fair score, 0.25."""
    min_duration: float = DEFAULT_PACE.min_duration
    """Shortest reach, s (1.5)."""
    hold: float = 0.5
    """Time spent still at the goal at the end, s."""
    min_height: float = 0.045
    """Least flange height above the table before the final approach, m (beta_2 is 0.03)."""
    approach_height: float = 0.05
    """The flange may go below ``min_height`` only within this distance of the goal, m."""
    max_height: float = 0.45
    """Highest the flange may go, m."""
    clearance: float = 0.08
    """Least projected distance to the distractor (beta_1), m; kept where reachable."""
    amplitudes: tuple[float, ...] = tuple(np.round(np.linspace(0.0, 0.24, 25), 3).tolist())
    """Bump amplitudes tried, m."""
    skews: tuple[float, ...] = (0.6, 0.8, 1.0)
    """Bump skews tried (exponent k)."""
    detour_cost: float = 0.4
    """Legibility given up per metre of extra path length."""
    beta: float = DEFAULT_BETA
    """Rationality of the observer model, per metre."""
    max_reach: float = 0.68
    """Farthest flange point from the shoulder (0, 0, 0.267), m."""
    combine: str = "mean"
    """For several observers: maximise the 'mean' of their legibilities or the 'min' (the
    worst-served observer's)."""


@dataclass(frozen=True)
class LegiblePath:
    """A timed end-effector path."""

    positions: NDArray[np.float64]
    """(T, 3) flange positions at the control rate, hold at the goal included."""
    dt: float
    """Seconds between samples."""
    amplitude: float
    """Chosen bump amplitude, m."""
    skew: float
    """Chosen bump skew."""
    normal: NDArray[np.float64]
    """World direction of the bump."""
    legibility: float
    """Dragan legibility of the path from the viewpoint (before the hold); for several
    viewpoints, their mean or minimum (``PlannerConfig.combine``)."""
    clearance: float
    """Least projected distance to the distractor, m (the least over the observers)."""
    legibility_per_view: tuple[float, ...] = ()
    """Dragan legibility from each viewpoint planned for, in their order."""


_SHOULDER = np.array([0.0, 0.0, 0.267])


def _bump_normal(
    start: NDArray, goal: NDArray, distractor: NDArray, viewpoint: Viewpoint
) -> NDArray[np.float64]:
    s2, g2, d2 = (viewpoint.project(p) for p in (start, goal, distractor))
    line = g2 - s2
    length = float(np.linalg.norm(line))
    if length < 1e-9:
        raise ValueError("start and goal coincide in the observer's image; nothing to plan")
    perp = np.array([-line[1], line[0]]) / length
    side = float(np.dot(d2 - s2, perp))
    # Away from the distractor; when it sits on the line, go up in the image (over it).
    on_line = abs(side) < 1e-6
    sign = (1.0 if perp[1] >= 0 else -1.0) if on_line else -math.copysign(1.0, side)
    n2 = sign * perp
    return n2[0] * viewpoint.right + n2[1] * viewpoint.up


def _resample(geo: NDArray, arc: NDArray, target: NDArray) -> NDArray[np.float64]:
    """Points of each path (C, S, 3) at the arc lengths ``target`` (C, N)."""
    return np.stack(
        [
            np.stack([np.interp(target[c], arc[c], geo[c, :, i]) for i in range(3)], axis=1)
            for c in range(geo.shape[0])
        ]
    )


def _normals(
    start: NDArray, goal: NDArray, distractor: NDArray, views: Sequence[Viewpoint]
) -> NDArray[np.float64]:
    """Candidate bump directions, (M, 3): each observer's own and, for several observers,
    blends of each pair (a bump up and sideways reads to the side and the top observer)."""
    own = [_bump_normal(start, goal, distractor, v) for v in views]
    blends = []
    for i in range(len(own)):
        for j in range(i + 1, len(own)):
            for w in _BLENDS:
                n = w * own[i] + (1.0 - w) * own[j]
                norm = float(np.linalg.norm(n))
                if norm > 1e-6:
                    blends.append(n / norm)
    return np.stack(own + blends)


_BLENDS = (0.25, 0.5, 0.75)


def plan_legible_path(
    start: ArrayLike,
    goal: ArrayLike,
    distractor: ArrayLike,
    viewpoint: Viewpoint | Sequence[Viewpoint],
    control_hz: float = 30.0,
    cfg: PlannerConfig | None = None,
) -> LegiblePath:
    """The most legible feasible candidate path from ``start`` to ``goal`` for ``viewpoint``.

    Given several viewpoints (observers watching together), the path is the one whose
    legibility combined over them (``cfg.combine``: their mean or their minimum) is best,
    among bumps in each observer's image plane and blends of them; it keeps clear of the
    distractor in every observer's projection where it can.
    """
    cfg = cfg or PlannerConfig()
    views = [viewpoint] if isinstance(viewpoint, Viewpoint) else list(viewpoint)
    if not views:
        raise ValueError("plan_legible_path needs at least one viewpoint")
    if cfg.combine not in ("mean", "min"):
        raise ValueError(f"PlannerConfig.combine {cfg.combine!r}: use 'mean' or 'min'")
    start, goal, distractor = (np.asarray(p, dtype=float) for p in (start, goal, distractor))
    normals = _normals(start, goal, distractor, views)
    amps = np.asarray(cfg.amplitudes, dtype=float)
    skews = np.asarray(cfg.skews, dtype=float)
    A, K = (m.reshape(-1) for m in np.meshgrid(amps, skews, indexing="ij"))
    # Every (amplitude, skew) for each bump direction; one direction for one observer.
    N = np.repeat(normals, len(A), axis=0)
    A, K = np.tile(A, len(normals)), np.tile(K, len(normals))

    # Dense geometric samples of every candidate: (C, S, 3).
    s = np.linspace(0.0, 1.0, 241)
    bump = np.sin(np.pi * s[None, :] ** K[:, None])
    geo = start + s[None, :, None] * (goal - start) + (A[:, None] * bump)[..., None] * N[:, None]
    seg = np.linalg.norm(np.diff(geo, axis=1), axis=2)
    arc = np.concatenate([np.zeros((len(A), 1)), np.cumsum(seg, axis=1)], axis=1)
    length = arc[:, -1]

    # Dragan legibility weighs normalised time, so candidates are compared on one sample
    # grid and only the winner is timed on the clock.
    grid = minimum_jerk(121)
    timed = _resample(geo, arc, grid[None, :] * length[:, None])

    goals = np.stack([goal, distractor])
    each = np.stack([np.asarray(dragan_legibility(timed, goals, v, beta=cfg.beta)) for v in views])
    legibility = each.mean(axis=0) if cfg.combine == "mean" else each.min(axis=0)

    # Constraints.
    z = geo[..., 2]
    near_goal = np.linalg.norm(geo - goal, axis=2) <= cfg.approach_height
    too_low = ((z < cfg.min_height) & ~near_goal).any(axis=1)
    too_high = (z > cfg.max_height).any(axis=1)
    too_far = (np.linalg.norm(geo - _SHOULDER, axis=2) > cfg.max_reach).any(axis=1)
    clearance = np.min(
        [np.linalg.norm(v.project(geo) - v.project(distractor), axis=2).min(axis=1) for v in views],
        axis=0,
    )
    feasible = ~(too_low | too_high | too_far)
    if not feasible.any():
        raise ValueError(
            f"no feasible legible path from {start.round(3).tolist()} to {goal.round(3).tolist()}"
            f" for viewpoint {', '.join(map(str, views))}: every candidate leaves the height or "
            "reach limits"
        )
    clear = feasible & (clearance >= cfg.clearance)
    pool = clear if clear.any() else feasible  # keep clear of the distractor where reachable
    objective = legibility - cfg.detour_cost * (length - length.min())
    objective = np.where(pool, objective, -np.inf)
    best = int(np.argmax(objective))

    duration = max(cfg.min_duration, 1.875 * float(length[best]) / cfg.max_speed)
    n = max(2, round(duration * control_hz) + 1)
    reach = _resample(
        geo[best : best + 1], arc[best : best + 1], minimum_jerk(n)[None] * length[best]
    )
    hold = np.repeat(goal[None, :], max(0, round(cfg.hold * control_hz)), axis=0)
    return LegiblePath(
        positions=np.concatenate([reach[0], hold]),
        dt=1.0 / control_hz,
        amplitude=float(A[best]),
        skew=float(K[best]),
        normal=N[best],
        legibility=float(legibility[best]),
        clearance=float(clearance[best]),
        legibility_per_view=tuple(float(v) for v in each[:, best]),
    )
