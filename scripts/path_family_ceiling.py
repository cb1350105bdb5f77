"""How legible the scripted demonstrator's own family of paths can be on eval's scenes: the
best pace-fair score of any straight reach with one sine bump (the planner's family, wider:
amplitudes 0 to 0.30 m, skews 0.4 to 1.4, the planner's bump direction and 12 more around
the reach) within the planner's height and reach limits, beside the planner's pick and the
straight line, per told view (docs/results/2026-12-24-observer-reward.md).

    uv run python scripts/path_family_ceiling.py [EPISODES] [SEED]

The same held-out scenes as ``legible-il eval --episodes EPISODES --cross-view --seed SEED``
(30 and 2024 by default); about a minute on one core.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from legible_il.arm.xarm6 import HOME_QPOS
from legible_il.demonstrator import planner
from legible_il.eval.evaluate import EvalConfig, _scenes
from legible_il.legibility.episode import score_episode
from legible_il.task.simulation import Simulation, SimulationConfig
from legible_il.task.viewpoint import Viewpoint

AMPLITUDES = np.linspace(0.0, 0.30, 16)
SKEWS = (0.4, 0.6, 0.8, 1.0, 1.4)
DT = 1.0 / 30.0


def _family(start: NDArray, goal: NDArray, first: NDArray) -> list[NDArray]:
    """Every candidate path (120 samples) from ``start`` to ``goal``, within the limits."""
    cfg = planner.PlannerConfig()
    d = (goal - start) / np.linalg.norm(goal - start)
    e1 = np.cross(d, [0.0, 0.0, 1.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(d, e1)
    directions = [first] + [np.cos(a) * e1 + np.sin(a) * e2 for a in np.radians(range(0, 360, 30))]
    u = np.linspace(0.0, 1.0, 120)
    out = []
    for n in directions:
        for amplitude in AMPLITUDES:
            for skew in SKEWS:
                path = start + u[:, None] * (goal - start)
                path = path + (amplitude * np.sin(np.pi * u**skew))[:, None] * n
                near = np.linalg.norm(path - goal, axis=1) <= cfg.approach_height
                z = path[:, 2]
                if ((z < cfg.min_height) & ~near).any() or (z > cfg.max_height).any():
                    continue
                if (np.linalg.norm(path - planner._SHOULDER, axis=1) > cfg.max_reach).any():
                    continue
                out.append(path)
    return out


def main(episodes: int = 30, seed: int = 2024) -> None:
    views = [Viewpoint.top(), Viewpoint.side()]
    cfg = EvalConfig(output=Path("unused"), cross_view=True, episodes=episodes, seed=seed)
    sim = Simulation.build(SimulationConfig())
    for told in views:
        other = views[1] if told is views[0] else views[0]
        rows = []
        for scene in _scenes(cfg, told, views, episodes):
            sim.reset(HOME_QPOS, scene.goal, scene.distractor)
            start = sim.ee_pos.copy()

            def fair(path: NDArray, view: Viewpoint, scene=scene) -> float:
                return score_episode(path, scene.goal, scene.distractor, view, DT).pace_fair_score

            pick = planner.plan_legible_path(start, scene.goal, scene.distractor, told).positions
            first = planner._bump_normal(start, scene.goal, scene.distractor, told)
            family = _family(start, scene.goal, first)
            scores = [fair(p, told) for p in family]
            best = family[int(np.argmax(scores))]
            line = start + np.linspace(0.0, 1.0, 60)[:, None] * (scene.goal - start)
            rows.append(
                (
                    fair(pick, told),
                    max(scores),
                    fair(line, told),
                    fair(pick, other),
                    fair(best, other),
                )
            )
        r = np.asarray(rows).mean(axis=0)
        print(
            f"told {told}: planner {r[0]:.3f}, best of the family {r[1]:.3f} "
            f"({r[1] / r[0] - 1:+.0%}), straight {r[2]:.3f}; watched from {other}: "
            f"planner {r[3]:.3f}, best {r[4]:.3f} (Mix drop {r[4] / r[1] - 1:+.0%})"
        )
    sim.close()


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:3]))
