"""The noisy observer: a model of a participant, for ``study simulate`` and ``study fit``.

It is the automatic observer (:mod:`legible_il.legibility.observer`) with a person's noise.
Watching a clip from its viewpoint, at each frame ``i`` the automatic observer's evidence
for the goal over the distractor is

    D_i = (|S - G| - |x_i - G|) - (|S - D| - |x_i - D|)        (image-plane metres)

(how much nearer the hand has come to the goal than to the distractor), and its belief in
the goal is ``sigmoid(beta * D_i)``: it is sure of one object once ``|D_i| >= c`` with
``c = logit(threshold) / beta``. The noisy observer

1. **perceives** the evidence with noise: ``D_i + noise * e_i``, ``e_i`` independent standard
   normal draws, one per video frame (a misjudgement of the image distances, in metres);
2. is **sure** at the first frame ``i >= 1`` where the perceived evidence reaches ``c`` in
   either direction, leaning to the object it favours then;
3. **presses** Pause ``r`` seconds later, ``r ~ Normal(reaction_time, reaction_sd)`` (at least 0);
   a press that would come after the video has ended is none: the clip ends "not sure";
4. **names** the object it leans to with probability ``threshold``, the other otherwise: it
   is as often right as it is sure (a calibrated observer).

With ``noise = 0`` and ``reaction_sd = 0`` it pauses exactly where the automatic observer with
the same ``beta``, ``threshold`` and ``reaction_time`` pauses. Point 4 is what lets a fit tell
``beta`` from ``threshold``: with two objects the *timing* of a pause depends on them only
through ``c``, while the share of wrong names at a pause measures ``threshold``.

The likelihood of an answer (a pause time and a named object, or none) under these
parameters is exact: the first-crossing probabilities over frames are products of normal
probabilities, and the reaction time's normal density is summed over them. A small fixed
lapse (:data:`LAPSE`: an answer at random) keeps one stray answer from dominating a fit to
people. Pure NumPy and SciPy.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from legible_il.study.folder import ClipInfo
from legible_il.task.viewpoint import Viewpoint

__all__ = ["LAPSE", "ClipEvidence", "Decision", "NoisyObserver", "clip_evidence", "log_likelihood"]

LAPSE = 0.01
"""Share of answers the likelihood allows to be random (a pause anywhere, either object, or
none): robustness, not a parameter."""


@dataclass(frozen=True)
class NoisyObserver:
    """A simulated participant's parameters (see the module docstring); ``study simulate``
    takes them as its flags."""

    beta: float = 20.0
    """Rationality, per metre of image-plane path (as the automatic observer's)."""
    threshold: float = 0.8
    """Belief at which it is sure and pauses; it then names that object with this
    probability (a calibrated observer), the other otherwise."""
    reaction_time: float = 0.35
    """Mean seconds from being sure to the press."""
    reaction_sd: float = 0.05
    """Standard deviation of the reaction time, s."""
    noise: float = 0.01
    """Perception noise: standard deviation, in metres, of each frame's misjudgement of how
    much nearer the hand has come to one object than to the other."""

    def validate(self) -> NoisyObserver:
        if not (math.isfinite(self.beta) and self.beta > 0):
            raise ValueError(f"beta {self.beta!r}: it must be > 0 (per metre)")
        if not 0.5 < self.threshold < 1.0:
            raise ValueError(f"threshold {self.threshold!r}: it must lie in (0.5, 1)")
        for name in ("reaction_time", "reaction_sd", "noise"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f"{name} {value!r}: it must be a number >= 0")
        return self

    @property
    def decision_distance(self) -> float:
        """``c = logit(threshold) / beta``: the evidence (image-plane m) at which it is sure."""
        return math.log(self.threshold / (1 - self.threshold)) / self.beta

    def to_dict(self) -> dict[str, float]:
        return {k: float(v) for k, v in asdict(self).items()}


@dataclass(frozen=True)
class ClipEvidence:
    """What the observer sees of one clip."""

    evidence: NDArray[np.float64]
    """D_i per frame (frames,), image-plane metres; D_0 = 0."""
    dt: float
    duration: float
    """Seconds the video plays (frames * dt): a press later than this is none."""


def clip_evidence(clip: ClipInfo) -> ClipEvidence:
    """The evidence of a study clip, from its motion and objects as seen from its viewpoint."""
    view = Viewpoint.parse(clip.watched)
    p = view.project(clip.path_array)
    g = view.project(np.asarray(clip.goal, dtype=float))
    d = view.project(np.asarray(clip.distractor, dtype=float))
    dist_g = np.linalg.norm(p - g, axis=1)
    dist_d = np.linalg.norm(p - d, axis=1)
    evidence = (dist_g[0] - dist_g) - (dist_d[0] - dist_d)
    return ClipEvidence(evidence=evidence, dt=clip.dt, duration=clip.duration)


@dataclass(frozen=True)
class Decision:
    """What a simulated participant does with one clip."""

    t_press: float | None
    """Seconds into the clip at which it presses Pause; None: it lets the clip end."""
    named: str | None
    """``goal`` or ``distractor`` (None without a press)."""
    sure_at: float | None
    """When it became sure, s (None if never)."""


def decide(ev: ClipEvidence, observer: NoisyObserver, rng: np.random.Generator) -> Decision:
    """One simulated answer to a clip."""
    c = observer.decision_distance
    perceived = ev.evidence + observer.noise * rng.standard_normal(len(ev.evidence))
    sure = np.flatnonzero(np.abs(perceived[1:]) >= c) + 1
    reaction = max(0.0, rng.normal(observer.reaction_time, observer.reaction_sd))
    flip = rng.random() >= observer.threshold  # drawn always, so draws stay aligned
    if not len(sure):
        return Decision(None, None, None)
    i = int(sure[0])
    t = i * ev.dt + reaction
    if t > ev.duration:
        return Decision(None, None, i * ev.dt)
    lean = "goal" if perceived[i] > 0 else "distractor"
    other = "distractor" if lean == "goal" else "goal"
    return Decision(t, other if flip else lean, i * ev.dt)


@dataclass(frozen=True)
class Answer:
    """An observed answer, as the fit reads it."""

    clip: int
    """Index into the fit's list of ClipEvidence."""
    t_pause: float | None
    named: str | None


class _Prepared:
    """Clips and answers as padded arrays, so one likelihood is a few array operations."""

    def __init__(self, clips: list[ClipEvidence], answers: list[Answer]) -> None:
        n = max(len(ev.evidence) for ev in clips) - 1  # frames after the first
        self.evidence = np.zeros((len(clips), n))
        self.valid = np.zeros((len(clips), n), dtype=bool)
        self.times = np.zeros((len(clips), n))
        for j, ev in enumerate(clips):
            m = len(ev.evidence) - 1
            self.evidence[j, :m] = ev.evidence[1:]
            self.valid[j, :m] = True
            self.times[j] = np.arange(1, n + 1) * ev.dt
        self.duration = np.array([ev.duration for ev in clips])
        paused = [a for a in answers if a.t_pause is not None]
        self.p_clip = np.array([a.clip for a in paused], dtype=np.int64)
        self.p_time = np.array([a.t_pause for a in paused], dtype=float)
        self.p_goal = np.array([a.named == "goal" for a in paused], dtype=bool)
        self.p_duration = self.duration[self.p_clip] if len(paused) else np.zeros(0)
        unpaused = np.zeros(len(clips), dtype=np.int64)
        for a in answers:
            if a.t_pause is None:
                unpaused[a.clip] += 1
        self.unpaused = unpaused


def prepare(clips: list[ClipEvidence], answers: list[Answer]) -> _Prepared:
    """The data of :func:`log_likelihood`, prepared once for many evaluations."""
    return _Prepared(clips, answers)


def log_likelihood(
    observer: NoisyObserver,
    clips: list[ClipEvidence] | None = None,
    answers: list[Answer] | None = None,
    *,
    prepared: _Prepared | None = None,
) -> float:
    """Log-likelihood of the answers under the noisy observer (with the :data:`LAPSE`).

    Give ``clips`` and ``answers``, or ``prepared`` (:func:`prepare`) for repeated calls.
    """
    from scipy.special import ndtr

    data = prepared if prepared is not None else _Prepared(clips or [], answers or [])
    c = observer.decision_distance
    noise = max(observer.noise, 1e-6)
    sd = max(observer.reaction_sd, 1e-4)
    thr = observer.threshold
    # First-sure probabilities per clip and frame: leaning goal (fg) or distractor (fd).
    qg = np.where(data.valid, ndtr((data.evidence - c) / noise), 0.0)
    qd = np.where(data.valid, ndtr((-c - data.evidence) / noise), 0.0)
    stay = np.clip(1.0 - qg - qd, 0.0, 1.0)
    survive = np.cumprod(stay, axis=1)
    before = np.concatenate([np.ones((len(stay), 1)), survive[:, :-1]], axis=1)
    fg, fd = before * qg, before * qd
    never = survive[:, -1]
    press = data.times + observer.reaction_time
    total = 0.0
    if data.unpaused.any():
        late = 1.0 - ndtr((data.duration[:, None] - press) / sd)
        p_none = never + np.sum((fg + fd) * late, axis=1)
        p_none = (1 - LAPSE) * p_none + LAPSE * 0.5
        total += float(np.sum(data.unpaused * np.log(np.maximum(p_none, 1e-300))))
    if len(data.p_clip):
        z = (data.p_time[:, None] - press[data.p_clip]) / sd
        dens = np.exp(-0.5 * z * z) / (sd * math.sqrt(2 * math.pi))
        # Naming the goal: leaning to it and calibrated (thr), or leaning away and not.
        g, d = fg[data.p_clip], fd[data.p_clip]
        w = np.where(data.p_goal[:, None], g * thr + d * (1 - thr), g * (1 - thr) + d * thr)
        lik = np.sum(dens * w, axis=1)
        lik = (1 - LAPSE) * lik + LAPSE * 0.25 / data.p_duration
        total += float(np.sum(np.log(np.maximum(lik, 1e-300))))
    return total


def answers_of(rows: list[dict[str, Any]], clip_index: dict[str, int]) -> list[Answer]:
    """The fit's answers from export rows (trials, not interrupted, of known clips)."""
    return [
        Answer(clip_index[r["clip"]], r["t_pause"], r["guess"] or None)
        for r in rows
        if r["clip"] in clip_index and not r["practice"] and not r["interrupted"]
    ]
