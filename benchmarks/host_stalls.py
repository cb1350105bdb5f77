"""When the host stopped this virtual machine: a probe to run beside a timing benchmark.

    uv run python benchmarks/host_stalls.py [--seconds 20]

On a shared virtual machine the host may stop the guest's CPUs for tens of milliseconds (a
CPU quota spent, another tenant's turn). The guest kernel does not always see it: here the
lost time shows neither as steal in /proc/stat nor as anything but the running thread's own
CPU time, so a control tick the host interrupted looks like a long computation.

The probe tells them apart. One process per CPU, pinned to it at real-time priority 50 (above
the panel's control loop), sleeps 1 ms at a time and records every wake-up more than
``threshold`` late. Nothing in the guest can keep a top-priority thread from waking for that
long; when both CPUs' probes are late over the same interval, the whole machine was stopped.
Each probe costs about 3% of its CPU.

Run alone, it prints the stalls of both CPUs over ``--seconds``.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field

__all__ = ["HostStalls", "overlaps"]

Interval = tuple[float, float]


def _probe(cpu: int, threshold: float) -> None:
    """Runs in the probe's process until its stdin closes; prints the late intervals."""
    import select

    os.sched_setaffinity(0, {cpu})
    try:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(50))
    except PermissionError:
        print(json.dumps({"error": "real-time priority refused"}), flush=True)
        return
    print(json.dumps({"ready": True}), flush=True)
    last = time.perf_counter()
    while True:
        # Wakes every millisecond, or at once when stdin closes (the parent is done).
        if select.select([sys.stdin], [], [], 0.001)[0]:
            break
        now = time.perf_counter()
        if now - last > threshold:
            print(json.dumps({"late": [last, now]}), flush=True)
        last = now


def _merge_both(a: list[Interval], b: list[Interval]) -> list[Interval]:
    """The intervals when both CPUs were stopped: one sweep over two time-ordered lists
    (each probe reports its stops in order, and they do not overlap)."""
    both: list[Interval] = []
    i = j = 0
    while i < len(a) and j < len(b):
        s, e = max(a[i][0], b[j][0]), min(a[i][1], b[j][1])
        if e > s:
            both.append((s, e))
        if a[i][1] < b[j][1]:  # the one that ends first cannot meet anything later
            i += 1
        else:
            j += 1
    return both


def overlaps(start: float, end: float, stalls: list[Interval]) -> bool:
    """Whether [start, end] overlaps one of ``stalls``."""
    return any(s < end and e > start for s, e in stalls)


@dataclass
class HostStalls:
    """The probes, one per CPU, as a context manager; the stalls arrive as they happen."""

    threshold: float = 0.004
    """A wake-up this late (s) counts as a stall (1 ms sleeps)."""
    cpus: tuple[int, ...] = ()
    """CPUs to watch; default: every CPU this process may use."""
    per_cpu: dict[int, list[Interval]] = field(default_factory=dict)
    """perf_counter() intervals when each CPU's probe was late (appended as they come)."""
    error: str | None = None
    _procs: list[tuple[int, subprocess.Popen[str]]] = field(default_factory=list)
    _readers: list[threading.Thread] = field(default_factory=list)

    def __enter__(self) -> HostStalls:
        cpus = self.cpus or tuple(sorted(os.sched_getaffinity(0)))
        for cpu in cpus:
            proc = subprocess.Popen(
                [sys.executable, __file__, "--probe", str(cpu), "--threshold", str(self.threshold)],
                stdin=subprocess.PIPE,
                stdout=subprocess.PIPE,
                text=True,
            )
            self._procs.append((cpu, proc))
            self.per_cpu[cpu] = []
            assert proc.stdout is not None
            first = json.loads(proc.stdout.readline() or "{}")
            if not first.get("ready"):
                self.error = first.get("error", f"the probe on CPU {cpu} did not start")
            reader = threading.Thread(target=self._read, args=(cpu, proc), daemon=True)
            reader.start()
            self._readers.append(reader)
        return self

    def _read(self, cpu: int, proc: subprocess.Popen[str]) -> None:
        assert proc.stdout is not None
        for line in proc.stdout:
            start, end = json.loads(line)["late"]
            self.per_cpu[cpu].append((float(start), float(end)))

    def __exit__(self, *exc: object) -> None:
        for _, proc in self._procs:
            assert proc.stdin is not None
            proc.stdin.close()  # the probe stops
            proc.wait(timeout=30)
        for reader in self._readers:
            reader.join(timeout=30)

    @property
    def machine(self) -> list[Interval]:
        """Intervals when every CPU's probe was late: the host stopped the whole machine."""
        lists = [list(v) for v in self.per_cpu.values()]
        if not lists or self.error is not None:
            return []
        both = lists[0]
        for other in lists[1:]:
            both = _merge_both(both, other)
        return both

    def summary(self, t0: float, t1: float) -> str:
        """The stalls between perf_counter() times t0 and t1, in words."""
        if self.error is not None:
            return f"host-stall probe failed: {self.error}"

        def ms(intervals: list[Interval]) -> str:
            inside = [(max(s, t0), min(e, t1)) for s, e in intervals if e > t0 and s < t1]
            total = 1e3 * sum(e - s for s, e in inside)
            worst = 1e3 * max((e - s for s, e in inside), default=0.0)
            return f"{len(inside)} ({total:.0f} ms, worst {worst:.0f} ms)"

        cpus = ", ".join(f"CPU {c}: {ms(v)}" for c, v in sorted(self.per_cpu.items()))
        return f"host stalls, whole machine: {ms(self.machine)}; {cpus}"


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--seconds", type=float, default=20.0)
    parser.add_argument("--threshold", type=float, default=0.004, help="late wake-up, s")
    parser.add_argument("--probe", type=int, default=None, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.probe is not None:
        _probe(args.probe, args.threshold)
        return
    load = ", ".join(f"{x:.1f}" for x in os.getloadavg())
    with HostStalls(threshold=args.threshold) as stalls:
        t0 = time.perf_counter()
        time.sleep(args.seconds)
        t1 = time.perf_counter()
    print(f"load average {load}; over {args.seconds:g} s: {stalls.summary(t0, t1)}")


if __name__ == "__main__":
    main()
