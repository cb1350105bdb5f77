"""``legible-il eval``: replay a policy, the scripted demonstrator or a recorded dataset per
viewpoint, score legibility automatically, and write eval.json, report.md and plots.

A condition is (query viewpoint, observer viewpoint): the motion is produced for the query
viewpoint (the policy or demonstrator is told it; a dataset episode was recorded for it) and
scored as the observer at the observer viewpoint sees it. With ``cross_view`` every pair is a
condition, the paper's Mix ablation; otherwise only the matching pairs. Scenes are drawn from
a seed the training data never used and, with ``cross_view``, are ambiguous for every
viewpoint evaluated, so a condition that does not match is not easy by accident.

Every episode is scored by :func:`legible_il.legibility.episode.score_episode`: its clip (start to
arrival plus 0.5 s, :mod:`legible_il.legibility.clip`) watched by the automatic observer
(:mod:`legible_il.legibility.observer`), whose parameters eval.json records.

With ``viewpoint_grid`` the viewpoints are a grid over a view region, a policy runs beside
the demonstrator on the same scenes, and :mod:`legible_il.eval.viewmap` adds the map; with
``observer_sets`` each set's motion is scored by each of its observers
(:mod:`legible_il.eval.multi`).
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from legible_il.datasets.validate import require_sound
from legible_il.errors import UserError
from legible_il.eval.adaptation import adaptation
from legible_il.eval.config import EvalConfig
from legible_il.eval.cues import farther_guess_score, scene_cues
from legible_il.eval.multi import score_observers, set_rows
from legible_il.eval.report import write_plots, write_report, write_videos
from legible_il.eval.rollouts import load_policy, rollout_demonstrator, rollout_policy
from legible_il.eval.viewmap import (
    generalisation,
    grid_rows,
    paired_scores,
    training_views,
    write_viewmap,
)
from legible_il.hub.resolve import resolve_dataset, resolve_policy
from legible_il.legibility.clip import ARRIVAL_RADIUS, HOLD_AFTER_ARRIVAL
from legible_il.legibility.episode import score_episode
from legible_il.legibility.motion import motion_stats
from legible_il.legibility.observer import load_observer
from legible_il.legibility.results import EpisodeScore, Run, read_runs, summarise, write_runs
from legible_il.outputs import check_output_folder
from legible_il.robots.sim import XArm6SimConfig
from legible_il.task.observers import set_label
from legible_il.task.sampling import TaskConfig, ambiguous_for, sample_scene
from legible_il.task.viewpoint import Viewpoint, ViewpointError
from legible_il.task.views import choice_text

__all__ = ["EvalConfig", "evaluate"]


def _canonical(p2: np.ndarray, start: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """Image-plane points in the frame where start is (0, 0) and goal is (1, 0)."""
    axis = goal - start
    scale = float(np.dot(axis, axis)) or 1.0
    rel = p2 - start
    return np.stack([rel @ axis, rel[..., 0] * -axis[1] + rel[..., 1] * axis[0]], -1) / scale


def _score_run(run: Run, observer_view: Any, observer: Any) -> EpisodeScore:
    r = score_episode(run.ee_path, run.goal, run.distractor, observer_view, run.dt, observer)
    motion = motion_stats(run.ee_path, run.qpos, run.dt)
    grid = np.interp(np.linspace(0, 1, 50), np.linspace(0, 1, len(r.posterior)), r.posterior)
    proj = observer_view.project(r.clip.take(run.ee_path))
    start2, goal2 = proj[0], observer_view.project(run.goal)
    distractor2d = _canonical(observer_view.project(run.distractor), start2, goal2)
    return replace(
        EpisodeScore.of(run.query, observer_view, r, motion),
        posterior=[round(float(v), 5) for v in grid],
        path2d=_canonical(proj, start2, goal2).round(4).tolist(),
        distractor2d=distractor2d.round(4).tolist(),
    )


def _scenes(cfg: EvalConfig, query: Any, views: list[Any], n: int) -> list[Any]:
    """``n`` held-out scenes for ``query``: ambiguous for it and, with ``cross_view``, for
    every viewpoint evaluated, with the objects ``min_separation`` apart in every one of
    those views' image planes (so each observer can tell them apart)."""
    task = TaskConfig(sampler=cfg.scenes)
    # sample_scene already made the scene ambiguous for the query (as far as its view
    # allows) with the objects apart in its image: only the other observers are checked.
    others = [v for v in views if v != query] if cfg.cross_view else []
    scenes, k = [], 0
    while len(scenes) < n:
        seed = int(np.random.SeedSequence([cfg.seed, 7, k]).generate_state(1)[0])
        k += 1
        scene = sample_scene(task, query, seed)
        apart = all(
            float(np.linalg.norm(v.project(scene.goal - scene.distractor))) >= task.min_separation
            for v in others
        )
        if apart and all(ambiguous_for(task, scene.goal, scene.distractor, v) for v in others):
            scenes.append(scene)
        if k > 200 * n:
            raise UserError(
                f"cannot find {n} scenes ambiguous for every viewpoint of {[str(v) for v in views]}"
                "; evaluate fewer viewpoints together or without --cross-view"
            )
    return scenes


def _dataset_episodes(cfg: EvalConfig, views: list[Any]) -> list[Run]:
    import pyarrow.parquet as pq

    root = resolve_dataset(cfg.dataset or "", progress=cfg.progress)
    if not (root / "meta" / "info.json").is_file():
        raise UserError(f"--dataset {cfg.dataset}: not a LeRobot dataset (no meta/info.json)")
    require_sound(root, "--dataset")
    cols = [
        "episode_index",
        "observation.ee_pos",
        "observation.goal",
        "observation.distractor",
        "episode.viewpoint",
        "observation.state",
    ]
    files = sorted((root / "data").glob("*/*.parquet"))
    try:
        table = pq.read_table(files, columns=cols)
    except Exception as err:
        raise UserError(f"--dataset {cfg.dataset}: lacks legible-il columns ({err})") from None
    ep = np.asarray(table["episode_index"].to_numpy())
    arr = {
        c: np.asarray(
            table[c].combine_chunks().flatten().to_numpy(zero_copy_only=False), dtype=float
        ).reshape(len(ep), -1)
        for c in cols[1:]
    }
    try:
        fps = float(json.loads((root / "meta" / "info.json").read_text())["fps"])
    except (OSError, ValueError, KeyError, TypeError) as err:
        raise UserError(
            f"--dataset {cfg.dataset}: {root / 'meta' / 'info.json'} has no readable fps "
            f"({err}); run legible-il dataset validate on it"
        ) from None
    if not fps > 0:
        raise UserError(f"--dataset {cfg.dataset}: info.json gives fps {fps}; it must be > 0")
    out, counts = [], [0] * len(views)
    for e in np.unique(ep):
        rows = ep == e
        recorded = Viewpoint.recorded(*arr["episode.viewpoint"][rows][0])
        # Matched with a tolerance: the degrees went through float32 (-45,32.7 is not exact).
        i = next((i for i, v in enumerate(views) if v.matches(recorded)), None)
        if i is None or counts[i] >= cfg.episodes:
            continue
        counts[i] += 1
        out.append(
            Run(
                views[i],
                arr["observation.ee_pos"][rows],
                arr["observation.state"][rows][:, :6],
                arr["observation.goal"][rows][0],
                arr["observation.distractor"][rows][0],
                dt=1.0 / fps,
                origin=f"episode {int(e)}",
            )
        )
    return out


def _grid_views(cfg: EvalConfig) -> list[Any]:
    if cfg.cross_view:
        raise UserError(
            "--viewpoint-grid with --cross-view: a grid view is watched from itself; evaluate "
            "the cross-view ablation on a few --viewpoints instead"
        )
    if cfg.dataset:
        raise UserError("--viewpoint-grid: give --policy or --demonstrator, not --dataset")
    if cfg.reference is not None and not (cfg.policy or cfg.baseline):
        raise UserError(
            "--reference: it is the demonstrator's map to compare a --policy or --baseline with"
        )
    if not (cfg.hold_out_radius >= 0 and math.isfinite(cfg.hold_out_radius)):
        raise UserError(f"--hold-out-radius {cfg.hold_out_radius}: it must be >= 0 degrees")
    try:
        assert cfg.viewpoint_grid is not None
        return cfg.view_region.grid(*cfg.viewpoint_grid)
    except ViewpointError as err:
        raise UserError(f"--viewpoint-grid / --view-region: {err}") from None


def _read_reference(cfg: EvalConfig, views: list[Any]) -> list[dict[str, Any]]:
    """The demonstrator's conditions from an earlier grid evaluation on the same scenes."""
    assert cfg.reference is not None
    path = cfg.reference / "eval.json" if cfg.reference.is_dir() else cfg.reference
    try:
        ref = json.loads(path.read_text())
    except (OSError, ValueError) as err:
        raise UserError(f"--reference {cfg.reference}: cannot read {path} ({err})") from None
    problems = []
    if ref.get("source", {}).get("kind") != "demonstrator":
        problems.append(f"its source is {ref.get('source')}, not the demonstrator")
    for key, mine in (("seed", cfg.seed), ("episodes_per_condition", cfg.episodes)):
        if ref.get(key) != mine:
            problems.append(f"{key} {ref.get(key)} (this evaluation: {mine})")
    # An eval.json without "scenes" predates the balanced sampler: its scenes were "between".
    if ref.get("scenes", "between") != cfg.scenes:
        problems.append(f"scenes {ref.get('scenes', 'between')} (this evaluation: {cfg.scenes})")
    if [c["query_viewpoint"] for c in ref.get("conditions", [])] != [str(v) for v in views]:
        problems.append("its views are not this grid's")
    if problems:
        raise UserError(
            f"--reference {path}: not the same scenes: {'; '.join(problems)}; run "
            "`eval --demonstrator` with the same --viewpoint-grid, --view-region, --seed, "
            "--scenes and --episodes, or leave --reference out"
        )
    return ref["conditions"]


def _reference_episodes(folder: Path) -> list[tuple[str, str, bool, float]]:
    """(view, scene origin, arrived, score) of each episode of a saved reference map."""
    path = folder / "runs.jsonl" if folder.is_dir() else folder.parent / "runs.jsonl"
    try:
        rows = read_runs(path)
    except (OSError, ValueError, KeyError) as err:
        raise UserError(f"--reference {folder}: cannot read {path} ({err})") from None
    if any("pace_fair_score" not in r["scores"][r["query"]] for r in rows):
        raise UserError(
            f"--reference {folder}: {path} predates the pace-fair score; run `eval "
            "--demonstrator` with the same --viewpoint-grid, --seed and --episodes again"
        )
    return [
        (
            r["query"],
            r["origin"],
            r["scores"][r["query"]]["success"],
            r["scores"][r["query"]]["pace_fair_score"],
        )
        for r in rows
    ]


def _adaptation(
    told: dict[Any, tuple[list[Any], list[np.ndarray]]], roll: Any, progress: bool
) -> list[dict[str, Any]]:
    """Each pair of viewpoints: every scene of either, rolled out told the other too, and
    the paths told each compared (:mod:`legible_il.eval.adaptation`)."""
    from dataclasses import replace

    from tqdm import tqdm

    views = list(told)
    out = []
    pairs = [(a, b) for i, a in enumerate(views) for b in views[i + 1 :]]
    for first, second in tqdm(pairs, desc="adaptation", unit="pair", disable=not progress):
        matched: list[tuple[np.ndarray, np.ndarray]] = []
        for query, other in ((first, second), (second, first)):
            scenes, paths = told[query]
            again = [p for p, _ in roll([replace(s, viewpoint=other) for s in scenes])]
            matched += [
                (mine, theirs) if query == first else (theirs, mine)
                for mine, theirs in zip(paths, again, strict=True)
            ]
        out.append(adaptation(matched, first, second))
    return out


def _conditions(scores: list[EpisodeScore], views: list[Any], cross: bool) -> list[dict]:
    conditions = []
    for q in views:
        for o in views if cross else [q]:
            group = [s for s in scores if s.query == str(q) and s.observer == str(o)]
            if group:
                conditions.append(summarise(group, str(q), str(o)))
    return conditions


def _cues(
    runs: list[Run], scores: list[EpisodeScore], views: list[Any], observer: Any
) -> dict[str, dict[str, float | None]]:
    """Per query viewpoint: how often simple rules about the objects' places would pick the
    goal (0.5 is chance), and the Eq. 3 score of a viewer who clicks the farther object at
    once (:mod:`legible_il.eval.cues`)."""
    out = {}
    for view in views:
        mine = [r for r in runs if str(r.query) == str(view)]
        if not mine:
            continue
        # Each run's clip as watched from its own view (one score per run and view).
        clips = [s.t_video for s in scores if s.query == s.observer == str(view)]
        cues: dict[str, float | None] = dict(
            scene_cues([(r.goal, r.distractor, view) for r in mine])
        )
        if len(clips) == len(mine):
            cues["farther_object_score"] = farther_guess_score(
                [r.goal for r in mine], [r.distractor for r in mine], clips, observer.reaction_time
            )
        out[str(view)] = cues
    return out


def _observer_sets(cfg: EvalConfig) -> list[tuple[str, tuple[Any, ...]]]:
    if cfg.observer_sets and cfg.dataset:
        raise UserError("--observer-sets: give --policy or --demonstrator, not --dataset")
    out = []
    for views in cfg.observer_sets:
        if len(views) < 2:
            raise UserError(
                f"--observer-sets {choice_text(views)}: a set needs two observers, e.g. top+side"
            )
        out.append((set_label(views), views))
    return out


def _evaluate_sets(
    cfg: EvalConfig, sets: list[tuple[str, tuple[Any, ...]]], policy: Any, observer: Any
) -> list[dict[str, Any]]:
    """Each set's motion and each member's own motion on the same scenes, scored by all."""
    from dataclasses import replace as with_

    dt = 1.0 / XArm6SimConfig().control_hz
    rows = []
    for label, views in sets:
        scenes = _scenes(with_(cfg, cross_view=True), views[0], list(views), cfg.episodes)

        def produce(for_views: tuple[Any, ...], scenes: list[Any], views: tuple[Any, ...]) -> list:
            told = [with_(s, viewpoint=for_views[0]) for s in scenes]
            if policy is not None:
                paths = rollout_policy(
                    policy,
                    told,
                    name=str(cfg.policy),
                    batch=cfg.batch,
                    max_seconds=cfg.max_seconds,
                    observers=for_views,
                )
            else:
                paths = rollout_demonstrator(
                    told, for_views if len(for_views) > 1 else None, baseline=cfg.baseline
                )
            return [
                score_observers(p, s.goal, s.distractor, views, dt, observer)
                for (p, _), s in zip(paths, scenes, strict=True)
            ]

        joint = produce(views, scenes, views)
        alone = {str(v): produce((v,), scenes, views) for v in views}
        rows.append(set_rows(label, views, joint, alone))
    return rows


def evaluate(cfg: EvalConfig) -> dict[str, Any]:
    """Run the evaluation; write ``cfg.output``; return the eval.json content."""
    from tqdm import tqdm

    sources = [s for s in (cfg.policy, cfg.dataset, cfg.demonstrator or None, cfg.baseline) if s]
    if len(sources) != 1:
        raise UserError(
            "give exactly one of --policy DIR, --dataset PATH, --demonstrator or --baseline "
            "straight|straight-fast"
        )
    if cfg.episodes < 1:
        raise UserError(f"--episodes {cfg.episodes}: evaluate at least 1 episode")
    views = list(cfg.viewpoints)
    if not views:
        raise UserError("--viewpoints: give at least one viewpoint")
    check_output_folder(cfg.output, "--output")
    if cfg.output.is_dir() and any(cfg.output.iterdir()) and not cfg.overwrite:
        held = ", ".join(sorted(p.name for p in cfg.output.iterdir())[:4])
        raise UserError(
            f"--output {cfg.output} already holds earlier results ({held}); choose a new "
            "folder or pass --overwrite"
        )
    if cfg.viewpoint_grid is not None:
        views = _grid_views(cfg)
    elif cfg.reference is not None:
        raise UserError("--reference: it compares a --viewpoint-grid evaluation; add one")

    sets = _observer_sets(cfg)
    observer = load_observer(cfg.observer)
    grid = cfg.viewpoint_grid is not None
    reference = _read_reference(cfg, views) if cfg.reference is not None else None
    reference_runs: list[Run] = []
    told: dict[Any, tuple[list[Any], list[np.ndarray]]] = {}
    """Per query viewpoint, its scenes and the flange paths told it."""
    t0 = time.perf_counter()
    scores: list[EpisodeScore] = []
    policy = None
    roller: Any = None  # rolls scenes out with the source (none for a dataset)
    if cfg.dataset:
        episodes = _dataset_episodes(cfg, views)
        if not episodes:
            raise UserError(
                f"--dataset {cfg.dataset}: no episodes for viewpoints {' '.join(map(str, views))}"
            )
        runs = episodes
        source = {"kind": "dataset", "path": cfg.dataset}
    else:
        if cfg.policy:
            policy = load_policy(str(resolve_policy(cfg.policy, progress=cfg.progress)))
        else:
            policy = None

        dt = 1.0 / XArm6SimConfig().control_hz
        runs = []
        # On a grid a policy or the control is compared with the demonstrator on the very
        # same scenes.
        inline_reference = bool(policy or cfg.baseline) and grid and cfg.reference is None

        def roll(scenes: list[Any]) -> list[tuple[np.ndarray, np.ndarray]]:
            if policy is not None:
                return rollout_policy(
                    policy, scenes, name=str(cfg.policy), batch=cfg.batch,
                    max_seconds=cfg.max_seconds,
                )  # fmt: skip
            return rollout_demonstrator(scenes, baseline=cfg.baseline)

        roller = roll
        bar = tqdm(views, desc="rollouts", unit="viewpoint", disable=not cfg.progress)
        for query in bar:
            scenes = _scenes(cfg, query, views, cfg.episodes)
            paths = roll(scenes)
            told[query] = (scenes, [p for p, _ in paths])
            runs += [
                Run(query, p, q, s.goal, s.distractor, dt=dt, origin=f"scene seed {s.seed}")
                for (p, q), s in zip(paths, scenes, strict=True)
            ]
            if inline_reference:
                reference_runs += [
                    Run(query, p, q, s.goal, s.distractor, dt=dt, origin=f"scene seed {s.seed}")
                    for (p, q), s in zip(rollout_demonstrator(scenes), scenes, strict=True)
                ]
        source = (
            {"kind": "policy", "path": cfg.policy, "type": policy.type}
            if policy is not None
            else {"kind": "baseline", "baseline": cfg.baseline}
            if cfg.baseline
            else {"kind": "demonstrator"}
        )
    for run in runs:
        for watched_from in views if cfg.cross_view else [run.query]:
            scores.append(_score_run(run, watched_from, observer))

    conditions = _conditions(scores, views, cfg.cross_view)
    reference_episodes: list[tuple[str, str, bool, float]] = []
    reference_scores: list[EpisodeScore] = []
    if reference_runs:
        reference_scores = [_score_run(r, r.query, observer) for r in reference_runs]
        reference = _conditions(reference_scores, views, False)
        reference_episodes = [
            (str(r.query), r.origin, s.success, s.pace_fair_score)
            for r, s in zip(reference_runs, reference_scores, strict=True)
        ]
    elif cfg.reference is not None:
        reference_episodes = _reference_episodes(cfg.reference)
    result: dict[str, Any] = {
        "source": source,
        "episodes_per_condition": cfg.episodes,
        "seed": cfg.seed,
        "scenes": cfg.scenes,
        "viewpoints": [str(v) for v in views],
        "cross_view": cfg.cross_view,
        "observer": observer.to_dict(),
        "clip": {"arrival_radius_m": ARRIVAL_RADIUS, "hold_after_arrival_s": HOLD_AFTER_ARRIVAL},
        "conditions": conditions,
    }
    result["cues"] = _cues(runs, scores, views, observer)
    if cfg.cross_view and cfg.adaptation and roller is not None and not grid and len(told) >= 2:
        result["adaptation"] = _adaptation(told, roller, cfg.progress)
    training = None
    if grid:
        assert cfg.viewpoint_grid is not None
        training = training_views(cfg.policy) if cfg.policy else None
        pairs = None
        if reference is not None:  # grid runs are scored from their own view: 1 score a run
            mine = [
                (str(r.query), r.origin, s.success, s.pace_fair_score)
                for r, s in zip(runs, scores, strict=True)
            ]
            pairs = paired_scores(mine, reference_episodes)
        rows = grid_rows(views, conditions, reference, training, cfg.hold_out_radius, pairs)
        result["grid"] = {
            "az_step": cfg.viewpoint_grid[0],
            "el_step": cfg.viewpoint_grid[1],
            "view_region": str(cfg.view_region),
            "hold_out_radius": cfg.hold_out_radius,
            "training_views": training.description if training is not None else None,
            "reference": (
                None
                if reference is None
                else {"kind": "demonstrator", "from": str(cfg.reference or "the same run")}
            ),
            "views": rows,
        }
        result["generalisation"] = generalisation(rows)
    if sets:
        result["observer_sets"] = _evaluate_sets(cfg, sets, policy, observer)
    result["seconds"] = round(time.perf_counter() - t0, 2)
    cfg.output.mkdir(parents=True, exist_ok=True)
    (cfg.output / "eval.json").write_text(json.dumps(result, indent=2, allow_nan=False))

    write_runs(runs, scores, cfg.output / "runs.jsonl")
    if reference_runs:  # the demonstrator's episodes on the same scenes
        write_runs(reference_runs, reference_scores, cfg.output / "reference_runs.jsonl")
    write_report(result, cfg.output / "report.md")
    write_plots(scores, conditions, cfg.output, threshold=observer.threshold)
    if grid:
        write_viewmap(result, cfg.output / "viewmap.png", training)
    if cfg.video:
        write_videos(runs, views, cfg.cross_view, cfg.output)
    return result
