"""Where a long control tick spends its CPU time: a diagnostic beside bench_panel.py.

    uv run python benchmarks/panel_tick_segments.py [--seconds 30]

A real panel (no browser) records with the observer video while the target moves round a
circle. Each part of the tick (IK, physics, recording, mirroring) is timed in the control
thread's CPU time, with the thread's page faults, and the machine's steal time (CPU the host
took from this virtual machine, from /proc/stat) is read over the run. If the long ticks are
spread over every part, and their sum is near the steal time, the host is the cause, not the
panel.
"""

from __future__ import annotations

import argparse
import math
import resource
import socket
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

import legible_il  # noqa: F401  (sets MUJOCO_GL before MuJoCo loads)
from legible_il.teleop.panel import RecordConfig
from legible_il.teleop.panel_app import Panel


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _steal_and_total() -> tuple[int, int]:
    """(steal, all) CPU ticks of the machine so far (the first line of /proc/stat)."""
    fields = [int(x) for x in Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:]]
    return fields[7], sum(fields)


def _timed(obj: Any, name: str, into: list[float]) -> None:
    """Wrap ``obj.name`` so that each call's CPU time (ms, calling thread) lands in ``into``."""
    inner: Callable[..., Any] = getattr(obj, name)

    def timed(*args: Any, **kwargs: Any) -> Any:
        c0 = time.thread_time()
        try:
            return inner(*args, **kwargs)
        finally:
            into.append(1e3 * (time.thread_time() - c0))

    setattr(obj, name, timed)


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--seconds", type=float, default=30.0, help="recording time, s")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        panel = Panel(RecordConfig(dataset=Path(tmp) / "demos", port=_free_port()))
        ticks: list[tuple[float, float, int]] = []
        tick = panel._tick

        def measured_tick() -> None:
            r0, c0 = resource.getrusage(resource.RUSAGE_THREAD), time.thread_time()
            tick()
            r1 = resource.getrusage(resource.RUSAGE_THREAD)
            faults = r1.ru_minflt - r0.ru_minflt + r1.ru_majflt - r0.ru_majflt
            kernel = 1e3 * (r1.ru_stime - r0.ru_stime)
            ticks.append((1e3 * (time.thread_time() - c0), kernel, faults))

        panel._tick = measured_tick  # type: ignore[method-assign]
        panel.start()
        parts: dict[str, list[float]] = {}
        try:
            for label, obj, name in (
                ("IK", panel.ik, "step"),
                ("physics (send_action)", panel.robot, "send_action"),
                ("observation", panel.robot, "get_observation"),
                ("recorder.add_frame", panel.recorder, "add_frame"),
                ("mirror to the browser", panel.mirror, "update"),
            ):
                _timed(obj, name, parts.setdefault(label, []))
            panel.submit(panel.start_episode).result()
            time.sleep(2.0)  # warm-up
            first = len(ticks)
            firsts = {k: len(v) for k, v in parts.items()}
            steal0, all0 = _steal_and_total()
            t0 = time.perf_counter()
            while (t := time.perf_counter() - t0) < args.seconds:
                p = [0.42 + 0.1 * math.cos(t), 0.15 * math.sin(t), 0.15 + 0.05 * math.sin(2 * t)]
                panel.submit(lambda p=p: panel.set_target(p))
                time.sleep(0.05)
            steal1, all1 = _steal_and_total()
        finally:
            panel.stop()
    cpu = np.array([t[0] for t in ticks[first:]])
    sys_ms = np.array([t[1] for t in ticks[first:]])
    faults = sum(t[2] for t in ticks[first:])
    print(
        f"ticks {len(cpu)}: CPU median {np.median(cpu):.1f} p99 {np.percentile(cpu, 99):.1f} "
        f"worst {cpu.max():.1f} ms (of it in the kernel: worst {sys_ms.max():.1f} ms); "
        f"page faults {faults}"
    )
    long = cpu[cpu > 20]
    print(f"ticks over 20 ms of CPU: {len(long)}, {long.sum():.0f} ms in all")
    for label, ms in parts.items():
        v = np.asarray(ms[firsts[label] :])
        print(
            f"  {label:<24} p99 {np.percentile(v, 99):5.2f} worst {v.max():6.1f} ms, "
            f"{int((v > 20).sum())} calls over 20 ms"
        )
    hz = 100  # USER_HZ: /proc/stat counts in 10 ms ticks
    print(
        f"steal over the run: {(steal1 - steal0) * 1000 // hz} ms of "
        f"{(all1 - all0) * 1000 // hz} ms of CPU ({100 * (steal1 - steal0) / (all1 - all0):.1f}%)"
    )


if __name__ == "__main__":
    main()
