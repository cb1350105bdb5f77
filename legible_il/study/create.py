"""``legible-il study create``: pick clips per condition from ``legible-il eval`` outputs, render
them from the observer's camera, and write a self-contained study folder.

A condition is (source, told viewpoint, watched viewpoint): the motion comes from a source (a
policy, the demonstrator, a dataset: one eval folder each), was produced for the told
viewpoint, and is shown from the watched one (an eval run with ``--cross-view`` scores every
run from every viewpoint, which gives the mismatched conditions of the paper's Mix
ablation). Each condition gets ``clips_per_condition`` clips, drawn with the seed, preferring
episodes no other clip of the same source and told viewpoint uses, so a participant rarely
sees one motion twice; practice clips come from what is left. Each clip is exactly the clip
every command scores (:func:`legible_il.legibility.clip.clip_of`: the start to arrival plus 0.5 s),
and the automatic observer of its eval folder answers it here
(:func:`legible_il.legibility.episode.score_episode`), so the report compares people and the
automatic observer on the same frames.
"""

from __future__ import annotations

import json
import shutil
import uuid
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from legible_il.errors import UserError
from legible_il.eval.cues import farther_guess_score, scene_cues
from legible_il.legibility.clip import clip_of
from legible_il.legibility.episode import GUESS_NAMES, score_episode
from legible_il.legibility.observer import ObserverConfig
from legible_il.legibility.pace import DEFAULT_PACE, retime_with
from legible_il.legibility.results import read_runs
from legible_il.study.clips import object_boxes, render_clip, study_scene
from legible_il.study.config import CreateConfig
from legible_il.study.folder import (
    DEFAULT_CONSENT,
    DEFAULT_INSTRUCTIONS,
    FORMAT,
    PRACTICE_NOTE,
    STUDY_FILE,
    load_study,
)
from legible_il.task.sampling import TaskConfig
from legible_il.task.simulation import Simulation, SimulationConfig
from legible_il.task.viewpoint import Viewpoint, ViewpointError

__all__ = ["create_study"]


@dataclass(frozen=True)
class _Source:
    folder: Path
    label: str
    kind: str
    observer: Any
    runs: list[dict[str, Any]]
    summary: dict[str, Any]


def _label(source: dict[str, Any]) -> str:
    kind = str(source.get("kind", "source"))
    if kind == "demonstrator":
        return "demonstrator"
    if kind == "baseline":
        return f"{source.get('baseline') or 'straight'} line"
    path = str(source.get("path") or "").rstrip("/")
    name = Path(path).name if path else ""
    return f"{kind} {name}".strip()


def _load_source(folder: Path) -> _Source:
    where = f"--eval {folder}"
    if not folder.is_dir():
        raise UserError(f"{where}: no such folder; give the --output folder of legible-il eval")
    meta_path, runs_path = folder / "eval.json", folder / "runs.jsonl"
    if not meta_path.is_file():
        raise UserError(f"{where}: no eval.json there; give the --output folder of legible-il eval")
    if not runs_path.is_file():
        raise UserError(
            f"{where}: no runs.jsonl (the episodes' motion) there: it was made by an older "
            "legible-il; re-run legible-il eval"
        )
    try:
        meta = json.loads(meta_path.read_text())
        runs = read_runs(runs_path)
    except (OSError, ValueError, KeyError) as err:
        raise UserError(
            f"{where}: cannot read eval.json or runs.jsonl ({err}); re-run legible-il eval"
        ) from None
    if not runs:
        raise UserError(f"{where}: runs.jsonl holds no episodes; re-run legible-il eval")
    try:
        observer = ObserverConfig(**(meta.get("observer") or {})).validate()
    except (TypeError, ValueError) as err:
        raise UserError(f"{meta_path}: its observer is not valid ({err})") from None
    for i, run in enumerate(runs):
        missing = [
            k
            for k in ("query", "dt", "goal", "distractor", "ee_path", "qpos", "scores")
            if k not in run
        ]
        if missing:
            raise UserError(
                f"{runs_path} line {i + 1}: lacks {', '.join(missing)}; re-run legible-il eval"
            )
        if len(run["ee_path"]) != len(run["qpos"]) or len(run["ee_path"]) < 2:
            raise UserError(f"{runs_path} line {i + 1}: ee_path and qpos disagree in length")
    source = dict(meta.get("source") or {"kind": "unknown"})
    return _Source(
        folder=folder,
        label=_label(source),
        kind=str(source.get("kind", "unknown")),
        observer=observer,
        runs=runs,
        summary={"folder": str(folder), **source, "observer": observer.to_dict()},
    )


def _check(cfg: CreateConfig) -> None:
    if not cfg.eval:
        raise UserError("--eval: give at least one legible-il eval output folder")
    if cfg.clips_per_condition < 1:
        raise UserError(f"--clips-per-condition {cfg.clips_per_condition}: it must be at least 1")
    if cfg.practice < 0:
        raise UserError(f"--practice {cfg.practice}: it must be 0 or more")
    for name, value in (("width", cfg.width), ("height", cfg.height)):
        if not (64 <= value <= 1920 and value % 2 == 0):
            raise UserError(f"--{name} {value}: it must be an even number of pixels in [64, 1920]")
    if cfg.completion_url is not None and not cfg.completion_url.startswith(
        ("https://", "http://")
    ):
        raise UserError(f"--completion-url {cfg.completion_url}: give an http(s) URL")
    if cfg.output.exists():
        raise UserError(
            f"--output {cfg.output}: it exists already; give a new folder for the study"
        )


def create_study(cfg: CreateConfig) -> dict[str, Any]:
    """Make the study folder ``cfg.output``; return a summary (folder, conditions, clips)."""
    _check(cfg)
    sources = [_load_source(Path(f)) for f in cfg.eval]
    labels = [s.label for s in sources]
    for i, s in enumerate(sources):
        if labels.count(s.label) > 1:  # two evals of one kind: tell them apart by folder
            sources[i] = replace(s, label=f"{s.label} ({s.folder.name})")
    if len({s.label for s in sources}) != len(sources):
        raise UserError("--eval: two folders have the same name and source; give distinct folders")

    rng = np.random.default_rng(cfg.seed)
    # Conditions in a stable order: source, told, watched as the eval wrote them.
    conditions: list[dict[str, str]] = []
    candidates: dict[str, list[tuple[int, int, str]]] = {}
    for si, s in enumerate(sources):
        for ri, run in enumerate(s.runs):
            for watched in run["scores"]:
                key = f"{s.label} | told {run['query']} | watched {watched}"
                if key not in candidates:
                    candidates[key] = []
                    conditions.append(
                        {
                            "key": key,
                            "source": s.label,
                            "told": str(run["query"]),
                            "watched": watched,
                        }
                    )
                candidates[key].append((si, ri, watched))

    used_runs: set[tuple[int, int]] = set()
    used_pairs: set[tuple[int, int, str]] = set()
    picks: list[tuple[dict[str, str], tuple[int, int, str], bool]] = []
    for cond in conditions:
        pool = candidates[cond["key"]]
        if len(pool) < cfg.clips_per_condition:
            raise UserError(
                f"condition {cond['key']!r} has {len(pool)} episode(s), fewer than "
                f"--clips-per-condition {cfg.clips_per_condition}; lower it or run legible-il "
                "eval with more --episodes"
            )
        order = [pool[i] for i in rng.permutation(len(pool))]
        # Episodes no clip of this source and told view shows yet come first.
        order.sort(key=lambda c: (c[0], c[1]) in used_runs)
        for c in order[: cfg.clips_per_condition]:
            used_runs.add((c[0], c[1]))
            used_pairs.add(c)
            picks.append((cond, c, False))
    spare = [c for cond in conditions for c in candidates[cond["key"]] if c not in used_pairs]
    spare = [spare[i] for i in rng.permutation(len(spare))]
    spare.sort(key=lambda c: (c[0], c[1]) in used_runs)
    if len(spare) < cfg.practice:
        raise UserError(
            f"--practice {cfg.practice}: only {len(spare)} episode view(s) are left after the "
            "trial clips; lower --practice or run legible-il eval with more --episodes"
        )
    by_key = {c["key"]: c for c in conditions}
    for c in spare[: cfg.practice]:
        s, run = sources[c[0]], sources[c[0]].runs[c[1]]
        key = f"{s.label} | told {run['query']} | watched {c[2]}"
        picks.insert(0, (by_key[key], c, True))

    tmp = cfg.output.with_name(cfg.output.name + ".partial")
    if tmp.exists():
        shutil.rmtree(tmp)
    (tmp / "clips").mkdir(parents=True)
    try:
        clips = _render_all(cfg, sources, picks, rng, tmp)
        study = {
            "format": FORMAT,
            "id": uuid.uuid4().hex,
            "title": cfg.title,
            "consent": DEFAULT_CONSENT,
            "instructions": DEFAULT_INSTRUCTIONS + (PRACTICE_NOTE if cfg.practice else ""),
            "completion_url": cfg.completion_url,
            "seed": cfg.seed,
            "clips_per_condition": cfg.clips_per_condition,
            "sources": [s.summary for s in sources],
            "scene": _scene_summary(cfg),
            "conditions": conditions,
            "clips": clips,
        }
        (tmp / STUDY_FILE).write_text(json.dumps(study, indent=1, allow_nan=False))
        load_study(tmp)  # what serve will read: check it before it is in place
        tmp.rename(cfg.output)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    trials = [c for c in clips if not c["practice"]]
    return {
        "study": str(cfg.output),
        "conditions": len(conditions),
        "trial_clips": len(trials),
        "practice_clips": len(clips) - len(trials),
        "cues": _cues(trials, sources),
        "serve": f"legible-il study serve {cfg.output}",
    }


def _cues(trials: list[dict[str, Any]], sources: list[_Source]) -> dict[str, float | None]:
    """What simple rules about the objects' places would score on the trial clips: the
    share of clips whose goal is the farther object (0.5 is chance), and the Eq. 3 score of a
    participant who clicks the farther object as soon as each clip starts."""
    if not trials:
        return {}
    reaction = sources[0].observer.reaction_time if sources else 0.0
    cues: dict[str, float | None] = dict(
        scene_cues([(c["goal"], c["distractor"], Viewpoint.parse(c["watched"])) for c in trials])
    )
    cues["farther_object_score"] = farther_guess_score(
        [c["goal"] for c in trials],
        [c["distractor"] for c in trials],
        [c["t_video"] for c in trials],
        reaction,
    )
    return cues


def _scene_summary(cfg: CreateConfig) -> dict[str, Any]:
    scene, task = study_scene(), TaskConfig()
    return {
        "width": cfg.width,
        "height": cfg.height,
        "camera_target": list(scene.camera_target),
        "camera_extent_m": scene.camera_extent,
        "object_radius_m": task.object_radius,
        "object_height_m": task.object_height,
        "object_rgba": list(scene.goal_rgba),
    }


def _render_all(
    cfg: CreateConfig,
    sources: list[_Source],
    picks: list[tuple[dict[str, str], tuple[int, int, str], bool]],
    rng: np.random.Generator,
    out: Path,
) -> list[dict[str, Any]]:
    from tqdm import tqdm

    scene = study_scene()
    sim = Simulation.build(SimulationConfig(scene=scene))
    clips = []
    try:
        for cond, (si, ri, watched), practice in tqdm(
            picks, desc="study clips", unit="clip", disable=not cfg.progress
        ):
            s = sources[si]
            run = s.runs[ri]
            try:
                view = Viewpoint.parse(watched)
            except ViewpointError as err:
                raise UserError(f"{s.folder / 'runs.jsonl'} line {ri + 1}: {err}") from None
            dt = float(run["dt"])
            ee_path, qpos = np.asarray(run["ee_path"]), np.asarray(run["qpos"])
            if cfg.pace == "shared":  # the path as it moves at the one reference pace
                ee_path, moved = retime_with(ee_path, qpos, run["goal"], dt)
                assert moved is not None
                qpos, dt = moved, DEFAULT_PACE.dt
            clip = clip_of(ee_path, run["goal"], dt)
            r = score_episode(ee_path, run["goal"], run["distractor"], view, dt, s.observer)
            clip_id = f"{int(rng.integers(2**48)):012x}"
            file = f"clips/{clip_id}.mp4"
            sim.set_objects(run["goal"], run["distractor"])
            frames = render_clip(sim, clip.take(qpos), view, dt, out / file, cfg.width, cfg.height)
            assert frames == clip.n_samples
            first = ["goal", "distractor"][int(rng.integers(2))]
            letters = {"A": first, "B": "distractor" if first == "goal" else "goal"}
            clips.append(
                {
                    "id": clip_id,
                    "file": file,
                    "practice": practice,
                    "condition": cond["key"],
                    "source": s.label,
                    "told": str(run["query"]),
                    "watched": watched,
                    "eval": s.folder.name,
                    "run": ri,
                    "origin": str(run.get("origin", "")),
                    "dt": dt,
                    "frames": clip.n_samples,
                    "t_video": round(clip.t_video, 9),
                    "arrived": clip.arrived,
                    "width": cfg.width,
                    "height": cfg.height,
                    "goal": [float(v) for v in run["goal"]],
                    "distractor": [float(v) for v in run["distractor"]],
                    "letters": letters,
                    "boxes": object_boxes(
                        run["goal"],
                        run["distractor"],
                        view,
                        scene,
                        sim.cfg.task,
                        cfg.width,
                        cfg.height,
                    ),
                    "pace": cfg.pace,
                    "path": np.round(clip.take(ee_path), 6).tolist(),
                    "automatic": {
                        "score": r.observer_score,
                        "pace_fair_score": r.pace_fair_score,
                        "t_pause": r.t_pause,
                        "guess": GUESS_NAMES.get(r.guess),
                        "observer": s.observer.to_dict(),
                    },
                }
            )
    finally:
        sim.close()
    return clips
