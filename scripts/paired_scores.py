"""Paired pace-fair comparison of eval folders against a reference on the same scenes: per
told view (watched from it), over the scenes where both arrive, the ratio of the mean scores
and the mean difference ± its standard error (docs/results/2026-12-24-observer-reward.md).

    uv run python scripts/paired_scores.py REFERENCE_EVAL_DIR EVAL_DIR ...

Every folder must come from ``legible-il eval`` with the same ``--episodes``, ``--seed`` and
``--cross-view`` (the same scenes); each scene is matched by its seed in runs.jsonl.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np


def _scores(folder: Path) -> dict[tuple[str, str], float | None]:
    """(told view, scene) -> the pace-fair score watched from the view told; None where the
    episode did not arrive."""
    out: dict[tuple[str, str], float | None] = {}
    with (folder / "runs.jsonl").open() as f:
        for line in f:
            run = json.loads(line)
            seen = run["scores"][run["query"]]
            out[(run["query"], run["origin"])] = (
                seen["pace_fair_score"] if seen["success"] else None
            )
    return out


def main(reference: Path, folders: list[Path]) -> None:
    ref = _scores(reference)
    for folder in folders:
        mine, cells = _scores(folder), []
        for view in dict.fromkeys(k[0] for k in ref):
            both = [
                k for k in ref if k[0] == view and ref[k] is not None and mine.get(k) is not None
            ]
            a = np.array([mine[k] for k in both], dtype=float)
            b = np.array([ref[k] for k in both], dtype=float)
            if len(both) < 2:
                cells.append(f"{view}: n {len(both)}")
                continue
            diff = a - b
            sem = diff.std(ddof=1) / np.sqrt(len(diff))
            ratio = f"{a.mean() / b.mean() - 1:+.0%}" if b.mean() > 0 else "n/a"
            cells.append(f"{view}: {ratio} ({diff.mean():+.3f} ± {sem:.3f}, n {len(both)})")
        print(f"{folder}: " + " | ".join(cells))


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(Path(sys.argv[1]), [Path(a) for a in sys.argv[2:]])
