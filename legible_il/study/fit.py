"""``legible-il study fit``: the observer parameters that best explain the recorded answers.

Maximum likelihood under the noisy observer of :mod:`legible_il.study.model` (its exact
likelihood of each pause time and named object, or of a clip that ended unpaused), over
``beta``, ``threshold``, the reaction time and two nuisance parameters (the reaction time's
spread and the perception noise). The optimiser works on ``c = logit(threshold) / beta``
(the evidence at which the observer is sure, which the pause times measure) and on
``threshold`` (which the share of wrong names at a pause measures), so the two are nearly
independent; ``beta = logit(threshold) / c``. Uncertainty: a bootstrap over participants
(participants resampled with replacement, the fit repeated), giving a standard error and a
percentile 95% interval per parameter.

The file written is the observer config ``eval``, ``score`` and ``dataset info`` take with
``--observer``: ``{"observer": {"beta", "threshold", "reaction_time"}, "fit": {...}}``.
"""

from __future__ import annotations

import json
import math
import sys
from collections.abc import Sequence
from typing import Any

import numpy as np

from legible_il.errors import UserError
from legible_il.legibility.observer import ObserverConfig
from legible_il.study.analysis import analysed_rows
from legible_il.study.config import FitConfig
from legible_il.study.folder import load_study
from legible_il.study.model import (
    Answer,
    ClipEvidence,
    NoisyObserver,
    answers_of,
    clip_evidence,
    log_likelihood,
    prepare,
)
from legible_il.study.store import Store

__all__ = ["fit", "fit_answers"]

# Bounds of the optimiser's coordinates (see _unpack).
_BOUNDS = [
    (math.log(0.002), math.log(1.0)),  # log c, m
    (-6.0, 7.0),  # logit(2 * threshold - 1): threshold in (0.501, 0.9995)
    (0.0, 3.0),  # reaction time, s
    (math.log(0.005), math.log(2.0)),  # log reaction sd, s
    (math.log(1e-4), math.log(0.5)),  # log perception noise, m
]


def _unpack(x: Sequence[float]) -> NoisyObserver:
    c = math.exp(x[0])
    thr = 0.5 + 0.5 / (1.0 + math.exp(-x[1]))
    beta = math.log(thr / (1 - thr)) / c
    return NoisyObserver(
        beta=beta,
        threshold=thr,
        reaction_time=float(x[2]),
        reaction_sd=math.exp(x[3]),
        noise=math.exp(x[4]),
    )


def _pack(o: NoisyObserver) -> list[float]:
    u = 2 * o.threshold - 1
    x = [
        math.log(o.decision_distance),
        math.log(u / (1 - u)),
        o.reaction_time,
        math.log(max(o.reaction_sd, 0.006)),
        math.log(max(o.noise, 2e-4)),
    ]
    return [min(max(v, lo), hi) for v, (lo, hi) in zip(x, _BOUNDS, strict=True)]


def _maximise(
    clips: list[ClipEvidence], answers: list[Answer], starts: list[list[float]]
) -> tuple[NoisyObserver, float]:
    from scipy.optimize import minimize

    data = prepare(clips, answers)

    def loss(x: np.ndarray) -> float:
        return -log_likelihood(_unpack(x.tolist()), prepared=data)

    best = None
    for x0 in starts:
        res = minimize(loss, np.array(x0), method="L-BFGS-B", bounds=_BOUNDS)
        if best is None or res.fun < best.fun:
            best = res
    assert best is not None
    return _unpack(best.x.tolist()), -float(best.fun)


def _starts(clips: list[ClipEvidence]) -> list[list[float]]:
    top = max(float(np.max(np.abs(ev.evidence))) for ev in clips) or 0.1
    out = []
    for share, thr in ((0.25, 0.8), (0.5, 0.8), (0.5, 0.95)):
        c = share * top
        beta = math.log(thr / (1 - thr)) / c
        out.append(_pack(NoisyObserver(beta, thr, 0.3, 0.1, 0.01)))
    return out


def fit_answers(
    clips: list[ClipEvidence],
    answers: list[Answer],
    participant_of: list[str],
    *,
    bootstrap: int = 100,
    seed: int = 0,
    progress: bool = False,
) -> dict[str, Any]:
    """The maximum-likelihood observer for ``answers`` (``participant_of[k]`` is answer k's
    participant) and its bootstrap uncertainty over participants."""
    best, ll = _maximise(clips, answers, _starts(clips))
    people = sorted(set(participant_of))
    by_person: dict[str, list[int]] = {p: [] for p in people}
    for k, p in enumerate(participant_of):
        by_person[p].append(k)
    rng = np.random.default_rng(seed)
    names = ("beta", "threshold", "reaction_time", "reaction_sd", "noise", "decision_distance")
    samples: dict[str, list[float]] = {n: [] for n in names}
    start = _pack(best)
    from tqdm import tqdm

    for _ in tqdm(range(bootstrap), desc="bootstrap", unit="refit", disable=not progress):
        chosen = rng.choice(len(people), size=len(people), replace=True)
        picked = [answers[k] for i in chosen for k in by_person[people[i]]]
        o, _ll = _maximise(clips, picked, [start])
        for n in names:
            samples[n].append(getattr(o, n) if n != "decision_distance" else o.decision_distance)
    estimates = {}
    for n in names:
        value = getattr(best, n) if n != "decision_distance" else best.decision_distance
        entry: dict[str, Any] = {"value": float(value)}
        if bootstrap >= 2:
            s = np.asarray(samples[n])
            entry["se"] = float(np.std(s, ddof=1))
            entry["ci95"] = [float(v) for v in np.percentile(s, [2.5, 97.5])]
        estimates[n] = entry
    return {"observer": best, "log_likelihood": ll, "estimates": estimates}


MIN_PARTICIPANTS = 5
MIN_PAUSED_ANSWERS = 30
"""Below these the three parameters are not pinned down: 2 people and 9 answers fitted a
beta of 486 and a reaction time of 1.57 s. 30 paused answers is 10 per parameter."""


def fit_warnings(participants: int, answers: int, paused: int) -> list[str]:
    """What makes a fit under-determined, each said with the counts it rests on."""
    out = []
    if participants < MIN_PARTICIPANTS or paused < MIN_PAUSED_ANSWERS:
        out.append(
            f"the fit rests on {participants} participant(s), {answers} answer(s) and "
            f"{paused} paused answer(s), fewer than {MIN_PARTICIPANTS} participants and "
            f"{MIN_PAUSED_ANSWERS} paused answers (10 per parameter): its beta, threshold "
            "and reaction time are under-determined; see the bootstrap's spread in "
            "fit.estimates, and collect more answers before using it"
        )
    return out


def fit(cfg: FitConfig) -> dict[str, Any]:
    """Fit the study's people (or simulated participants); write ``cfg.output``."""
    if cfg.output.suffix.lower() != ".json":
        raise UserError(f"--output {cfg.output}: name a .json file (an observer config)")
    if not cfg.output.parent.is_dir():
        raise UserError(f"--output {cfg.output}: folder {cfg.output.parent} does not exist")
    if cfg.bootstrap < 0:
        raise UserError(f"--bootstrap {cfg.bootstrap}: it must be 0 or more")
    study = load_study(cfg.study, check_videos=False)
    with Store(study, cfg.database, create=False) as store:
        rows = store.rows()
    who = "simulated participants" if cfg.simulated else "people"
    if cfg.completed_only:
        rows = [r for r in rows if r["completed"]]
    mine = analysed_rows(rows, cfg.simulated)  # as the report: no interrupted, no too-soon
    index = {c.id: i for i, c in enumerate(study.trials)}
    evidence = [clip_evidence(c) for c in study.trials]
    answers = answers_of(mine, index)
    participants = [r["participant"] for r in mine if r["clip"] in index]
    if not answers:
        other = [r for r in rows if bool(r["simulated"]) != cfg.simulated and not r["practice"]]
        hint = (
            " (there are answers of simulated participants: add --simulated to fit those)"
            if other and not cfg.simulated
            else ""
        )
        raise UserError(f"{study.root}: no answers of {who} to fit{hint}")
    if len(set(participants)) < 2:
        raise UserError(
            f"{study.root}: answers of {len(set(participants))} {who}; a fit needs at least 2"
        )
    result = fit_answers(
        evidence,
        answers,
        participants,
        bootstrap=cfg.bootstrap,
        seed=cfg.seed,
        progress=cfg.progress,
    )
    best: NoisyObserver = result["observer"]
    observer = ObserverConfig(
        beta=round(best.beta, 6),
        threshold=round(best.threshold, 6),
        reaction_time=round(best.reaction_time, 6),
    ).validate()
    paused = [a for a in answers if a.t_pause is not None]
    warnings = fit_warnings(len(set(participants)), len(answers), len(paused))
    for warning in warnings:
        print(f"legible-il: warning: {warning}", file=sys.stderr)
    out = {
        "observer": observer.to_dict(),
        "fit": {
            "study": str(study.root),
            "study_id": study.id,
            "fitted": who,
            "participants": len(set(participants)),
            "answers": len(answers),
            "paused": len(paused),
            "method": "maximum likelihood under the noisy observer of legible_il.study.model "
            "(perception noise per frame, normal reaction time, calibrated naming, 1% lapse); "
            f"uncertainty from {cfg.bootstrap} bootstrap resamples of the participants",
            "log_likelihood": result["log_likelihood"],
            "estimates": result["estimates"],
            "warnings": warnings,
        },
    }
    cfg.output.write_text(json.dumps(out, indent=2, allow_nan=False) + "\n")
    return out
