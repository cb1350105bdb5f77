"""``legible-il study report``: report.md, results.json and scores.png in the study folder.

The numbers are :func:`legible_il.study.analysis.analyse`'s; people and simulated
participants get sections of their own (and bars of their own in scores.png), never mixed.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from legible_il.errors import UserError
from legible_il.study.analysis import analyse
from legible_il.study.config import ReportConfig
from legible_il.study.folder import load_study
from legible_il.study.store import Store

__all__ = ["report", "write_plot", "write_report"]


def _fmt(stat: dict[str, Any] | None, digits: int = 3) -> str:
    if not stat or stat.get("mean") is None:
        return "n/a"
    sem = f" ± {stat['sem']:.{digits}f}" if stat.get("sem") is not None else ""
    return f"{stat['mean']:.{digits}f}{sem}"


def _pct(v: float | None) -> str:
    return "n/a" if v is None else f"{v:.0%}"


def _num(v: float | None, digits: int = 3) -> str:
    return "n/a" if v is None else f"{v:.{digits}f}"


def _section(title: str, g: dict[str, Any], who: str) -> list[str]:
    rank = g["agreement"]["rank"]
    ci = rank.get("ci95")
    rho = (
        f"{rank['spearman']:.2f}" + (f" (95% CI {ci[0]:.2f} to {ci[1]:.2f})" if ci else "")
        if rank.get("spearman") is not None
        else rank.get("note", "n/a")
    )
    lines = [
        f"## {title}",
        "",
        f"{g['participants']} participants ({g['completed']} completed), {g['answers']} answers; "
        f"mean score {_fmt(g['score'])} (mean ± sem over participants), right guesses "
        f"{_pct(g['correct_share'])}.",
        "",
        "| condition | n | score (mean ± sem) | right guesses | no pause | t_pause (s) | "
        "automatic observer | its pace-fair score | its right guesses | its t_pause (s) | "
        "guess agreement | between-participant sd |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for c in g["conditions"]:
        fair = c.get("automatic_pace_fair_score") or {"mean": None, "sem": None}
        lines.append(
            f"| {c['label']} | {c['n_participants']} | {_fmt(c['score'])} | "
            f"{_pct(c['correct_share'])} | {_pct(c['no_pause_share'])} | "
            f"{_fmt(c['t_pause_s'], 2)} | "
            f"{_fmt(c['automatic_score'])} | {_fmt(fair)} | "
            f"{_pct(c['automatic_correct_share'])} | "
            f"{_fmt(c['automatic_t_pause_s'], 2)} | {_pct(c['guess_agreement'])} | "
            f"{_num(c['between_participant_sd'])} |"
        )
    lines += [
        "",
        f"{who} and the automatic observer, per clip ({rank['clips']} clips): Spearman rank "
        f"correlation {rho}; mean score difference ({who.lower()} minus the automatic "
        f"observer) {_num(g['agreement']['mean_difference'])}; guess agreement "
        f"{_pct(g['agreement']['guess_agreement'])} of answers name what the automatic observer "
        'named ("not sure" included).',
        "",
        f"Between participants: the standard deviation of their mean scores is "
        f"{_num(g['variability']['between_participant_sd'])}; two participants give the same "
        f"answer to a clip {_pct(g['variability']['participant_guess_agreement'])} of the time.",
        "",
        "| clip | condition | n | score | right guesses | t_pause (s) | automatic score | "
        "automatic guess |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for c in g["clips"]:
        lines.append(
            f"| {c['clip']} | {c['label']} | {c['n']} | {c['score']:.3f} | "
            f"{_pct(c['correct_share'])} | {_num(c['t_pause_s'], 2)} | "
            f"{c['automatic_score']:.3f} | "
            f"{c['automatic_guess'] or 'none'} |"
        )
    return [*lines, ""]


def write_report(study: Any, results: dict[str, Any], path: Path) -> None:
    lines = [
        f"# Study report: {study.title}",
        "",
        f"Study {study.id}, {len(study.trials)} clips in {len(study.conditions)} conditions "
        f"({len(study.practice)} practice clip(s) not scored). Score: Eq. 3, (t_video - "
        "t_pause) / t_video for a right guess, 0 for a wrong one or none; t_pause is the "
        "video's own time at the press. The automatic observer's numbers are on exactly the "
        "same clips (the parameters of each eval folder). Excluded: "
        f"{results['excluded']['practice']} practice answers, "
        f"{results['excluded']['interrupted']} interrupted clips (the page was reloaded or "
        f"left while a clip played), {results['excluded']['too_soon']} answers that came back "
        "sooner than the clip could be watched (by the server's clock)"
        + (
            f", and the {results['excluded']['unfinished_participants']} participants who did "
            "not finish (--completed-only)."
            if results["excluded"].get("unfinished_participants")
            else "."
        ),
        "",
    ]
    if results.get("people"):
        lines += _section("People", results["people"], "People")
    else:
        lines += ["## People", "", "No answers from people yet.", ""]
    if results.get("simulated"):
        lines += _section(
            "Simulated participants (not people: `legible-il study simulate`)",
            results["simulated"],
            "Simulated participants",
        )
    lines += ["Plot: scores.png. Every answer: `legible-il study export`."]
    path.write_text("\n".join(lines) + "\n")


def write_plot(results: dict[str, Any], path: Path) -> None:
    """scores.png: :func:`plot_scores` saved."""
    import matplotlib.pyplot as plt

    fig = plot_scores(results)
    fig.savefig(path)
    plt.close(fig)


def plot_scores(results: dict[str, Any]) -> Any:
    """Bars per condition, as the paper's Fig. 3: people (mean ± sem over participants),
    simulated participants when there are any, and the automatic observer on the same clips.

    A mean of 0 with answers is drawn as a thick line on the axis and labelled "0" (a bar of
    height 0 is invisible, and looks like no answers); each bar's n is written above its
    error bar, dark on white; the axis reaches above the highest error bar."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    looks: dict[str, dict[str, Any]] = {
        "people": {"color": "tab:blue"},
        "simulated": {"color": "0.75", "hatch": "//", "edgecolor": "0.3"},
    }
    groups = [
        (name, label, looks[name])
        for name, label in (("people", "people"), ("simulated", "simulated participants"))
        if results.get(name)
    ]
    first = results[groups[0][0]] if groups else None
    conditions = first["conditions"] if first else []
    keys = [c["key"] for c in conditions]
    labels = [
        c["label"].replace(": ", ":\n").replace(", watched", ",\nwatched") for c in conditions
    ]
    width = 0.8 / (len(groups) + 1)
    fig, ax = plt.subplots(figsize=(max(5.0, 1.6 * len(keys) + 1.5), 4.2), dpi=110)
    x = np.arange(len(keys))
    tops: list[float] = [1.0]
    label_box = {"facecolor": "white", "edgecolor": "none", "pad": 0.5, "alpha": 0.85}

    def bars(offset: float, means: list[float | None], sems: list[float], ns, **style: Any):
        heights = [m or 0.0 for m in means]
        drawn = ax.bar(x + offset, heights, width, yerr=sems, capsize=3, **style)
        colour = drawn.patches[0].get_facecolor() if drawn.patches else "k"
        for bar, mean, sem, n in zip(drawn, means, sems, ns, strict=True):
            centre = bar.get_x() + bar.get_width() / 2
            top = (mean or 0.0) + sem
            tops.append(top)
            if mean is not None and mean == 0.0 and (n is None or n > 0):
                ax.hlines(0.0, bar.get_x(), bar.get_x() + bar.get_width(), colors=[colour], lw=4)
                ax.text(centre, 0.015, "0", ha="center", va="bottom", fontsize=7)
                top = 0.05
            if n is not None:
                ax.text(
                    centre, top + 0.02, f"n={n}", ha="center", va="bottom", fontsize=7,
                    color="0.1", bbox=label_box,
                )  # fmt: skip

    for k, (name, label, style) in enumerate(groups):
        by_key = {c["key"]: c for c in results[name]["conditions"]}
        means = [by_key[key]["score"]["mean"] if key in by_key else None for key in keys]
        sems = [(by_key[key]["score"]["sem"] or 0.0) if key in by_key else 0.0 for key in keys]
        ns = [by_key[key]["n_participants"] if key in by_key else 0 for key in keys]
        bars((k - len(groups) / 2) * width, means, sems, ns, label=label, **style)
    bars(
        (len(groups) - len(groups) / 2) * width,
        [c["automatic_score"]["mean"] for c in conditions],
        [c["automatic_score"]["sem"] or 0.0 for c in conditions],
        [None] * len(conditions),
        color="tab:orange",
        label="automatic observer (same clips)",
    )
    ax.set_xticks(x, labels, fontsize=8)
    ax.set_ylim(0, max(tops) + 0.12)  # room for the n labels above the highest error bar
    ax.set_ylabel("legibility score (Eq. 3)")
    only_simulated = [name for name, _, _ in groups] == ["simulated"]
    ax.set_title(
        "Legibility per condition: mean ± sem over participants, the automatic observer's over "
        "clips" + ("\n(simulated participants only: no people yet)" if only_simulated else ""),
        fontsize=9,
    )
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    return fig


def report(cfg: ReportConfig) -> dict[str, Any]:
    if cfg.bootstrap < 0:
        raise UserError(f"--bootstrap {cfg.bootstrap}: it must be 0 or more")
    study = load_study(cfg.study, check_videos=False)
    with Store(study, cfg.database, create=False) as store:
        rows = store.rows()
    left_out = 0
    if cfg.completed_only:
        left_out = len({r["participant"] for r in rows if not r["completed"]})
        rows = [r for r in rows if r["completed"]]
    results = analyse(study, rows, bootstrap=cfg.bootstrap)
    results["excluded"]["unfinished_participants"] = left_out
    results = {"study": study.id, "title": study.title, **results}
    root = Path(cfg.study)
    (root / "results.json").write_text(json.dumps(results, indent=2, allow_nan=False) + "\n")
    write_report(study, results, root / "report.md")
    write_plot(results, root / "scores.png")
    summary: dict[str, Any] = {
        "report": str(root / "report.md"),
        "results": str(root / "results.json"),
        "plot": str(root / "scores.png"),
    }
    for name in ("people", "simulated"):
        g = results.get(name)
        summary[name] = (
            None
            if not g
            else {
                "participants": g["participants"],
                "answers": g["answers"],
                "score": g["score"]["mean"],
            }
        )
    return summary
