"""Dataset push, pull and validate through the real huggingface_hub client against the tests'
FakeHub on 127.0.0.1, beside their baseline: a plain copy of the same folder, in one run.

    uv run python benchmarks/bench_hub.py --dataset outputs/demos

The ratio push/copy (and pull/copy) says what the Hub protocol, LeRobot's push_to_hub (which
loads the dataset) and the checks cost on top of moving the bytes. The real Hub adds the
network; Xet is off here (FakeHub speaks LFS only).
"""

from __future__ import annotations

import argparse
import importlib
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--dataset", type=Path, required=True, help="a legible-il dataset")
    args = parser.parse_args()
    os.environ["HF_HUB_DISABLE_PROGRESS_BARS"] = "1"
    import pytest

    from legible_il.datasets.validate import find_faults
    from legible_il.hub.dataset import (
        DatasetPullConfig,
        DatasetPushConfig,
        pull_dataset,
        push_dataset,
    )

    # LeRobot's import (torch, datasets) is a one-off of seconds: done before timing.
    lerobot_dataset = importlib.import_module("lerobot.datasets.lerobot_dataset")
    assert lerobot_dataset is not None

    # The tests' FakeHub (tests/ is put on sys.path above; pyright does not see it).
    fake_hub = importlib.import_module("helpers.fake_hub")
    FakeHub, point_client_at = fake_hub.FakeHub, fake_hub.point_client_at
    hub = FakeHub({"tok": "bench"}).start()
    patch = pytest.MonkeyPatch()
    with tempfile.TemporaryDirectory() as tmp:
        point_client_at(hub, patch, "tok", Path(tmp) / "home")
        t0 = time.perf_counter()
        shutil.copytree(args.dataset, Path(tmp) / "copy")
        copy = time.perf_counter() - t0
        t0 = time.perf_counter()
        find_faults(args.dataset)
        check = time.perf_counter() - t0
        t0 = time.perf_counter()
        sent = push_dataset(
            DatasetPushConfig(dataset=args.dataset, repo_id="bench/demos", progress=False)
        )
        push = time.perf_counter() - t0
        t0 = time.perf_counter()
        pull_dataset(DatasetPullConfig("bench/demos", Path(tmp) / "pulled", progress=False))
        pull = time.perf_counter() - t0
    patch.undo()
    hub.stop()
    print(f"dataset: {sent['episodes']} episodes, {sent['files']} files, {sent['bytes']} bytes")
    print(f"copytree (baseline)  {copy:7.2f} s")
    print(f"validate             {check:7.2f} s")
    print(f"push (incl. validate){push:7.2f} s   ratio to copy {push / copy:7.0f}x")
    print(f"pull (incl. validate){pull:7.2f} s   ratio to copy {pull / copy:7.0f}x")
    print(f"load average         {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
