"""The real arm's servo stream through UFACTORY's SDK against the xArm controller emulator,
beside the same stream against FakeXArmAPI (the SDK's surface simulated in-process: no SDK
code, no network), in one run.

XArm6Real streams ``set_servo_angle_j`` at 100 Hz and at 250 Hz (the controller's most),
interpolating 30 Hz targets (a slow sine on joint 1); through the SDK, with the stream in
this process and in its own (the default), each with this process idle and with a thread of
it spinning (as the panel's pages do). For each backend it measures, where the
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
import threading
import time
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path
from typing import Any

os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np

from legible_il.arm.xarm6 import JOINT_NAMES
from legible_il.emulator.control import EmulatorControl
from legible_il.emulator.process import EmulatedArm
from legible_il.robots.arm_stream import ArmStoppedError, ArmStream
from legible_il.robots.fake_xarm import FakeXArmAPI
from legible_il.robots.real import XArm6Real, XArm6RealConfig


@contextlib.contextmanager
def emulator(log: Path) -> Iterator[EmulatorControl]:
    """``legible-il emulate-xarm`` on a free loopback address, stopped by SIGTERM after."""
    arm = EmulatedArm(log).start()
    try:
        yield arm.control
    finally:
        arm.stop()


def stream(robot: XArm6Real, seconds: float) -> tuple[float, str]:
    """Send 30 Hz targets for ``seconds``: when the steady part began (perf_counter), and
    the fault that stopped the arm ("" if none: a stall here is a result, not a crash)."""
    robot.connect()
    try:
        t0 = time.perf_counter()
        k = 0
        while time.perf_counter() - t0 < seconds:  # a slow sine on joint 1, paced at 30 Hz
            q = [0.2 * np.sin(2 * np.pi * 0.3 * k / 30.0), 0, 0, 0, 0, 0]
            try:
                robot.send_action(
                    {f"{j}.pos": float(v) for j, v in zip(JOINT_NAMES, q, strict=True)}
                )
            except ArmStoppedError:
                break
            k += 1
        fault = robot.fault
    finally:
        robot.disconnect()
    return t0 + 0.2, "" if fault is None else f"stopped: {fault.meaning}"


def config(ip: str, hz: float) -> XArm6RealConfig:
    # A generous deadline: this measures the jitter rather than stopping at the first stall.
    return XArm6RealConfig(ip=ip, stream_hz=hz, shadow=False, pace_actions=True, max_late=1.0)


def fake_run(hz: float, seconds: float) -> dict[str, Any]:
    fakes: list[FakeXArmAPI] = []

    def make(ip: str) -> FakeXArmAPI:
        fakes.append(FakeXArmAPI(ip, is_radian=True, do_not_open=True))
        return fakes[-1]

    start, fault = stream(XArm6Real(config("fake", hz), make_api=make), seconds)
    arrivals = np.array([t for t, _ in fakes[-1].servo_calls])
    return {"arrivals": arrivals[arrivals > start], "rtt": np.array([]), "fault": fault}


def emulator_run(
    control: EmulatorControl, hz: float, seconds: float, isolate: bool, busy: bool
) -> dict[str, Any]:
    """The stream through the SDK; in this process (``isolate`` off: the SDK's round trip
    is timed too) or in its own; ``busy``: a thread of this process spins meanwhile, as the
    panel's pages and a policy do."""
    control.call("reset")
    robot = XArm6Real(replace(config(control.host, hz), isolate=isolate))
    rtt: list[float] = []
    connect = robot.connect

    def timed_connect(calibrate: bool = True) -> None:
        connect(calibrate)
        stream = robot.stream
        if not isinstance(stream, ArmStream):
            return  # in its own process: no round trip to time here
        api = stream.api
        send = api.set_servo_angle_j

        def timed(*args: Any, **kwargs: Any) -> int:
            t = time.perf_counter()
            code = send(*args, **kwargs)
            rtt.append(time.perf_counter() - t)
            return code

        api.set_servo_angle_j = timed

    robot.connect = timed_connect  # type: ignore[method-assign]
    stop = threading.Event()
    spinner = threading.Thread(target=_spin, args=(stop,), daemon=True)
    if busy:
        spinner.start()
    try:
        start, fault = stream(robot, seconds)
    finally:
        stop.set()
        if busy:
            spinner.join()
    arrivals = np.array(control.call("servo_log")["times"])
    status = control.status()
    assert status["error"] == 0, status
    arrivals = arrivals[arrivals > start]
    return {"arrivals": arrivals, "rtt": np.array(rtt[20:]), "fault": fault}


def _spin(stop: threading.Event) -> None:
    """Pure Python work that keeps the interpreter lock whenever it may."""
    x = 0
    while not stop.is_set():
        for i in range(10_000):
            x ^= i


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
            rows = [("FakeXArmAPI", fake, "")]
            for name, isolate, busy in (
                ("SDK -> emulator", False, False),
                ("  in its own process", True, False),
                ("  this one busy", False, True),
                ("  own process, busy", True, True),
            ):
                run = emulator_run(control, hz, args.seconds, isolate, busy)
                rtt = np.percentile(run["rtt"], [50, 99]) * 1000 if len(run["rtt"]) else None
                extra = "" if rtt is None else f"{rtt[0]:.3f} / {rtt[1]:.3f}"
                rows.append((name, figures(run["arrivals"], hz), extra or run["fault"]))
            for name, f, extra in rows:
                print(
                    f"{hz:5.0f} Hz  {name:<22}{f['rate']:9.2f}{f['p50']:9.3f}{f['p99']:9.3f}"
                    f"{f['jitter']:11.3f}  {extra:>26}"
                )
            emu, own, busy, own_busy = (r[1] for r in rows[1:])
            print(
                f"{'':9}ratio emulator / fake: rate {emu['rate'] / fake['rate']:.3f}, "
                f"p99 period {emu['p99'] / fake['p99']:.2f}, "
                f"jitter {emu['jitter'] / fake['jitter']:.2f}"
            )
            print(
                f"{'':9}own process / this one: jitter {own['jitter'] / emu['jitter']:.2f} idle, "
                f"{own_busy['jitter'] / busy['jitter']:.2f} with this process busy\n"
            )
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
