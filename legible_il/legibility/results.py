"""The data of ``legible-il eval``: episodes, their scores, and the rows of eval.json.

:mod:`legible_il.eval.evaluate` produces these and :mod:`legible_il.eval.report` draws them;
both import this module, neither imports the other. Pure NumPy.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from legible_il.legibility.episode import EpisodeLegibility
    from legible_il.legibility.motion import MotionStats

__all__ = [
    "MIN_SUCCESS",
    "EpisodeScore",
    "Run",
    "cross_view_drops",
    "read_runs",
    "summarise",
    "write_runs",
]

MIN_SUCCESS = 0.9
"""Success rate under which a condition's legibility is flagged as not comparable."""


@dataclass(frozen=True)
class Run:
    """One episode's motion: what was produced for the query viewpoint."""

    query: Any
    """The viewpoint the motion was produced (or recorded) for."""
    ee_path: np.ndarray
    """(T, 3) flange positions, one per ``dt``."""
    qpos: np.ndarray
    """(T, 6) joint positions, rad."""
    goal: np.ndarray
    distractor: np.ndarray
    dt: float = 1 / 30
    """Seconds between samples: the control period, or ``1 / fps`` of a dataset."""
    origin: str = ""
    """Where it came from: ``scene seed N`` for a rollout, ``episode N`` of a dataset."""


@dataclass
class EpisodeScore:
    """One episode scored from one observer viewpoint."""

    query: str
    observer: str
    success: bool
    time_to_goal: float | None
    observer_score: float
    dragan_legibility: float
    min_clearance: float
    posterior: list[float] = field(repr=False)
    """P(goal) on a normalised time grid of 50 points, for the plots."""
    path2d: list[list[float]] = field(repr=False)
    """The path in the observer's image, in the start-goal frame (start 0,0; goal 1,0)."""
    distractor2d: list[float] = field(repr=False)
    t_pause: float | None = None
    """Seconds into the clip at which the observer paused; None if never."""
    guess: int = -1
    """The observer's guess: 0 the goal, 1 the distractor, -1 none."""
    t_video: float = math.nan
    """The clip's duration, s."""
    pace_fair_score: float = math.nan
    """Eq. 3 on the path re-timed to the reference pace (:mod:`legible_il.legibility.pace`)."""
    pace_fair_guess: int = -1
    """The observer's guess on the re-timed clip."""
    peak_tool_speed: float = math.nan
    """Fastest flange speed of the recording, m/s."""
    peak_joint_speed: float = math.nan
    """Fastest joint speed of the recording, deg/s."""
    over_limit: bool = False
    """Whether the recording moved faster than the xArm6 can."""

    @classmethod
    def of(
        cls, query: Any, observer: Any, r: EpisodeLegibility, motion: MotionStats | None = None
    ) -> EpisodeScore:
        """The numbers of a scored episode, without the plots' series (see evaluate)."""
        speeds = {}
        if motion is not None:
            speeds = {
                "peak_tool_speed": motion.peak_tool_speed,
                "peak_joint_speed": motion.peak_joint_speed,
                "over_limit": motion.over_limit,
            }
        return cls(
            query=str(query),
            observer=str(observer),
            success=r.clip.arrived,
            time_to_goal=r.clip.time_to_goal,
            observer_score=r.observer_score,
            dragan_legibility=r.dragan_legibility,
            min_clearance=r.min_clearance,
            posterior=[],
            path2d=[],
            distractor2d=[],
            t_pause=r.t_pause,
            guess=r.guess,
            t_video=r.clip.t_video,
            pace_fair_score=r.pace_fair_score,
            pace_fair_guess=r.pace_fair_guess,
            **speeds,
        )


def _stat(values: list[float]) -> dict[str, float | None]:
    vals = [v for v in values if v is not None and math.isfinite(v)]
    if not vals:
        return {"mean": None, "sem": None}
    sem = float(np.std(vals, ddof=1) / math.sqrt(len(vals))) if len(vals) > 1 else None
    return {"mean": float(np.mean(vals)), "sem": sem}


def _peak(values: list[float]) -> dict[str, float | None]:
    """Mean and highest of per-episode peaks (NaN: not measured)."""
    vals = [v for v in values if math.isfinite(v)]
    if not vals:
        return {"mean": None, "max": None}
    return {"mean": float(np.mean(vals)), "max": float(np.max(vals))}


def _share(flags: list[bool]) -> float | None:
    return float(np.mean(flags)) if flags else None


def summarise(group: list[EpisodeScore], query: str, observer: str) -> dict[str, Any]:
    """One condition's row of eval.json: the success rate and each measure's mean and SEM.

    ``pace_fair_score_arrived`` averages, over the episodes that reach the goal, the score
    of their paths re-timed to the reference pace: the headline, fair between sources whose
    success rates differ and between sources that move at different speeds.
    ``observer_score_arrived`` is the paper's Eq. 3 on the same episodes as they moved;
    ``observer_score`` averages every episode, one that never arrives watched over its whole
    rollout (a policy hovering on the observer's line of sight through the goal can look
    sure of it).
    ``correct_guess_rate`` is the share of episodes whose observer paused and guessed the
    goal, ``no_pause_rate`` the share where it never paused; ``t_pause_s`` averages the
    episodes where it paused.
    """
    arrived = [s for s in group if s.success]
    return {
        "query_viewpoint": query,
        "observer_viewpoint": observer,
        "n": len(group),
        "success_rate": float(np.mean([s.success for s in group])),
        "time_to_goal_s": _stat([s.time_to_goal for s in group if s.time_to_goal is not None]),
        "pace_fair_score_arrived": _stat([s.pace_fair_score for s in arrived]),
        "pace_fair_score": _stat([s.pace_fair_score for s in group]),
        "observer_score_arrived": _stat([s.observer_score for s in arrived]),
        "observer_score": _stat([s.observer_score for s in group]),
        "correct_guess_rate": _share([s.guess == 0 for s in group]),
        "correct_guess_rate_arrived": _share([s.guess == 0 for s in arrived]),
        "no_pause_rate": _share([s.guess < 0 for s in group]),
        "t_pause_s": _stat([s.t_pause for s in group if s.t_pause is not None]),
        "t_video_s": _stat([s.t_video for s in group]),
        "dragan_legibility": _stat([s.dragan_legibility for s in group]),
        "min_clearance": _stat([s.min_clearance for s in group]),
        "peak_tool_speed_m_s": _peak([s.peak_tool_speed for s in group]),
        "peak_joint_speed_deg_s": _peak([s.peak_joint_speed for s in group]),
        "over_limit": sum(bool(s.over_limit) for s in group),
    }


def cross_view_drops(result: dict[str, Any]) -> list[dict[str, Any]]:
    """For each query viewpoint and each other observer: the pace-fair score and Eq. 3 over
    the episodes that arrive, told and watched from the same viewpoint, watched from the
    other, and the relative drops, with both conditions' success rates.

    ``comparable`` is False when either condition arrives in under :data:`MIN_SUCCESS` of
    its episodes: its arrived score then stands for the few runs that made it.
    """
    by = {(c["query_viewpoint"], c["observer_viewpoint"]): c for c in result["conditions"]}
    drops = []
    for (q, o), c in by.items():
        if q == o or (q, q) not in by:
            continue
        matched = by[(q, q)]
        same = matched["observer_score_arrived"]["mean"]
        other = c["observer_score_arrived"]["mean"]
        if same is None or other is None:
            continue
        fair_same = matched.get("pace_fair_score_arrived", {}).get("mean")
        fair_other = c.get("pace_fair_score_arrived", {}).get("mean")
        fair_drop = None
        if fair_same is not None and fair_other is not None and fair_same > 0:
            fair_drop = (fair_same - fair_other) / fair_same
        drops.append(
            {
                "query": q,
                "observer": o,
                "pace_fair_matched": fair_same,
                "pace_fair_mismatched": fair_other,
                "pace_fair_drop": fair_drop,
                "matched": same,
                "mismatched": other,
                "drop": (same - other) / same if same > 0 else None,
                "success_rate": matched["success_rate"],
                "comparable": min(matched["success_rate"], c["success_rate"]) >= MIN_SUCCESS,
            }
        )
    return drops


def write_runs(runs: list[Run], scores: list[EpisodeScore], path: Path) -> None:
    """``runs.jsonl``: one line per episode, its motion and its scores from each viewpoint.

    What a later tool needs to show the same clips (``legible-il study create`` renders
    them): the told viewpoint, the objects, the time step, the flange path and the joints,
    and per watching viewpoint the observer's score, pause and guess.
    """
    by_run: dict[int, dict[str, Any]] = {}
    per_run = len(scores) // max(1, len(runs))
    for i, run in enumerate(runs):
        mine = scores[i * per_run : (i + 1) * per_run]
        by_run[i] = {
            "index": i,
            "query": str(run.query),
            "origin": run.origin,
            "dt": run.dt,
            "goal": [round(float(v), 6) for v in run.goal],
            "distractor": [round(float(v), 6) for v in run.distractor],
            "ee_path": np.round(run.ee_path, 6).tolist(),
            "qpos": np.round(run.qpos, 6).tolist(),
            "scores": {
                s.observer: {
                    "success": s.success,
                    "observer_score": s.observer_score,
                    "pace_fair_score": s.pace_fair_score,
                    "t_pause": s.t_pause,
                    "guess": s.guess,
                    "t_video": s.t_video,
                }
                for s in mine
            },
        }
    with path.open("w") as fh:
        for row in by_run.values():
            fh.write(json.dumps(row, allow_nan=False) + "\n")


def read_runs(path: Path) -> list[dict[str, Any]]:
    """The lines of a ``runs.jsonl`` (see :func:`write_runs`), with arrays as NumPy."""
    out = []
    for line in path.read_text().splitlines():
        if not line.strip():
            continue
        row = json.loads(line)
        for key in ("goal", "distractor", "ee_path", "qpos"):
            row[key] = np.asarray(row[key], dtype=np.float64)
        out.append(row)
    return out
