"""Automatic legibility scores for reaching trajectories, seen from an observer's viewpoint.

Legibility follows Dragan, Lee and Srinivasa (2013), computed, as in Nikolaidis et al. (2016),
on the trajectory and the goals projected orthographically into the observer's image plane
(:meth:`legible_il.task.viewpoint.Viewpoint.project`). The observer infers the goal from the
path seen so far::

    P(G | xi_{S->Q})  ∝  exp(-C(xi_{S->Q}) - V_G(Q)) / exp(-V_G(S)) * P(G)

    Legibility(xi) = ∫ P(G* | xi_{S->xi(t)}) f(t) dt / ∫ f(t) dt,   f(t) = T - t

with the cost of a path its length in the image plane times ``beta`` (``C = beta * length``)
and ``V_G(q) = beta * |q - G|``, the cost of the straight line from ``q`` to ``G`` in the plane.
``beta`` is the observer's rationality (an inverse temperature, per metre): 5 cm of detour
away from a goal makes it ``e`` times less likely. The default, 20 per metre, moves the
posterior clearly over a 30-50 cm reach: heading straight for one of two goals 20 cm apart
at 40 cm gives it about 0.7 half way and 0.98 at the end.

Because the path's own cost is common to every goal, it cancels in the normalisation: the
posterior after a sample depends only on where the path started and where it is now (in the
image plane), not on the way it came. A detour therefore helps exactly while it lasts, and a
path that stops at a distractor lying on the straight line to the goal stays ambiguous: this
observer has no notion of stopping.

Conventions. ``paths`` are world end-effector positions of shape (B, T, 3), or (T, 3) for one
trajectory, sampled every ``dt`` seconds. ``goals`` are candidate goal positions of shape
(B, K, 3), or (K, 3) shared by every trajectory; index 0 is the true goal, the others
(index 1 in the usual two-object scene) are distractors; K >= 2. Outputs carry the batch
shape of the inputs: (B, ...) when either input has a batch axis, no batch axis (a 0-d array
for per-trajectory numbers) when neither has. ``viewpoint`` is a :class:`Viewpoint`, or
its command-line text (``top``, ``side``, ``AZ,EL``). Everything is vectorised over batch and
time: no Python loop runs per trajectory or per sample.

The automatic observer that turns the posterior into an Eq. 3 score (pause, guess) is
:mod:`legible_il.legibility.observer`; what part of an episode it watches is
:mod:`legible_il.legibility.clip`. Pure NumPy: no torch, MuJoCo or plotting import.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from legible_il.legibility.observer import (
    DEFAULT_OBSERVER,
    TRUE_GOAL,
    ObserverConfig,
    ObserverResult,
    watch,
)
from legible_il.task.viewpoint import Viewpoint

__all__ = [
    "DEFAULT_BETA",
    "DEFAULT_GOAL_RADIUS",
    "DEFAULT_OBSERVER",
    "TRUE_GOAL",
    "ObserverConfig",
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

DEFAULT_BETA = DEFAULT_OBSERVER.beta
"""Observer rationality, per metre of image-plane path: 5 cm of detour costs a factor ``e``."""
DEFAULT_GOAL_RADIUS = 0.03
"""Distance to the true goal, metres, at which a reach counts as arrived (3 cm: gripper size)."""

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


# -- validation ------------------------------------------------------------------------------


def _as_float_array(name: str, value: ArrayLike, expected: str) -> FloatArray:
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(
            f"{name} could not be read as numbers ({exc}); expected {expected}"
        ) from None
    return arr


def _check_finite(name: str, arr: FloatArray) -> None:
    bad = ~np.isfinite(arr)
    if bad.any():
        first = tuple(int(i) for i in np.argwhere(bad)[0])
        raise ValueError(
            f"{name} has {int(bad.sum())} NaN or infinite value(s), the first at index {first} "
            f"(value {arr[first]}); every coordinate must be a finite number of metres"
        )


def _check_positive(name: str, value: float) -> float:
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not (math.isfinite(out) and out > 0.0):
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    return out


def _prepare_paths(paths: ArrayLike) -> FloatArray:
    expected = "shape (T, 3) or (B, T, 3): T >= 2 samples of (x, y, z) in metres"
    p = _as_float_array("paths", paths, expected)
    if p.ndim not in (2, 3) or p.shape[-1] != 3:
        raise ValueError(f"paths has shape {p.shape}; expected {expected}")
    if p.shape[-2] < 2:
        raise ValueError(
            f"paths has shape {p.shape}: only {p.shape[-2]} sample(s) per trajectory; "
            "expected at least 2 (a start and one more sample)"
        )
    _check_finite("paths", p)
    return p


def _prepare(paths: ArrayLike, goals: ArrayLike) -> tuple[FloatArray, FloatArray, bool]:
    """Validated (B, T, 3) paths, (B, K, 3) goals, and whether the caller passed a batch."""
    p = _prepare_paths(paths)
    expected = "shape (K, 3) or (B, K, 3) with K >= 2 (index 0 the true goal, then distractors)"
    g = _as_float_array("goals", goals, expected)
    if g.ndim not in (2, 3) or g.shape[-1] != 3:
        raise ValueError(f"goals has shape {g.shape}; expected {expected}")
    if g.shape[-2] < 2:
        raise ValueError(
            f"goals has shape {g.shape}: only {g.shape[-2]} goal(s); expected {expected}"
        )
    _check_finite("goals", g)
    batched = p.ndim == 3 or g.ndim == 3
    if p.ndim == 3 and g.ndim == 3 and p.shape[0] != g.shape[0]:
        raise ValueError(
            f"paths has {p.shape[0]} trajectories (shape {p.shape}) but goals has {g.shape[0]} "
            f"goal sets (shape {g.shape}); give one goal set per trajectory, or one (K, 3) set "
            "for all"
        )
    b = p.shape[0] if p.ndim == 3 else (g.shape[0] if g.ndim == 3 else 1)
    # broadcast_to makes views: shared goals or a shared path cost no copies.
    p3 = np.broadcast_to(p if p.ndim == 3 else p[None], (b, *p.shape[-2:]))
    g3 = np.broadcast_to(g if g.ndim == 3 else g[None], (b, *g.shape[-2:]))
    return p3, g3, batched


def _as_viewpoint(viewpoint: Viewpoint | str) -> Viewpoint:
    # ViewpointError is a ValueError, like every other input error here.
    return Viewpoint.parse(viewpoint) if isinstance(viewpoint, str) else viewpoint


def _prior(prior: ArrayLike | None, b: int, k: int) -> FloatArray:
    """(B, K) prior, normalised to sum to 1 over the goals."""
    if prior is None:
        return np.full((b, k), 1.0 / k)
    expected = f"shape ({k},) or ({b}, {k}): non-negative weights, not all zero, one per goal"
    pr = _as_float_array("prior", prior, expected)
    if pr.shape not in ((k,), (b, k)):
        raise ValueError(f"prior has shape {pr.shape}; expected {expected}")
    _check_finite("prior", pr)
    total = pr.sum(axis=-1, keepdims=True)
    if (pr < 0).any() or (total <= 0).any():
        raise ValueError(f"prior {pr.tolist()} is invalid; expected {expected}")
    return np.broadcast_to(pr / total, (b, k))


def _coords(points: FloatArray) -> list[FloatArray]:
    """The D coordinates of (B, N, D) points as contiguous (B, 1, N) arrays."""
    return [np.ascontiguousarray(points[..., d])[:, None, :] for d in range(points.shape[-1])]


def _pairwise_dist(points: FloatArray, targets: FloatArray) -> FloatArray:
    """Distances from (B, T, D) points to (B, K, D) targets, goal-major: (B, K, T)."""
    # Goal-major, one coordinate at a time: every operation runs along contiguous time, about
    # twice as fast as broadcasting (B, T, K, D) (D is 2 or 3: the loop is not over data).
    sq = np.zeros((points.shape[0], targets.shape[1], points.shape[1]))
    for d, x in enumerate(_coords(points)):
        diff = x - targets[:, :, d, None]
        diff *= diff
        sq += diff
    return np.sqrt(sq, out=sq)


def _norm(v: FloatArray) -> FloatArray:
    """Euclidean norm over the last axis (einsum: faster than np.linalg.norm here)."""
    return np.sqrt(np.einsum("...d,...d->...", v, v))


def _unbatch[S: np.generic](arr: NDArray[S], batched: bool) -> NDArray[S]:
    return arr if batched else arr.reshape(arr.shape[1:])


# -- cores on validated (B, T, 3) / (B, K, 3) arrays -------------------------------------------
# The posterior is kept goal-major, (B, K, T), inside this module (see _pairwise_dist) and
# transposed to (B, T, K) only when returned.


def _posterior(p2: FloatArray, g2: FloatArray, beta: float, prior: FloatArray) -> FloatArray:
    """Goal-major posterior (B, K, T) from image-plane paths (B, T, 2) and goals (B, K, 2)."""
    dist = _pairwise_dist(p2, g2)
    # log P(G | xi_{S->Q}) = beta * (|S - G| - |Q - G|) + log P(G) + const. The path cost
    # C(xi_{S->Q}) = beta * length is the same for every goal and cancels in the normalisation.
    with np.errstate(divide="ignore"):  # a prior of 0 gives log 0 = -inf: an impossible goal
        log_prior = np.log(prior)
    logits = beta * (dist[:, :, :1] - dist) + log_prior[:, :, None]
    # logsumexp: subtracting the maximum over goals keeps exp() in range for any beta and scale.
    logits -= logits.max(axis=1, keepdims=True)
    post = np.exp(logits, out=logits)
    post /= post.sum(axis=1, keepdims=True)
    # At t = 0 the observer has seen nothing: the prior, exactly (not up to rounding).
    post[:, :, 0] = prior
    return post


def _time_major(post: FloatArray) -> FloatArray:
    return np.ascontiguousarray(post.transpose(0, 2, 1))


def _legibility(post: FloatArray) -> FloatArray:
    n = post.shape[2]
    # Trapezoid rule on samples t_i = i dt with f(t_i) = (n - 1 - i) dt; dt cancels in the ratio.
    w = np.arange(n - 1, -1, -1, dtype=np.float64)
    w[0] *= 0.5  # w[-1] is already 0: f(T) = 0
    w /= w.sum()  # = (n - 1)^2 / 2, the exact ∫ f dt / dt^2
    return post[:, TRUE_GOAL, :] @ w


def _clearance(p2: FloatArray, g2: FloatArray) -> FloatArray:
    # Distance from each image-plane path segment to each distractor, then the minimum: a
    # segment test, so a path sampled coarsely cannot jump over a distractor unnoticed.
    # Goal-major (B, K-1, T-1) arrays, one coordinate at a time, as in _pairwise_dist.
    xs = _coords(p2)
    a = [x[:, :, :-1] for x in xs]
    ab = [x[:, :, 1:] - x[:, :, :-1] for x in xs]
    ad = [g2[:, 1:, d, None] - a_d for d, a_d in enumerate(a)]
    ab2 = np.zeros_like(ab[0])
    dot = np.zeros_like(ad[0])
    for ad_d, ab_d in zip(ad, ab, strict=True):
        ab2 += ab_d * ab_d
        dot += ad_d * ab_d
    # Parameter of the closest point on each segment; zero-length segments use their start.
    s = np.divide(dot, ab2, out=np.zeros_like(dot), where=np.broadcast_to(ab2 > 0, dot.shape))
    np.clip(s, 0.0, 1.0, out=s)
    off2 = np.zeros_like(dot)
    for ad_d, ab_d in zip(ad, ab, strict=True):
        off2 += (ad_d - s * ab_d) ** 2
    return np.sqrt(off2.min(axis=(1, 2)))


def _length(p: FloatArray) -> FloatArray:
    return _norm(np.diff(p, axis=-2)).sum(axis=-1)


def _time_to_goal(p: FloatArray, g: FloatArray, dt: float, radius: float) -> FloatArray:
    near = _pairwise_dist(p, g[:, TRUE_GOAL : TRUE_GOAL + 1, :])[:, 0, :] <= radius
    return np.where(near.any(axis=1), np.argmax(near, axis=1) * dt, np.nan)


# -- public API ------------------------------------------------------------------------------


def _posterior_of(
    paths: ArrayLike,
    goals: ArrayLike,
    viewpoint: Viewpoint | str,
    beta: float,
    prior: ArrayLike | None,
) -> tuple[FloatArray, bool]:
    """Validated inputs to the projected posterior (batch-major) and whether it was batched."""
    p, g, batched = _prepare(paths, goals)
    vp = _as_viewpoint(viewpoint)
    b, k = g.shape[:2]
    beta = _check_positive("beta", beta)
    return _posterior(vp.project(p), vp.project(g), beta, _prior(prior, b, k)), batched


def goal_posterior(
    paths: ArrayLike,
    goals: ArrayLike,
    viewpoint: Viewpoint | str,
    *,
    beta: float = DEFAULT_BETA,
    prior: ArrayLike | None = None,
) -> FloatArray:
    """The observer's posterior over goals after each sample, shape (B, T, K).

    Computed on the path and goals projected into ``viewpoint``'s image plane:
    ``P(G | xi_{0..t}) ∝ exp(beta * (|S - G| - |xi(t) - G|)) * P(G)``, which is Dragan's
    ``exp(-C - V_G(Q)) / exp(-V_G(S)) P(G)`` with length costs (the path's own cost cancels).

    Args:
        paths: end-effector positions, (B, T, 3) or (T, 3), metres.
        goals: candidate goals, (B, K, 3) or (K, 3); index 0 the true goal.
        viewpoint: the observer, or its text ('top', 'side', 'AZ,EL').
        beta: rationality, per metre of image-plane path (> 0).
        prior: (K,) or (B, K) non-negative weights (normalised here); uniform by default.

    Returns:
        Posteriors whose rows sum to 1 and whose first row is the prior. Evaluated in log
        space, so it neither overflows nor returns NaN for any beta or scale.

    Raises:
        ValueError: for badly shaped or non-finite inputs, or a non-positive ``beta``.
    """
    post, batched = _posterior_of(paths, goals, viewpoint, beta, prior)
    return _unbatch(_time_major(post), batched)


def dragan_legibility(
    paths: ArrayLike,
    goals: ArrayLike,
    viewpoint: Viewpoint | str,
    *,
    beta: float = DEFAULT_BETA,
    prior: ArrayLike | None = None,
) -> FloatArray:
    """Dragan's legibility, ``∫ P(G* | xi_{0..t}) f(t) dt / ∫ f(t) dt`` with ``f(t) = T - t``.

    The integral over the samples is the trapezoid rule (exact for ``∫ f``), so early
    samples weigh most and the last weighs nothing. In [0, 1]; shape (B,).
    Arguments as for :func:`goal_posterior`.
    """
    post, batched = _posterior_of(paths, goals, viewpoint, beta, prior)
    return _unbatch(_legibility(post), batched)


def _observer_of(observer: ObserverConfig, k: int) -> ObserverConfig:
    if not isinstance(observer, ObserverConfig):
        raise ValueError(f"observer must be an ObserverConfig, got {type(observer).__name__}")
    return observer.validate(k)


def observer_score(
    paths: ArrayLike,
    goals: ArrayLike,
    viewpoint: Viewpoint | str,
    dt: float,
    *,
    observer: ObserverConfig = DEFAULT_OBSERVER,
    prior: ArrayLike | None = None,
) -> ObserverResult:
    """The automatic observer's answer to each clip, scored like the human study's Eq. 3.

    It watches the clip online and pauses ``observer.reaction_time`` after the first sample
    at which its posterior for one object reaches ``observer.threshold``; it guesses that
    object; the score is ``(t_video - t_pause) / t_video`` for a right guess, 0 for a wrong
    one or none (see :mod:`legible_il.legibility.observer`). ``paths`` are the clips as watched
    (:func:`legible_il.legibility.clip.clip_of` makes them from recordings): ``t_video`` is
    ``dt * (n_samples - 1)``.

    Args:
        dt: seconds between samples (> 0).
        observer: beta, threshold (> 1/K) and reaction time.
        Other arguments as for :func:`goal_posterior` (whose ``beta`` is ``observer.beta``).

    Returns:
        ``ObserverResult(score, t_pause, guess)``, each of shape (B,): t_pause in seconds
        (NaN where it never paused), guess an index into ``goals`` (-1 where it never paused).
    """
    dt = _check_positive("dt", dt)
    p, g, batched = _prepare(paths, goals)
    b, k = g.shape[:2]
    observer = _observer_of(observer, k)
    vp = _as_viewpoint(viewpoint)
    post = _posterior(vp.project(p), vp.project(g), observer.beta, _prior(prior, b, k))
    res = watch(post, dt, observer)
    return ObserverResult(
        score=_unbatch(res.score, batched),
        t_pause=_unbatch(res.t_pause, batched),
        guess=_unbatch(res.guess, batched),
    )


def min_clearance(paths: ArrayLike, goals: ArrayLike, viewpoint: Viewpoint | str) -> FloatArray:
    """Smallest image-plane distance from the path (as line segments) to any distractor, (B,).

    Distractors are ``goals[..., 1:, :]``; with one distractor this is the distance to it.
    """
    p, g, batched = _prepare(paths, goals)
    vp = _as_viewpoint(viewpoint)
    out = _clearance(vp.project(p), vp.project(g))
    return _unbatch(out, batched)


def path_length(paths: ArrayLike) -> FloatArray:
    """Length of the 3D polyline through the samples, metres; (B,) or 0-d for one path."""
    return np.asarray(_length(_prepare_paths(paths)), dtype=np.float64)


def time_to_goal(
    paths: ArrayLike, goals: ArrayLike, dt: float, *, radius: float = DEFAULT_GOAL_RADIUS
) -> FloatArray:
    """Seconds until the first sample within ``radius`` metres (3D) of the true goal, (B,).

    NaN where the path never gets that close.
    """
    p, g, batched = _prepare(paths, goals)
    dt = _check_positive("dt", dt)
    radius = _check_positive("radius", radius)
    return _unbatch(_time_to_goal(p, g, dt, radius), batched)


def height_profile(paths: ArrayLike) -> FloatArray:
    """Height ``z`` of each sample, metres: shape (B, T) or (T,)."""
    return np.array(_prepare_paths(paths)[..., 2])


def height_range(paths: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Lowest and highest ``z`` of each path, metres: two arrays of shape (B,)."""
    z = _prepare_paths(paths)[..., 2]
    return np.asarray(z.min(axis=-1)), np.asarray(z.max(axis=-1))


def score_trajectories(
    paths: ArrayLike,
    goals: ArrayLike,
    viewpoint: Viewpoint | str,
    dt: float,
    *,
    observer: ObserverConfig = DEFAULT_OBSERVER,
    prior: ArrayLike | None = None,
    radius: float = DEFAULT_GOAL_RADIUS,
) -> dict[str, NDArray[Any]]:
    """Every measure of this module in one pass (inputs validated and projected once).

    Returns a dict of arrays, per trajectory unless noted:
    ``posterior`` (B, T, K), ``dragan_legibility``, ``observer_score``, ``t_pause``,
    ``guess``, ``min_clearance``, ``path_length``, ``time_to_goal``, ``height`` (B, T),
    ``min_height``, ``max_height``. The posterior and Dragan legibility use
    ``observer.beta``. Arguments and meanings as in the single functions.
    """
    p, g, batched = _prepare(paths, goals)
    vp = _as_viewpoint(viewpoint)
    b, k = g.shape[:2]
    observer = _observer_of(observer, k)
    dt = _check_positive("dt", dt)
    radius = _check_positive("radius", radius)
    p2, g2 = vp.project(p), vp.project(g)
    post = _posterior(p2, g2, observer.beta, _prior(prior, b, k))
    obs = watch(post, dt, observer)
    z = p[..., 2]
    out: dict[str, NDArray[Any]] = {
        "posterior": _time_major(post),
        "dragan_legibility": _legibility(post),
        "observer_score": obs.score,
        "t_pause": obs.t_pause,
        "guess": obs.guess,
        "min_clearance": _clearance(p2, g2),
        "path_length": _length(p),
        "time_to_goal": _time_to_goal(p, g, dt, radius),
        "height": np.array(z),
        "min_height": z.min(axis=-1),
        "max_height": z.max(axis=-1),
    }
    return {key: _unbatch(val, batched) for key, val in out.items()}
