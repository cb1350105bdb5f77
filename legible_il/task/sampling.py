"""Seeded sampling of legible-reach scenes: a goal and a distractor on the table.

Pure NumPy. A scene is *ambiguous* for a viewpoint when the straight path from the start to
the goal passes within the distractor's radius beta_1 in that viewpoint's projection: a robot
that just goes straight there looks, to that observer, as if it might be heading for the
distractor. Those are the scenes where legible motion matters, and the default.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from legible_il.errors import UserError
from legible_il.task.viewpoint import Viewpoint

if TYPE_CHECKING:
    from legible_il.task.viewregion import ViewRegion

__all__ = [
    "Region",
    "Scene",
    "TaskConfig",
    "episode_plan",
    "is_ambiguous",
    "sample_scene",
    "sample_scene_for_all",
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
    ambiguity_radius: float = 0.08
    """beta_1: the distractor region's radius in the image plane, m (the reward uses it too)."""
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


_SHOULDER = np.array([0.0, 0.0, 0.267])


def episode_plan(
    seed: int, index: int, viewpoints: list[Any], region: ViewRegion | None = None
) -> tuple[Any, int]:
    """Viewpoint and scene seed of episode ``index`` of a recording seeded ``seed`` (round
    robin over the viewpoints): ``legible-il generate`` and the simulated arm's automatic
    scenes under ``lerobot-record`` draw the same scenes.

    A ``random`` entry draws the view from ``region`` with a generator of (seed, index) alone,
    so a resumed run, which starts at the next index, continues the same sequence.
    """
    from legible_il.task.viewregion import ViewRegion, is_random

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
            or all(
                is_ambiguous(cfg.start, scene.goal, scene.distractor, v, cfg.ambiguity_radius)
                for v in others
            )
        ):
            return Scene(scene.goal, scene.distractor, first, seed)
    raise UserError(
        f"no scene in 200 draws is ambiguous for every viewpoint of "
        f"{[str(v) for v in viewpoints]}: choose observers that can confuse the same objects"
    )
