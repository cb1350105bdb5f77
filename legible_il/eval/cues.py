"""Cues that would give the goal away without watching the motion, measured on a set of scenes.

A scene set is fair when no simple rule picks the goal better than chance: not "the object
farther from the robot" (with the distractor put on the way to the goal, the goal always
was: a person who noticed scored about 1 by clicking the far object at once), nor the
nearer one, nor the one on the left or higher in the observer's image, nor the brighter one
in the render. :func:`scene_cues` gives the share of scenes in which each rule would pick the
goal (0.5 is chance); :func:`render_brightness_cue` renders them; :func:`farther_guess_score`
is what a viewer who clicks the farther object as soon as the clip starts would score
(Eq. 3), which ``eval`` and ``study create`` report beside the observer's scores.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from legible_il.task.sampling import goal_is_farther
from legible_il.task.scene import DISTRACTOR_BODY, GOAL_BODY, OBSERVER_CAMERA

if TYPE_CHECKING:
    from legible_il.task.simulation import Simulation
    from legible_il.task.viewpoint import Viewpoint

__all__ = ["farther_guess_score", "render_brightness_cue", "scene_cues"]


def _share(flags: list[bool]) -> float | None:
    return float(np.mean(flags)) if flags else None


def scene_cues(scenes: Sequence[tuple[Any, Any, Viewpoint]]) -> dict[str, float | None]:
    """For (goal, distractor, viewpoint) scenes: the share in which the goal is the farther
    object from the robot's base (on the table), and in which it is left of, and higher
    than, the distractor in the observer's image (scenes where the two are level in the
    image, within a millimetre, are left out of that share; None when all are).

    "Nearer" and "right" are one minus these.
    """
    farther, left, higher = [], [], []
    for goal, distractor, view in scenes:
        g, d = np.asarray(goal, dtype=float), np.asarray(distractor, dtype=float)
        farther.append(bool(goal_is_farther(g, d)))
        g2, d2 = view.project(g), view.project(d)
        if abs(g2[0] - d2[0]) > 1e-3:
            left.append(bool(g2[0] < d2[0]))
        if abs(g2[1] - d2[1]) > 1e-3:
            higher.append(bool(g2[1] > d2[1]))
    return {
        "goal_farther": _share(farther),
        "goal_left_in_image": _share(left),
        "goal_higher_in_image": _share(higher),
    }


def render_brightness_cue(
    sim: Simulation, scenes: Sequence[tuple[Any, Any, Viewpoint]], width: int = 96, height: int = 72
) -> float | None:
    """The share of scenes in which the goal's pixels are brighter on average than the
    distractor's, rendered from each scene's observer (objects hidden from view in a scene
    leave it out)."""
    import mujoco

    model = sim.model
    ids = {
        name: {g for g in range(model.ngeom) if model.geom_bodyid[g] == model.body(name).id}
        for name in (GOAL_BODY, DISTRACTOR_BODY)
    }
    seg = mujoco.Renderer(model, height, width)
    seg.enable_segmentation_rendering()
    brighter = []
    try:
        for goal, distractor, view in scenes:
            sim.set_objects(goal, distractor)
            rgb = sim.render(view, width, height).astype(float).mean(axis=2)
            seg.update_scene(sim.data, camera=OBSERVER_CAMERA)  # render() pointed it
            labels = seg.render()
            geom = np.where(labels[..., 1] == mujoco.mjtObj.mjOBJ_GEOM, labels[..., 0], -1)
            means = []
            for name in (GOAL_BODY, DISTRACTOR_BODY):
                mask = np.isin(geom, list(ids[name]))
                means.append(float(rgb[mask].mean()) if mask.any() else None)
            if None not in means:
                brighter.append(bool(means[0] > means[1]))
    finally:
        seg.close()
    return _share(brighter)


def farther_guess_score(
    goals: Sequence[Any], distractors: Sequence[Any], t_videos: Sequence[float], reaction: float
) -> float | None:
    """Mean Eq. 3 of a viewer who clicks the farther object ``reaction`` s into each clip:
    ``(t_video - reaction) / t_video`` where that is the goal, 0 where it is not."""
    scores = [
        max(0.0, (t - reaction) / t) if goal_is_farther(g, d) and t > 0 else 0.0
        for g, d, t in zip(goals, distractors, t_videos, strict=True)
    ]
    return float(np.mean(scores)) if scores else None
