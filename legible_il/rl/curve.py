"""The learning curve: success rate and episode reward against environment steps, per
viewpoint, from episodes.csv."""

from __future__ import annotations

import csv
from collections import defaultdict
from pathlib import Path
from typing import Any

import numpy as np

from legible_il.task.viewpoint import Viewpoint, ViewpointError

__all__ = ["plot_learning_curve"]


def _rolling(values: np.ndarray, window: int) -> np.ndarray:
    kernel = np.ones(min(window, len(values)))
    return np.convolve(values, kernel, "valid") / len(kernel)


_BANDS = ((0.0, 30.0), (30.0, 60.0), (60.0, 90.0))


def _pooled(by_view: dict[str, list[tuple[int, float, int]]]) -> dict[str, list]:
    """Views drawn at random (each seen in a few episodes) pooled into elevation bands; a view
    that recurs (a named one) keeps its own curve."""
    total = sum(len(rows) for rows in by_view.values())
    if len(by_view) <= 6:
        return by_view
    out: dict[str, list[tuple[int, float, int]]] = defaultdict(list)
    for view, rows in by_view.items():
        if len(rows) >= 0.05 * total:
            out[view] += rows
            continue
        try:
            el = Viewpoint.parse(view).elevation
        except ViewpointError:
            out["other"] += rows
            continue
        lo, hi = next(b for b in _BANDS if el <= b[1])
        out[f"random, elevation {lo:g}-{hi:g}"] += rows
    return {k: sorted(v) for k, v in out.items()}


def plot_learning_curve(episodes_csv: Path, png: Path, window: int = 50) -> dict[str, Any]:
    """Write ``png``; return the final success rate per viewpoint (last ``window`` episodes);
    random views are pooled by elevation band."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    by_view: dict[str, list[tuple[int, float, int]]] = defaultdict(list)
    if episodes_csv.is_file():
        with episodes_csv.open(newline="") as f:
            for row in csv.DictReader(f):
                by_view[row["viewpoint"]].append(
                    (int(row["step"]), float(row["reward"]), int(row["success"]))
                )
    by_view = _pooled(by_view)
    fig, (ax_s, ax_r) = plt.subplots(1, 2, figsize=(10, 3.6), dpi=120)
    final: dict[str, float] = {}
    for view, rows in sorted(by_view.items()):
        steps, rewards, succ = (np.array(c) for c in zip(*rows, strict=True))
        w = min(window, len(rows))
        x = steps[w - 1 :]
        ax_s.plot(x, _rolling(succ.astype(float), w), label=view)
        ax_r.plot(x, _rolling(rewards, w), label=view)
        final[view] = float(np.mean(succ[-w:]))
    ax_s.set(xlabel="environment steps", ylabel=f"success rate (last {window})", ylim=(0, 1.02))
    ax_r.set(xlabel="environment steps", ylabel=f"episode reward (last {window})")
    for ax in (ax_s, ax_r):
        ax.grid(alpha=0.3)
        if by_view:
            ax.legend(title="viewpoint")
    fig.suptitle("SAC on joint torques, viewpoint-aware legibility reward")
    fig.tight_layout()
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png)
    plt.close(fig)
    return {"learning_curve": str(png), "final_success_rate": final}
