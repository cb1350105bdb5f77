"""The data-scaling curve of docs/views.md: held-out success and relative observer score
of BC policies trained on N random-view demonstrations, from their `eval --viewpoint-grid`
folders.

    uv run python scripts/viewpoint_scaling.py OUT.png [SERIES/]N=EVAL_DIR ...

Each EVAL_DIR's eval.json must be a grid evaluation with a reference (the demonstrator on the
same scenes); the curve pools its held-out views (``generalisation.held_out``). A SERIES
prefix (e.g. ``seed22/480=...``) draws several curves on one plot, one line style each (data
seeds, say); without one every point is one series.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

_STYLES = ("-", ":", "-.")  # "--" marks the targets
_CURVES = (  # held_out key, marker, colour, alpha, label
    ("success_rate", "o", "tab:blue", 1.0, "success rate"),
    ("relative_score", "s", "tab:orange", 1.0, "observer score / demonstrator's (arrived)"),
    ("worst_success_rate", "o", "tab:blue", 0.4, "worst view's success"),
)


def _read(args: list[str]) -> dict[str, list[tuple[int, dict]]]:
    """The points of each series, sorted by N."""
    series: dict[str, list[tuple[int, dict]]] = {}
    for arg in args:
        key, folder = arg.split("=", 1)
        name, _, n = key.rpartition("/")
        path = Path(folder) / "eval.json"
        if not path.is_file():
            raise SystemExit(f"{path}: missing; give an `eval --viewpoint-grid` output folder")
        if not n.isdigit():
            raise SystemExit(f"{arg}: N must be a number of demonstrations, as in 480=DIR")
        summary = json.loads(path.read_text()).get("generalisation")
        if not summary:
            raise SystemExit(f"{path}: no 'generalisation': make it with eval --viewpoint-grid")
        held = summary.get("held_out") or summary["all"]
        series.setdefault(name, []).append((int(n), held))
    return {name: sorted(points, key=lambda p: p[0]) for name, points in series.items()}


def main(argv: list[str]) -> int:
    if len(argv) < 2 or any("=" not in a for a in argv[1:]):
        print(__doc__, file=sys.stderr)
        return 2
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from legible_il.eval.viewmap import TARGET_RELATIVE_SCORE, TARGET_SUCCESS

    series = _read(argv[1:])
    fig, ax = plt.subplots(figsize=(5.6, 3.6), dpi=120)
    all_ns: set[int] = set()
    for k, (name, points) in enumerate(series.items()):
        ns = [n for n, _ in points]
        all_ns.update(ns)
        ls, tag = _STYLES[k % len(_STYLES)], f" ({name})" if name else ""
        for key, marker, color, alpha, label in _CURVES:
            values = [h.get(key, float("nan")) for _, h in points]
            ax.plot(ns, values, marker, ls=ls, color=color, alpha=alpha, label=label + tag)
    ax.axhline(TARGET_SUCCESS, color="tab:blue", ls="--", lw=0.8)
    ax.axhline(TARGET_RELATIVE_SCORE, color="tab:orange", ls="--", lw=0.8)
    ticks = sorted(all_ns)
    ax.set_xscale("log", base=2)
    ax.set_xticks(ticks, [str(n) for n in ticks])
    ax.set_xlabel("random-view demonstrations")
    ax.set_ylim(0, 1.05)
    views = next(iter(series.values()))[0][1]["views"]
    ax.set_title(f"BC on held-out views ({views} grid views, dashed: targets)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7 if len(series) > 1 else 8, loc="lower right")
    fig.tight_layout()
    fig.savefig(argv[0])
    for name, points in series.items():
        for n, held in points:
            print(
                f"{name + ' ' if name else ''}{n}: success {held['success_rate']:.3f}, "
                f"relative score {held.get('relative_score')}, "
                f"worst view's success {held['worst_success_rate']}"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
