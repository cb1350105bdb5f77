"""RL training throughput of each algorithm (and environment count), side by side in one run;
with ``--to-bar``, the wall time each setting takes to reach the success bar.

    uv run python benchmarks/bench_rl.py [--algos sac sac-jax crossq] [--n-envs 4]
        [--steps 3000] [--updates-per-step 1.0]
    uv run python benchmarks/bench_rl.py --to-bar [--seeds 0 1] [--max-steps 200000]

For each algorithm and environment count: environment steps per second of sampling alone
(random torques through the vectorised env) and of training (with the settings of
``legible-il rl train``, timed after ``learning_starts`` and a warm-up that compiles the JAX
updates), where that training time goes (the gradient updates, the environment steps, the
rest: acting, the replay buffer, callbacks), the projected wall time of a 200K step run, and
each row's training speed over the first row's.

``--to-bar`` trains, for each seed, the settings of ``rl train`` before issue 19 (SB3's SAC on
the raw observation) and today's defaults, one after the other, each validated every 10K
steps on 20 fixed scenes per view and stopped when every view reaches ``--bar`` (or at
``--max-steps``): it prints the wall time and steps to the bar, and the ratio. This takes
real training time (up to about 30 min a run for the old settings). The machine's load
average is printed with the figures: on a shared machine they are noisy.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from dataclasses import replace
from pathlib import Path
from typing import Any


def timed_learn(model: Any, steps: int) -> tuple[float, dict[str, float], int]:
    """``model.learn(steps)`` continued: its wall time, the seconds spent in the gradient
    updates and in the environment steps, and the number of updates."""
    spent = {"updates": 0.0, "env": 0.0}
    updates = 0
    train, step = model.train, model.env.step

    def timed_train(gradient_steps: int, batch_size: int = 64) -> None:
        nonlocal updates
        t0 = time.perf_counter()
        train(gradient_steps, batch_size)
        spent["updates"] += time.perf_counter() - t0
        updates += gradient_steps

    def timed_step(actions: Any) -> Any:
        t0 = time.perf_counter()
        out = step(actions)
        spent["env"] += time.perf_counter() - t0
        return out

    model.train, model.env.step = timed_train, timed_step
    t = time.perf_counter()
    model.learn(steps, reset_num_timesteps=False)
    return time.perf_counter() - t, spent, updates


def main() -> None:
    from legible_il.rl.algos import ALGOS
    from legible_il.rl.config import RLTrainConfig

    defaults = RLTrainConfig(output=Path("."))  # the settings of `legible-il rl train`
    parser = argparse.ArgumentParser(description="RL training steps/s per algorithm and envs")
    parser.add_argument("--algos", nargs="+", choices=ALGOS, default=list(ALGOS))
    parser.add_argument("--n-envs", type=int, nargs="+", default=[defaults.n_envs])
    parser.add_argument("--steps", type=int, default=3000)
    parser.add_argument("--updates-per-step", type=float, default=defaults.updates_per_step)
    parser.add_argument("--hidden", type=int, nargs="+", default=list(defaults.hidden))
    parser.add_argument("--batch-size", type=int, default=defaults.batch_size)
    parser.add_argument("--to-bar", action="store_true", help="wall time to the success bar")
    parser.add_argument("--seeds", type=int, nargs="+", default=[0])
    parser.add_argument("--max-steps", type=int, default=defaults.steps)
    parser.add_argument("--bar", type=float, default=defaults.stop_at)
    parser.add_argument(
        "--settings", nargs="+", choices=("before", "today"), default=["before", "today"]
    )
    args = parser.parse_args()
    if args.to_bar:
        to_bar(defaults, args.seeds, args.max_steps, args.bar, args.settings)
        return

    import numpy as np
    import torch

    from legible_il.rl.algos import limit_jax_threads
    from legible_il.rl.train import build_model, make_vec_env

    torch.set_num_threads(1)
    limit_jax_threads(1)
    base = RLTrainConfig(
        output=Path(tempfile.mkdtemp()),
        hidden=tuple(args.hidden),
        batch_size=args.batch_size,
        updates_per_step=args.updates_per_step,
        learning_starts=1000,
        progress=False,
    )
    first = None
    for algo in args.algos:
        for n in args.n_envs:
            cfg = replace(base, n_envs=n, algo=algo)
            env = make_vec_env(cfg, 0)
            env.reset()
            actions = np.random.default_rng(0).uniform(-1, 1, (500, n, 6)).astype(np.float32)
            t = time.perf_counter()
            for a in actions:
                env.step(a)
            sample = 500 * n / (time.perf_counter() - t)
            model = build_model(cfg, env)
            model.learn(cfg.learning_starts + 200)  # fill the buffer; compile the updates
            wall, spent, updates = timed_learn(model, args.steps)
            trained = args.steps / wall
            first = first or trained
            env.close()
            rest = wall - spent["updates"] - spent["env"]
            print(
                f"{algo:8s} {n} env(s): sampling {sample:6.0f} env steps/s, "
                f"training {trained:6.1f} env steps/s ({trained / first:.2f}x; "
                f"200K steps in {200_000 / trained / 60:5.1f} min); of the training time "
                f"updates {100 * spent['updates'] / wall:.0f}% "
                f"({1000 * spent['updates'] / max(updates, 1):.2f} ms each, {updates}), "
                f"env steps {100 * spent['env'] / wall:.0f}%, the rest {100 * rest / wall:.0f}%",
                flush=True,
            )
    print(
        f"hidden {args.hidden}, batch {args.batch_size}, {args.updates_per_step} updates/step, "
        f"1 thread; load average {os.getloadavg()[0]:.2f}"
    )


def to_bar(defaults: Any, seeds: list[int], max_steps: int, bar: float, which: list[str]) -> None:
    """Train the old and today's settings to the validation bar; print wall time and steps."""
    from legible_il.rl.train import train

    named = {
        "before": ("before (sac, raw observation)", replace(defaults, algo="sac", offsets=False)),
        "today": ("today's defaults", defaults),
    }
    settings = dict(named[w] for w in which)
    root = Path(tempfile.mkdtemp())
    for seed in seeds:
        walls = {}
        for name, cfg in settings.items():
            cfg = replace(
                cfg,
                output=root / f"{len(walls)}_seed{seed}",
                seed=seed,
                steps=max_steps,
                validate_every=10_000,
                validate_episodes=20,
                stop_at=bar,
                progress=False,
            )
            out = train(cfg)
            reached = out["validation"]["stopped_at_bar"]
            walls[name] = out["wall_s"] if reached else None
            what = f"reached the bar at {reached} steps" if reached else "did not reach it"
            print(
                f"seed {seed} {name:30s} ({cfg.algo}, offsets {cfg.offsets}): {what}, "
                f"{out['steps']} steps in {out['wall_s'] / 60:.1f} min "
                f"({out['steps_per_s']} env steps/s)",
                flush=True,
            )
        if len(walls) == 2:
            old, new = walls.values()
            if old and new:
                print(f"seed {seed}: {old / new:.2f}x less wall time to the bar", flush=True)
            else:
                print(f"seed {seed}: wall to the bar, before {old} s, today {new} s", flush=True)
    load = os.getloadavg()[0]
    print(f"bar {bar:.0%} of 20 validation scenes per view; load average {load:.2f}")


if __name__ == "__main__":
    main()
