"""What pushes and pulls share: Hub errors as one clear message, quiet progress bars, the
LeRobot home folder, and a download that lands all at once or not at all."""

from __future__ import annotations

import contextlib
import json
import os
import re
import shutil
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from legible_il import durable
from legible_il.errors import UserError

__all__ = [
    "PROVENANCE",
    "atomic_download",
    "card_validation_at_endpoint",
    "check_repo_id",
    "folder_size",
    "hub_errors",
    "is_repo_id",
    "lerobot_home",
    "previous_pull",
    "progress_bars",
    "pull_lock",
    "read_provenance",
    "recover_interrupted_pull",
]

# A Hub repo id: namespace/name, letters, digits, '-', '_', '.' (no '--' or '..', as the Hub).
_REPO_ID = re.compile(r"[A-Za-z0-9][\w.-]{0,95}/[A-Za-z0-9][\w.-]{0,95}", re.ASCII)

PROVENANCE = Path(".cache") / "huggingface" / "legible-il-pull.json"
"""Where a pulled folder records what it was pulled from. ``.cache/huggingface`` is the folder
huggingface_hub keeps beside ``local_dir`` downloads and never uploads, so a pulled dataset
pushed again does not carry it."""


def is_repo_id(value: str) -> bool:
    """Whether ``value`` reads as a Hub repo id (``namespace/name``)."""
    return bool(_REPO_ID.fullmatch(value)) and ".." not in value and "--" not in value


def check_repo_id(repo_id: str) -> None:
    """Raise a UserError unless ``repo_id`` reads as a Hub repo id."""
    if not is_repo_id(repo_id):
        raise UserError(
            f"repo id {repo_id!r}: a Hub repo id is namespace/name (letters, digits, '-', '_', '.')"
        )


def lerobot_home() -> Path:
    """LeRobot's home (``$HF_LEROBOT_HOME``, default ``$HF_HOME/lerobot``), read now.

    Mirrors ``lerobot.utils.constants.HF_LEROBOT_HOME`` without importing it (that imports
    torch) and reads the environment at call time rather than at import.
    """
    if os.environ.get("HF_LEROBOT_HOME"):
        return Path(os.environ["HF_LEROBOT_HOME"]).expanduser()
    hf_home = os.environ.get("HF_HOME") or Path(
        os.environ.get("XDG_CACHE_HOME", "~/.cache"), "huggingface"
    )
    return Path(hf_home).expanduser() / "lerobot"


def progress_bars(enabled: bool) -> contextlib.AbstractContextManager[Any]:
    """huggingface_hub's own progress bars on (its default) or off for the block."""
    if enabled:
        return contextlib.nullcontext()
    from huggingface_hub.utils import disable_progress_bars

    return disable_progress_bars()


def _token_hint() -> str:
    from huggingface_hub import get_token

    if get_token() is None:
        return "no token is set: set HF_TOKEN or run `hf auth login`"
    return "the token in use (HF_TOKEN or `hf auth login`) is invalid or may not have access"


@contextlib.contextmanager
def hub_errors(repo_id: str, what: str, revision: str | None = None) -> Iterator[None]:
    """Turn the Hub client's failures into one UserError naming the repo and the fix."""
    import httpx
    from huggingface_hub import constants
    from huggingface_hub.errors import (
        HfHubHTTPError,
        LocalEntryNotFoundError,
        OfflineModeIsEnabled,
        RemoteEntryNotFoundError,
        RepositoryNotFoundError,
        RevisionNotFoundError,
    )

    where = constants.ENDPOINT
    try:
        yield
    except UserError:
        raise
    except OfflineModeIsEnabled:
        raise UserError(
            f"{what} {repo_id}: HF_HUB_OFFLINE is set, so the Hub cannot be reached; unset it "
            "or give a local folder"
        ) from None
    except RevisionNotFoundError:
        raise UserError(
            f"{what} {repo_id}: revision {revision!r} does not exist on {where}; give an "
            "existing branch, tag or commit (--revision)"
        ) from None
    except RepositoryNotFoundError as err:
        status = err.response.status_code if err.response is not None else "?"
        raise UserError(
            f"{what} {repo_id}: not found on {where} ({status}), or it is private and "
            f"{_token_hint()}"
        ) from None
    except RemoteEntryNotFoundError as err:
        raise UserError(f"{what} {repo_id}: a file is missing on {where} ({err})") from None
    except HfHubHTTPError as err:
        status = err.response.status_code if err.response is not None else None
        if status == 401:
            raise UserError(
                f"{what} {repo_id}: {where} refused the credentials (401): {_token_hint()}"
            ) from None
        if status == 403:
            raise UserError(
                f"{what} {repo_id}: {where} forbids this (403): the token may not write to "
                f"{repo_id.split('/')[0]}/; use a token with write access to that namespace"
            ) from None
        first = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
        raise UserError(f"{what} {repo_id}: the Hub answered {status}: {first}") from None
    except LocalEntryNotFoundError as err:
        # huggingface_hub's answer when it could not reach the Hub and has no local copy.
        cause = err.__cause__ or err
        raise UserError(
            f"{what} {repo_id}: cannot reach {where} ({type(cause).__name__}); check the "
            "network, HF_ENDPOINT or HF_HUB_OFFLINE and retry"
        ) from None
    except ValueError as err:
        # huggingface_hub refusing a file name ('..', an absolute path, .git/): one line.
        first = str(err).strip().splitlines()[0] if str(err).strip() else ""
        if not first.startswith(("Invalid filename", "Invalid `path_in_repo`")):
            raise
        raise UserError(f"{what} {repo_id}: {first}") from None
    except (httpx.TransportError, ConnectionError, TimeoutError) as err:
        raise UserError(
            f"{what} {repo_id}: network error talking to {where} ({type(err).__name__}: {err}); "
            "check the connection or HF_ENDPOINT and retry"
        ) from None
    except RuntimeError as err:
        # huggingface_hub wraps a failed LFS upload in a RuntimeError with the network cause.
        cause = err.__cause__
        if isinstance(cause, httpx.TransportError | ConnectionError | OSError):
            raise UserError(
                f"{what} {repo_id}: upload interrupted ({err}; {type(cause).__name__}); retry"
            ) from None
        raise


@contextlib.contextmanager
def card_validation_at_endpoint() -> Iterator[None]:
    """Validate repo cards against the Hub being pushed to.

    huggingface_hub 1.33's ``RepoCard.validate`` posts to ``https://huggingface.co`` whatever
    ``HF_ENDPOINT`` says (repocard.py), so a push to a mirror or a local Hub would reach the
    public Hub, or fail where it is unreachable. For the block, the same request goes to
    ``HF_ENDPOINT`` instead; with the default endpoint nothing changes.
    """
    from huggingface_hub import constants, repocard
    from huggingface_hub.errors import HfHubHTTPError
    from huggingface_hub.utils import get_session, hf_raise_for_status

    if constants.ENDPOINT.rstrip("/") == "https://huggingface.co":
        yield
        return
    original = repocard.RepoCard.validate

    def validate(self: Any, repo_type: str | None = None) -> None:
        body = {"repoType": repo_type or self.repo_type, "content": str(self)}
        response = get_session().post(
            f"{constants.ENDPOINT}/api/validate-yaml", json=body, headers={"Accept": "text/plain"}
        )
        try:
            hf_raise_for_status(response)
        except HfHubHTTPError:
            if response.status_code == 400:
                raise ValueError(response.text) from None
            raise

    repocard.RepoCard.validate = validate  # type: ignore[method-assign]
    try:
        yield
    finally:
        repocard.RepoCard.validate = original  # type: ignore[method-assign]


def _aside(target: Path) -> Path:
    """Where the fallback swap (no renameat2) keeps the previous copy for a moment."""
    return target.with_name(f".{target.name}.old")


def _publish(staging: Path, target: Path) -> None:
    """Put the finished ``staging`` folder at ``target`` durably: every file and folder of it
    fsynced, then one atomic swap (or the crash-safe fallback), then the parent fsynced;
    the old copy goes."""
    durable.fsync_tree(staging)
    replaced = durable.swap_in(staging, target, _aside(target))
    if replaced is not None:
        shutil.rmtree(replaced, ignore_errors=True)


def recover_interrupted_pull(target: Path) -> None:
    """After a crash inside the fallback swap: put the previous copy back if ``target`` is
    missing, or remove the stale one if the new copy made it in (call under the pull lock)."""
    aside = _aside(target)
    try:
        durable.recover_swap(target, aside, lambda p: read_provenance(p) is not None)
    except FileExistsError:
        raise UserError(
            f"{target} holds something other than a pull, and {aside} holds the copy an "
            f"interrupted pull moved aside; nothing was changed: move {target} away and pull "
            "again (the copy is put back)"
        ) from None


def pull_lock(target: Path) -> contextlib.AbstractContextManager[Any]:
    """A lock file beside ``target``: processes pulling the same folder (``accelerate launch``
    runs one per GPU) take turns; the later ones then find it up to date."""
    from filelock import FileLock

    target.parent.mkdir(parents=True, exist_ok=True)
    return FileLock(str(target.with_name(f".{target.name}.lock")))


def read_provenance(folder: Path) -> dict[str, Any] | None:
    """What a folder was pulled from (repo_id, repo_type, revision, commit), if pulled."""
    try:
        return json.loads((folder / PROVENANCE).read_text())
    except (OSError, json.JSONDecodeError):
        return None


def previous_pull(target: Path, repo_id: str) -> dict[str, Any] | None:
    """The provenance of an earlier pull of ``repo_id`` at ``target`` (None if empty or
    absent); a UserError if ``target`` holds anything else, which a pull must not replace.
    A copy that a crash left aside is put back first (call under :func:`pull_lock`)."""
    recover_interrupted_pull(target)
    previous = read_provenance(target) if target.is_dir() else None
    occupied = target.exists() and (not target.is_dir() or any(target.iterdir()))
    if occupied and (previous is None or previous.get("repo_id") != repo_id):
        raise UserError(
            f"{target} already holds something other than a pull of {repo_id}; give "
            "another folder or remove it"
        )
    return previous


def atomic_download(
    repo_id: str,
    repo_type: str,
    commit: str,
    revision: str,
    target: Path,
    check: Callable[[Path], None],
) -> None:
    """Download ``repo_id`` at ``commit`` into a hidden sibling of ``target``, run ``check``
    on it (it raises UserError to refuse), then swap it in for ``target`` atomically.

    An interrupted or refused pull leaves ``target`` as it was (absent, or the previous good
    copy); the staging folder is removed, or, after a ``kill -9``, cleared by the next pull.
    Once this returns, the new copy survives a power cut.
    """
    from huggingface_hub import snapshot_download

    durable.make_dirs(target.parent)
    recover_interrupted_pull(target)
    staging = target.with_name(f".{target.name}.pull")
    shutil.rmtree(staging, ignore_errors=True)
    try:
        snapshot_download(repo_id, repo_type=repo_type, revision=commit, local_dir=staging)
        check(staging)
        record = {"repo_id": repo_id, "repo_type": repo_type, "revision": revision}
        (staging / PROVENANCE).parent.mkdir(parents=True, exist_ok=True)
        (staging / PROVENANCE).write_text(json.dumps({**record, "commit": commit}, indent=2))
        _publish(staging, target)
    finally:
        shutil.rmtree(staging, ignore_errors=True)


def folder_size(folder: Path) -> tuple[int, int]:
    """Files and bytes under ``folder``, huggingface_hub's local cache left out."""
    files = [
        p
        for p in folder.rglob("*")
        if p.is_file() and ".cache" not in p.relative_to(folder).parts[:1]
    ]
    return len(files), sum(p.stat().st_size for p in files)
