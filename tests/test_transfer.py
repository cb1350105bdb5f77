"""What Hub pushes and pulls share (legible_il.hub.transfer), its parts that need no Hub: repo
id checks, LeRobot's home folder, a pulled folder's provenance, whether a target may be
pulled into, and the durable publish of a finished download with its crash recovery."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from helpers.renames import Killed, dies_after_renaming, no_exchange

from legible_il import durable
from legible_il.errors import UserError
from legible_il.hub import transfer
from legible_il.hub.transfer import (
    PROVENANCE,
    check_repo_id,
    folder_size,
    is_repo_id,
    lerobot_home,
    previous_pull,
    read_provenance,
    recover_interrupted_pull,
)


def _pulled(folder: Path, repo_id: str = "alice/demos", commit: str = "c1") -> Path:
    """A folder as a pull leaves it: its files and the provenance record."""
    (folder / "meta").mkdir(parents=True)
    (folder / "meta" / "info.json").write_text(json.dumps({"commit": commit}))
    record = {"repo_id": repo_id, "repo_type": "dataset", "revision": "main", "commit": commit}
    (folder / PROVENANCE).parent.mkdir(parents=True)
    (folder / PROVENANCE).write_text(json.dumps(record))
    return folder


def _commit(folder: Path) -> str:
    return json.loads((folder / "meta" / "info.json").read_text())["commit"]


@pytest.mark.parametrize(
    "repo_id",
    ["alice/demos", "a/b", "Org-1/data_set.v2", "x" * 96 + "/" + "y" * 96, "lerobot/pusht"],
)
def test_hub_repo_ids_are_accepted(repo_id: str) -> None:
    assert is_repo_id(repo_id)
    check_repo_id(repo_id)


@pytest.mark.parametrize(
    "repo_id",
    [
        "demos",  # no namespace
        "alice/",
        "/demos",
        "alice/demos/extra",
        "-alice/demos",  # must start with a letter or digit
        "alice/.demos",
        "alice/de mos",
        "alice/de--mos",  # the Hub refuses '--' and '..'
        "alice/de..mos",
        "x" * 97 + "/demos",  # 96 characters at most
        "./outputs/demos",  # a local path, not a repo id
        "",
    ],
)
def test_what_is_no_repo_id_is_refused_with_the_form_to_give(repo_id: str) -> None:
    assert not is_repo_id(repo_id)
    with pytest.raises(UserError, match=r"a Hub repo id is namespace/name \(letters, digits"):
        check_repo_id(repo_id)


def test_a_repo_id_with_a_trailing_newline_is_refused() -> None:
    assert not is_repo_id("alice/demos\n")


def test_a_repo_id_is_ascii_as_the_hubs_are() -> None:
    assert is_repo_id("alice/donnees_2") and not is_repo_id("alice/données")


def test_lerobot_home_follows_the_environment_read_at_call_time(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    for name in ("HF_LEROBOT_HOME", "HF_HOME", "XDG_CACHE_HOME"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert lerobot_home() == tmp_path / "home" / ".cache" / "huggingface" / "lerobot"
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert lerobot_home() == tmp_path / "xdg" / "huggingface" / "lerobot"
    monkeypatch.setenv("HF_HOME", str(tmp_path / "hf"))
    assert lerobot_home() == tmp_path / "hf" / "lerobot"
    monkeypatch.setenv("HF_LEROBOT_HOME", "~/robots")
    assert lerobot_home() == tmp_path / "home" / "robots"
    monkeypatch.setenv("HF_LEROBOT_HOME", "")  # empty: as if unset
    assert lerobot_home() == tmp_path / "hf" / "lerobot"


def test_the_provenance_lives_where_huggingface_hub_never_uploads() -> None:
    assert PROVENANCE.parts[:2] == (".cache", "huggingface")


def test_provenance_is_read_back_and_anything_else_is_none(tmp_path: Path) -> None:
    folder = _pulled(tmp_path / "demos")
    assert read_provenance(folder) == {
        "repo_id": "alice/demos",
        "repo_type": "dataset",
        "revision": "main",
        "commit": "c1",
    }
    assert read_provenance(tmp_path / "nothing") is None
    (folder / PROVENANCE).write_text("{not json")
    assert read_provenance(folder) is None


def test_an_absent_or_empty_target_may_be_pulled_into(tmp_path: Path) -> None:
    assert previous_pull(tmp_path / "absent", "alice/demos") is None
    (tmp_path / "empty").mkdir()
    assert previous_pull(tmp_path / "empty", "alice/demos") is None


def test_an_earlier_pull_of_the_same_repo_is_found(tmp_path: Path) -> None:
    target = _pulled(tmp_path / "demos", commit="c7")
    previous = previous_pull(target, "alice/demos")
    assert previous is not None and previous["commit"] == "c7"


@pytest.mark.parametrize("what", ["another repo", "own files", "a file", "broken provenance"])
def test_a_target_holding_anything_else_is_refused(tmp_path: Path, what: str) -> None:
    target = tmp_path / "demos"
    if what == "another repo":
        _pulled(target, repo_id="bob/demos")
    elif what == "own files":
        target.mkdir()
        (target / "notes.txt").write_text("mine")
    elif what == "a file":
        target.write_text("mine")
    else:
        _pulled(target)
        (target / PROVENANCE).write_text("")
    with pytest.raises(UserError, match=r"already holds something other than a pull of alice/"):
        previous_pull(target, "alice/demos")
    assert target.exists()


def test_publish_swaps_the_download_in_and_removes_the_old_copy(tmp_path: Path) -> None:
    target = _pulled(tmp_path / "demos", commit="old")
    staging = _pulled(tmp_path / ".demos.pull", commit="new")
    transfer._publish(staging, target)
    assert _commit(target) == "new" and not staging.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["demos"]  # nothing left beside it
    first = _pulled(tmp_path / ".fresh.pull", commit="first")
    transfer._publish(first, tmp_path / "fresh")  # no previous copy
    assert _commit(tmp_path / "fresh") == "first"


def test_a_pull_killed_mid_fallback_swap_is_put_back(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Where names cannot be exchanged (NFS): killed after the old copy went aside, before
    the new one came in; the next pull's recovery puts the old copy back."""
    monkeypatch.setattr(durable, "exchange", no_exchange)
    target = _pulled(tmp_path / "demos", commit="old")
    staging = _pulled(tmp_path / ".demos.pull", commit="new")

    with monkeypatch.context() as m:
        m.setattr(os, "rename", dies_after_renaming(target))
        with pytest.raises(Killed):
            transfer._publish(staging, target)
    assert not target.exists() and (tmp_path / ".demos.old").is_dir()
    recover_interrupted_pull(target)
    assert _commit(target) == "old" and not (tmp_path / ".demos.old").exists()
    assert previous_pull(target, "alice/demos") is not None
    transfer._publish(staging, target)  # the retry, whole this time
    assert _commit(target) == "new" and not (tmp_path / ".demos.old").exists()


def test_a_stale_copy_aside_is_removed_once_the_new_pull_made_it_in(tmp_path: Path) -> None:
    target = _pulled(tmp_path / "demos", commit="new")
    _pulled(tmp_path / ".demos.old", commit="old")
    assert previous_pull(target, "alice/demos") is not None  # recovers first
    assert not (tmp_path / ".demos.old").exists() and _commit(target) == "new"


def test_a_copy_aside_beside_a_folder_that_is_no_pull_is_refused_and_kept(tmp_path: Path) -> None:
    target = tmp_path / "demos"
    target.mkdir()
    (target / "notes.txt").write_text("mine")
    _pulled(tmp_path / ".demos.old", commit="old")
    with pytest.raises(UserError, match=r"holds something other than a pull, and .*\.demos\.old"):
        recover_interrupted_pull(target)
    assert (target / "notes.txt").read_text() == "mine"
    assert _commit(tmp_path / ".demos.old") == "old"


def test_folder_size_counts_the_files_but_not_the_hub_cache(tmp_path: Path) -> None:
    folder = _pulled(tmp_path / "demos")
    (folder / "data").mkdir()
    (folder / "data" / "chunk.parquet").write_bytes(b"x" * 100)
    (folder / ".cache" / "huggingface" / "download.lock").write_bytes(b"y" * 1000)
    info = len((folder / "meta" / "info.json").read_bytes())
    assert folder_size(folder) == (2, 100 + info)
    assert folder_size(tmp_path / "empty") == (0, 0)


def test_the_pull_lock_is_a_hidden_file_beside_the_target(tmp_path: Path) -> None:
    target = tmp_path / "new" / "demos"
    with transfer.pull_lock(target):
        assert (tmp_path / "new" / ".demos.lock").exists()
        assert not target.exists()
