"""The end of a sweep: summary.json and summary.md (a row per trial and a mean per variant,
sorted by a stated criterion) and curves.png (training success by variant)."""

from __future__ import annotations

import json
import math
from collections import defaultdict
from pathlib import Path
from typing import Any

import numpy as np

from legible_il.sweep.spec import SweepSpec

__all__ = ["CRITERION", "rank_key", "write_summary"]

CRITERION = (
    "worst view's eval success (highest first), then the mean over views of the pace-fair "
    "score over arrived episodes (highest first)"
)


def _mean(values: list[float | None]) -> float | None:
    vals = [v for v in values if v is not None and math.isfinite(v)]
    return float(np.mean(vals)) if vals else None


def rank_key(row: dict[str, Any]) -> tuple[float, float]:
    """The sort key of :data:`CRITERION` (negated, for an ascending sort; missing last)."""
    worst = row["eval_success_min"]
    score = row["pace_fair_score_arrived_mean"]
    return (-(worst if worst is not None else -1.0), -(score if score is not None else -1.0))


def _row(record: dict[str, Any], views: list[str]) -> dict[str, Any]:
    ev = record["eval"]
    success = [ev["success"].get(v) for v in views]
    scores = [ev["observer_score_arrived"].get(v) for v in views]
    # A trial recorded before the pace-fair score has none: it ranks last.
    fair = [(ev.get("pace_fair_score_arrived") or {}).get(v) for v in views]
    return {
        "trial": record["trial"],
        "variant": record["variant"],
        "seed": record["seed"],
        "settings": record["settings"],
        "training_success": {v: record["training"]["success"].get(v) for v in views},
        "eval_success": dict(zip(views, success, strict=True)),
        "pace_fair_score_arrived": dict(zip(views, fair, strict=True)),
        "observer_score_arrived": dict(zip(views, scores, strict=True)),
        "cross_view_drop": ev["cross_view_drop"],
        "eval_success_min": min((s for s in success if s is not None), default=None),
        "pace_fair_score_arrived_mean": _mean(fair),
        "observer_score_arrived_mean": _mean(scores),
        "wall_s": record["wall_s"],
        "run": record["run"],
    }


def _variant_means(rows: list[dict[str, Any]], views: list[str]) -> list[dict[str, Any]]:
    by: dict[str, list[dict[str, Any]]] = defaultdict(list)
    for r in rows:
        by[r["variant"]].append(r)
    out = []
    for variant, group in by.items():
        drops = sorted({k for r in group for k in r["cross_view_drop"]})
        out.append(
            {
                "variant": variant,
                "seeds": sorted(r["seed"] for r in group),
                "settings": group[0]["settings"],
                **{
                    key: {v: _mean([r[key][v] for r in group]) for v in views}
                    for key in (
                        "training_success",
                        "eval_success",
                        "pace_fair_score_arrived",
                        "observer_score_arrived",
                    )
                },
                "cross_view_drop": {
                    k: _mean([r["cross_view_drop"].get(k) for r in group]) for k in drops
                },
                "eval_success_min": _mean([r["eval_success_min"] for r in group]),
                "pace_fair_score_arrived_mean": _mean(
                    [r["pace_fair_score_arrived_mean"] for r in group]
                ),
                "observer_score_arrived_mean": _mean(
                    [r["observer_score_arrived_mean"] for r in group]
                ),
                "wall_s": _mean([r["wall_s"] for r in group]),
            }
        )
    return sorted(out, key=rank_key)


def write_summary(out: Path, spec: SweepSpec, records: list[dict[str, Any]]) -> dict[str, Any]:
    """Write summary.json, summary.md and curves.png in ``out`` from the finished trials'
    records; return summary.json's content."""
    views = list(spec.eval.viewpoints)
    rows = sorted((_row(r, views) for r in records), key=rank_key)
    summary = {
        "criterion": CRITERION,
        "viewpoints": views,
        "varied": list(spec.varied()),
        "eval": {"episodes": spec.eval.episodes, "cross_view": spec.eval.cross_view},
        "trials_total": len(spec.variants) * len(spec.seeds),
        "trials_done": len(rows),
        "trials": rows,
        "variants": _variant_means(rows, views),
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2, allow_nan=False))
    (out / "summary.md").write_text(_markdown(summary))
    _plot_curves(records, out / "curves.png")
    return summary


def _pct(v: float | None) -> str:
    return "n/a" if v is None else f"{100 * v:.0f}%"


def _num(v: float | None) -> str:
    return "n/a" if v is None else f"{v:.2f}"


def _drop(v: float | None) -> str:
    return "n/a" if v is None else f"{-100 * v:+.0f}%"


def _views(d: dict[str, Any], views: list[str], fmt: Any) -> str:
    return " / ".join(fmt(d.get(v)) for v in views)


def _table(rows: list[dict[str, Any]], summary: dict[str, Any], per_seed: bool) -> list[str]:
    views, varied = summary["viewpoints"], summary["varied"]
    drops = sorted({k for r in rows for k in r["cross_view_drop"]})
    vs = " / ".join(views)
    head = [
        "variant",
        *(["seed"] if per_seed else ["seeds"]),
        *varied,
        f"training success {vs}",
        f"eval success {vs}",
        f"pace-fair score (arrived) {vs}",
        f"Eq. 3 score (arrived) {vs}",
        *([f"cross-view drop {' / '.join(d.replace('->', '→') for d in drops)}"] if drops else []),
        "wall time",
    ]
    lines = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    for r in rows:
        cells = [
            r["variant"],
            str(r["seed"]) if per_seed else ", ".join(map(str, r["seeds"])),
            *(str(r["settings"].get(k)) for k in varied),
            _views(r["training_success"], views, _pct),
            _views(r["eval_success"], views, _pct),
            _views(r["pace_fair_score_arrived"], views, _num),
            _views(r["observer_score_arrived"], views, _num),
            *([" / ".join(_drop(r["cross_view_drop"].get(d)) for d in drops)] if drops else []),
            "n/a" if r["wall_s"] is None else f"{r['wall_s'] / 60:.1f} min",
        ]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def _markdown(summary: dict[str, Any]) -> str:
    done, total = summary["trials_done"], summary["trials_total"]
    ev = summary["eval"]
    lines = [
        "# Sweep summary",
        "",
        f"{done} of {total} trials finished. Evaluation: `eval"
        f"{' --cross-view' if ev['cross_view'] else ''} --episodes {ev['episodes']}` on "
        "held-out scenes; training success is over the last 50 training episodes of each view.",
        "Cross-view drop: told one view and watched from the other, relative to watched from "
        "the same (arrived episodes; negative is a drop).",
        "",
        f"Sorted by {summary['criterion']}.",
        "",
        "## Mean over seeds, per variant",
        "",
        *_table(summary["variants"], summary, per_seed=False),
        "",
        "## Every trial",
        "",
        *_table(summary["trials"], summary, per_seed=True),
        "",
        "Learning curves by variant: [curves.png](curves.png).",
        "",
    ]
    return "\n".join(lines)


def _plot_curves(records: list[dict[str, Any]], png: Path, window: int = 50) -> None:
    """Training success (rolling mean over ``window`` episodes, views pooled) against steps:
    one colour per variant, one line per seed."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4.2), dpi=120)
    variants = sorted({r["variant"] for r in records})
    colours = plt.get_cmap("tab10")
    for i, variant in enumerate(variants):
        labelled = False
        for r in sorted((r for r in records if r["variant"] == variant), key=lambda r: r["seed"]):
            steps = np.asarray(r["curve"]["step"])
            success = np.asarray(r["curve"]["success"], dtype=float)
            if len(steps) == 0:
                continue
            w = min(window, len(steps))
            rolled = np.convolve(success, np.ones(w) / w, "valid")
            ax.plot(
                steps[w - 1 :],
                rolled,
                color=colours(i % 10),
                alpha=0.85,
                label=None if labelled else variant,
            )
            labelled = True
    ax.set(
        xlabel="environment steps",
        ylabel=f"training success (last {window} episodes)",
        ylim=(0, 1.02),
        title="Learning curves by variant (one line per seed)",
    )
    ax.grid(alpha=0.3)
    if records:
        ax.legend(title="variant", fontsize="small")
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)
