"""The noisy observer: without noise it is the automatic observer; its likelihood is right; the
fit recovers known parameters from answers drawn offline (no browser: quick)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from legible_il.legibility.episode import score_episode
from legible_il.legibility.metrics import goal_posterior
from legible_il.legibility.observer import ObserverConfig
from legible_il.study.fit import fit_answers
from legible_il.study.model import (
    Answer,
    ClipEvidence,
    NoisyObserver,
    clip_evidence,
    decide,
    log_likelihood,
)
from legible_il.task.viewpoint import Viewpoint


def test_evidence_is_the_automatic_observers_belief(study):
    for clip in study.clips:
        ev = clip_evidence(clip)
        post = goal_posterior(
            clip.path_array, np.stack([clip.goal, clip.distractor]), clip.watched, beta=20.0
        )
        assert np.allclose(1 / (1 + np.exp(-20.0 * ev.evidence)), post[:, 0], atol=1e-9)
        assert ev.duration == pytest.approx(clip.frames * clip.dt)


@pytest.mark.parametrize(("beta", "threshold", "delay"), [(20.0, 0.8, 0.0), (35.0, 0.9, 0.3)])
def test_without_noise_it_pauses_where_the_automatic_observer_does(study, beta, threshold, delay):
    noiseless = NoisyObserver(beta, threshold, delay, reaction_sd=0.0, noise=0.0)
    for clip in study.clips:
        auto = score_episode(
            clip.path_array,
            clip.goal,
            clip.distractor,
            Viewpoint.parse(clip.watched),
            clip.dt,
            ObserverConfig(beta, threshold, delay),
        )
        d = decide(clip_evidence(clip), noiseless, np.random.default_rng(0))
        if auto.t_pause is None:
            assert d.t_press is None or d.t_press > auto.clip.t_video
        else:
            assert d.t_press == pytest.approx(auto.t_pause)
            assert d.sure_at == pytest.approx(auto.t_pause - delay)


def test_named_object_is_right_as_often_as_the_threshold():
    ev = ClipEvidence(
        evidence=np.linspace(0.0, 0.3, 91, dtype=np.float64), dt=1 / 30, duration=91 / 30
    )
    o = NoisyObserver(20.0, 0.75, 0.2, 0.05, 0.005)
    named = [decide(ev, o, np.random.default_rng(k)).named for k in range(4000)]
    assert named.count("goal") / len(named) == pytest.approx(0.75, abs=0.025)


def test_likelihood_matches_the_simulation():
    """The likelihood's P(no pause) and P(goal named) agree with simulated frequencies."""
    rising = np.asarray(np.linspace(0.0, 0.12, 61) ** 1.3, dtype=np.float64)
    ev = ClipEvidence(evidence=rising, dt=1 / 30, duration=61 / 30)
    o = NoisyObserver(25.0, 0.85, 0.4, 0.1, 0.01)
    draws = [decide(ev, o, np.random.default_rng(k)) for k in range(3000)]
    p_none = sum(d.t_press is None for d in draws) / len(draws)
    model_none = math.exp(log_likelihood(o, [ev], [Answer(0, None, None)]))
    assert model_none == pytest.approx((1 - 0.01) * p_none + 0.01 * 0.5, abs=0.03)
    # The density over pause times integrates, with P(none), to 1.
    grid = np.linspace(0, ev.duration, 400)
    dens = [
        math.exp(log_likelihood(o, [ev], [Answer(0, float(t), "goal")]))
        + math.exp(log_likelihood(o, [ev], [Answer(0, float(t), "distractor")]))
        for t in grid
    ]
    assert float(np.trapezoid(dens, grid)) + model_none == pytest.approx(1.0, abs=0.02)


def test_fit_recovers_known_parameters_offline(study):
    true = NoisyObserver(
        beta=30.0, threshold=0.85, reaction_time=0.3, reaction_sd=0.06, noise=0.008
    )
    evidence = [clip_evidence(c) for c in study.trials]
    answers, who = [], []
    for p in range(40):
        for j, ev in enumerate(evidence):
            d = decide(ev, true, np.random.default_rng([11, p, j]))
            answers.append(Answer(j, d.t_press, d.named))
            who.append(f"p{p}")
    best = fit_answers(evidence, answers, who, bootstrap=0)["observer"]
    assert best.threshold == pytest.approx(0.85, abs=0.05)
    assert best.beta == pytest.approx(30.0, rel=0.3)
    assert best.reaction_time == pytest.approx(0.3, abs=0.04)
    assert best.decision_distance == pytest.approx(true.decision_distance, rel=0.12)
