"""A motion watched by several observers at once: the multi-observer score, and the rows of
``legible-il eval --observer-sets``.

The multi-observer score of a motion is nothing but a set of single-observer scores: each
observer watches the same clip (:func:`legible_il.legibility.episode.score_episode`, unchanged) and
gives its own pace-fair score and Eq. 3 score; the set reports each of them, their mean and
their minimum (the worst-served observer), the pace-fair score first and Eq. 3 under
``eq3``. Pure NumPy.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from legible_il.legibility.episode import EpisodeLegibility, score_episode
from legible_il.legibility.observer import DEFAULT_OBSERVER, ObserverConfig
from legible_il.task.viewpoint import Viewpoint

__all__ = ["MultiObserverLegibility", "score_observers", "set_rows"]


@dataclass(frozen=True)
class MultiObserverLegibility:
    """One motion's clip watched from each of several viewpoints."""

    viewpoints: tuple[Viewpoint, ...]
    per_observer: tuple[EpisodeLegibility, ...]
    """Each observer's own scoring of the clip, in the order of ``viewpoints``."""

    @property
    def scores(self) -> tuple[float, ...]:
        """Each observer's Eq. 3 score."""
        return tuple(r.observer_score for r in self.per_observer)

    @property
    def pace_fair_scores(self) -> tuple[float, ...]:
        """Each observer's pace-fair score (the clip re-timed to the demonstrator's pace)."""
        return tuple(r.pace_fair_score for r in self.per_observer)

    @property
    def mean(self) -> float:
        return float(np.mean(self.scores))

    @property
    def min(self) -> float:
        return float(np.min(self.scores))

    def to_dict(self) -> dict[str, Any]:
        return {
            "observers": [str(v) for v in self.viewpoints],
            "scores": list(self.scores),
            "pace_fair_scores": list(self.pace_fair_scores),
            "mean": self.mean,
            "min": self.min,
            "per_observer": {
                str(v): r.to_dict() for v, r in zip(self.viewpoints, self.per_observer, strict=True)
            },
        }


def score_observers(
    path: ArrayLike,
    goal: ArrayLike,
    distractor: ArrayLike,
    viewpoints: Sequence[Viewpoint | str],
    dt: float,
    observer: ObserverConfig = DEFAULT_OBSERVER,
) -> MultiObserverLegibility:
    """Score one flange path (T, 3) for a set of observers: each one's single score."""
    views = tuple(v if isinstance(v, Viewpoint) else Viewpoint.parse(v) for v in viewpoints)
    if not views:
        raise ValueError("score_observers needs at least one viewpoint")
    per = tuple(score_episode(path, goal, distractor, v, dt, observer) for v in views)
    return MultiObserverLegibility(views, per)


def _stat(values: list[float]) -> dict[str, float | None]:
    if not values:
        return {"mean": None, "sem": None}
    sem = float(np.std(values, ddof=1) / math.sqrt(len(values))) if len(values) > 1 else None
    return {"mean": float(np.mean(values)), "sem": sem}


def set_rows(
    label: str,
    views: Sequence[Viewpoint],
    joint: list[MultiObserverLegibility],
    alone: dict[str, list[MultiObserverLegibility]],
) -> dict[str, Any]:
    """One observer set's entry of eval.json, on the pace-fair score (the same on Eq. 3
    under ``eq3``).

    ``joint``: per scene, the motion produced for the whole set, scored by every observer;
    ``alone[str(v)]``: per scene (the same scenes), the motion produced for ``v`` alone,
    scored by every observer. Scores average the episodes where the motion arrived (the
    headline rule); ``given_up`` is how much of the score of the motion made for an observer
    alone that observer loses when the motion is made for the set instead.
    """
    arrived = [m.per_observer[0].clip.arrived for m in joint]
    return {
        "observers": label,
        "n": len(joint),
        "success_rate": float(np.mean(arrived)) if arrived else 0.0,
        "score": "pace_fair",
        **_summary(views, joint, alone, lambda m: m.pace_fair_scores),
        "eq3": _summary(views, joint, alone, lambda m: m.scores),
    }


def _summary(
    views: Sequence[Viewpoint],
    joint: list[MultiObserverLegibility],
    alone: dict[str, list[MultiObserverLegibility]],
    scores: Callable[[MultiObserverLegibility], tuple[float, ...]],
) -> dict[str, Any]:
    ok = [m for m in joint if m.per_observer[0].clip.arrived]
    per_observer = {}
    for i, v in enumerate(views):
        own = [scores(m)[i] for m in alone[str(v)] if m.per_observer[i].clip.arrived]
        mine = [scores(m)[i] for m in ok]
        others = {
            str(u): _stat([scores(m)[i] for m in alone[str(u)] if m.per_observer[i].clip.arrived])
            for u in views
            if str(u) != str(v)
        }
        a, b = _stat(mine)["mean"], _stat(own)["mean"]
        per_observer[str(v)] = {
            "for_the_set": _stat(mine),
            "for_this_observer_alone": _stat(own),
            "for_another_observer_alone": others,
            "given_up": (b - a) / b if a is not None and b else None,
        }
    arrived_alone = {
        u: [m for m in ms if m.per_observer[0].clip.arrived] for u, ms in alone.items()
    }
    return {
        "mean": _stat([float(np.mean(scores(m))) for m in ok]),
        "min": _stat([float(np.min(scores(m))) for m in ok]),
        "per_observer": per_observer,
        "alone": {
            str(u): {
                "success_rate": float(np.mean([m.per_observer[0].clip.arrived for m in alone[u]])),
                "mean": _stat([float(np.mean(scores(m))) for m in ms]),
                "min": _stat([float(np.min(scores(m))) for m in ms]),
            }
            for u, ms in arrived_alone.items()
        },
    }
