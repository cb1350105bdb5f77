"""Validation during training: the deterministic policy on fixed scenes of each training view.

Training success is that of the stochastic policy, and the two part ways: a run that trains
to 92% may reach 37% of held-out scenes with the mean action (docs/results/rl.md). So every
``validate_every`` steps the policy that would be exported (``predict(deterministic=True)``)
runs ``validate_episodes`` fixed scenes per training viewpoint (for 'random', one scene from
each of ``validate_region_views`` views spread evenly over the region). The rows go to
``validation.csv``; the best policy so far (by its worst view, then its mean) is exported to
``policy/`` at once, so a run that later collapses keeps it; and a run may stop as soon as
every view reaches ``stop_at``: the wall time to the success bar.

The scenes are drawn from a seed sequence of their own, so they are none of the training
scenes and none of ``legible-il eval``'s held-out ones (seed 2024 by default).
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

from legible_il.rl.callbacks import append_csv
from legible_il.rl.config import RLTrainConfig
from legible_il.rl.curriculum import DistractorRamp
from legible_il.task.sampling import TaskConfig, sample_scene
from legible_il.task.viewpoint import Viewpoint
from legible_il.task.views import choice_text

__all__ = ["VALIDATION_FIELDS", "Validation", "best_so_far", "validation_scenes"]

VALIDATION_FIELDS = ("step", "wall_s", "view", "episodes", "success_rate", "mean_steps")
_SCENE_TAG = 1013
"""The second word of the validation scenes' seed sequence (``eval``'s is 7)."""


def validation_scenes(
    cfg: RLTrainConfig, episodes: int, region_views: int | None = None
) -> dict[str, list[Any]]:
    """``episodes`` fixed scenes for each named training viewpoint and, for 'random', one
    scene from each of ``region_views`` views spread evenly over the run's region (default
    ``cfg.validate_region_views``), keyed by the viewpoint as the run names it."""
    task, region = TaskConfig(), cfg.region()
    scenes: dict[str, list[Any]] = {}
    for i, view in enumerate(dict.fromkeys(cfg.views.viewpoints)):
        name = choice_text(view)
        if isinstance(view, str):  # random
            views = region.spread(region_views or cfg.validate_region_views)
        else:
            assert isinstance(view, Viewpoint)  # check_config refuses observer sets
            views = [view] * episodes
        scenes[name] = []
        for k, one in enumerate(views):
            seq = np.random.SeedSequence([cfg.seed, _SCENE_TAG, i, k])
            scenes[name].append(sample_scene(task, one, np.random.default_rng(seq)))
    return scenes


def run_scenes(
    predict: Callable[[np.ndarray], np.ndarray], envs: list[Any], scenes: list[Any]
) -> tuple[list[bool], list[int]]:
    """Roll ``predict`` (a batch of observations to a batch of actions) out on ``scenes``,
    ``len(envs)`` at a time (one call of ``predict`` a step for the whole batch, which is
    what costs with a jit-compiled actor); each scene's success, and its episode's steps."""
    successes: list[bool] = []
    steps: list[int] = []
    for start in range(0, len(scenes), len(envs)):
        batch = scenes[start : start + len(envs)]
        obs = [env.reset(options={"scene": s})[0] for env, s in zip(envs, batch, strict=False)]
        live = list(range(len(batch)))
        done = [False] * len(batch)
        count = [0] * len(batch)
        while live:
            actions = predict(np.stack([obs[j] for j in live]))
            still = []
            for j, a in zip(live, actions, strict=True):
                obs[j], _, terminated, truncated, info = envs[j].step(a)
                count[j] += 1
                if terminated or truncated:
                    done[j] = bool(info["is_success"])
                else:
                    still.append(j)
            live = still
        successes += done
        steps += count
    return successes, steps


def _chosen(output: Path) -> dict[str, Any] | None:
    """``output/policy/validation.json``: the record of the policy validation chose, if any."""
    path = output / "policy" / "validation.json"
    return json.loads(path.read_text()) if path.is_file() else None


def best_so_far(output: Path) -> tuple[float, float] | None:
    """(worst view, mean) success of the policy in ``output/policy``, if validation chose it."""
    record = _chosen(output)
    return None if record is None else (float(record["worst"]), float(record["mean"]))


class Validation(BaseCallback):
    """Every ``cfg.validate_every`` steps: validate, log, export the best, maybe stop."""

    def __init__(
        self,
        cfg: RLTrainConfig,
        export: Callable[[Any, Path], Path],
        make_env: Callable[[RLTrainConfig], Any],
        parallel: int = 40,
        scenes: dict[str, list[Any]] | None = None,
        ramp: DistractorRamp | None = None,
    ) -> None:
        """``scenes``: the scenes per view (default: :func:`validation_scenes`); ``ramp``:
        the run's distractor curriculum, begun at the first validation at the bar (the run
        stops at the bar only once it is complete)."""
        super().__init__()
        self.cfg = cfg
        self.export = export
        self.make_env = make_env
        self.parallel = parallel
        self.ramp = ramp
        self.reached: int | None = None
        """The step at which every view reached ``stop_at``, if it did."""
        record = _chosen(cfg.output)
        self.best = None if record is None else (float(record["worst"]), float(record["mean"]))
        weight = 0.0 if record is None else float(record.get("distractor_weight", 0.0))
        self.best_full = record is not None and (ramp is None or weight >= ramp.target)
        """Whether the best policy so far was trained with the reward at full weight (a
        policy from before the curriculum's end gives way to any after it)."""
        self._given = scenes

    def at_bar(self) -> bool:
        """Whether the best policy so far meets ``stop_at`` with the reward at full weight."""
        bar = self.cfg.stop_at
        return bar is not None and self.best is not None and self.best_full and self.best[0] >= bar

    def _on_training_start(self) -> None:
        self._t0 = time.perf_counter()
        self._envs: list[Any] = []  # made at the first validation (a short run has none)
        every = self.cfg.validate_every
        self._next = (self.num_timesteps // every + 1) * every
        self._file, self._writer = append_csv(self.cfg.output / "validation.csv", VALIDATION_FIELDS)

    def _predict(self, obs: np.ndarray) -> np.ndarray:
        return self.model.predict(obs, deterministic=True)[0]

    def _on_step(self) -> bool:
        if self.num_timesteps < self._next:
            return True
        self._next += self.cfg.validate_every
        if not self._envs:
            self._scenes = self._given or validation_scenes(self.cfg, self.cfg.validate_episodes)
            total = sum(len(s) for s in self._scenes.values())
            self._envs = [self.make_env(self.cfg) for _ in range(min(self.parallel, total))]
        every_scene = [s for scenes in self._scenes.values() for s in scenes]
        successes, steps = run_scenes(self._predict, self._envs, every_scene)
        rates, start = {}, 0
        for name, scenes in self._scenes.items():  # each view's scenes, in turn
            mine = slice(start, start + len(scenes))
            start = mine.stop
            rates[name] = float(np.mean(successes[mine]))
            self._writer.writerow(
                {
                    "step": self.num_timesteps,
                    "wall_s": round(time.perf_counter() - self._t0, 2),
                    "view": name,
                    "episodes": len(scenes),
                    "success_rate": round(rates[name], 4),
                    "mean_steps": round(float(np.mean(steps[mine])), 1),
                }
            )
        self._file.flush()
        worst, mean = min(rates.values()), float(np.mean(list(rates.values())))
        for name, rate in rates.items():
            self.logger.record(f"validation/success_{name}", rate)
        step, ramp = self.num_timesteps, self.ramp
        full = ramp is None or ramp.complete(step)
        if self.best is None or (full, worst, mean) >= (self.best_full, *self.best):
            self.best, self.best_full = (worst, mean), full
            folder = self.export(self.model, self.cfg.output / "policy")
            record: dict[str, Any] = {"step": step, "worst": worst, "mean": mean, "views": rates}
            if ramp is not None:
                record["distractor_weight"] = ramp.weight(step)
            (folder / "validation.json").write_text(json.dumps(record, indent=2))
        bar = self.cfg.stop_at
        if ramp is not None and ramp.start is None and worst >= (bar or 1.0):
            ramp.begin(step)
        if bar is not None and worst >= bar and full:
            self.reached = step
            return False  # SB3 ends learn(); train() saves the checkpoint
        return True

    def _on_training_end(self) -> None:
        self._file.close()
        for env in self._envs:
            env.close()
