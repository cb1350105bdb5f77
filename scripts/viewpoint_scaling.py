"""The data-scaling curve of docs/views.md: held-out success and relative observer score
of BC policies trained on N random-view demonstrations, from their `eval --viewpoint-grid`
folders.

    uv run python scripts/viewpoint_scaling.py OUT.png N=EVAL_DIR [N=EVAL_DIR ...]

Each EVAL_DIR's eval.json must be a grid evaluation with a reference (the demonstrator on the
same scenes); the curve pools its held-out views (``generalisation.held_out``).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path


def main(argv: list[str]) -> int:
    if len(argv) < 2 or any("=" not in a for a in argv[1:]):
        print(__doc__, file=sys.stderr)
        return 2
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from legible_il.eval.viewmap import TARGET_RELATIVE_SCORE, TARGET_SUCCESS

    points = []
    for arg in argv[1:]:
        n, folder = arg.split("=", 1)
        summary = json.loads((Path(folder) / "eval.json").read_text())["generalisation"]
        held = summary.get("held_out") or summary["all"]
        points.append((int(n), held["success_rate"], held.get("relative_score"), held))
    points.sort()
    ns = [p[0] for p in points]
    fig, ax = plt.subplots(figsize=(5.6, 3.6), dpi=120)
    ax.plot(ns, [p[1] for p in points], "o-", label="success rate")
    ax.plot(ns, [p[2] for p in points], "s-", label="observer score / demonstrator's (arrived)")
    ax.plot(
        ns,
        [p[3]["worst_success_rate"] for p in points],
        "o:",
        color="tab:blue",
        alpha=0.5,
        label="worst view's success",
    )
    ax.axhline(TARGET_SUCCESS, color="tab:blue", ls="--", lw=0.8)
    ax.axhline(TARGET_RELATIVE_SCORE, color="tab:orange", ls="--", lw=0.8)
    ax.set_xscale("log", base=2)
    ax.set_xticks(ns, [str(n) for n in ns])
    ax.set_xlabel("random-view demonstrations")
    ax.set_ylim(0, 1.05)
    ax.set_title(f"BC on held-out views ({points[0][3]['views']} grid views, dashed: targets)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    fig.savefig(argv[0])
    for n, success, rel, held in points:
        print(
            f"{n}: success {success:.3f}, relative score {rel}, "
            f"worst view's success {held['worst_success_rate']}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
