"""The pace-fair legibility score: Eq. 3 on the clip's path re-timed to one reference pace.

Eq. 3 scores ``(t_video - t_pause) / t_video``: the same path played faster leaves a fixed
tail (the hold after arrival, the observer's reaction time) a larger or smaller share of the
clip, so it scores differently though nothing about its legibility changed. Measured on
one straight path (reaction time 0): 0.340 at 8 s, 0.459 at 2 s, 0.773 at 0.3 s. A policy
must not look more legible merely by moving faster or slower, so every legibility number is
printed beside its pace-fair counterpart:

- take the path the arm moved along: from the start to arrival, and on to the goal's reach
  point (the last 3 cm or less, as the demonstrator's plan ends), or the whole path when it
  never arrives (:mod:`legible_il.legibility.clip`);
- re-time that path along its 3D arc length with the scripted demonstrator's profile: a
  minimum-jerk reach peaking at :attr:`Pace.peak_speed` (0.25 m/s), lasting at least
  :attr:`Pace.min_duration` (1.5 s), sampled every :attr:`Pace.dt`; pauses, hesitations and
  the speed it was played at are gone, the way it went is kept;
- cut it like every clip: at arrival plus :data:`HOLD_AFTER_ARRIVAL`;
- let the same observer watch it (its reaction time included) and score Eq. 3.

Why this one, rather than scoring the pause by the share of the path's length left: the
observer's reaction time is in seconds, so a length-based score still needs a pace to turn it
into a distance; re-timing makes the observer watch a clip of the pace the paper's people
watched and the demonstrations were recorded at, so the scripted demonstrator's own clips
score (nearly) the same both ways, and the study can show people the very clip scored.
The score depends on the path alone: the same path at any speed gets the same pace-fair
score. Pure NumPy.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from legible_il.legibility.clip import ARRIVAL_RADIUS, HOLD_AFTER_ARRIVAL, clip_of

__all__ = ["DEFAULT_PACE", "Pace", "minimum_jerk", "retime", "retime_with"]


@dataclass(frozen=True)
class Pace:
    """The reference pace every path is re-timed to: the scripted demonstrator's."""

    peak_speed: float = 0.25
    """Peak flange speed of the minimum-jerk profile, m/s (``PlannerConfig.max_speed``)."""
    min_duration: float = 1.5
    """Shortest reach, s (``PlannerConfig.min_duration``)."""
    dt: float = 1.0 / 30.0
    """Seconds between the re-timed samples (the recordings' 30 fps)."""

    def duration(self, length: float) -> float:
        """Seconds the reference pace takes for a path of ``length`` metres: a minimum-jerk
        profile peaks at 1.875 times its mean speed."""
        return max(self.min_duration, 1.875 * length / self.peak_speed)


DEFAULT_PACE = Pace()


def minimum_jerk(n: int) -> NDArray[np.float64]:
    """The share of the way covered at ``n`` evenly spaced moments of a minimum-jerk
    movement, from 0 to 1."""
    u = np.linspace(0.0, 1.0, n)
    return u**3 * (10.0 - 15.0 * u + 6.0 * u**2)


def retime(
    path: ArrayLike,
    goal: ArrayLike,
    dt: float,
    pace: Pace = DEFAULT_PACE,
    *,
    radius: float = ARRIVAL_RADIUS,
    hold: float = HOLD_AFTER_ARRIVAL,
) -> NDArray[np.float64]:
    """The recorded flange path (T, 3), ``dt`` s apart, as it moves at the reference pace:
    (N, 3) positions ``pace.dt`` apart, the hold after arrival included when it arrives.

    Raises:
        ValueError: for a path of fewer than 2 samples or a non-positive ``dt``.
    """
    return retime_with(path, None, goal, dt, pace, radius=radius, hold=hold)[0]


def retime_with(
    path: ArrayLike,
    carried: ArrayLike | None,
    goal: ArrayLike,
    dt: float,
    pace: Pace = DEFAULT_PACE,
    *,
    radius: float = ARRIVAL_RADIUS,
    hold: float = HOLD_AFTER_ARRIVAL,
) -> tuple[NDArray[np.float64], NDArray[np.float64] | None]:
    """:func:`retime`, and ``carried`` (T, K) values recorded with the path (the joint
    angles, for rendering the re-timed clip) moved along with it: interpolated at the same
    points of the path. Past arrival, where the re-timed path runs on to the goal's reach
    point, they are the last recorded values (where the arm ended up)."""
    p = np.asarray(path, dtype=np.float64)
    g = np.asarray(goal, dtype=np.float64)
    c = None if carried is None else np.asarray(carried, dtype=np.float64).reshape(len(p), -1)
    arrival = clip_of(p, g, dt, radius=radius, hold=hold).arrival  # validates the path
    # An arriving reach is timed as one movement to the goal itself, like the demonstrator's
    # plan, and then cut like any clip; what it did after arrival is not watched.
    moving = p if arrival is None else np.concatenate([p[: arrival + 1], g[None]])
    along = c if c is None or arrival is None else np.concatenate([c[: arrival + 1], c[-1:]])
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(moving, axis=0), axis=1))])
    length = float(arc[-1])
    if len(moving) < 2 or length <= 1e-9:  # it never moved: the start, held
        n = max(2, round(pace.min_duration / pace.dt) + 1)
        return (
            np.repeat(moving[:1], n, axis=0),
            None if along is None else np.repeat(along[:1], n, axis=0),
        )
    n = max(2, round(pace.duration(length) / pace.dt) + 1)
    s = length * minimum_jerk(n)
    # The arc length is non-decreasing; repeated values (the arm still) interpolate to the
    # first of them, which is where the arm stood.
    keep = np.concatenate([[True], np.diff(arc) > 0])

    def at(values: NDArray[np.float64]) -> NDArray[np.float64]:
        cols = values[keep]
        return np.stack([np.interp(s, arc[keep], cols[:, d]) for d in range(cols.shape[1])], 1)

    out, out_carried = at(moving), None if along is None else at(along)
    if arrival is not None:
        cut = clip_of(out, g, pace.dt, radius=radius, hold=hold)
        out = cut.take(out)
        out_carried = None if out_carried is None else cut.take(out_carried)
    return out, out_carried
