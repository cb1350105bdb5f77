"""The automatic observer and its legibility metrics: the project's verdicts, on the ground floor.

:mod:`~legible_il.legibility.metrics` holds the pure NumPy scores (the goal posterior of an
observer watching from a viewpoint, Dragan legibility, clearance, time to goal),
:mod:`~legible_il.legibility.observer` the automatic observer (Eq. 3) and its parameters,
:mod:`~legible_il.legibility.clip` the clip of an episode that every command watches,
:mod:`~legible_il.legibility.pace` the shared pace that the pace-fair score re-times a path to,
:mod:`~legible_il.legibility.motion` an episode's speeds against the arm's limits,
:mod:`~legible_il.legibility.episode` the one function that scores an episode with them all,
and :mod:`~legible_il.legibility.results` the result types. Everything here imports only
``task`` (viewpoints) and ``arm`` (the limits) below it; the commands that use it (eval,
score, the panel, the study, RL's reward) live above.
"""

from legible_il.legibility.clip import ARRIVAL_RADIUS, HOLD_AFTER_ARRIVAL, Clip, clip_of
from legible_il.legibility.episode import EpisodeLegibility, score_episode
from legible_il.legibility.metrics import (
    DEFAULT_BETA,
    DEFAULT_GOAL_RADIUS,
    TRUE_GOAL,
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
from legible_il.legibility.observer import (
    DEFAULT_OBSERVER,
    ObserverConfig,
    ObserverResult,
    load_observer,
)

__all__ = [
    "ARRIVAL_RADIUS",
    "DEFAULT_BETA",
    "DEFAULT_GOAL_RADIUS",
    "DEFAULT_OBSERVER",
    "HOLD_AFTER_ARRIVAL",
    "TRUE_GOAL",
    "Clip",
    "EpisodeLegibility",
    "ObserverConfig",
    "ObserverResult",
    "clip_of",
    "dragan_legibility",
    "goal_posterior",
    "height_profile",
    "height_range",
    "load_observer",
    "min_clearance",
    "observer_score",
    "path_length",
    "score_episode",
    "score_trajectories",
    "time_to_goal",
]
