"""Time vectorised legibility scoring against per-trajectory Python loops.

Scores ``--batch`` random reaches of ``--steps`` samples (all metrics, one viewpoint) with
:func:`legible_il.legibility.metrics.score_trajectories` in one call, then the same inputs with

* a plain Python loop over trajectories and samples (``math`` only), on ``--subset``
  trajectories and extrapolated to the full batch, and
* a Python loop over trajectories calling the NumPy code one trajectory at a time,

checks that all three agree, and prints the times and ratios::

    .venv/bin/python benchmarks/bench_legibility.py --batch 1000 --steps 300
"""

from __future__ import annotations

import argparse
import math
import time
from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from legible_il.legibility.metrics import (
    DEFAULT_BETA,
    DEFAULT_GOAL_RADIUS,
    score_trajectories,
)
from legible_il.legibility.observer import DEFAULT_OBSERVER
from legible_il.task.viewpoint import Viewpoint

KEYS = (
    "dragan_legibility",
    "observer_score",
    "t_pause",
    "guess",
    "min_clearance",
    "path_length",
    "time_to_goal",
    "min_height",
    "max_height",
)


def make_inputs(
    batch: int, steps: int, seed: int
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Random minimum-jerk reaches with a random bulge, and per-trajectory goal/distractor."""
    rng = np.random.default_rng(seed)
    tau = np.linspace(0.0, 1.0, steps)
    s = (10 * tau**3 - 15 * tau**4 + 6 * tau**5)[None, :, None]
    start = np.array([0.2, 0.0, 0.15]) + rng.normal(0, 0.02, (batch, 1, 3))
    goals = np.stack(
        [
            rng.uniform([0.35, -0.2, 0.02], [0.55, 0.2, 0.08], (batch, 3)),
            rng.uniform([0.35, -0.2, 0.02], [0.55, 0.2, 0.08], (batch, 3)),
        ],
        axis=1,
    )
    bulge = rng.normal(0, 0.08, (batch, 1, 3))
    paths = start + s * (goals[:, None, 0] - start) + np.sin(np.pi * s) * bulge
    return paths, goals


def score_python(
    path: list[list[float]], goals: list[list[float]], vp: Viewpoint, dt: float
) -> dict[str, float]:
    """Every metric for one trajectory with plain Python loops (the naive implementation)."""
    m = vp.projection_matrix.tolist()

    def proj(q: list[float]) -> tuple[float, float]:
        return (
            m[0][0] * q[0] + m[0][1] * q[1] + m[0][2] * q[2],
            m[1][0] * q[0] + m[1][1] * q[1] + m[1][2] * q[2],
        )

    p2 = [proj(q) for q in path]
    g2 = [proj(g) for g in goals]
    n, k = len(p2), len(g2)
    d0 = [math.dist(p2[0], g) for g in g2]
    post: list[list[float]] = []
    for q in p2:
        logits = [DEFAULT_BETA * (d0[j] - math.dist(q, g2[j])) for j in range(k)]
        top = max(logits)
        w = [math.exp(x - top) for x in logits]
        total = sum(w)
        post.append([x / total for x in w])
    # Legibility: trapezoid weights (n - 1 - i), the first halved.
    num = den = 0.0
    for i in range(n):
        f = (n - 1 - i) * (0.5 if i == 0 else 1.0)
        num += f * post[i][0]
        den += f
    # The online observer: the first sample at which one goal is believed >= the threshold
    # (and above every other), guessing that goal.
    first, guess = -1, -1
    for i in range(n):
        best = max(range(k), key=lambda j: post[i][j])
        others = [post[i][j] for j in range(k) if j != best]
        if post[i][best] >= DEFAULT_OBSERVER.threshold and post[i][best] > max(others):
            first, guess = i, best
            break
    committed = first >= 0
    clearance = math.inf
    for i in range(n - 1):
        ax, ay = p2[i]
        bx, by = p2[i + 1]
        for gx, gy in g2[1:]:
            ab2 = (bx - ax) ** 2 + (by - ay) ** 2
            t = 0.0 if ab2 == 0 else ((gx - ax) * (bx - ax) + (gy - ay) * (by - ay)) / ab2
            t = min(1.0, max(0.0, t))
            clearance = min(clearance, math.hypot(ax + t * (bx - ax) - gx, ay + t * (by - ay) - gy))
    length = sum(math.dist(path[i], path[i + 1]) for i in range(n - 1))
    ttg = math.nan
    for i, q in enumerate(path):
        if math.dist(q, goals[0]) <= DEFAULT_GOAL_RADIUS:
            ttg = i * dt
            break
    zs = [q[2] for q in path]
    return {
        "dragan_legibility": num / den,
        "observer_score": (n - 1 - first) / (n - 1) if committed and guess == 0 else 0.0,
        "t_pause": first * dt if committed else math.nan,
        "guess": float(guess),
        "min_clearance": clearance,
        "path_length": length,
        "time_to_goal": ttg,
        "min_height": min(zs),
        "max_height": max(zs),
    }


def best_time(fn: Callable[[], object], repeats: int) -> float:
    """Best wall time of ``repeats`` calls, seconds (the least disturbed by other load)."""
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description="Time vectorised legibility scoring.")
    parser.add_argument("--batch", type=int, default=1000, help="trajectories to score")
    parser.add_argument("--steps", type=int, default=300, help="samples per trajectory")
    parser.add_argument(
        "--subset",
        type=int,
        default=None,
        help="trajectories for the pure Python loop, extrapolated (default: all)",
    )
    parser.add_argument("--viewpoint", default="top", help="'top', 'side' or 'AZ,EL'")
    parser.add_argument("--repeats", type=int, default=5, help="timing repeats (best kept)")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    vp = Viewpoint.parse(args.viewpoint)
    dt = 1.0 / 30.0
    paths, goals = make_inputs(args.batch, args.steps, args.seed)
    subset = args.batch if args.subset is None else max(1, min(args.subset, args.batch))

    vec = score_trajectories(paths, goals, vp, dt)
    t_vec = best_time(lambda: score_trajectories(paths, goals, vp, dt), args.repeats)

    path_lists, goal_lists = paths[:subset].tolist(), goals[:subset].tolist()
    py: list[dict[str, float]] = []
    t0 = time.perf_counter()
    for p, g in zip(path_lists, goal_lists, strict=True):
        py.append(score_python(p, g, vp, dt))
    t_py = (time.perf_counter() - t0) * args.batch / subset

    def numpy_loop() -> list[dict[str, NDArray[np.float64]]]:
        return [score_trajectories(paths[i], goals[i], vp, dt) for i in range(args.batch)]

    t_np_loop = best_time(numpy_loop, max(1, args.repeats // 2))
    one_by_one = numpy_loop()

    # All three must give the same numbers, or the timings compare different work.
    for key in KEYS:
        want = vec[key]
        got_py = np.array([r[key] for r in py])
        got_np = np.array([r[key] for r in one_by_one])
        np.testing.assert_allclose(got_py, want[:subset], rtol=1e-9, atol=1e-12, err_msg=key)
        np.testing.assert_allclose(got_np, want, rtol=1e-12, err_msg=key)

    print(
        f"{args.batch} trajectories x {args.steps} steps, {goals.shape[1]} goals, "
        f"viewpoint {vp.label}, all metrics; results agree"
    )
    extrapolated = f", extrapolated from {subset}" if subset < args.batch else ""
    rows = [
        ("vectorised, one call", t_vec),
        (f"pure Python loop{extrapolated}", t_py),
        ("NumPy, one call per trajectory", t_np_loop),
    ]
    for name, seconds in rows:
        print(f"  {name:<44} {seconds * 1e3:9.1f} ms   {seconds / t_vec:6.1f}x")


if __name__ == "__main__":
    main()
