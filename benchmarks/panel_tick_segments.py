"""Where a long control tick spends its CPU time: a diagnostic beside bench_panel.py.

    uv run python benchmarks/panel_tick_segments.py [--seconds 30]

A real panel (no browser) records with the observer video while the target moves round a
circle. Each part of the tick (IK, physics, recording, mirroring) is timed in the control
thread's CPU time, with the thread's page faults. The control thread is pinned to one CPU
(``--cpu``), and that CPU's steal time (from /proc/stat, in 10 ms units) is read around
every tick. The host may stop this virtual machine without the guest counting it as steal,
the lost time then showing as the running thread's own CPU time: the probes of
``host_stalls.py`` (a top-priority thread on each CPU that should wake every millisecond)
catch those stops, and each long tick is checked against them. If the long ticks are spread
over every part and overlap the host's stops, the host is the cause, not the panel.
"""

from __future__ import annotations

import argparse
import math
import os
import resource
import socket
import tempfile
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from host_stalls import HostStalls, overlaps  # a sibling script: its folder is on sys.path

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


def _cpu_steal(cpu: int) -> int:
    """Steal ticks (10 ms) of one CPU so far."""
    with open("/proc/stat") as f:
        for line in f:
            if line.startswith(f"cpu{cpu} "):
                return int(line.split()[8])
    raise ValueError(f"cpu{cpu} is not in /proc/stat")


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
    parser.add_argument("--cpu", type=int, default=1, help="CPU the control thread runs on")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        panel = Panel(RecordConfig(dataset=Path(tmp) / "demos", port=_free_port()))
        # CPU ms, kernel ms, page faults, steal ticks, start and end (perf_counter).
        ticks: list[tuple[float, float, int, int, float, float]] = []
        tick = panel._tick
        pinned: list[bool] = []

        def measured_tick() -> None:
            if not pinned:
                os.sched_setaffinity(threading.get_native_id(), {args.cpu})
                pinned.append(True)
            s0 = _cpu_steal(args.cpu)
            w0 = time.perf_counter()
            r0, c0 = resource.getrusage(resource.RUSAGE_THREAD), time.thread_time()
            tick()
            r1 = resource.getrusage(resource.RUSAGE_THREAD)
            c1 = time.thread_time()
            faults = r1.ru_minflt - r0.ru_minflt + r1.ru_majflt - r0.ru_majflt
            kernel = 1e3 * (r1.ru_stime - r0.ru_stime)
            stolen = _cpu_steal(args.cpu) - s0
            ticks.append((1e3 * (c1 - c0), kernel, faults, stolen, w0, time.perf_counter()))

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
            with HostStalls() as stalls:
                while (t := time.perf_counter() - t0) < args.seconds:
                    p = [
                        0.42 + 0.1 * math.cos(t),
                        0.15 * math.sin(t),
                        0.15 + 0.05 * math.sin(2 * t),
                    ]
                    panel.submit(lambda p=p: panel.set_target(p))
                    time.sleep(0.05)
            t1 = time.perf_counter()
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
    stolen = 10.0 * np.array([t[3] for t in ticks[first:]])  # ms, at 10 ms resolution
    is_long = cpu > 20
    long = cpu[is_long]
    excess = float((long - np.median(cpu)).sum())
    print(f"ticks over 20 ms of CPU: {len(long)}, {long.sum():.0f} ms in all")
    if len(long):
        print(
            f"  with steal on CPU {args.cpu} during them: {int((stolen[is_long] > 0).sum())} "
            f"of {len(long)}; steal during them {stolen[is_long].sum():.0f} ms of their "
            f"{excess:.0f} ms over the median tick"
        )
        spans = [(t[4], t[5]) for t in ticks[first:]]
        hit = np.array([overlaps(a, b, stalls.machine) for a, b in spans], dtype=bool)
        print(
            f"  overlapping a stop of the whole machine by the host: "
            f"{int((hit & is_long).sum())} of {len(long)}"
        )
    print(stalls.summary(t0, t1))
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
