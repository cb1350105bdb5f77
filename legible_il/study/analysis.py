"""The numbers of a study: per condition, per clip, and people against the automatic observer.

Computed from the answer rows (:meth:`legible_il.study.store.Store.rows`, the same rows
``study export`` writes), so anyone can recompute them from the CSV. Practice answers and
interrupted clips (the page was reloaded or left while a clip played) are left out. People
and simulated participants are analysed separately, never together.

Per condition, as in the paper's Fig. 3: each participant's mean Eq. 3 score over the
condition's clips, then the mean ± standard error over participants (n participants); the
share of right guesses and the share of clips never paused, over answers; the mean
``t_pause`` over paused answers; the automatic observer's score on the same clips (mean ±
standard error over clips); guess agreement with it (the share of answers naming what it
named, "not sure" included); and the spread between participants (the standard deviation of
their condition means). Per clip: the mean human score beside the automatic observer's, and
over clips their Spearman rank correlation with a percentile bootstrap 95% interval over
clips. Pure NumPy and SciPy.
"""

from __future__ import annotations

import math
from collections import defaultdict
from typing import Any

import numpy as np

from legible_il.study.folder import Study

__all__ = ["analyse", "analysed_rows"]


def _stat(values: list[Any]) -> dict[str, float | None]:
    vals = [float(v) for v in values if v is not None and math.isfinite(v)]
    if not vals:
        return {"mean": None, "sem": None, "sd": None, "n": 0}
    sd = float(np.std(vals, ddof=1)) if len(vals) > 1 else None
    return {
        "mean": float(np.mean(vals)),
        "sem": sd / math.sqrt(len(vals)) if sd is not None else None,
        "sd": sd,
        "n": len(vals),
    }


def _share(flags: list[bool]) -> float | None:
    return float(np.mean(flags)) if flags else None


def _spearman(x: np.ndarray, y: np.ndarray) -> float | None:
    from scipy.stats import rankdata

    if len(x) < 3 or np.ptp(x) == 0 or np.ptp(y) == 0:
        return None
    # Spearman's rho: Pearson's correlation of the ranks (ties get their mean rank).
    rho = float(np.corrcoef(rankdata(x), rankdata(y))[0, 1])
    return rho if math.isfinite(rho) else None


def _rank_agreement(
    human: np.ndarray, auto: np.ndarray, bootstrap: int, rng: np.random.Generator
) -> dict[str, Any]:
    rho = _spearman(human, auto)
    out: dict[str, Any] = {"spearman": rho, "ci95": None, "clips": len(human), "bootstrap": 0}
    if rho is None:
        why = "fewer than 3 clips" if len(human) < 3 else "no variation in a score"
        out["note"] = f"no rank correlation: {why}"
        return out
    if bootstrap > 0:
        samples = []
        for _ in range(bootstrap):
            idx = rng.integers(0, len(human), len(human))
            r = _spearman(human[idx], auto[idx])
            if r is not None:
                samples.append(r)
        if len(samples) >= max(20, bootstrap // 2):
            lo, hi = np.percentile(samples, [2.5, 97.5])
            out["ci95"] = [float(lo), float(hi)]
            out["bootstrap"] = len(samples)
    return out


def analysed_rows(rows: list[dict[str, Any]], simulated: bool) -> list[dict[str, Any]]:
    """The answers analysed: trials, not interrupted, of people or of simulated participants."""
    return [
        r
        for r in rows
        if not r["practice"]
        and not r["interrupted"]
        and not r["too_soon"]
        and bool(r["simulated"]) == simulated
    ]


def _group(study: Study, rows: list[dict[str, Any]], bootstrap: int, seed: int) -> dict[str, Any]:
    rng = np.random.default_rng(seed)
    clips = {c.id: c for c in study.trials}
    people = sorted({r["participant"] for r in rows})
    conditions = []
    for cond in study.conditions:
        mine = [r for r in rows if r["condition"] == cond.key]
        cond_clips = [c for c in study.trials if c.condition == cond.key]
        if not cond_clips:
            continue
        per_person: dict[str, list[float]] = defaultdict(list)
        for r in mine:
            per_person[r["participant"]].append(float(r["score"]))
        means = [float(np.mean(v)) for v in per_person.values()]
        score = _stat(means)
        auto_guess = {c.id: c.automatic.get("guess") for c in cond_clips}
        conditions.append(
            {
                "key": cond.key,
                "label": cond.label,
                "source": cond.source,
                "told": cond.told,
                "watched": cond.watched,
                "n_participants": len(per_person),
                "n_answers": len(mine),
                "n_clips": len(cond_clips),
                "score": score,
                "between_participant_sd": score["sd"],
                "correct_share": _share([r["guess"] == "goal" for r in mine]),
                "no_pause_share": _share([r["t_pause"] is None for r in mine]),
                "t_pause_s": _stat([r["t_pause"] for r in mine if r["t_pause"] is not None]),
                "automatic_score": _stat(
                    [float(c.automatic.get("score") or 0.0) for c in cond_clips]
                ),
                "automatic_pace_fair_score": _stat(
                    [
                        float(c.automatic["pace_fair_score"])
                        for c in cond_clips
                        if c.automatic.get("pace_fair_score") is not None
                    ]
                ),
                "automatic_correct_share": _share(
                    [c.automatic.get("guess") == "goal" for c in cond_clips]
                ),
                "automatic_t_pause_s": _stat(
                    [
                        c.automatic.get("t_pause")
                        for c in cond_clips
                        if c.automatic.get("t_pause") is not None
                    ]
                ),
                "guess_agreement": _share(
                    [(r["guess"] or None) == auto_guess.get(r["clip"]) for r in mine]
                ),
            }
        )
    per_clip = []
    for cid, clip in clips.items():
        mine = [r for r in rows if r["clip"] == cid]
        if not mine:
            continue
        answers = [(r["guess"] or "none") for r in mine]
        pairs = [
            a == b for i, a in enumerate(answers) for b in answers[i + 1 :]
        ]  # participants naming the same thing
        per_clip.append(
            {
                "clip": cid,
                "condition": clip.condition,
                "label": study.condition(clip.condition).label,
                "n": len(mine),
                "score": float(np.mean([r["score"] for r in mine])),
                "correct_share": _share([r["guess"] == "goal" for r in mine]),
                "t_pause_s": _stat([r["t_pause"] for r in mine if r["t_pause"] is not None])[
                    "mean"
                ],
                "automatic_score": float(clip.automatic.get("score") or 0.0),
                "automatic_guess": clip.automatic.get("guess"),
                "automatic_t_pause_s": clip.automatic.get("t_pause"),
                "guess_agreement": _share(
                    [(r["guess"] or None) == clip.automatic.get("guess") for r in mine]
                ),
                "participant_agreement": _share(pairs),
            }
        )
    human = np.array([c["score"] for c in per_clip])
    auto = np.array([c["automatic_score"] for c in per_clip])
    overall_person: dict[str, list[float]] = defaultdict(list)
    for r in rows:
        overall_person[r["participant"]].append(float(r["score"]))
    person_means = [float(np.mean(v)) for v in overall_person.values()]
    between = [
        c["participant_agreement"] for c in per_clip if c["participant_agreement"] is not None
    ]
    return {
        "participants": len(people),
        "completed": len({r["participant"] for r in rows if r["completed"]}),
        "answers": len(rows),
        "score": _stat(person_means),
        "correct_share": _share([r["guess"] == "goal" for r in rows]),
        "conditions": conditions,
        "clips": per_clip,
        "agreement": {
            "rank": _rank_agreement(human, auto, bootstrap, rng),
            "mean_difference": float(np.mean(human - auto)) if len(per_clip) else None,
            "guess_agreement": _share(
                [
                    (r["guess"] or None) == clips[r["clip"]].automatic.get("guess")
                    for r in rows
                    if r["clip"] in clips
                ]
            ),
        },
        "variability": {
            "between_participant_sd": _stat(person_means)["sd"],
            "participant_guess_agreement": float(np.mean(between)) if between else None,
        },
    }


def analyse(
    study: Study, rows: list[dict[str, Any]], *, bootstrap: int = 2000, seed: int = 0
) -> dict[str, Any]:
    """``{"people": ..., "simulated": ...}``: each None without answers (see the module)."""
    out: dict[str, Any] = {}
    for name, flag in (("people", False), ("simulated", True)):
        mine = analysed_rows(rows, flag)
        out[name] = _group(study, mine, bootstrap, seed) if mine else None
    out["excluded"] = {
        "practice": sum(1 for r in rows if r["practice"]),
        "interrupted": sum(1 for r in rows if r["interrupted"] and not r["practice"]),
        "too_soon": sum(1 for r in rows if r["too_soon"] and not r["practice"]),
    }
    return out
