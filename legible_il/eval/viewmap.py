"""The legibility map of ``legible-il eval --viewpoint-grid``: one row per grid view, which views
a policy was trained on, the generalisation summary over held-out views, and viewmap.png.

A grid view is *held out* when it lies at least ``hold_out_radius`` degrees (great circle) from
every view any training episode used. The training views come from the run folder beside the
policy: a BC run's ``train_summary.json`` lists its dataset's episode views; an RL run's
``train_config.json`` names its viewpoints and, for ``random``, the region it drew from (taken
as a dense seeded sample of that region, its held-out discs left out).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from legible_il.task.viewpoint import Viewpoint
from legible_il.task.viewregion import ViewRegion, angles_between, is_random

__all__ = [
    "TARGET_RELATIVE_SCORE",
    "TARGET_SUCCESS",
    "TrainingViews",
    "generalisation",
    "grid_rows",
    "training_views",
    "write_viewmap",
]

TARGET_SUCCESS = 0.95
"""The bar a policy must meet on held-out views: success rate."""
TARGET_RELATIVE_SCORE = 0.9
"""The bar on held-out views: observer score (arrived) relative to the demonstrator's."""


@dataclass(frozen=True)
class TrainingViews:
    """The views a policy was trained on, as a point set (a region: a dense sample of it)."""

    views: list[Viewpoint]
    description: str
    """What they are, for eval.json and the report ('60 episodes over 2 views ...')."""
    points: list[Viewpoint]
    """The views to draw on the map (a region's dense sample is thinned)."""

    def nearest(self, view: Viewpoint) -> float:
        return float(angles_between([view], self.views).min())


def _run_folder(policy: Path) -> Path:
    return policy.parent if policy.name == "policy" else policy


def training_views(policy: str | Path) -> TrainingViews | None:
    """What the run beside ``policy`` (its run folder or its policy/ folder) trained on, or
    None when the folder says nothing about it (a policy pulled on its own, an old run)."""
    run = _run_folder(Path(policy))
    summary, config = run / "train_summary.json", run / "train_config.json"
    try:
        if summary.is_file():
            data = json.loads(summary.read_text())
            pairs = data.get("training_views")
            if not pairs:
                return None
            views = [Viewpoint.recorded(az, el) for az, el in pairs]
            return TrainingViews(
                views, f"{len(views)} distinct views of the dataset {data.get('dataset')}", views
            )
        if config.is_file():
            data = json.loads(config.read_text())
            named = [Viewpoint.parse(v) for v in data.get("viewpoints", []) if not is_random(v)]
            if not any(is_random(v) for v in data.get("viewpoints", [])):
                return TrainingViews(named, f"RL views {', '.join(map(str, named))}", named)
            region = ViewRegion.parse(data.get("view_region") or "-180:180,0:90")
            grid, radius = data.get("hold_out_grid"), float(data.get("hold_out_radius", 10.0))
            if grid:
                region = region.holding_out(region.grid(*grid), radius)
            dense = region.dense(4000)
            what = f"RL views drawn per episode from {region}"
            if grid:
                what += f", {radius:g} degrees around the {grid[0]:g} x {grid[1]:g} grid held out"
            if named:
                what += f", and {', '.join(map(str, named))}"
            return TrainingViews([*named, *dense], what, [*named, *dense[:400]])
    except (OSError, ValueError, TypeError, KeyError):
        return None
    return None


SCORE = "pace_fair_score_arrived"
"""The score the map compares: the pace-fair score over the episodes that arrive (Eq. 3 is
kept beside it in each row, as ``observer_score_arrived``)."""


def _arrived_total(c: dict[str, Any], key: str = SCORE) -> tuple[float, int]:
    """(sum of arrived scores, arrived episodes) of a condition row of eval.json."""
    k = round(c["n"] * c["success_rate"])
    mean = (c.get(key) or {}).get("mean")
    return (0.0, 0) if mean is None or k == 0 else (mean * k, k)


Episode = tuple[str, str, bool, float]
"""(view, scene origin, arrived, pace-fair score) of one scored episode."""


def paired_scores(
    mine: list[Episode], reference: list[Episode]
) -> dict[str, list[tuple[float, float]]]:
    """Per view, (source's score, reference's score) on each scene where both arrived: the
    comparison on the same scenes (matched by view and scene seed)."""
    ref = {(v, origin): score for v, origin, arrived, score in reference if arrived}
    pairs: dict[str, list[tuple[float, float]]] = {}
    for v, origin, arrived, score in mine:
        pairs.setdefault(v, [])
        if arrived and (v, origin) in ref:
            pairs[v].append((score, ref[(v, origin)]))
    return pairs


def grid_rows(
    views: list[Viewpoint],
    conditions: list[dict[str, Any]],
    reference: list[dict[str, Any]] | None,
    trained: TrainingViews | None,
    hold_out_radius: float,
    pairs: dict[str, list[tuple[float, float]]] | None = None,
) -> list[dict[str, Any]]:
    """One row per grid view: the source's success and arrived score, the reference's, their
    ratio on the same scenes (``pairs``: the scenes where the source arrived; without them,
    the ratio of the two arrived means), and how far the view is from the nearest training
    view."""
    by = {c["query_viewpoint"]: c for c in conditions}
    ref = {c["query_viewpoint"]: c for c in reference or []}
    rows = []
    for v in views:
        c = by[str(v)]
        score = c[SCORE]
        row: dict[str, Any] = {
            "viewpoint": str(v),
            "azimuth": v.azimuth,
            "elevation": v.elevation,
            "n": c["n"],
            "success_rate": c["success_rate"],
            SCORE: score,
            "observer_score_arrived": c["observer_score_arrived"],
            "observer_score": c["observer_score"],
        }
        r = ref.get(str(v))
        if r is not None:
            ref_score = (r.get(SCORE) or {}).get("mean")
            row["reference"] = {
                "success_rate": r["success_rate"],
                SCORE: r.get(SCORE) or {"mean": None, "sem": None},
                "observer_score_arrived": r["observer_score_arrived"],
            }
            row["relative_score"] = (
                score["mean"] / ref_score
                if score["mean"] is not None and ref_score not in (None, 0)
                else None
            )
            if pairs is not None:
                got = pairs.get(str(v), [])
                mine, theirs = sum(p[0] for p in got), sum(p[1] for p in got)
                row["paired"] = {"episodes": len(got), "score": mine, "reference_score": theirs}
                row["relative_score"] = mine / theirs if theirs > 0 else None
        if trained is not None:
            nearest = trained.nearest(v)
            row["nearest_training_view_deg"] = round(nearest, 2)
            row["trained"] = nearest < hold_out_radius
        rows.append(row)
    return rows


def _pooled(rows: list[dict[str, Any]], key: str | None) -> dict[str, Any]:
    conds = [(r[key] if key else r) | {"n": r["n"]} for r in rows if key is None or key in r]
    n = sum(c["n"] for c in conds)
    out: dict[str, Any] = {
        "episodes": n,
        "success_rate": (sum(c["n"] * c["success_rate"] for c in conds) / n) if n else None,
    }
    for name in (SCORE, "observer_score_arrived"):
        arrived = [_arrived_total(c, name) for c in conds]
        k = sum(a[1] for a in arrived)
        out[name] = (sum(a[0] for a in arrived) / k) if k else None
    return out


def generalisation(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Pooled over the held-out views (and over the trained ones): success, arrived score, the
    reference's on the same scenes, their ratio, and the views that miss either bar."""
    out: dict[str, Any] = {
        "targets": {"success_rate": TARGET_SUCCESS, "relative_score": TARGET_RELATIVE_SCORE}
    }
    groups = {"held_out": [r for r in rows if r.get("trained") is False]}
    groups["trained"] = [r for r in rows if r.get("trained") is True]
    if "trained" not in (rows[0] if rows else {}):
        groups = {"all": rows}  # training views unknown
    for name, group in groups.items():
        if not group:
            continue
        mine = _pooled(group, None)
        entry: dict[str, Any] = {"views": len(group), **mine}
        if all("reference" in r for r in group):
            ref = _pooled(group, "reference")
            entry["reference"] = ref
            a, b = mine[SCORE], ref[SCORE]
            entry["relative_score"] = a / b if a is not None and b else None
            if all("paired" in r for r in group):  # on the scenes where the source arrived
                k = sum(r["paired"]["episodes"] for r in group)
                theirs = sum(r["paired"]["reference_score"] for r in group)
                ref["pace_fair_score_same_scenes"] = theirs / k if k else None
                entry["relative_score"] = (
                    sum(r["paired"]["score"] for r in group) / theirs if theirs > 0 else None
                )
            ratios = [r["relative_score"] for r in group if r.get("relative_score") is not None]
            entry["worst_relative_score"] = min(ratios) if ratios else None
        entry["worst_success_rate"] = min(r["success_rate"] for r in group)
        entry["missing_the_bar"] = [
            r["viewpoint"]
            for r in group
            if r["success_rate"] < TARGET_SUCCESS
            or (r.get("relative_score") is not None and r["relative_score"] < TARGET_RELATIVE_SCORE)
            or ("reference" in r and r.get("relative_score") is None)
        ]
        if "relative_score" in entry and entry["relative_score"] is not None:
            entry["meets_targets"] = bool(
                mine["success_rate"] is not None
                and mine["success_rate"] >= TARGET_SUCCESS
                and entry["relative_score"] >= TARGET_RELATIVE_SCORE
            )
        out[name] = entry
    return out


def _wedges(rows: list[dict[str, Any]], az_step: float, el_step: float) -> list[tuple]:
    """(theta centre, theta width, r inner, r height) per row, in a polar plot whose radius is
    90 - elevation (the top view at the centre)."""
    out = []
    for r in rows:
        radius = 90.0 - r["elevation"]
        if radius <= 1e-9:  # the top view: a disc at the centre
            out.append((0.0, 2 * math.pi, 0.0, el_step / 2))
            continue
        lo = max(0.0, radius - el_step / 2)
        out.append((math.radians(r["azimuth"]), math.radians(az_step), lo, el_step))
    return out


def write_viewmap(
    result: dict[str, Any], path: Path, training: TrainingViews | None = None
) -> dict[str, int]:
    """viewmap.png: success and arrived observer score per grid view on polar maps (the top
    view at the centre, the horizon at the rim, azimuth 0 = +x up), the reference's score and
    the ratio beside them; views within the hold-out radius of a training view outlined.
    Returns the cells drawn in each panel, by its title."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import colormaps
    from matplotlib.colors import Normalize

    grid = result["grid"]
    rows = grid["views"]
    az_step, el_step = grid["az_step"], grid["el_step"]
    has_ref = all("reference" in r for r in rows)
    panels: list[tuple[str, list[float | None], tuple[float, float], str]] = [
        ("success rate", [r["success_rate"] for r in rows], (0.0, 1.0), "RdYlGn"),
        (
            "pace-fair score (arrived)",
            [r[SCORE]["mean"] for r in rows],
            (0.0, 0.7),
            "viridis",
        ),
    ]
    if has_ref:
        panels += [
            (
                "demonstrator's pace-fair score",
                [r["reference"][SCORE]["mean"] for r in rows],
                (0.0, 0.7),
                "viridis",
            ),
            (
                "score / demonstrator's",
                [r.get("relative_score") for r in rows],
                (0.5, 1.1),
                "RdYlGn",
            ),
        ]
    wedges = _wedges(rows, az_step, el_step)
    fig, axes = plt.subplots(
        1,
        len(panels),
        figsize=(4.1 * len(panels), 4.6),
        dpi=110,
        subplot_kw={"projection": "polar"},
        squeeze=False,
    )
    rim = 90.0 + el_step / 2
    for ax, (title, values, (lo, hi), cmap_name) in zip(axes[0], panels, strict=True):
        cmap = colormaps[cmap_name]
        ax.set_theta_zero_location("N")  # azimuth 0 (+x, across the table) up
        ax.set_theta_direction(1)  # counter-clockwise seen from above: +y to the left
        for (theta, width, r0, height), value, row in zip(wedges, values, rows, strict=True):
            colour = "lightgrey" if value is None else cmap((value - lo) / (hi - lo))
            trained = row.get("trained") is True
            disc = r0 == 0.0 and width > 6  # the top view: no seam drawn across it
            ax.bar(
                theta,
                height,
                width=width,
                bottom=r0,
                color=colour,
                edgecolor="none" if disc else "black" if trained else "white",
                linewidth=1.6 if trained else 0.5,
                align="center",
            )
            if disc and trained:
                ring = np.linspace(0, 2 * math.pi, 90)
                ax.plot(ring, np.full_like(ring, height), color="black", lw=1.6)
            percent = "rate" in title
            label = "n/a" if value is None else f"{value:.0%}" if percent else f"{value:.2f}"
            rc = r0 + height / 2 if width < 6 else 0.0
            ax.text(
                theta if width < 6 else 0.0,
                rc,
                label,
                ha="center",
                va="center",
                fontsize=6.5,
                zorder=6,
                bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.7},
            )
        if training is not None and len(training.points) <= 600:
            pts = training.points
            ax.scatter(
                [math.radians(p.azimuth) for p in pts],
                [90.0 - p.elevation for p in pts],
                s=2,
                c="black",
                alpha=0.35,
                zorder=5,
            )
        ax.set_ylim(0, rim)
        ax.grid(False)
        ax.set_yticks([])
        for el in sorted({r["elevation"] for r in rows if r["elevation"] < 90}):
            ax.text(math.radians(-135), 90 - el, f"{el:g}°", fontsize=6, color="dimgray")
        ax.set_xticks(
            np.radians([0, 90, 180, 270]),
            ["az 0 (+x)", "90\n(+y)", "180 (behind the arm)", "-90\n(-y: side)"],
            fontsize=7,
        )
        ax.tick_params(axis="x", pad=10)
        ax.set_title(title, fontsize=10, pad=14)
        sm = plt.cm.ScalarMappable(cmap=cmap, norm=Normalize(lo, hi))
        fig.colorbar(sm, ax=ax, shrink=0.6, pad=0.12, orientation="horizontal")
    src = result["source"]
    name = src.get("path") or (
        f"the {src['baseline']} control" if "baseline" in src else src["kind"]
    )
    marks = (
        f"outlined: within {grid['hold_out_radius']:g} deg of a training view; dots: training views"
        if training is not None
        else "training views unknown"
    )
    fig.suptitle(
        f"legibility map of {name}: centre = top view, rim = horizon; "
        f"{result['episodes_per_condition']} held-out scenes per view ({marks})",
        fontsize=9,
    )
    fig.tight_layout()
    fig.savefig(path)
    cells = {title: len(ax.patches) for ax, (title, *_) in zip(axes[0], panels, strict=True)}
    plt.close(fig)
    return cells
