"""How much a source's motion depends on the viewpoint it is told: the paper's claim that a
viewpoint-aware policy *adapts* its motion to where the observer stands.

On the same scene, the path told one viewpoint and the path told another are compared point
by point after both are re-sampled at the same fractions of their own length (so that the
pace, which the pace-fair score already takes out, does not count): the mean distance in 3D
and in each viewpoint's image plane. A source that ignores the viewpoint (the straight-line
control) scores 0; the scripted demonstrator, which rises for the side observer and swerves
for the top one, scores centimetres. ``eval --cross-view`` reports it beside the Mix drop.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["SAMPLES", "adaptation", "path_distance", "resample"]

SAMPLES = 50
"""Points along each path at which two paths are compared."""


def resample(path: ArrayLike, samples: int = SAMPLES) -> NDArray[np.float64]:
    """``samples`` points at equal fractions of the path's own length (its start repeated for
    a path that never moves)."""
    p = np.asarray(path, dtype=float)
    steps = np.linalg.norm(np.diff(p, axis=0), axis=-1)
    along = np.concatenate([[0.0], np.cumsum(steps)])
    if along[-1] <= 1e-12:
        return np.repeat(p[:1], samples, axis=0)
    at = np.linspace(0.0, along[-1], samples)
    return np.stack([np.interp(at, along, p[:, k]) for k in range(p.shape[1])], axis=1)


def path_distance(a: ArrayLike, b: ArrayLike, samples: int = SAMPLES) -> float:
    """Mean distance between two paths (any dimension) at the same fractions of their length."""
    return float(np.linalg.norm(resample(a, samples) - resample(b, samples), axis=-1).mean())


def _stat(values: Sequence[float]) -> dict[str, float]:
    v = np.asarray(values, dtype=float)
    sem = float(v.std(ddof=1) / np.sqrt(len(v))) if len(v) > 1 else 0.0
    return {"mean": round(float(v.mean()), 5), "sem": round(sem, 5)}


def adaptation(pairs: Sequence[tuple[ArrayLike, ArrayLike]], first: Any, second: Any) -> dict:
    """The paths told ``first`` and told ``second`` (viewpoints) on the same scenes, one pair
    a scene: the number of scenes, the mean 3D distance and the mean distance in each of the
    two viewpoints' image planes, m (mean ± sem over scenes)."""
    if not pairs:
        raise ValueError("adaptation needs at least one scene told both viewpoints")
    told = [(np.asarray(a, dtype=float), np.asarray(b, dtype=float)) for a, b in pairs]
    return {
        "told": [str(first), str(second)],
        "scenes": len(told),
        "path_distance_m": _stat([path_distance(a, b) for a, b in told]),
        "image_distance_m": {
            str(view): _stat([path_distance(view.project(a), view.project(b)) for a, b in told])
            for view in (first, second)
        },
    }
