"""``legible-il eval`` throughput: 100 episodes per viewpoint on top and side, with and
without ``--cross-view``, for the scripted demonstrator and a trained policy.

    uv run python benchmarks/bench_eval.py --policy outputs/bc [--episodes 100]

Cross-view scoring reuses the same rollouts (the motion depends only on the viewpoint the
policy is told), so its extra cost is scoring alone; scenes are drawn ambiguous for both
viewpoints, which costs a few more rejection samples.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import legible_il  # noqa: F401  (sets MUJOCO_GL before MuJoCo loads)


def main() -> None:
    parser = argparse.ArgumentParser(description="legible-il eval throughput")
    parser.add_argument("--policy", default=None, help="a legible-il train run folder")
    parser.add_argument("--episodes", type=int, default=100)
    args = parser.parse_args()

    from legible_il.eval.evaluate import EvalConfig, evaluate

    sources: list[tuple[str, str | None]] = [("demonstrator", None)]
    if args.policy:
        sources.append(("policy", args.policy))
    for name, policy in sources:
        for cross in (False, True):
            with tempfile.TemporaryDirectory() as tmp:
                t0 = time.perf_counter()
                cfg = EvalConfig(
                    output=Path(tmp),
                    episodes=args.episodes,
                    cross_view=cross,
                    demonstrator=policy is None,
                    policy=policy,
                    progress=False,
                )
                evaluate(cfg)
                seconds = time.perf_counter() - t0
            n = 2 * args.episodes
            label = "with --cross-view" if cross else "without --cross-view"
            print(f"{name}: {n} episodes {label}: {seconds:.1f} s ({n / seconds:.1f} episodes/s)")


if __name__ == "__main__":
    main()
