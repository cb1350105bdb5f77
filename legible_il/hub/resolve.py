"""A path or a Hub repo id to a local folder, pulling on demand: what ``train --dataset``,
``eval --policy`` / ``--dataset`` and ``rollout --policy`` call.

A local folder wins: an existing path is returned as it is, even if it also reads as a repo
id. A missing path whose first component exists here (``outputs/bcx`` beside ``outputs/``) is
a local path with a typo, never a repo id: it fails with "no such folder" rather than run a
stranger's policy. Otherwise ``user/name`` is pulled into LeRobot's home
($HF_LEROBOT_HOME/REPO_ID for a dataset, $HF_LEROBOT_HOME/policies/REPO_ID for a policy), or
reused there when it is already the commit the Hub serves for that revision; the repo id,
revision and commit are printed (on stderr: stdout is the command's JSON). With
``HF_HUB_OFFLINE=1`` an earlier pull is used without asking the Hub.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from legible_il.errors import UserError
from legible_il.hub.dataset import DatasetPullConfig, pull_dataset
from legible_il.hub.policy import PolicyPullConfig, pull_policy
from legible_il.hub.transfer import is_repo_id, lerobot_home, read_provenance
from legible_il.policies.kinds import policy_folder

__all__ = ["hub_source", "resolve_dataset", "resolve_policy"]


def _offline() -> bool:
    from huggingface_hub import constants

    return bool(constants.HF_HUB_OFFLINE)


def _is_local(kind: str, value: str) -> bool:
    """Whether ``value`` names a local path (True) or a Hub repo id (False); raises "no such
    folder" for a missing path whose first component exists here (a typo, not a repo id)."""
    if Path(value).exists() or not is_repo_id(value):
        return True
    first = value.split("/", 1)[0]
    if Path(first).exists():
        raise UserError(
            f"no such folder: {value} ({first}/ exists here, so this is a local path, not a "
            f"Hub repo id; check its spelling). To use the Hub repo {value}, pull it "
            f"into a folder of its own first (legible-il {kind} pull {value} DIR), then give DIR"
        )
    return False


def hub_source(folder: str | Path) -> str | None:
    """ "repo id at revision (commit ...)" for a folder pulled from the Hub, else None."""
    record = read_provenance(Path(folder))
    if not record or not record.get("repo_id"):
        return None
    commit = str(record.get("commit") or "?")[:12]
    return f"{record['repo_id']} at revision {record.get('revision') or 'main'} (commit {commit})"


def _pull_on_demand(kind: str, repo_id: str, target: Path, pull: Callable[[], Any]) -> Path:
    """``target`` after pulling ``repo_id`` into it (or, offline, an earlier pull there)."""
    if _offline():
        if (read_provenance(target) or {}).get("repo_id") == repo_id:
            print(
                f"legible-il: {kind} {repo_id} is no local folder: using the earlier pull of "
                f"{hub_source(target)} in {target} (HF_HUB_OFFLINE)",
                file=sys.stderr,
            )
            return target
        raise UserError(
            f"{kind} {repo_id}: HF_HUB_OFFLINE is set and it was never pulled (no {target}); "
            f"pull it online first (legible-il {kind} pull) or give a local folder"
        )
    try:
        pulled = pull()
    except UserError as err:
        raise UserError(f"{repo_id} is no local folder, and as a Hub repo id: {err}") from None
    done = "pulled" if pulled.get("downloaded", True) else "already pulled"
    print(
        f"legible-il: {kind} {repo_id} is no local folder: the Hub repo {repo_id} at "
        f"revision {pulled.get('revision')} (commit {str(pulled.get('commit'))[:12]}), "
        f"{done} into {target}",
        file=sys.stderr,
        flush=True,
    )
    return target


def resolve_dataset(
    path_or_repo_id: str | Path, *, revision: str | None = None, progress: bool = True
) -> Path:
    """The local folder of a dataset given as a path or a Hub repo id (pulled if needed).

    An existing path, or one that cannot be a repo id, comes back unchanged (the loader then
    says what is wrong with it); a missing one whose first component exists is refused.
    ``revision``: for a repo id, a branch, tag or commit (default: LeRobot's newest compatible
    version tag). Raises UserError (missing repo, private without a token, network, offline
    without an earlier pull).
    """
    value = str(path_or_repo_id)
    if _is_local("dataset", value):
        return Path(value)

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
    wrong with it); a missing one whose first component exists is refused; a Hub repo id is
    pulled (``revision``: branch, tag or commit, default main). Raises UserError.
    """
    value = str(path_or_repo_id)
    if _is_local("policy", value):
        return policy_folder(value)

    return _pull_on_demand(
        "policy",
        value,
        lerobot_home() / "policies" / value,
        lambda: pull_policy(PolicyPullConfig(repo_id=value, revision=revision, progress=progress)),
    )
