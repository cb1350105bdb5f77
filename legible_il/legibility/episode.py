"""Score one recorded episode as an observer watches it: the function every command calls.

``score``, ``eval`` (rollouts and datasets), ``dataset info``, the panel's final verdict, the
Hub cards and the study clips all score an episode with :func:`score_episode`: cut the
recording to its clip (:func:`legible_il.legibility.clip.clip_of`), then let the automatic observer
(:mod:`legible_il.legibility.observer`) watch it from a viewpoint. So the same motion gets the same
numbers from every command. Beside Eq. 3 it gives the pace-fair score: the same observer
watching the clip's path re-timed to the reference pace (:mod:`legible_il.legibility.pace`), which
no re-timing of the same path can change. Pure NumPy.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from legible_il.legibility.clip import Clip, clip_of
from legible_il.legibility.metrics import score_trajectories
from legible_il.legibility.observer import DEFAULT_OBSERVER, ObserverConfig
from legible_il.legibility.pace import DEFAULT_PACE, Pace, retime
from legible_il.task.viewpoint import Viewpoint

__all__ = ["GUESS_NAMES", "EpisodeLegibility", "score_episode"]

GUESS_NAMES = {0: "goal", 1: "distractor"}
"""What the observer's guess index means in a goal-and-distractor scene."""


@dataclass(frozen=True)
class EpisodeLegibility:
    """One episode's clip, watched from one viewpoint by one observer."""

    clip: Clip
    observer_score: float
    """Eq. 3: (t_video - t_pause) / t_video for a right guess, else 0."""
    t_pause: float | None
    """Seconds into the clip at which the observer paused; None if it never did."""
    guess: int
    """0 the goal, 1 the distractor, -1 no pause ("not sure")."""
    dragan_legibility: float
    min_clearance: float
    """Least image-plane distance from the clip's path to the distractor, m."""
    path_length: float
    """3D length of the clip's path, m."""
    posterior: NDArray[np.float64] = field(repr=False)
    """P(goal) after each sample of the clip."""
    pace_fair_score: float = math.nan
    """Eq. 3 on the clip's path re-timed to the reference pace (:mod:`legible_il.legibility.pace`):
    the same path at any speed scores the same."""
    pace_fair_guess: int = -1
    """The observer's guess on the re-timed clip: 0 the goal, 1 the distractor, -1 none."""

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready (None, never NaN): the clip, the observer's answer and the measures."""
        return {
            "pace_fair_score": self.pace_fair_score,
            "pace_fair_guess": GUESS_NAMES.get(self.pace_fair_guess),
            "observer_score": self.observer_score,
            "t_pause": self.t_pause,
            "guess": GUESS_NAMES.get(self.guess),
            "dragan_legibility": self.dragan_legibility,
            "min_clearance": self.min_clearance,
            "path_length": self.path_length,
            **self.clip.to_dict(),
        }


def score_episode(
    path: ArrayLike,
    goal: ArrayLike,
    distractor: ArrayLike,
    viewpoint: Viewpoint | str,
    dt: float,
    observer: ObserverConfig = DEFAULT_OBSERVER,
    pace: Pace = DEFAULT_PACE,
) -> EpisodeLegibility:
    """Cut the flange path (T, 3), ``dt`` s apart, to its clip and score it from ``viewpoint``.

    Raises:
        ValueError: for a malformed path, a non-positive ``dt`` or invalid observer parameters.
    """
    p = np.asarray(path, dtype=np.float64)
    g = np.asarray(goal, dtype=np.float64)
    clip = clip_of(p, g, dt)
    watched = clip.take(p)
    goals = np.stack([g, np.asarray(distractor, dtype=np.float64)])
    r = score_trajectories(watched, goals, viewpoint, dt, observer=observer)
    t_pause = float(r["t_pause"])
    fair = score_trajectories(retime(p, g, dt, pace), goals, viewpoint, pace.dt, observer=observer)
    return EpisodeLegibility(
        clip=clip,
        observer_score=float(r["observer_score"]),
        t_pause=t_pause if math.isfinite(t_pause) else None,
        guess=int(r["guess"]),
        dragan_legibility=float(r["dragan_legibility"]),
        min_clearance=float(r["min_clearance"]),
        path_length=float(r["path_length"]),
        posterior=np.asarray(r["posterior"])[:, 0],
        pace_fair_score=float(fair["observer_score"]),
        pace_fair_guess=int(fair["guess"]),
    )
