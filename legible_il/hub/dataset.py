"""``legible-il dataset push`` and ``pull``: a legible-il LeRobotDataset to and from the Hub.

Push does what LeRobot's own ``LeRobotDataset.push_to_hub`` does (the same files, LeRobot's
dataset card, the ``v3.0`` codebase tag), with a card that states the viewpoints, the
episodes per viewpoint and per source, fps, features and how the data was recorded, but sends
the files in one commit together with the deletion of whatever the new version no longer
has: the branch goes from one whole version to the next, and a failed upload leaves it as it
was (LeRobot uploads with ``upload_folder``, which deletes nothing and may split a large
folder into several commits). The tag moves last. Pull asks
LeRobot's version resolution (``get_safe_version``: the newest ``v3.x`` tag or branch this
LeRobot reads) which revision to take, downloads it beside the target and swaps it in only
once it is complete and passes ``legible-il dataset validate``.
"""

from __future__ import annotations

import contextlib
from pathlib import Path
from typing import Any

from legible_il.datasets.info import dataset_summary
from legible_il.datasets.validate import find_faults
from legible_il.errors import UserError
from legible_il.hub.config import DatasetPullConfig, DatasetPushConfig
from legible_il.hub.transfer import (
    atomic_download,
    card_validation_at_endpoint,
    check_repo_id,
    folder_size,
    hub_errors,
    lerobot_home,
    previous_pull,
    progress_bars,
    pull_lock,
)
from legible_il.task.viewpoint import Viewpoint

__all__ = [
    "DatasetPullConfig",
    "DatasetPushConfig",
    "card_description",
    "pull_dataset",
    "push_dataset",
    "resolve_revision",
]

# What each legible-il feature is, for the card (docs/datasets.md's table).
_FEATURE_DOC = {
    "observation.state": "joint positions (rad), then joint velocities (rad/s)",
    "observation.ee_pos": "flange position, m",
    "observation.goal": "goal reach point, m",
    "observation.distractor": "distractor reach point, m",
    "observation.viewpoint": "unit direction to the observer",
    "action": "joint position targets, rad",
    "episode.viewpoint": "observer azimuth, elevation in degrees (constant over the episode)",
    "episode.scene_seed": "seed the scene was drawn from (-1: placed by hand)",
    "episode.success": "flange within 3 cm of the goal at the end",
    "episode.source": "0 scripted, 1 human, 2 policy",
    "observation.images.observer": "video of what the observer sees",
}

_PAPER = (
    "A Robot Learning System for Viewpoint-aware Legible Motion Planning "
    "(the task legible-il implements)"
)

_HOW_RECORDED = {
    "scripted": "the scripted legible demonstrator (`legible-il generate`), executed with "
    "DART noise on the joint targets while the clean targets are recorded",
    "human": "a person in the browser teleop panel (`legible-il record`), dragging the "
    "simulated arm through IK",
    "policy": "rollouts of a trained policy",
}


def _first_faults(faults: list[Any]) -> str:
    """The first five validation faults, one line: kind, where, what."""
    return "; ".join(f"{f.kind} {f.where}: {f.message}" for f in faults[:5])


def _counts_table(summary: dict[str, Any]) -> str:
    lines = [
        "| viewpoint | azimuth, elevation (deg) | episodes | frames | success "
        "| pace-fair score, arrived | Eq. 3 score, arrived | right guesses |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ]

    def shown(stat: dict[str, Any]) -> str:
        mean, sem = stat.get("mean"), stat.get("sem")
        return "n/a" if mean is None else f"{mean:.3f}" + (f" ± {sem:.3f}" if sem else "")

    for name, v in summary["per_viewpoint"].items():
        vp = Viewpoint.parse(name)
        leg = v.get("legibility") or {}
        right = leg.get("correct_guess_rate")
        lines.append(
            f"| {name} | {vp.azimuth:g}, {vp.elevation:g} | {v['episodes']} | {v['frames']} "
            f"| {v['success_rate']:.0%} | {shown(leg.get('pace_fair_score_arrived') or {})} | "
            f"{shown(leg.get('observer_score_arrived') or {})} | "
            f"{'n/a' if right is None else f'{right:.0%}'} |"
        )
    lines += ["", "| source | episodes | frames |", "| --- | --- | --- |"]
    for name, s in summary["per_source"].items():
        lines.append(f"| {name} | {s['episodes']} | {s['frames']} |")
    return "\n".join(lines)


def _observer_note(summary: dict[str, Any]) -> str:
    obs = summary.get("observer")
    if not obs:
        return "Legibility was not scored."
    return (
        "Observer score: legible-il's automatic observer (beta "
        f"{obs['beta']:g} per m, threshold {obs['threshold']:g}, reaction time "
        f"{obs['reaction_time']:g} s) watches each episode's clip (start to arrival plus "
        "0.5 s) from its own viewpoint, pauses the first time it is sure, and scores the "
        "paper's Eq. 3, (t_video - t_pause) / t_video for a right guess, else 0; mean ± sem "
        "over the episodes that arrive. Right guesses: the share of all episodes whose "
        "observer guessed the goal."
    )


def card_description(summary: dict[str, Any], repo_id: str) -> str:
    """The legible-il part of the dataset card (LeRobot's template holds the rest)."""
    feats = "\n".join(
        f"| `{k}` | {f['dtype']} | {tuple(f['shape'])} | {_FEATURE_DOC.get(k, 'LeRobot own')} |"
        for k, f in summary["features"].items()
    )
    how = "\n".join(
        f"- **{src}** ({s['episodes']} episodes): {_HOW_RECORDED.get(src, 'unknown source')}"
        for src, s in summary["per_source"].items()
    )
    views = ", ".join(summary["per_viewpoint"])
    return f"""Legible reaching demonstrations for a UFACTORY xArm6 (simulated in MuJoCo), \
recorded with legible-il: motion from which an observer at a \
given viewpoint can tell early which of two objects the arm reaches for. Each episode was \
recorded for one observer viewpoint (its `episode.viewpoint`; the task string names it too).

- **Viewpoints:** {views}
- **Episodes:** {summary["episodes"]}, **frames:** {summary["frames"]}, **fps:** {summary["fps"]}
- **Robot:** {summary["robot_type"]}; **video:** {"yes" if summary["video"] else "no"}

{_counts_table(summary)}

{_observer_note(summary)}

### How it was recorded

Through legible-il's durable recorder into LeRobotDataset {summary["codebase_version"]} at \
{summary["fps"]} fps, one control step per frame, by:

{how}

### Features

| feature | dtype | shape | what |
| --- | --- | --- | --- |
{feats}

### Use

```bash
legible-il dataset pull {repo_id}
legible-il train --dataset {repo_id} --output outputs/bc
```
"""


def _validated_summary(root: Path) -> dict[str, Any]:
    if not (root / "meta" / "info.json").is_file():
        raise UserError(f"{root}: not a LeRobot dataset (no meta/info.json); give a dataset folder")
    faults = find_faults(root)
    if faults:
        kinds = _first_faults(faults)
        raise UserError(
            f"{root}: {len(faults)} fault(s), not pushed ({kinds}); see legible-il dataset "
            f"validate {root}"
        )
    return dataset_summary(root)


def _version_commit(api: Any, cfg: DatasetPushConfig, root: Path) -> Any:
    """The new version as one commit: every file LeRobot's push_to_hub would upload, and the
    deletion of the branch's dataset files that this version no longer has (a re-recorded
    dataset with fewer episodes would otherwise keep the old episodes' files beside the new
    metadata). One commit, so the branch never holds half of either version."""
    from huggingface_hub import CommitOperationAdd, CommitOperationDelete
    from huggingface_hub.utils import DEFAULT_IGNORE_PATTERNS, filter_repo_objects

    ignore = ["images/*", *DEFAULT_IGNORE_PATTERNS]  # LeRobot's scratch frames, Hub cache
    if not cfg.videos:
        ignore.append("videos/*")
    local = sorted(
        filter_repo_objects(
            (p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file()),
            ignore_patterns=ignore,
        )
    )
    kept = ("data", "meta", "videos") if cfg.videos else ("data", "meta")
    remote = api.list_repo_files(cfg.repo_id, repo_type="dataset", revision=cfg.branch)
    have = set(local)
    stale = [f for f in remote if f.split("/")[0] in kept and f not in have]
    operations: list[Any] = [CommitOperationDelete(path_in_repo=f) for f in stale]
    operations += [CommitOperationAdd(path_in_repo=f, path_or_fileobj=root / f) for f in local]
    message = f"Upload {len(local)} file(s)" + (
        f", remove {len(stale)} the new version no longer has" if stale else ""
    )
    return api.create_commit(
        cfg.repo_id,
        repo_type="dataset",
        revision=cfg.branch,
        operations=operations,
        commit_message=message,
    )


def push_dataset(cfg: DatasetPushConfig) -> dict[str, Any]:
    """Push the dataset; returns the repo, branch, the v3.0 tag's commit and what was sent."""
    check_repo_id(cfg.repo_id)
    root = Path(cfg.dataset)
    summary = _validated_summary(root)
    from huggingface_hub import HfApi, constants
    from huggingface_hub.errors import RevisionNotFoundError
    from lerobot.datasets.dataset_metadata import CODEBASE_VERSION
    from lerobot.datasets.lerobot_dataset import LeRobotDataset
    from lerobot.datasets.utils import create_lerobot_dataset_card

    dataset = LeRobotDataset(cfg.repo_id, root=root)  # reads the local folder, no network
    with (
        hub_errors(cfg.repo_id, "dataset push", cfg.branch),
        progress_bars(cfg.progress),
        card_validation_at_endpoint(),
    ):
        api = HfApi()
        api.create_repo(cfg.repo_id, repo_type="dataset", private=cfg.private, exist_ok=True)
        if cfg.branch:
            # LeRobot branches from the v3.0 tag, which a new repo lacks: branch from main then.
            refs = api.list_repo_refs(cfg.repo_id, repo_type="dataset")
            names = {r.name for r in [*refs.branches, *refs.tags]}
            api.create_branch(
                cfg.repo_id,
                branch=cfg.branch,
                revision=CODEBASE_VERSION if CODEBASE_VERSION in names else None,
                repo_type="dataset",
                exist_ok=True,
            )
        _version_commit(api, cfg, root)
        # LeRobot's card, then its tag (as its push_to_hub does), once the files are in.
        card = create_lerobot_dataset_card(
            tags=["legible-il", *cfg.tags],
            dataset_info=dataset.meta.info,
            license=cfg.license,
            repo_id=cfg.repo_id,
            dataset_description=card_description(summary, cfg.repo_id),
            paper=_PAPER,
        )
        card.push_to_hub(repo_id=cfg.repo_id, repo_type="dataset", revision=cfg.branch)
        with contextlib.suppress(RevisionNotFoundError):
            api.delete_tag(cfg.repo_id, tag=CODEBASE_VERSION, repo_type="dataset")
        api.create_tag(cfg.repo_id, tag=CODEBASE_VERSION, revision=cfg.branch, repo_type="dataset")
        refs = api.list_repo_refs(cfg.repo_id, repo_type="dataset")
    tag = next((t.target_commit for t in refs.tags if t.name == CODEBASE_VERSION), None)
    files, size = folder_size(root)
    return {
        "repo_id": cfg.repo_id,
        "url": f"{constants.ENDPOINT}/datasets/{cfg.repo_id}",
        "branch": cfg.branch or "main",
        "tag": CODEBASE_VERSION,
        "commit": tag,
        "private": cfg.private,
        "episodes": summary["episodes"],
        "frames": summary["frames"],
        "files": files,
        "bytes": size,
    }


def resolve_revision(repo_id: str, revision: str | None) -> tuple[str, str]:
    """The revision to pull and its commit: a version (default v3.0) through LeRobot's
    ``get_safe_version``, any other branch, tag or commit as given."""
    from huggingface_hub import HfApi
    from lerobot.datasets.dataset_metadata import CODEBASE_VERSION
    from lerobot.datasets.utils import (
        BackwardCompatibilityError,
        ForwardCompatibilityError,
        get_safe_version,
        is_valid_version,
    )

    wanted = revision or CODEBASE_VERSION
    if is_valid_version(wanted):
        try:
            wanted = get_safe_version(repo_id, wanted)
        except (BackwardCompatibilityError, ForwardCompatibilityError) as err:
            first = str(err).strip().splitlines()[0]
            raise UserError(f"dataset {repo_id}: no version this LeRobot reads ({first})") from None
        except RuntimeError:  # LeRobot's "must be tagged with a codebase version"
            raise UserError(
                f"dataset {repo_id}: it has no LeRobot version tag (v3.x), so it was not pushed "
                "with LeRobot's push_to_hub; pass --revision main to take it anyway"
            ) from None
    info = HfApi().dataset_info(repo_id, revision=wanted)
    if info.sha is None:
        raise UserError(f"dataset {repo_id}: the Hub gave no commit for revision {wanted}")
    return wanted, info.sha


def pull_dataset(cfg: DatasetPullConfig) -> dict[str, Any]:
    """Pull the dataset into ``cfg.path`` (default $HF_LEROBOT_HOME/REPO_ID); returns where,
    which revision and commit, and whether it was already up to date."""
    check_repo_id(cfg.repo_id)

    target = Path(cfg.path) if cfg.path is not None else lerobot_home() / cfg.repo_id
    revision = cfg.revision

    def check(folder: Path) -> None:
        faults = find_faults(folder)
        if faults:
            kinds = _first_faults(faults)
            raise UserError(
                f"dataset {cfg.repo_id}@{revision}: not a sound legible-il dataset, not kept "
                f"({len(faults)} fault(s): {kinds})"
            )

    with pull_lock(target):
        previous = previous_pull(target, cfg.repo_id)
        with hub_errors(cfg.repo_id, "dataset pull", cfg.revision), progress_bars(cfg.progress):
            revision, commit = resolve_revision(cfg.repo_id, cfg.revision)
            fresh = not (
                previous is not None
                and previous.get("commit") == commit
                and not find_faults(target)
            )
            if fresh:
                atomic_download(cfg.repo_id, "dataset", commit, revision, target, check)
    files, size = folder_size(target)
    return {
        "repo_id": cfg.repo_id,
        "path": str(target),
        "revision": revision,
        "commit": commit,
        "downloaded": fresh,
        "files": files,
        "bytes": size,
    }
