"""The real arm's control stream, measured against FakeXArmAPI (the SDK's surface, the
controller simulated in-process), through XArm6Real's own code path.

1. Jitter: the period between consecutive ``set_servo_angle_j`` calls (the command leaving
   the process) while 30 Hz targets are interpolated, at 100 Hz and 250 Hz, beside a baseline
   loop paced the same way that does nothing (the floor of ``time.sleep`` scheduling here).
2. Latency: from a gizmo move (the panel's gizmo callback, as viser calls it) to the first
   servo command towards the new target, beside the simulation's panel (gizmo move to its
   ``send_action``), which the real arm adds its stream stage to.

    MUJOCO_GL=egl .venv/bin/python benchmarks/bench_real.py
"""

from __future__ import annotations

import argparse
import os
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np
import viser

from legible_il.arm.xarm6 import JOINT_NAMES
from legible_il.robots.fake_xarm import FakeXArmAPI
from legible_il.robots.real import XArm6Real, XArm6RealConfig
from legible_il.teleop.panel import RecordConfig
from legible_il.teleop.panel_app import Panel


def stats_ms(periods: np.ndarray) -> str:
    p50, p99 = np.percentile(periods, [50, 99]) * 1000
    return f"p50 {p50:6.3f} ms  p99 {p99:6.3f} ms  max {periods.max() * 1000:6.2f} ms"


def baseline_periods(hz: float, seconds: float) -> np.ndarray:
    """A loop paced like the stream (deadline-based sleep) that sends nothing."""
    period, stamps = 1.0 / hz, []
    next_t = time.perf_counter()
    end = next_t + seconds
    while next_t < end:
        stamps.append(time.perf_counter())
        next_t += period
        pause = next_t - time.perf_counter()
        if pause > 0:
            time.sleep(pause)
    return np.diff(stamps)


def stream_periods(hz: float, seconds: float) -> np.ndarray:
    fakes: list[FakeXArmAPI] = []

    def make(ip: str) -> FakeXArmAPI:
        fakes.append(FakeXArmAPI(ip, is_radian=True, do_not_open=True))
        return fakes[-1]

    # A generous deadline: this measures the jitter rather than stopping at the first stall.
    cfg = XArm6RealConfig(ip="fake", stream_hz=hz, shadow=False, pace_actions=True, max_late=1.0)
    robot = XArm6Real(cfg, make_api=make)
    robot.connect()
    try:
        t0 = time.perf_counter()
        k = 0
        while time.perf_counter() - t0 < seconds:  # a slow sine on joint 1 at 30 Hz
            q = [0.2 * np.sin(2 * np.pi * 0.3 * k / 30.0), 0, 0, 0, 0, 0]
            robot.send_action({f"{j}.pos": float(v) for j, v in zip(JOINT_NAMES, q, strict=True)})
            k += 1
        assert robot.fault is None, robot.fault
    finally:
        robot.disconnect()
    stamps = np.array([t for t, _ in fakes[-1].servo_calls])
    return np.diff(stamps[stamps > t0 + 0.2])


def drag(panel: Panel, position: Any) -> None:
    """What viser does when the driver drags the end-effector gizmo."""
    gizmo = panel.target_gizmo
    gizmo.position = np.asarray(position, dtype=float)
    event = viser.TransformControlsEvent(client=None, client_id=None, target=gizmo, phase="end")
    panel.on_target_drag(event)


def latencies(real: bool, moves: int, root: Path) -> tuple[list[float], list[float]]:
    """Gizmo move -> send_action, and (real arm) gizmo move -> set_servo_angle_j, s."""
    fakes: list[FakeXArmAPI] = []

    def make(ip: str) -> FakeXArmAPI:
        fakes.append(FakeXArmAPI(ip, is_radian=True, do_not_open=True))
        return fakes[-1]

    robot = {"robot": "xarm6", "robot_ip": "fake", "shadow": False, "max_late": 1.0}
    robot = robot if real else {}
    cfg = RecordConfig(
        dataset=root / ("real" if real else "sim"), port=0, video=False, width=64, height=48,
        **robot,
    )  # fmt: skip
    panel = Panel(cfg, make_api=make if real else None)
    panel.start()
    to_action: list[float] = []
    to_wire: list[float] = []
    try:
        lock = threading.Lock()
        state: dict[str, Any] = {"t0": None, "action": None, "wire": None, "last_a": None}
        send = panel.robot.send_action

        def timed_send(action: dict[str, Any]) -> dict[str, Any]:
            q = np.array([action[f"{j}.pos"] for j in JOINT_NAMES])
            with lock:
                last, state["last_a"] = state["last_a"], q
                waiting = state["t0"] is not None and state["action"] is None
                if waiting and last is not None and np.abs(q - last).max() > 1e-9:
                    state["action"] = time.perf_counter()
            return send(action)

        panel.robot.send_action = timed_send  # type: ignore[method-assign]
        if real:
            fake = fakes[-1]
            last_q: dict[str, Any] = {"q": None}

            def on_servo(now: float) -> None:
                q = np.array(fake.servo_calls[-1][1])
                prev, last_q["q"] = last_q["q"], q
                with lock:
                    waiting = state["t0"] is not None and state["wire"] is None
                    if waiting and prev is not None and np.abs(q - prev).max() > 1e-9:
                        state["wire"] = now

            fake.on_servo = on_servo
        assert panel.wait_until(lambda: panel.tick_count > 10)
        targets = [np.array([0.35, 0.02, 0.2]), np.array([0.35, -0.02, 0.2])]
        for k in range(moves + 1):
            time.sleep(0.8)  # settle: the IK, the stream and the fake arm come to rest
            with lock:
                state.update(t0=time.perf_counter(), action=None, wire=None)
            drag(panel, targets[k % 2])
            deadline = time.monotonic() + 2.0
            while time.monotonic() < deadline:
                with lock:
                    done = state["action"] is not None and (not real or state["wire"] is not None)
                if done:
                    break
                time.sleep(0.001)
            with lock:
                if k == 0:  # the first move starts from home, not from rest at a target
                    continue
                to_action.append(state["action"] - state["t0"])
                if real:
                    to_wire.append(state["wire"] - state["t0"])
    finally:
        panel.stop()
    return to_action, to_wire


def main() -> None:
    parser = argparse.ArgumentParser(description="Real-arm stream jitter and latency (fake).")
    parser.add_argument("--seconds", type=float, default=5.0, help="stream time per rate")
    parser.add_argument("--moves", type=int, default=20, help="gizmo moves per panel")
    args = parser.parse_args()
    print(f"load average before: {os.getloadavg()[0]:.2f} (2 cores)")
    print("\n1. Stream period (command leaving the process), 30 Hz targets interpolated")
    for hz in (100.0, 250.0):
        base = baseline_periods(hz, args.seconds)
        real = stream_periods(hz, args.seconds)
        ideal = 1000 / hz
        print(f"  {hz:5.0f} Hz (ideal {ideal:.3f} ms)")
        print(f"    baseline sleep loop : {stats_ms(base)}")
        print(f"    XArm6Real stream    : {stats_ms(real)}")
        dev_b = np.percentile(np.abs(base - 1 / hz), 99)
        dev_r = np.percentile(np.abs(real - 1 / hz), 99)
        print(f"    p99 |period - ideal|: {dev_r * 1000:.3f} ms vs {dev_b * 1000:.3f} ms "
              f"baseline (ratio {dev_r / dev_b:.2f})")  # fmt: skip

    print("\n2. Gizmo move -> command, median (p90) over", args.moves, "moves")
    with tempfile.TemporaryDirectory() as tmp:
        sim_action, _ = latencies(False, args.moves, Path(tmp))
        real_action, real_wire = latencies(True, args.moves, Path(tmp))

    def fmt(xs: list[float]) -> str:
        return f"{np.median(xs) * 1000:6.1f} ms ({np.percentile(xs, 90) * 1000:6.1f} ms)"

    print(f"  simulation: gizmo -> send_action        {fmt(sim_action)}")
    print(f"  real arm  : gizmo -> send_action        {fmt(real_action)}")
    print(f"  real arm  : gizmo -> set_servo_angle_j  {fmt(real_wire)}")
    ratio = np.median(real_wire) / np.median(sim_action)
    print(f"  ratio real (to the wire) / simulation (to send_action): {ratio:.2f}")
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
