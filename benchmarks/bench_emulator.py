"""The real arm's servo stream through UFACTORY's SDK against the xArm controller emulator,
beside the same stream against FakeXArmAPI (the SDK's surface simulated in-process: no SDK
code, no network), in one run.

XArm6Real streams ``set_servo_angle_j`` at 100 Hz and at 250 Hz (the controller's most),
interpolating 30 Hz targets (a slow sine on joint 1). For each backend it measures, where the
commands arrive (the fake's call log; the emulator's own arrival log, on the same monotonic
clock): the achieved rate, the period's median and 99th percentile, and the jitter (99th
percentile of |period - 1/rate|); for the SDK also the round trip of one
``set_servo_angle_j`` (send, the controller's reply). It prints the ratios emulator / fake.

The emulator runs as ``legible-il emulate-xarm`` in a process of its own, on a free loopback
address (binding port 502 needs root or CAP_NET_BIND_SERVICE).

    MUJOCO_GL=egl .venv/bin/python benchmarks/bench_emulator.py [--seconds 5]
"""

from __future__ import annotations

import argparse
import contextlib
import os
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np

from legible_il.emulator.control import EmulatorControl
from legible_il.emulator.process import EmulatedArm
from legible_il.robots.fake_xarm import FakeXArmAPI
from legible_il.robots.real import XArm6Real, XArm6RealConfig
from legible_il.robots.xarm6 import JOINT_NAMES


@contextlib.contextmanager
def emulator(log: Path) -> Iterator[EmulatorControl]:
    """``legible-il emulate-xarm`` on a free loopback address, stopped by SIGTERM after."""
    arm = EmulatedArm(log).start()
    try:
        yield arm.control
    finally:
        arm.stop()


def stream(robot: XArm6Real, seconds: float) -> float:
    """Send 30 Hz targets for ``seconds``; when the steady part began (perf_counter)."""
    robot.connect()
    try:
        t0 = time.perf_counter()
        k = 0
        while time.perf_counter() - t0 < seconds:  # a slow sine on joint 1, paced at 30 Hz
            q = [0.2 * np.sin(2 * np.pi * 0.3 * k / 30.0), 0, 0, 0, 0, 0]
            robot.send_action({f"{j}.pos": float(v) for j, v in zip(JOINT_NAMES, q, strict=True)})
            k += 1
        assert robot.fault is None, robot.fault
    finally:
        robot.disconnect()
    return t0 + 0.2


def config(ip: str, hz: float) -> XArm6RealConfig:
    # A generous deadline: this measures the jitter rather than stopping at the first stall.
    return XArm6RealConfig(ip=ip, stream_hz=hz, shadow=False, pace_actions=True, max_late=1.0)


def fake_run(hz: float, seconds: float) -> dict[str, Any]:
    fakes: list[FakeXArmAPI] = []

    def make(ip: str) -> FakeXArmAPI:
        fakes.append(FakeXArmAPI(ip, is_radian=True, do_not_open=True))
        return fakes[-1]

    start = stream(XArm6Real(config("fake", hz), make_api=make), seconds)
    arrivals = np.array([t for t, _ in fakes[-1].servo_calls])
    return {"arrivals": arrivals[arrivals > start], "rtt": np.array([])}


def emulator_run(control: EmulatorControl, hz: float, seconds: float) -> dict[str, Any]:
    control.call("reset")
    robot = XArm6Real(config(control.host, hz))
    rtt: list[float] = []
    connect = robot.connect

    def timed_connect(calibrate: bool = True) -> None:
        connect(calibrate)
        api = robot.api
        send = api.set_servo_angle_j

        def timed(*args: Any, **kwargs: Any) -> int:
            t = time.perf_counter()
            code = send(*args, **kwargs)
            rtt.append(time.perf_counter() - t)
            return code

        api.set_servo_angle_j = timed

    robot.connect = timed_connect  # type: ignore[method-assign]
    start = stream(robot, seconds)
    arrivals = np.array(control.call("servo_log")["times"])
    status = control.status()
    assert status["error"] == 0, status
    return {"arrivals": arrivals[arrivals > start], "rtt": np.array(rtt[20:])}


def figures(arrivals: np.ndarray, hz: float) -> dict[str, float]:
    periods = np.diff(arrivals)
    span = arrivals[-1] - arrivals[0]
    return {
        "rate": (len(arrivals) - 1) / span,
        "p50": float(np.percentile(periods, 50)) * 1000,
        "p99": float(np.percentile(periods, 99)) * 1000,
        "jitter": float(np.percentile(np.abs(periods - 1 / hz), 99)) * 1000,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description="Servo stream: the SDK on the emulator vs fake.")
    parser.add_argument("--seconds", type=float, default=5.0, help="stream time per run")
    args = parser.parse_args()
    print(f"load average before: {os.getloadavg()[0]:.2f} ({os.cpu_count()} cores)")
    with tempfile.TemporaryDirectory() as tmp, emulator(Path(tmp) / "emulator.log") as control:
        print(f"emulator at {control.host}; {args.seconds:g} s of 30 Hz targets per run\n")
        head = f"{'stream':>7}  {'backend':<22}{'rate Hz':>9}{'p50 ms':>9}{'p99 ms':>9}"
        print(head + f"{'jitter ms':>11}{'SDK round trip p50/p99 ms':>28}")
        for hz in (100.0, 250.0):
            fake = figures(fake_run(hz, args.seconds)["arrivals"], hz)
            run = emulator_run(control, hz, args.seconds)
            emu = figures(run["arrivals"], hz)
            rtt = np.percentile(run["rtt"], [50, 99]) * 1000
            for name, f, extra in (
                ("FakeXArmAPI", fake, ""),
                ("SDK -> emulator", emu, f"{rtt[0]:.3f} / {rtt[1]:.3f}"),
            ):
                print(
                    f"{hz:5.0f} Hz  {name:<22}{f['rate']:9.2f}{f['p50']:9.3f}{f['p99']:9.3f}"
                    f"{f['jitter']:11.3f}{extra:>28}"
                )
            print(
                f"{'':9}ratio emulator / fake: rate {emu['rate'] / fake['rate']:.3f}, "
                f"p99 period {emu['p99'] / fake['p99']:.2f}, "
                f"jitter {emu['jitter'] / fake['jitter']:.2f}\n"
            )
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
