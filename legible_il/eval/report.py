"""report.md, the plots and the observer clips of ``legible-il eval``."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from legible_il.legibility.clip import clip_of
from legible_il.legibility.results import MIN_SUCCESS, cross_view_drops
from legible_il.task.simulation import Simulation

if TYPE_CHECKING:
    from legible_il.legibility.results import EpisodeScore, Run

__all__ = ["write_plots", "write_report", "write_videos"]


def _fmt(stat: dict[str, Any], digits: int = 3) -> str:
    if stat["mean"] is None:
        return "n/a"
    sem = f" ± {stat['sem']:.{digits}f}" if stat["sem"] is not None else ""
    return f"{stat['mean']:.{digits}f}{sem}"


def _peak(stat: dict[str, Any], fmt: str) -> str:
    """Mean of the episodes' peaks (the highest in brackets)."""
    if stat.get("mean") is None:
        return "n/a"
    return f"{format(stat['mean'], fmt)} ({format(stat['max'], fmt)})"


def _pct(value: float | None) -> str:
    return "n/a" if value is None else f"{value:.0%}"


def write_report(result: dict[str, Any], path: Path) -> None:
    src = result["source"]
    obs = result.get("observer") or {}
    clip = result.get("clip") or {}
    lines = [
        "# legible-il evaluation",
        "",
        f"Source: {src['kind']}"
        + (f" `{src['path']}`" if "path" in src else "")
        + (f" {src['baseline']}" if "baseline" in src else ""),
        f"; {result['episodes_per_condition']} episodes per query viewpoint, seed "
        f"{result['seed']}.",
        "",
        "Observer score: the automatic observer's Eq. 3, (t_video - t_pause) / t_video when "
        "its guess is the goal, 0 when it guesses the distractor or never pauses. It watches "
        "each clip online and pauses at the first moment it is sure (beta "
        f"{obs.get('beta', 'n/a')} per m, threshold {obs.get('threshold', 'n/a')}, reaction "
        f"time {obs.get('reaction_time', 'n/a')} s); a clip runs from the start to arrival "
        f"(within {clip.get('arrival_radius_m', 'n/a')} m of the goal) plus "
        f"{clip.get('hold_after_arrival_s', 'n/a')} s, or the whole rollout if it never "
        "arrives. 'Arrived' averages the episodes that reach the goal; 'all' "
        "counts every episode. The pace-fair score (the headline) is the same observer's "
        "Eq. 3 on each path re-timed to the scripted demonstrator's pace, so that moving "
        "faster or slower cannot change it. Peak speeds are the fastest between two "
        "samples (the xArm6 allows 1 m/s at the flange and 180 deg/s per joint); "
        "'over limit' counts episodes faster than that. Mean ± standard error.",
        "",
        "| told (query) | watched from | n | success | pace-fair score, arrived | "
        "Eq. 3 score, arrived | Eq. 3 score, all | time to goal (s) | peak flange speed "
        "(m/s) | peak joint speed (deg/s) | over limit | right guesses | no pause | "
        "t_pause (s) | Dragan legibility | min clearance (m) |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- "
        "| --- | --- |",
    ]
    short, fast = [], []
    for c in result["conditions"]:
        lines.append(
            f"| {c['query_viewpoint']} | {c['observer_viewpoint']} | {c['n']} | "
            f"{c['success_rate']:.0%} | {_fmt(c['pace_fair_score_arrived'])} | "
            f"{_fmt(c['observer_score_arrived'])} | {_fmt(c['observer_score'])} | "
            f"{_fmt(c['time_to_goal_s'], 2)} | {_peak(c['peak_tool_speed_m_s'], '.2f')} | "
            f"{_peak(c['peak_joint_speed_deg_s'], '.0f')} | {c['over_limit']} | "
            f"{_pct(c.get('correct_guess_rate'))} | {_pct(c.get('no_pause_rate'))} | "
            f"{_fmt(c['t_pause_s'], 2)} | "
            f"{_fmt(c['dragan_legibility'])} | {_fmt(c['min_clearance'])} |"
        )
        if c["success_rate"] < MIN_SUCCESS:
            short.append(f"told {c['query_viewpoint']} ({c['success_rate']:.0%})")
        if c["over_limit"]:
            fast.append(f"told {c['query_viewpoint']} ({c['over_limit']} of {c['n']})")
    if fast:
        lines += [
            "",
            "**Faster than the arm**: episodes that moved faster than a real xArm6 can: "
            + ", ".join(dict.fromkeys(fast))
            + ". Their motion is no result for the arm.",
        ]
    if short:
        lines += [
            "",
            f"**Caution**: reaches its goal in under {MIN_SUCCESS:.0%} of episodes: "
            + ", ".join(dict.fromkeys(short))
            + ". Its arrived score stands for the runs that made it, and its score over all "
            "episodes counts rollouts that never arrive; neither compares fairly with a "
            "source that arrives.",
        ]
    cues = result.get("cues") or {}
    if cues:
        lines += [
            "",
            "Cues on these scenes: the share in which a rule about the objects' places picks "
            "the goal (0.5 is chance), and the Eq. 3 score of a viewer who clicks the farther "
            "object as soon as the clip starts.",
            "",
            "| told | goal farther | goal left in image | goal higher in image | "
            "'farther object' score |",
            "| --- | --- | --- | --- | --- |",
        ]
        for view, c in cues.items():
            lines.append(
                f"| {view} | {_num(c.get('goal_farther'), '.0%')} | "
                f"{_num(c.get('goal_left_in_image'), '.0%')} | "
                f"{_num(c.get('goal_higher_in_image'), '.0%')} | "
                f"{_num(c.get('farther_object_score'))} |"
            )
    drops = cross_view_drops(result)
    if drops:
        lines += ["", "## Cross-view drop (the paper's Mix ablation)", ""]
        if src["kind"] == "dataset":
            lines += [
                "Caution: a dataset's scenes are as recorded, ambiguous for the viewpoint "
                "each episode was recorded for but not necessarily for the other, so a "
                "mismatched row can score high because its scene was easy from there. Policies "
                "and the demonstrator are evaluated on scenes ambiguous for every viewpoint.",
                "",
            ]
        lines += [
            "Scores over the episodes that arrive, told and watched from the same "
            "viewpoint against watched from another: the pace-fair score first, then Eq. 3.",
            "",
            "| told | watched from | success | pace-fair matched | pace-fair mismatched | "
            "pace-fair drop | Eq. 3 matched | Eq. 3 mismatched | Eq. 3 drop |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
        ]
        for d in drops:
            note = "" if d["comparable"] else f" (under {MIN_SUCCESS:.0%} success: not comparable)"
            lines.append(
                f"| {d['query']} | {d['observer']} | {d['success_rate']:.0%} | "
                f"{_num(d['pace_fair_matched'])} | {_num(d['pace_fair_mismatched'])} | "
                f"{_num(d['pace_fair_drop'], '.0%')}{note} | "
                f"{d['matched']:.3f} | {d['mismatched']:.3f} | {_num(d['drop'], '.0%')}{note} |"
            )
    if result.get("adaptation"):
        lines += [
            "",
            "## Adaptation: how much the motion depends on the viewpoint told",
            "",
            "On the same scenes (each view's, rolled out told the other view too), the mean "
            "distance between the flange paths told each viewpoint, compared at the same "
            "fractions of their length (pace does not count): in 3D and in each viewpoint's "
            "image plane, mean ± sem over scenes. A source that ignores the viewpoint scores 0.",
            "",
            "| told | scenes | 3D distance (cm) | image distance (cm) |",
            "| --- | --- | --- | --- |",
        ]
        for a in result["adaptation"]:
            d3 = a["path_distance_m"]
            image = ", ".join(
                f"{view} {100 * st['mean']:.2f} ± {100 * st['sem']:.2f}"
                for view, st in a["image_distance_m"].items()
            )
            lines.append(
                f"| {' vs '.join(a['told'])} | {a['scenes']} | "
                f"{100 * d3['mean']:.2f} ± {100 * d3['sem']:.2f} | {image} |"
            )
    if "grid" in result:
        lines += _grid_lines(result)
    if result.get("observer_sets"):
        lines += _set_lines(result["observer_sets"])
    plots = "paths.png, posterior.png, scores.png" + (", viewmap.png" if "grid" in result else "")
    lines += ["", f"Plots: {plots}."]
    path.write_text("\n".join(lines) + "\n")


def _num(value: float | None, fmt: str = ".3f") -> str:
    return "n/a" if value is None else format(value, fmt)


def _set_lines(sets: list[dict[str, Any]]) -> list[str]:
    """Observers watching together: what each gives up to the set's motion."""
    lines = [
        "",
        "## Observers watching together",
        "",
        "On scenes ambiguous for every observer of a set: each observer's pace-fair score "
        "(arrived; Eq. 3 in brackets) of the motion made for the whole set, of the motion made "
        "for that observer alone, and of the motion made for the other observer alone; 'gives "
        "up' is the relative loss against the motion made for that observer alone. Mean and "
        "min: of the set's observers' scores, per episode.",
        "",
        "| observers | n | success | watched from | for the set | for it alone | for the other "
        "alone | gives up | set's mean | set's min |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for row in sets:
        eq3 = row.get("eq3", row)  # an eval.json from before the pace-fair sets: Eq. 3 only

        def both(fair: dict[str, Any], paper: dict[str, Any]) -> str:
            return f"{_fmt(fair)} ({_num(paper['mean'], '.3f')})"

        for name, e in row["per_observer"].items():
            q = eq3["per_observer"][name]
            other = ", ".join(
                both(v, q["for_another_observer_alone"][k])
                for k, v in e["for_another_observer_alone"].items()
            )
            lines.append(
                f"| {row['observers']} | {row['n']} | {row['success_rate']:.0%} | {name} | "
                f"{both(e['for_the_set'], q['for_the_set'])} | "
                f"{both(e['for_this_observer_alone'], q['for_this_observer_alone'])} | {other} | "
                f"{_num(e['given_up'], '.1%')} | {both(row['mean'], eq3['mean'])} | "
                f"{both(row['min'], eq3['min'])} |"
            )
    return lines


def _grid_lines(result: dict[str, Any]) -> list[str]:
    """The legibility map as a table, and the generalisation summary over held-out views."""
    grid = result["grid"]
    rows = grid["views"]
    has_ref = any("reference" in r for r in rows)
    known = grid["training_views"] is not None
    lines = [
        "",
        f"## Legibility map ({grid['az_step']:g} x {grid['el_step']:g} degree grid over "
        f"{grid['view_region']})",
        "",
        "Each view told and watched from itself, on its own held-out scenes. "
        + (
            f"Training views: {grid['training_views']}; a view within "
            f"{grid['hold_out_radius']:g} degrees of one is 'trained', else held out."
            if known
            else "The training views are unknown (no train_summary.json or "
            "train_config.json beside the policy)."
        ),
        "",
    ]
    head = "| view | success | pace-fair score, arrived | Eq. 3 score, arrived |"
    rule = "| --- | --- | --- | --- |"
    if has_ref:
        head += " demonstrator's score | relative |"
        rule += " --- | --- |"
    if known:
        head += " nearest training view (deg) | held out |"
        rule += " --- | --- |"
    lines += [head, rule]
    for r in rows:
        fair = _fmt(r.get("pace_fair_score_arrived") or {"mean": None})
        score = _fmt(r["observer_score_arrived"])
        line = f"| {r['viewpoint']} | {r['success_rate']:.0%} | {fair} | {score} |"
        if has_ref:
            ref = r.get("reference") or {}
            line += (
                f" {_fmt(ref['pace_fair_score_arrived']) if ref else 'n/a'} | "
                f"{_num(r.get('relative_score'), '.0%')} |"
            )
        if known:
            line += f" {r['nearest_training_view_deg']:.1f} | {'no' if r['trained'] else 'yes'} |"
        lines.append(line)
    summary = result.get("generalisation") or {}
    names = {"held_out": "held-out views", "trained": "trained views", "all": "every view"}
    entries = [(names[k], summary[k]) for k in names if k in summary]
    if entries:
        t = summary["targets"]
        lines += [
            "",
            f"Pooled over episodes (targets on held-out views: success >= "
            f"{t['success_rate']:.0%}, arrived pace-fair score >= {t['relative_score']:.0%} of the "
            "demonstrator's on the same scenes):",
            "",
            "| views | n views | success | worst view's success | pace-fair score, arrived | "
            "demonstrator's | relative | worst view's relative | views missing a bar |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
        ]
        for name, e in entries:
            ref = e.get("reference") or {}
            lines.append(
                f"| {name} | {e['views']} | {_num(e['success_rate'], '.1%')} | "
                f"{e['worst_success_rate']:.0%} | {_num(e['pace_fair_score_arrived'])} | "
                f"{_num(ref.get('pace_fair_score_arrived'))} | "
                f"{_num(e.get('relative_score'), '.1%')} | "
                f"{_num(e.get('worst_relative_score'), '.0%')} | "
                f"{', '.join(e['missing_the_bar']) or 'none'} |"
            )
    return lines


def write_plots(
    scores: list[EpisodeScore],
    conditions: list[dict[str, Any]],
    out: Path,
    threshold: float | None = None,
) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    keys = [(c["query_viewpoint"], c["observer_viewpoint"]) for c in conditions]
    label = [f"told {q}\nwatched {o}" if q != o else f"{q}" for q, o in keys]

    # Projected paths in the start-goal frame: start (0, 0), goal (1, 0).
    fig, axes = plt.subplots(1, len(keys), figsize=(3.4 * len(keys), 3.2), dpi=110, squeeze=False)
    for ax, key, name in zip(axes[0], keys, label, strict=True):
        group = [s for s in scores if (s.query, s.observer) == key][:12]
        for s in group:
            p = np.asarray(s.path2d)
            ax.plot(p[:, 0], p[:, 1], color="tab:blue", alpha=0.6, lw=1)
            ax.plot(*s.distractor2d, "x", color="tab:red", ms=6)
        ax.plot(0, 0, "ko", ms=4)
        ax.plot(1, 0, "*", color="tab:green", ms=12)
        ax.set_title(name, fontsize=9)
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(alpha=0.3)
        ax.set_xlabel("towards the goal (start-goal units)", fontsize=8)
    axes[0][0].set_ylabel("across, in the observer's image", fontsize=8)
    fig.suptitle(
        "end-effector paths as each observer sees them (goal *, distractors x)", fontsize=10
    )
    fig.tight_layout()
    fig.savefig(out / "paths.png")
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 3.6), dpi=110)
    t = np.linspace(0, 1, 50)
    for key, name in zip(keys, label, strict=True):
        post = np.array([s.posterior for s in scores if (s.query, s.observer) == key])
        mean = post.mean(0)
        sem = post.std(0, ddof=1) / np.sqrt(len(post)) if len(post) > 1 else np.zeros_like(mean)
        ax.plot(t, mean, label=name.replace("\n", ", "))
        ax.fill_between(t, mean - sem, mean + sem, alpha=0.2)
    if threshold is not None:
        ax.axhline(threshold, color="grey", ls="--", lw=0.8, label="observer's threshold")
    ax.set_xlabel("time (fraction of the reach)")
    ax.set_ylabel("observer's P(true goal)")
    ax.set_ylim(0, 1)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "posterior.png")
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(max(4, 1.3 * len(keys)), 3.6), dpi=110)
    means = [c["observer_score_arrived"]["mean"] or 0.0 for c in conditions]
    sems = [c["observer_score_arrived"]["sem"] or 0.0 for c in conditions]
    colors = ["tab:blue" if q == o else "tab:orange" for q, o in keys]
    ax.bar(range(len(keys)), means, yerr=sems, color=colors, capsize=4)
    ax.set_xticks(range(len(keys)), label, fontsize=8)
    for i, c in enumerate(conditions):
        ax.text(i, 0.02, f"{c['success_rate']:.0%}", ha="center", fontsize=7)
    ax.set_ylabel("observer score, arrived episodes (Eq. 3)")
    ax.set_ylim(0, 1)
    ax.set_title(
        "legibility per condition (orange: told one view, watched from another;\n"
        "in the bar: success rate)",
        fontsize=9,
    )
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "scores.png")
    plt.close(fig)


def write_videos(runs: list[Run], views: list[Any], cross_view: bool, out: Path) -> None:
    """One mp4 per condition: its first episode's clip replayed from the observer's camera."""
    import av
    import mujoco

    sim = Simulation.build()
    try:
        for query in views:
            run = next((r for r in runs if r.query == query), None)
            if run is None:
                continue
            sim.reset(goal=run.goal, distractor=run.distractor)
            for observer in views if cross_view else [query]:
                name = f"told_{query.label}_watched_{observer.label}.mp4"
                with av.open(str(out / name), "w") as container:
                    stream = container.add_stream("libopenh264", rate=round(1 / run.dt))
                    assert isinstance(stream, av.VideoStream)
                    stream.width, stream.height, stream.pix_fmt = 320, 240, "yuv420p"
                    for q in clip_of(run.ee_path, run.goal, run.dt).take(run.qpos):
                        sim.data.qpos[:6] = q
                        mujoco.mj_forward(sim.model, sim.data)
                        frame = av.VideoFrame.from_ndarray(sim.render(observer), format="rgb24")
                        for packet in stream.encode(frame):
                            container.mux(packet)
                    for packet in stream.encode():
                        container.mux(packet)
    finally:
        sim.close()
