"""Seeded sampling of legible-reach scenes: a goal and a distractor on the table.

Pure NumPy. Two samplers, by name (:attr:`TaskConfig.sampler`):

- ``balanced`` (the default): a scene is *ambiguous* for a viewpoint when a straight reach
  to the goal fools the observer for most of its length: watching it in that viewpoint's
  image, the observer's posterior for the goal (the model of :mod:`legible_il.legibility.metrics`
  at ``ambiguity_beta``) stays under ``ambiguous_belief`` (0.6) until ``ambiguous_until``
  (60%) of the path. The two objects' places are drawn so that the scene is ambiguous
  whichever of them is the goal, and a fair coin picks the goal: so the goal is the nearer
  object in half the scenes (the distractor then lies beyond it), and no rule that compares
  the two places (farther, nearer, left, higher in the image, brighter in the render)
  predicts the goal better than chance, in any view. 60% rather than 70%:
  with the distractor between start and goal, a straight reach turns sure of the goal soon
  after passing it, and only about 1 draw in 2,500 keeps the belief under 0.6 to 70% of the
  path from the top (1 in 200,000 from the top and the side together), against 1 in 100 to
  60% (1 in 200 for both);
- ``between``: the earlier sampler, kept so that older scenes can be drawn again: ambiguous
  when the straight path passes within the distractor's radius beta_1 (``ambiguity_radius``)
  in the image, which puts the distractor on the way, so the goal is always the farther
  object; a person who notices scores about 1 by clicking the far object at once.

Ambiguous scenes are where legible motion matters, and the default (``ambiguous_only``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from legible_il.errors import UserError
from legible_il.task.viewpoint import Viewpoint
from legible_il.task.viewregion import ViewRegion, is_random

__all__ = [
    "SAMPLERS",
    "Region",
    "Scene",
    "TaskConfig",
    "ambiguous_for",
    "episode_plan",
    "goal_is_farther",
    "is_ambiguous",
    "objects_refusal",
    "sample_scene",
    "sample_scene_for_all",
    "straight_belief",
]


@dataclass(frozen=True)
class Region:
    """An axis-aligned rectangle on the table, metres in the world frame."""

    x: tuple[float, float] = (0.38, 0.60)
    """Range of x (forward from the robot base)."""
    y: tuple[float, float] = (-0.25, 0.25)
    """Range of y (to the robot's left)."""

    def validate(self, name: str) -> None:
        for axis, (lo, hi) in (("x", self.x), ("y", self.y)):
            if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
                raise UserError(
                    f"{name}.{axis} = ({lo}, {hi}): it must be two finite numbers, low <= high"
                )

    def sample(self, rng: np.random.Generator) -> NDArray[np.float64]:
        return np.array([rng.uniform(*self.x), rng.uniform(*self.y)])


@dataclass(frozen=True)
class TaskConfig:
    """Where objects may stand and what counts as success."""

    goal_region: Region = field(default_factory=Region)
    """Where the goal may stand."""
    distractor_region: Region = field(default_factory=Region)
    """Where the distractor may stand."""
    object_radius: float = 0.025
    """Radius of both objects (cylinders of the same size, told apart only by position), m."""
    object_height: float = 0.05
    """Height of both objects, m. The reach point is the centre of an object's top face."""
    min_separation: float = 0.12
    """Least distance between the objects' reach points, in 3D and in the viewpoint's image
    plane, so the observer can tell them apart, m."""
    max_reach: float = 0.65
    """Farthest reach point from the shoulder axis (joint 2), m; the xArm6 reaches about 0.7."""
    ambiguous_only: bool = True
    """Sample only scenes that are ambiguous for the viewpoint (see module docstring)."""
    sampler: Literal["balanced", "between"] = "balanced"
    """``balanced``: a straight reach fools the observer for most of its length and the goal
    is the nearer object half the time; ``between``: the earlier sampler, the distractor on
    the way to a goal that is always the farther object (see module docstring)."""
    ambiguous_belief: float = 0.6
    """``balanced``: the straight reach's goal posterior stays under this ..."""
    ambiguous_until: float = 0.6
    """``balanced``: ... until this share of the straight path."""
    ambiguity_beta: float = 20.0
    """``balanced``: the observer's rationality for that test, per m (the default
    observer's)."""
    ambiguity_radius: float = 0.08
    """beta_1: the distractor region's radius in the image plane, m (the reward uses it too;
    the ``between`` sampler's ambiguity test)."""
    success_radius: float = 0.03
    """The end effector within this 3D distance of the goal's reach point is success, m."""
    start: tuple[float, float, float] = (0.207, 0.0, 0.112)
    """End-effector start position (the home pose), used for the ambiguity test, m."""
    max_tries: int = 10_000
    """Rejection-sampling attempts before the regions are declared unable to hold a scene."""

    def validate(self) -> None:
        self.goal_region.validate("goal_region")
        self.distractor_region.validate("distractor_region")
        for name in (
            "object_radius",
            "object_height",
            "min_separation",
            "ambiguity_radius",
            "success_radius",
            "max_reach",
        ):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise UserError(f"task.{name} = {value}: it must be a positive number of metres")
        if self.sampler not in SAMPLERS:
            raise UserError(f"task.sampler = {self.sampler!r}: use one of {', '.join(SAMPLERS)}")
        for name in ("ambiguous_belief", "ambiguous_until"):
            value = getattr(self, name)
            if not (math.isfinite(value) and 0 < value <= 1):
                raise UserError(f"task.{name} = {value}: it must lie in (0, 1]")


@dataclass(frozen=True)
class Scene:
    """One sampled task instance."""

    goal: NDArray[np.float64]
    """Reach point of the goal object (top-face centre), world frame, m."""
    distractor: NDArray[np.float64]
    """Reach point of the distractor object, world frame, m."""
    viewpoint: Viewpoint
    """The observer the motion is for."""
    seed: int | None = None
    """Seed the scene was drawn from, if drawn from one."""

    @property
    def objects(self) -> NDArray[np.float64]:
        """(2, 3) reach points: goal first, then distractor."""
        return np.stack([self.goal, self.distractor])


def _segment_distance(p: NDArray, a: NDArray, b: NDArray) -> float:
    ab = b - a
    t = float(np.clip(np.dot(p - a, ab) / max(float(np.dot(ab, ab)), 1e-12), 0.0, 1.0))
    return float(np.linalg.norm(p - (a + t * ab)))


def is_ambiguous(
    start: ArrayLike, goal: ArrayLike, distractor: ArrayLike, viewpoint: Viewpoint, radius: float
) -> bool:
    """Whether the straight start-to-goal path passes within ``radius`` of the distractor,
    in ``viewpoint``'s image plane."""
    s, g, d = (viewpoint.project(np.asarray(p, dtype=float)) for p in (start, goal, distractor))
    return _segment_distance(d, s, g) < radius


SAMPLERS = ("balanced", "between")
"""The scene samplers, by name (see the module docstring)."""

_SHOULDER = np.array([0.0, 0.0, 0.267])


def objects_refusal(goal: ArrayLike, distractor: ArrayLike, cfg: TaskConfig) -> str | None:
    """Why a goal and a distractor given by hand cannot make a scene (None: they can): each
    a finite point on or above the table within the arm's reach, the two at least as far
    apart as the scene sampler keeps them."""
    points = {
        "goal": np.asarray(goal, dtype=float),
        "distractor": np.asarray(distractor, dtype=float),
    }
    for name, p in points.items():
        if p.shape != (3,) or not np.isfinite(p).all():
            return f"the {name} {p.tolist()} is not a finite point X Y Z (m)"
        if p[2] < 0:
            return f"the {name} {p.tolist()} is below the table (z < 0)"
        reach = float(np.linalg.norm(p - _SHOULDER))
        if reach > cfg.max_reach:
            return (
                f"the {name} {p.tolist()} is {reach:.2f} m from the arm's shoulder, out of "
                f"reach (at most {cfg.max_reach} m)"
            )
    gap = float(np.linalg.norm(points["goal"] - points["distractor"]))
    if gap < cfg.min_separation:
        return (
            f"the goal and the distractor are {gap:.3f} m apart: keep them at least "
            f"{cfg.min_separation} m apart, as every sampled scene is"
        )
    return None


_BELIEF_SAMPLES = 15
"""Points along the straight path at which the ambiguity test reads the posterior."""
_BATCH = 512
"""Candidate scenes drawn at once by the balanced sampler."""


def straight_belief(
    start: ArrayLike,
    goals: ArrayLike,
    distractors: ArrayLike,
    viewpoint: Viewpoint,
    until: float,
    beta: float,
) -> NDArray[np.float64]:
    """The highest posterior for the goal that an observer at ``viewpoint`` reaches while a
    straight reach from ``start`` covers the first ``until`` of its way to each goal, (B,).

    The posterior of :mod:`legible_il.legibility.metrics` (computed here too, since the task
    sits below the observer's package): ``P(G | Q) ∝ exp(beta (|S - G| - |Q - G|))``, in
    the image plane, for a goal and a distractor at equal prior.
    """
    s2 = viewpoint.project(np.asarray(start, dtype=float))
    g2 = viewpoint.project(np.atleast_2d(np.asarray(goals, dtype=float)))
    d2 = viewpoint.project(np.atleast_2d(np.asarray(distractors, dtype=float)))
    u = np.linspace(0.0, until, _BELIEF_SAMPLES)
    q = s2 + u[None, :, None] * (g2 - s2)[:, None, :]
    to_goal = np.linalg.norm(q - g2[:, None], axis=2)
    to_distractor = np.linalg.norm(q - d2[:, None], axis=2)
    logit = beta * ((to_goal[:, :1] - to_goal) - (to_distractor[:, :1] - to_distractor))
    return (1.0 / (1.0 + np.exp(-logit))).max(axis=1)


def goal_is_farther(goal: ArrayLike, distractor: ArrayLike) -> NDArray[np.bool_]:
    """Whether the goal stands farther from the robot's base than the distractor (on the
    table: x and y), for (3,) or (B, 3) positions."""
    g, d = np.asarray(goal, dtype=float), np.asarray(distractor, dtype=float)
    return np.linalg.norm(g[..., :2], axis=-1) > np.linalg.norm(d[..., :2], axis=-1)


def ambiguous_for(
    cfg: TaskConfig, goal: ArrayLike, distractor: ArrayLike, viewpoint: Viewpoint
) -> bool:
    """Whether a scene is ambiguous for ``viewpoint`` by ``cfg.sampler``'s test; for the
    balanced sampler, whichever of the two objects is the goal (so that choosing scenes for
    other observers too keeps the coin's balance)."""
    if cfg.sampler == "between":
        return is_ambiguous(cfg.start, goal, distractor, viewpoint, cfg.ambiguity_radius)
    return all(
        straight_belief(cfg.start, g, d, viewpoint, cfg.ambiguous_until, cfg.ambiguity_beta)[0]
        < cfg.ambiguous_belief
        for g, d in ((goal, distractor), (distractor, goal))
    )


def episode_plan(
    seed: int, index: int, viewpoints: list[Any], region: ViewRegion | None = None
) -> tuple[Any, int]:
    """Viewpoint and scene seed of episode ``index`` of a recording seeded ``seed`` (round
    robin over the viewpoints): ``legible-il generate`` and the simulated arm's automatic
    scenes under ``lerobot-record`` draw the same scenes.

    A ``random`` entry draws the view from ``region`` with a generator of (seed, index) alone,
    so a resumed run, which starts at the next index, continues the same sequence.
    """
    scene_seed = int(np.random.SeedSequence([seed, index]).generate_state(1, dtype=np.uint32)[0])
    view = viewpoints[index % len(viewpoints)]
    if isinstance(view, str) and is_random(view):
        rng = np.random.default_rng(np.random.SeedSequence([seed, index, _VIEW_STREAM]))
        view = (region or ViewRegion()).sample(rng)
    return view, scene_seed


_VIEW_STREAM = 21
"""Third word of a random view's seed: its own stream, apart from the scene's (seed, index)."""


def sample_scene(
    cfg: TaskConfig, viewpoint: Viewpoint, rng: np.random.Generator | int | None = None
) -> Scene:
    """Draw a goal and a distractor for ``viewpoint``; the same seed gives the same scene."""
    cfg.validate()
    seed = rng if isinstance(rng, int) else None
    gen = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
    if cfg.sampler == "balanced":
        return _sample_balanced(cfg, viewpoint, gen, seed)
    z = cfg.object_height
    for _ in range(cfg.max_tries):
        goal = np.append(cfg.goal_region.sample(gen), z)
        distractor = np.append(cfg.distractor_region.sample(gen), z)
        if max(np.linalg.norm(goal - _SHOULDER), np.linalg.norm(distractor - _SHOULDER)) > (
            cfg.max_reach
        ):
            continue
        separation = min(
            float(np.linalg.norm(goal - distractor)),
            float(np.linalg.norm(viewpoint.project(goal - distractor))),
        )
        if separation < cfg.min_separation:
            continue
        if cfg.ambiguous_only and not is_ambiguous(
            cfg.start, goal, distractor, viewpoint, cfg.ambiguity_radius
        ):
            continue
        return Scene(goal=goal, distractor=distractor, viewpoint=viewpoint, seed=seed)
    what = "an ambiguous scene" if cfg.ambiguous_only else "a scene"
    raise UserError(
        f"the sampling regions cannot hold {what} for viewpoint {viewpoint}: goal_region "
        f"x={cfg.goal_region.x} y={cfg.goal_region.y}, distractor_region "
        f"x={cfg.distractor_region.x} y={cfg.distractor_region.y} gave no goal and distractor "
        f"at least min_separation={cfg.min_separation} m apart (also in the image plane) and "
        f"within max_reach={cfg.max_reach} m in {cfg.max_tries} tries; widen the regions"
        + (" or set ambiguous_only=False" if cfg.ambiguous_only else "")
    )


def _region_draws(region: Region, n: int, z: float, gen: np.random.Generator) -> NDArray:
    return np.stack([gen.uniform(*region.x, n), gen.uniform(*region.y, n), np.full(n, z)], axis=1)


def _sample_balanced(
    cfg: TaskConfig, viewpoint: Viewpoint, gen: np.random.Generator, seed: int | None
) -> Scene:
    """The balanced sampler: two object places that make an ambiguous scene whichever of
    them is the goal, then a fair coin picks the goal. So every rule that compares the two
    objects' places (farther, nearer, left, higher, brighter in the render) picks the goal
    in half the scenes, in expectation, in every view.

    A view that cannot hold such scenes (an observer at the horizon in front of or behind
    the arm sees both objects level, one behind the other) gets the most ambiguous it can:
    the share of the path the straight reach must stay unsure over is lowered in steps of
    0.1 until a scene is found."""
    first_is_goal = bool(gen.random() < 0.5)
    until = cfg.ambiguous_until
    while True:
        pair = _ambiguous_pair(cfg, viewpoint, gen, until)
        if pair is not None:
            a, b = pair
            goal, distractor = (a, b) if first_is_goal else (b, a)
            return Scene(goal=goal, distractor=distractor, viewpoint=viewpoint, seed=seed)
        if not cfg.ambiguous_only or until <= _LEAST_UNTIL + 1e-9:
            break
        until = max(_LEAST_UNTIL, round(until - 0.1, 6))
    what = "an ambiguous scene" if cfg.ambiguous_only else "a scene"
    raise UserError(
        f"the sampling regions cannot hold {what} for viewpoint {viewpoint}: goal_region "
        f"x={cfg.goal_region.x} y={cfg.goal_region.y}, distractor_region "
        f"x={cfg.distractor_region.x} y={cfg.distractor_region.y} gave no pair of places "
        f"min_separation={cfg.min_separation} m apart (also in the image plane) within "
        f"max_reach={cfg.max_reach} m"
        + (", ambiguous whichever is the goal," if cfg.ambiguous_only else "")
        + f" in {cfg.max_tries} draws; widen the regions"
    )


_LEAST_UNTIL = 0.1
"""The least share of the path over which a balanced scene keeps a straight reach unsure."""


def _ambiguous_pair(
    cfg: TaskConfig, viewpoint: Viewpoint, gen: np.random.Generator, until: float
) -> tuple[NDArray, NDArray] | None:
    """Two object places that keep every constraint, ambiguous (to ``until``) whichever is
    the goal; None when ``cfg.max_tries`` draws hold none."""
    z = cfg.object_height
    for _ in range(max(1, cfg.max_tries // _BATCH)):
        a = _region_draws(cfg.goal_region, _BATCH, z, gen)
        b = _region_draws(cfg.distractor_region, _BATCH, z, gen)
        reach = np.maximum(
            np.linalg.norm(a - _SHOULDER, axis=1), np.linalg.norm(b - _SHOULDER, axis=1)
        )
        ok = reach <= cfg.max_reach
        ok &= np.linalg.norm(a - b, axis=1) >= cfg.min_separation
        ok &= np.linalg.norm(viewpoint.project(a - b), axis=1) >= cfg.min_separation
        if cfg.ambiguous_only:
            for goal, other in ((a, b), (b, a)):
                belief = straight_belief(
                    cfg.start, goal, other, viewpoint, until, cfg.ambiguity_beta
                )
                ok &= belief < cfg.ambiguous_belief
        hits = np.flatnonzero(ok)
        if len(hits):
            return a[hits[0]], b[hits[0]]
    return None


def sample_scene_for_all(
    cfg: TaskConfig, viewpoints: Sequence[Viewpoint], rng: np.random.Generator | int | None = None
) -> Scene:
    """A scene for observers watching together: drawn for the first viewpoint, and also
    ambiguous for (with the objects ``min_separation`` apart in the image of) every other.
    Its ``viewpoint`` is the first; one viewpoint gives exactly :func:`sample_scene`."""
    if len(viewpoints) == 1:
        return sample_scene(cfg, viewpoints[0], rng)
    seed = rng if isinstance(rng, int) else None
    gen = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
    first, others = viewpoints[0], viewpoints[1:]
    for _ in range(200):
        scene = sample_scene(cfg, first, gen)
        apart = all(
            float(np.linalg.norm(v.project(scene.goal - scene.distractor))) >= cfg.min_separation
            for v in others
        )
        if apart and (
            not cfg.ambiguous_only
            or all(ambiguous_for(cfg, scene.goal, scene.distractor, v) for v in others)
        ):
            return Scene(scene.goal, scene.distractor, first, seed)
    raise UserError(
        f"no scene in 200 draws is ambiguous for every viewpoint of "
        f"{[str(v) for v in viewpoints]}: choose observers that can confuse the same objects"
    )
