"""CPU of the xArm controller emulator's cycle while the arm is at rest and nothing commands
it: the controller as it is (the cycle rests until a command or a reset arrives) beside the
same controller ticking at its full 250 Hz (the cycle before it could rest), in one run.

    MUJOCO_GL=egl .venv/bin/python benchmarks/bench_emulator_idle.py [--seconds 5]

Both run in this process, one after the other, with no client; the figure is this
process's CPU time over the wall time, after the arm has settled. Then each answers a
``motion_enable`` followed by a servo target in mode 1, and the time until its cycle moves
the arm is printed (a rest must not delay a command).
"""

from __future__ import annotations

import argparse
import time

import legible_il  # noqa: F401  (sets MUJOCO_GL before MuJoCo loads)
from legible_il.emulator.config import EmulatorConfig
from legible_il.emulator.controller import Controller


class Ticking(Controller):
    """The controller whose cycle never rests: it ticks every period, at rest or not."""

    def _rest(self, period: float) -> float:
        time.sleep(period)
        with self.lock:
            self._cycles += 1
        return time.perf_counter()


def _measure(kind: type[Controller], seconds: float) -> tuple[float, float]:
    """(CPU share of a core at rest, seconds from a servo target to the first step)."""
    c = kind(EmulatorConfig())
    c.start()
    try:
        time.sleep(1.0)  # settle at home
        t0, c0 = time.perf_counter(), time.process_time()
        time.sleep(seconds)
        share = (time.process_time() - c0) / (time.perf_counter() - t0)
        c.motion_enable(8, True)
        c.set_mode(1)
        c.set_state(0)
        time.sleep(0.2)
        before = c.snapshot.cycles
        sent = time.perf_counter()
        c.servo_j([0.05, 0, 0, 0, 0, 0])
        while c.snapshot.cycles <= before + 1:  # the command's own publish, then a step
            time.sleep(0.0005)
        return share, time.perf_counter() - sent
    finally:
        c.stop()


def main() -> None:
    parser = argparse.ArgumentParser(description="emulator CPU at rest: resting vs ticking")
    parser.add_argument("--seconds", type=float, default=5.0, help="measured rest, s")
    args = parser.parse_args()
    rows = {
        name: _measure(kind, args.seconds)
        for name, kind in [("resting", Controller), ("ticking", Ticking)]
    }
    for name, (share, latency) in rows.items():
        print(
            f"{name:8s} CPU at rest {share * 100:5.2f}% of a core; "
            f"servo target to first step {latency * 1e3:5.1f} ms"
        )
    print(f"ratio ticking / resting CPU: {rows['ticking'][0] / max(rows['resting'][0], 1e-9):.1f}")


if __name__ == "__main__":
    main()
