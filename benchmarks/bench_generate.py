"""``legible-il generate`` throughput with and without observer video, beside its baseline: the
same scripted rollouts (simulation, IK, rendering) without writing a dataset, in one run.

    uv run python benchmarks/bench_generate.py [--episodes 60]

The ratio rollout/generate says what durable recording costs on top of producing the motion.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import legible_il  # noqa: F401  (sets MUJOCO_GL before MuJoCo loads)


def rollouts(episodes: int, video: bool) -> float:
    """Seconds for the scripted rollouts alone (no dataset)."""
    from legible_il.datasets.generate import episode_plan
    from legible_il.demonstrator.scripted import ScriptedDemonstrator, ScriptedDemonstratorConfig
    from legible_il.robots.sim import XArm6Sim, XArm6SimConfig
    from legible_il.task.sampling import TaskConfig, sample_scene
    from legible_il.task.viewpoint import Viewpoint

    views = [Viewpoint.top(), Viewpoint.side()]
    robot = XArm6Sim(XArm6SimConfig())
    teleop = ScriptedDemonstrator(ScriptedDemonstratorConfig())
    robot.connect()
    teleop.connect()
    t0 = time.perf_counter()
    for index in range(episodes):
        view, seed = episode_plan(0, index, views)
        scene = sample_scene(TaskConfig(), view, seed)
        robot.reset()
        robot.set_scene(scene.goal, scene.distractor)
        teleop.start(scene, robot.sim.qpos)
        while not teleop.done:
            robot.get_observation()
            if video:
                robot.sim.render(view, 320, 240)
            robot.send_action(teleop.get_action())
    seconds = time.perf_counter() - t0
    teleop.disconnect()
    robot.disconnect()
    return seconds


def main() -> None:
    parser = argparse.ArgumentParser(description="legible-il generate throughput")
    parser.add_argument("--episodes", type=int, default=60)
    args = parser.parse_args()

    from legible_il.datasets.generate import GenerateConfig, generate

    for video in (False, True):
        base = rollouts(args.episodes, video)
        with tempfile.TemporaryDirectory() as tmp:
            out = generate(
                GenerateConfig(
                    dataset=Path(tmp) / "demos", episodes=args.episodes, video=video, progress=False
                )
            )
        label = "with 240x320 video" if video else "without video"
        print(
            f"generate {args.episodes} episodes {label}: {out['seconds']:.1f} s "
            f"({out['episodes_per_second']:.2f} episodes/s, {out['frames_added']} frames, "
            f"success {out['success_rate']:.0%})"
        )
        print(
            f"  baseline rollouts alone: {base:.1f} s ({args.episodes / base:.2f} episodes/s); "
            f"ratio generate/rollouts {out['seconds'] / base:.2f}"
        )


if __name__ == "__main__":
    main()
