"""A path or a Hub repo id to a local folder, pulling on demand: what ``train --dataset``,
``eval --policy`` / ``--dataset`` and ``rollout --policy`` call.

A local folder wins: an existing path is returned as it is, even if it also reads as a repo
id. Otherwise ``user/name`` is pulled into LeRobot's home ($HF_LEROBOT_HOME/REPO_ID for a
dataset, $HF_LEROBOT_HOME/policies/REPO_ID for a policy), or reused there when it is already
the commit the Hub serves for that revision. With ``HF_HUB_OFFLINE=1`` an earlier pull is used
without asking the Hub.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from legible_il.errors import UserError

__all__ = ["resolve_dataset", "resolve_policy"]


def _offline() -> bool:
    from huggingface_hub import constants

    return bool(constants.HF_HUB_OFFLINE)


def _pull_on_demand(kind: str, repo_id: str, target: Path, pull: Callable[[], Any]) -> Path:
    """``target`` after pulling ``repo_id`` into it (or, offline, an earlier pull there)."""
    from legible_il.hub.transfer import read_provenance

    if _offline():
        if (read_provenance(target) or {}).get("repo_id") == repo_id:
            return target
        raise UserError(
            f"{kind} {repo_id}: HF_HUB_OFFLINE is set and it was never pulled (no {target}); "
            f"pull it online first (legible-il {kind} pull) or give a local folder"
        )
    try:
        pull()
    except UserError as err:
        raise UserError(f"{repo_id} is no local folder, and as a Hub repo id: {err}") from None
    return target


def resolve_dataset(
    path_or_repo_id: str | Path, *, revision: str | None = None, progress: bool = True
) -> Path:
    """The local folder of a dataset given as a path or a Hub repo id (pulled if needed).

    An existing path, or one that cannot be a repo id, comes back unchanged (the loader then
    says what is wrong with it). ``revision``: for a repo id, a branch, tag or commit (default:
    LeRobot's newest compatible version tag). Raises UserError (missing repo, private without
    a token, network, offline without an earlier pull).
    """
    from legible_il.hub.transfer import is_repo_id, lerobot_home

    value = str(path_or_repo_id)
    if Path(value).exists() or not is_repo_id(value):
        return Path(value)
    from legible_il.hub.dataset import DatasetPullConfig, pull_dataset

    return _pull_on_demand(
        "dataset",
        value,
        lerobot_home() / value,
        lambda: pull_dataset(
            DatasetPullConfig(repo_id=value, revision=revision, progress=progress)
        ),
    )


def resolve_policy(
    path_or_repo_id: str | Path, *, revision: str | None = None, progress: bool = True
) -> Path:
    """The local folder holding a policy's config.json and model.safetensors.

    A local run folder of ``legible-il train`` gives its ``policy/`` folder; any other existing
    path, or one that cannot be a repo id, comes back unchanged (the loader then says what is
    wrong with it); a Hub repo id is pulled (``revision``: branch, tag or commit, default
    main). Raises UserError.
    """
    from legible_il.hub.transfer import is_repo_id, lerobot_home
    from legible_il.policies.kinds import policy_folder

    value = str(path_or_repo_id)
    if Path(value).exists() or not is_repo_id(value):
        return policy_folder(value)
    from legible_il.hub.policy import PolicyPullConfig, pull_policy

    return _pull_on_demand(
        "policy",
        value,
        lerobot_home() / "policies" / value,
        lambda: pull_policy(PolicyPullConfig(repo_id=value, revision=revision, progress=progress)),
    )
