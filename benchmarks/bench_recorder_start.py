"""How long a recorder process takes to start: ``ProcessRecorder`` open and close, its child
forked from the fork server (what the panel does) beside the same child spawned (a fresh
interpreter that imports LeRobot itself each time), in one run.

    uv run python benchmarks/bench_recorder_start.py [--opens 4]

The first fork pays the server's own start and imports; every later one in the same process
does not. Prints each way's first and median later open + close, and the ratio of the
medians.
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import statistics
import tempfile
import time
from pathlib import Path

import legible_il  # noqa: F401  (sets MUJOCO_GL before MuJoCo loads)
from legible_il.datasets import process_recorder
from legible_il.datasets.process_recorder import ProcessRecorder
from legible_il.datasets.recorder import RecorderConfig


def _opens(n: int, root: Path) -> list[float]:
    """Seconds of each of ``n`` open + close of a recorder with observer video."""
    out = []
    for k in range(n):
        t0 = time.perf_counter()
        with ProcessRecorder(RecorderConfig(root=root / f"d{k}", image_size=(48, 64))):
            pass
        out.append(time.perf_counter() - t0)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description="ProcessRecorder start: fork server vs spawn")
    parser.add_argument("--opens", type=int, default=4, help="recorders opened each way")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        forked = _opens(args.opens, Path(tmp) / "forked")
        default = process_recorder._context
        process_recorder._context = lambda: mp.get_context("spawn")
        try:
            spawned = _opens(args.opens, Path(tmp) / "spawned")
        finally:
            process_recorder._context = default
    for name, times in (("fork server", forked), ("spawn", spawned)):
        later = statistics.median(times[1:]) if len(times) > 1 else float("nan")
        print(f"{name:12} first {times[0]:5.2f} s, later (median) {later:5.2f} s")
    ratio = statistics.median(forked[1:]) / statistics.median(spawned[1:])
    print(f"ratio fork server / spawn, later opens: {ratio:.3f}")


if __name__ == "__main__":
    main()
