"""Simulation speed: environment control steps beside bare MuJoCo on the same scene, and
render time per frame, measured side by side in one run.

    uv run python benchmarks/bench_sim.py [--seconds 3]

The baseline runs the same control periods (500 Hz / 30 Hz = 16.7 ``mj_step`` calls each,
the same commands) as bare ``mj_step`` calls; the ratio says what the Python around the
physics (validation, reward, observation) costs on top of it.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable

import legible_il  # noqa: F401  (sets MUJOCO_GL before MuJoCo loads)


def _rate(fn: Callable[[], object], seconds: float) -> float:
    """Calls of ``fn`` per second over about ``seconds`` (best of three slices)."""
    best = 0.0
    for _ in range(3):
        n, t0 = 0, time.perf_counter()
        while (elapsed := time.perf_counter() - t0) < seconds / 3:
            fn()
            n += 1
        best = max(best, n / elapsed)
    return best


def bench_control(actuation: str, seconds: float) -> None:
    import mujoco
    import numpy as np

    from legible_il.arm.xarm6 import EFFORT_LIMITS
    from legible_il.task.env import LegibleReachEnv

    env = LegibleReachEnv(actuation=actuation, episode_seconds=1e9)
    env.reset(seed=0)
    actions = np.random.default_rng(0).uniform(-0.05, 0.05, size=(1024, 6)).astype(np.float32)
    if actuation == "position":
        actions += env.sim.qpos.astype(np.float32)
    commands = actions * (EFFORT_LIMITS if actuation == "torque" else 1.0)
    model, data = env.sim.model, mujoco.MjData(env.sim.model)
    data.qpos[:] = env.sim.qpos
    count = {"env": 0, "bare": 0}

    def env_step() -> None:
        env.step(actions[count["env"] % 1024])
        count["env"] += 1

    def bare_period() -> None:
        k = count["bare"]
        data.ctrl[:] = commands[k % 1024]
        mujoco.mj_step(model, data, nstep=16 if k % 3 == 2 else 17)  # 16.67 on average
        count["bare"] += 1

    raw = _rate(lambda: mujoco.mj_step(model, data), seconds)
    bare = _rate(bare_period, seconds)
    control = _rate(env_step, seconds)
    print(f"[{actuation}] raw mj_step: {raw:,.0f}/s ({1e6 / raw:.1f} us)")
    print(
        f"[{actuation}] 30 Hz control periods: env.step {control:,.0f}/s, bare MuJoCo {bare:,.0f}/s"
    )
    print(
        f"[{actuation}] ratio env/bare: {control / bare:.2f} (Python overhead "
        f"{100 * (bare / control - 1):.0f}% on top of physics); env runs {control / 30:.0f}x "
        "real time"
    )
    env.close()


def bench_render(seconds: float) -> None:
    from legible_il.task.simulation import Simulation
    from legible_il.task.viewpoint import Viewpoint

    sim = Simulation.build()
    sim.set_objects([0.5, 0.1, 0.05], [0.4, 0.0, 0.05])
    for view in ("top", "side", "-45,30"):
        vp = Viewpoint.parse(view)
        sim.render(vp, 320, 240)
        fps = _rate(lambda vp=vp: sim.render(vp, 320, 240), seconds)
        print(f"render 240x320 from {view}: {1e3 / fps:.1f} ms/frame")
    sim.close()


def main() -> None:
    parser = argparse.ArgumentParser(description="legible-il simulation and render speed")
    parser.add_argument("--seconds", type=float, default=3.0, help="time per measurement")
    args = parser.parse_args()
    for actuation in ("torque", "position"):
        bench_control(actuation, args.seconds)
    bench_render(args.seconds)


if __name__ == "__main__":
    main()
