"""Behaviour-cloning input path and training time, measured side by side in one run.

    uv run python benchmarks/bench_train.py [--dataset PATH] [--batches 200]

Samples per second of the in-memory path (columns read once with pyarrow, batches sliced
from tensors) beside the stock path (``LeRobotDataset`` + ``torch.utils.data.DataLoader``) on
the same dataset, as a ratio; then the wall time of ``legible-il train``'s 1000 iterations.
Without ``--dataset`` it first generates the paper's 60 demonstrations (no video).
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path


def main() -> None:
    parser = argparse.ArgumentParser(description="legible-il train input path and wall time")
    parser.add_argument("--dataset", type=Path, default=None)
    parser.add_argument("--batches", type=int, default=200)
    parser.add_argument("--batch-size", type=int, default=256)
    args = parser.parse_args()

    import torch
    from lerobot.datasets.lerobot_dataset import LeRobotDataset
    from torch.utils.data import DataLoader, TensorDataset

    from legible_il.bc.train import TrainConfig, train
    from legible_il.datasets.generate import GenerateConfig, generate
    from legible_il.policies.data import load_demonstrations
    from legible_il.policies.mlp import INPUT_KEYS

    torch.set_num_threads(1)
    tmp = Path(tempfile.mkdtemp())
    root = args.dataset
    if root is None:
        root = tmp / "demos"
        generate(GenerateConfig(dataset=root, episodes=60, video=False, progress=False))
    keys = (*INPUT_KEYS, "action")

    t0 = time.perf_counter()
    demos = load_demonstrations(root, keys)
    tensors = [torch.from_numpy(demos.columns[k].copy()) for k in keys]
    fast = DataLoader(TensorDataset(*tensors), batch_size=args.batch_size, shuffle=True)
    load_fast = time.perf_counter() - t0

    def rate(loader: DataLoader) -> float:
        n, t0 = 0, time.perf_counter()
        while n < args.batches:
            for _ in loader:
                n += 1
                if n >= args.batches:
                    break
        return args.batches * args.batch_size / (time.perf_counter() - t0)

    fast_rate = rate(fast)
    t0 = time.perf_counter()
    stock_ds = LeRobotDataset(f"local/{root.name}", root=root)
    stock = DataLoader(stock_ds, batch_size=args.batch_size, shuffle=True, num_workers=0)
    load_stock = time.perf_counter() - t0
    stock_rate = rate(stock)
    print(f"in-memory path: {fast_rate:,.0f} samples/s (load {load_fast:.2f} s)")
    print(f"LeRobotDataset + DataLoader: {stock_rate:,.0f} samples/s (load {load_stock:.2f} s)")
    print(f"ratio in-memory / stock: {fast_rate / stock_rate:.0f}x")

    t0 = time.perf_counter()
    result = train(TrainConfig(dataset=str(root), output=tmp / "run", steps=1000, progress=False))
    wall = time.perf_counter() - t0
    print(
        f"train 1000 iterations on {len(demos.episodes)} demonstrations ({len(demos)} frames): "
        f"{result['seconds']:.1f} s in the loop, {wall:.1f} s wall (load and save included); "
        f"final train/val loss {result['final_train_loss']:.4f}/{result['final_val_loss']:.4f}"
    )


if __name__ == "__main__":
    main()
