"""Automatic evaluation of reaching trajectories: viewpoint-based legibility and geometry.

:mod:`legible_il.eval.legibility` holds the pure NumPy scores (re-exported here);
:mod:`legible_il.eval.score` is the ``score`` command's plain function.
"""

from legible_il.eval.legibility import (
    DEFAULT_BETA,
    DEFAULT_CONFIDENCE,
    DEFAULT_GOAL_RADIUS,
    TRUE_GOAL,
    ObserverResult,
    dragan_legibility,
    goal_posterior,
    height_profile,
    height_range,
    min_clearance,
    observer_score,
    path_length,
    score_trajectories,
    time_to_goal,
)

__all__ = [
    "DEFAULT_BETA",
    "DEFAULT_CONFIDENCE",
    "DEFAULT_GOAL_RADIUS",
    "TRUE_GOAL",
    "ObserverResult",
    "dragan_legibility",
    "goal_posterior",
    "height_profile",
    "height_range",
    "min_clearance",
    "observer_score",
    "path_length",
    "score_trajectories",
    "time_to_goal",
]
