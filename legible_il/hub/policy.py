"""``legible-il policy push`` and ``pull``: a trained policy to and from the Hub.

Either kind legible-il trains: a behaviour-cloning ``legible_mlp`` (``legible-il train``) or
the SAC actor ``legible_sac`` (``legible-il rl train``). The repo takes LeRobot's policy
layout (``config.json`` + ``model.safetensors`` at its root, so the policy class's
``from_pretrained(repo_id)`` loads it too), the run's small files (BC: ``train_summary.json``,
``train_log.jsonl``, ``loss.png``; RL: ``train_config.json``, ``progress.csv``,
``learning_curve.png``), the latest ``eval.json`` found beside the run, and a model card with
what it was trained on, the steps and that evaluation.
LeRobot's own ``push_model_to_hub`` needs a LeRobot ``TrainPipelineConfig``, which
``legible-il train`` does not use, so the upload is one ``HfApi.upload_folder`` commit.
"""

from __future__ import annotations

import json
import shutil
import tempfile
from pathlib import Path
from typing import Any

from legible_il.errors import UserError
from legible_il.hub.config import PolicyPullConfig, PolicyPushConfig
from legible_il.hub.transfer import (
    atomic_download,
    card_validation_at_endpoint,
    check_repo_id,
    hub_errors,
    is_repo_id,
    lerobot_home,
    previous_pull,
    progress_bars,
    pull_lock,
)
from legible_il.policies.kinds import POLICY_CLASSES, policy_folder

__all__ = [
    "PolicyPullConfig",
    "PolicyPushConfig",
    "find_policy_files",
    "model_card",
    "policy_kind",
    "pull_policy",
    "push_policy",
]

_RUN_FILES = {
    "legible_mlp": ("train_summary.json", "train_log.jsonl", "loss.png"),
    "legible_sac": ("train_config.json", "progress.csv", "learning_curve.png"),
}
"""The small files of a run, per policy kind, pushed beside the policy (never checkpoints)."""
_RUN_MARKERS = ("train_summary.json", "train_config.json")


def _kinds() -> str:
    return " or ".join(repr(k) for k in POLICY_CLASSES)


def policy_kind(policy: Path) -> str:
    """The ``type`` of the legible-il policy in ``policy`` (its config.json)."""
    config = policy / "config.json"
    try:
        kind = json.loads(config.read_text()).get("type")
    except json.JSONDecodeError as err:
        raise UserError(f"{config} is not valid JSON ({err})") from None
    if kind not in POLICY_CLASSES:
        raise UserError(f"{config}: a {kind!r} policy, not a legible-il one ({_kinds()})")
    return kind


def find_policy_files(run: Path) -> tuple[Path, Path, Path | None]:
    """(run folder, policy folder, latest eval.json or None) of a run or a policy folder."""
    run = Path(run)
    policy = policy_folder(run)
    if policy == run and any((run.parent / m).is_file() for m in _RUN_MARKERS):
        run = run.parent  # given the policy/ folder of a run
    config = policy / "config.json"
    if not config.is_file() or not (policy / "model.safetensors").is_file():
        raise UserError(
            f"{run}: no config.json and model.safetensors there or in policy/; give the run "
            "folder of legible-il train or legible-il rl train"
        )
    policy_kind(policy)
    evals = []
    for candidate in [run / "eval.json", *sorted(run.glob("*/eval.json"))]:
        try:
            if json.loads(candidate.read_text()).get("source", {}).get("kind") == "policy":
                evals.append(candidate)
        except (OSError, json.JSONDecodeError):
            continue
    latest = max(evals, key=lambda p: p.stat().st_mtime) if evals else None
    return run, policy, latest


def _eval_table(result: dict[str, Any]) -> str:
    obs = result.get("observer")
    lines = [
        (
            f"Automatic observer: beta {obs['beta']:g} per m, threshold {obs['threshold']:g}, "
            f"reaction time {obs['reaction_time']:g} s; each clip runs from the start to "
            "arrival plus 0.5 s."
            if obs
            else "Automatic observer: not recorded (an eval.json older than legible-il's "
            "online observer; re-run legible-il eval for comparable numbers)."
        ),
        "",
        "| told (query) | watched from | episodes | success | pace-fair score, arrived "
        "| Eq. 3 score, arrived | Eq. 3 score, all | time to goal (s) | peak flange speed "
        "(m/s) | Dragan legibility |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]

    def fmt(stat: dict[str, Any]) -> str:
        mean, sem = stat.get("mean"), stat.get("sem")
        if mean is None:
            return "n/a"
        return f"{mean:.3f}" + (f" ± {sem:.3f}" if sem else "")

    for c in result.get("conditions", []):
        lines.append(
            f"| {c['query_viewpoint']} | {c['observer_viewpoint']} | {c['n']} "
            f"| {c['success_rate']:.0%} | {fmt(c.get('pace_fair_score_arrived') or {})} "
            f"| {fmt(c.get('observer_score_arrived') or {})} "
            f"| {fmt(c['observer_score'])} | {fmt(c.get('time_to_goal_s') or {})} "
            f"| {fmt(c.get('peak_tool_speed_m_s') or {})} | {fmt(c['dragan_legibility'])} |"
        )
    return "\n".join(lines)


def _bc_training(summary: dict[str, Any] | None) -> tuple[str, str | None]:
    """(the card's Training section, the dataset's Hub id if it came from the Hub)."""
    dataset = str((summary or {}).get("dataset") or "unknown")
    on_hub = is_repo_id(dataset) and not Path(dataset).exists()
    if summary:
        cfg = summary.get("config", {})
        shown = f"[{dataset}](../datasets/{dataset})" if on_hub else dataset
        training = (
            f"- **Dataset:** {shown}\n"
            f"- **Steps:** {summary.get('steps')} (batch {cfg.get('batch_size')}, lr "
            f"{cfg.get('lr')}, hidden {cfg.get('hidden')}, seed {cfg.get('seed')})\n"
            f"- **Training frames:** {summary.get('train_frames')}, held-out episodes: "
            f"{len(summary.get('val_episodes', []))}\n"
            f"- **Final loss:** train {summary.get('final_train_loss'):.4g}, validation "
            f"{summary.get('final_val_loss'):.4g} (normalised MSE)\n"
            f"- **Time:** {summary.get('seconds')} s on {summary.get('processes')} process(es)"
        )
    else:
        training = "No train_summary.json was found beside this policy."
    return training, dataset if on_hub else None


def _rl_training(config: dict[str, Any] | None, progress: list[dict[str, str]]) -> str:
    """The card's Training section of a SAC run: reward, steps, SAC settings, last success."""
    if not config:
        return "No train_config.json was found beside this policy."
    shaping = config.get("shaping") or {}
    added = ", ".join(f"{k} {v:g}" for k, v in shaping.items() if v) or "none (Eq. 1 as written)"
    lines = [
        "- **Algorithm:** Stable-Baselines3 SAC on joint torques (`legible-il rl train`)",
        "- **Reward:** the paper's Eq. 1 in the episode's viewpoint projection; shaping terms "
        f"added: {added}",
        f"- **Viewpoints:** {', '.join(config.get('viewpoints') or [])} (one drawn per episode)",
        f"- **Steps:** {config.get('steps')} ({config.get('n_envs')} environments, seed "
        f"{config.get('seed')}, hidden {config.get('hidden')}, batch {config.get('batch_size')}, "
        f"{config.get('updates_per_step')} updates per step, torque scale "
        f"{config.get('torque_scale')})",
    ]
    if progress:
        last = progress[-1]
        lines.append(
            f"- **Training success** (last 100 episodes, exploring) at step {last.get('step')}: "
            f"{float(last.get('success_rate', 'nan')):.0%}, mean episode reward "
            f"{float(last.get('mean_reward', 'nan')):.1f}"
        )
    return "\n".join(lines)


_ABOUT = {
    "legible_mlp": (
        "A behaviour-cloning MLP in LeRobot's policy format, trained with legible-il on "
        "demonstrations",
        "joint position targets",
    ),
    "legible_sac": (
        "The actor of a SAC policy in LeRobot's policy format, trained with legible-il by "
        "reinforcement learning with the viewpoint-aware legibility reward",
        "joint torques in N m (drive the arm in torque mode: `legible-il eval` and "
        "`legible-il rollout --robot sim` do; the real arm refuses torque policies)",
    ),
}


def model_card(
    repo_id: str,
    kind: str,
    run_files: dict[str, Any],
    evaluation: dict[str, Any] | None,
) -> Any:
    """The policy's ModelCard: what it was trained on, the steps, the latest evaluation.

    ``run_files``: the run's parsed files, ``train_summary.json`` for BC or
    ``train_config.json`` and ``progress.csv`` (a list of rows) for SAC.
    """
    from huggingface_hub import ModelCard, ModelCardData

    dataset = None
    if kind == "legible_sac":
        training = _rl_training(
            run_files.get("train_config.json"), run_files.get("progress.csv") or []
        )
    else:
        training, dataset = _bc_training(run_files.get("train_summary.json"))
    data = ModelCardData(
        license="apache-2.0",
        library_name="lerobot",
        pipeline_tag="robotics",
        tags=["robotics", "lerobot", kind, "legible-il"],
        model_name=kind,
        datasets=[dataset] if dataset else None,
    )
    what, outputs = _ABOUT[kind]
    if evaluation:
        ev = (
            f"From `legible-il eval` ({evaluation.get('episodes_per_condition')} held-out "
            f"scenes per viewpoint, seed {evaluation.get('seed')}"
            f"{', cross-view' if evaluation.get('cross_view') else ''}; eval.json in this "
            f"repo):\n\n{_eval_table(evaluation)}"
        )
    else:
        ev = "Not evaluated yet: run `legible-il eval --policy REPO_ID --output DIR`."
    content = f"""---
{data.to_yaml()}
---

# {kind}: viewpoint-aware legible reaching

{what} to reach a goal on a simulated UFACTORY
xArm6 so that an observer at a given viewpoint can tell early which of two objects it reaches
for. Inputs: joint state, flange position, goal, distractor and the viewpoint encoding; output:
{outputs}.

## Training

{training}

## Evaluation

{ev}

## Use

```bash
legible-il policy pull {repo_id} outputs/policy
legible-il eval --policy {repo_id} --output outputs/eval
```
"""
    return ModelCard(content)


def push_policy(cfg: PolicyPushConfig) -> dict[str, Any]:
    """Push the policy, its run files, the latest eval.json and a model card in one commit."""
    check_repo_id(cfg.repo_id)
    run, policy, latest_eval = find_policy_files(cfg.run)
    from huggingface_hub import HfApi, constants

    kind = policy_kind(policy)
    run_files = _read_run_files(run, kind)
    evaluation = json.loads(latest_eval.read_text()) if latest_eval else None
    card = model_card(cfg.repo_id, kind, run_files, evaluation)
    with tempfile.TemporaryDirectory(prefix="legible-il-push-") as tmp:
        staging = Path(tmp)
        for name in ("config.json", "model.safetensors"):
            shutil.copy2(policy / name, staging / name)
        for name in _RUN_FILES[kind]:
            if (run / name).is_file():
                shutil.copy2(run / name, staging / name)
        if latest_eval is not None:
            shutil.copy2(latest_eval, staging / "eval.json")
        (staging / "README.md").write_text(str(card), encoding="utf-8")
        sent = sorted(p.name for p in staging.iterdir())
        with (
            hub_errors(cfg.repo_id, "policy push", cfg.branch),
            progress_bars(cfg.progress),
            card_validation_at_endpoint(),
        ):
            card.validate(repo_type="model")
            api = HfApi()
            api.create_repo(cfg.repo_id, repo_type="model", private=cfg.private, exist_ok=True)
            if cfg.branch:
                api.create_branch(cfg.repo_id, branch=cfg.branch, exist_ok=True)
            commit = api.upload_folder(
                repo_id=cfg.repo_id,
                folder_path=staging,
                repo_type="model",
                revision=cfg.branch,
                commit_message=f"Upload {kind} policy, run files and model card",
            )
    return {
        "repo_id": cfg.repo_id,
        "url": f"{constants.ENDPOINT}/{cfg.repo_id}",
        "branch": cfg.branch or "main",
        "commit": commit.oid,
        "files": sent,
        "eval": str(latest_eval) if latest_eval else None,
        "private": cfg.private,
    }


def _read_run_files(run: Path, kind: str) -> dict[str, Any]:
    """The run's files the card reads: JSON parsed, CSV as rows; missing or bad ones left out."""
    import csv

    found: dict[str, Any] = {}
    for name in _RUN_FILES[kind]:
        path = run / name
        try:
            if name.endswith(".json"):
                found[name] = json.loads(path.read_text())
            elif name.endswith(".csv"):
                with path.open(newline="") as f:
                    found[name] = list(csv.DictReader(f))
        except (OSError, ValueError):
            continue
    return found


def _is_policy(folder: Path) -> bool:
    try:
        _check_policy(folder)
    except UserError:
        return False
    return True


def _check_policy(folder: Path) -> None:
    config = folder / "config.json"
    try:
        kind = json.loads(config.read_text()).get("type")
    except (OSError, json.JSONDecodeError):
        kind = None
    weights = (folder / "model.safetensors").is_file()
    if kind not in POLICY_CLASSES or not weights:
        raise UserError(
            f"the repo holds no legible-il policy ({_kinds()}; config.json type {kind!r}, "
            f"model.safetensors {'present' if weights else 'missing'}); not kept"
        )


def pull_policy(cfg: PolicyPullConfig) -> dict[str, Any]:
    """Pull the policy into ``cfg.output``; returns where, the revision and its commit."""
    check_repo_id(cfg.repo_id)
    from huggingface_hub import HfApi

    target = cfg.output if cfg.output is not None else lerobot_home() / "policies" / cfg.repo_id
    revision = cfg.revision or "main"
    with pull_lock(target):
        previous = previous_pull(target, cfg.repo_id)
        with hub_errors(cfg.repo_id, "policy pull", revision), progress_bars(cfg.progress):
            commit = HfApi().model_info(cfg.repo_id, revision=revision).sha or revision
            fresh = not (
                previous is not None and previous.get("commit") == commit and _is_policy(target)
            )
            if fresh:
                atomic_download(cfg.repo_id, "model", commit, revision, target, _check_policy)
    return {
        "repo_id": cfg.repo_id,
        "path": str(target),
        "revision": revision,
        "commit": commit,
        "downloaded": fresh,
        "files": sorted(p.name for p in target.iterdir() if p.is_file()),
    }
