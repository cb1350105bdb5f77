"""Crash-safe folders (legible_il.durable): fsyncing a tree, mkdir -p, the atomic swap of a
finished folder for the old one, and the fallback swap and its recovery where names cannot be
exchanged, each crash state made on disk as a kill between the renames leaves it."""

from __future__ import annotations

import errno
import os
from pathlib import Path

import pytest
from helpers.renames import Killed, dies_after_renaming, no_exchange

from legible_il import durable


def _folder(path: Path, text: str) -> Path:
    """A small dataset-like folder whose files say which copy it is."""
    (path / "meta").mkdir(parents=True)
    (path / "meta" / "info.json").write_text(text)
    (path / "data.bin").write_text(text)
    return path


def _which(path: Path) -> str:
    return (path / "meta" / "info.json").read_text()


def test_fsync_tree_syncs_every_file_and_directory_and_counts_them(tmp_path: Path) -> None:
    root = _folder(tmp_path / "new", "new")
    (root / "meta" / "empty").mkdir()
    os.symlink("data.bin", root / "link")  # made durable with its directory, not on its own
    assert durable.fsync_tree(root) == 2 + 3  # data.bin, info.json; new, meta, empty


def test_fsync_tree_skips_files_known_durable_and_remembers_those_asked_for(
    tmp_path: Path,
) -> None:
    root = _folder(tmp_path / "new", "new")
    synced: set[tuple[int, int]] = set()
    remembered = []

    def remember(rel: Path) -> bool:
        remembered.append(rel)
        return rel.parts[0] == "meta"

    assert durable.fsync_tree(root, synced, remember) == 4
    assert sorted(remembered) == [Path("data.bin"), Path("meta/info.json")]
    info = (root / "meta" / "info.json").stat()
    assert synced == {(info.st_dev, info.st_ino)}
    # A hard link of the remembered file, in another tree, is the same inode: skipped.
    other = tmp_path / "other"
    other.mkdir()
    os.link(root / "meta" / "info.json", other / "info.json")
    (other / "fresh.txt").write_text("x")
    assert durable.fsync_tree(other, synced) == 2  # fresh.txt and the directory


def test_fsync_of_a_missing_path_raises(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError):
        durable.fsync_file(tmp_path / "nothing")
    with pytest.raises(NotADirectoryError):
        durable.fsync_dir(_folder(tmp_path / "f", "x") / "data.bin")


def test_make_dirs_creates_every_missing_parent_and_leaves_existing_ones(tmp_path: Path) -> None:
    deep = tmp_path / "a" / "b" / "c"
    durable.make_dirs(deep)
    assert deep.is_dir()
    (deep / "keep.txt").write_text("mine")
    durable.make_dirs(deep)  # already there: nothing changes
    durable.make_dirs(tmp_path / "a" / "b" / "d")
    assert (deep / "keep.txt").read_text() == "mine" and (tmp_path / "a" / "b" / "d").is_dir()


def test_exchange_swaps_two_names_at_once(tmp_path: Path) -> None:
    a, b = _folder(tmp_path / "a", "first"), _folder(tmp_path / "b", "second")
    durable.exchange(a, b)
    assert (_which(a), _which(b)) == ("second", "first")


def test_exchange_with_a_missing_name_raises_naming_it(tmp_path: Path) -> None:
    a = _folder(tmp_path / "a", "first")
    with pytest.raises(FileNotFoundError) as err:
        durable.exchange(a, tmp_path / "missing")
    assert err.value.errno == errno.ENOENT and err.value.filename == str(tmp_path / "missing")
    assert _which(a) == "first"


def test_swap_in_with_no_previous_copy_renames_and_returns_none(tmp_path: Path) -> None:
    new, target = _folder(tmp_path / ".new", "new"), tmp_path / "target"
    assert durable.swap_in(new, target, tmp_path / ".aside") is None
    assert _which(target) == "new" and not new.exists()


def test_swap_in_exchanges_and_hands_back_the_previous_copy_at_the_new_name(
    tmp_path: Path,
) -> None:
    new = _folder(tmp_path / ".new", "new")
    target = _folder(tmp_path / "target", "old")
    replaced = durable.swap_in(new, target, tmp_path / ".aside")
    assert replaced == new and _which(target) == "new" and _which(new) == "old"
    assert not (tmp_path / ".aside").exists()


def test_swap_in_raises_a_failure_that_is_not_a_missing_exchange(tmp_path: Path) -> None:
    """Only 'cannot exchange here' falls back; a new folder that is gone is an error."""
    target = _folder(tmp_path / "target", "old")
    with pytest.raises(FileNotFoundError):
        durable.swap_in(tmp_path / ".gone", target, tmp_path / ".aside")
    assert _which(target) == "old" and not (tmp_path / ".aside").exists()


def test_without_exchange_swap_in_moves_the_old_copy_aside_and_replaces_a_stale_one(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(durable, "exchange", no_exchange)
    new = _folder(tmp_path / ".new", "new")
    target = _folder(tmp_path / "target", "old")
    aside = _folder(tmp_path / ".aside", "older")  # left by an earlier crash: stale
    assert durable.swap_in(new, target, aside) == aside
    assert _which(target) == "new" and _which(aside) == "old" and not new.exists()


@pytest.mark.parametrize("errno_", [errno.EINVAL, errno.ENOSYS, errno.EOPNOTSUPP])
def test_every_way_the_kernel_saysno_exchange_falls_back(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, errno_: int
) -> None:
    def refuse(a: Path, b: Path) -> None:
        raise OSError(errno_, os.strerror(errno_))

    monkeypatch.setattr(durable, "exchange", refuse)
    new, target = _folder(tmp_path / ".new", "new"), _folder(tmp_path / "target", "old")
    assert durable.swap_in(new, target, tmp_path / ".aside") == tmp_path / ".aside"
    assert _which(target) == "new"


def test_recover_swap_with_nothing_aside_does_nothing(tmp_path: Path) -> None:
    target = _folder(tmp_path / "target", "new")
    assert durable.recover_swap(target, tmp_path / ".aside", lambda p: True) is None
    assert durable.recover_swap(tmp_path / "absent", tmp_path / ".aside", lambda p: True) is None
    assert _which(target) == "new"


def test_a_crash_between_the_renames_is_recovered_by_putting_the_old_copy_back(
    tmp_path: Path,
) -> None:
    """Killed after ``target`` went aside and before ``new`` came in: no target at all."""
    target, aside = tmp_path / "target", _folder(tmp_path / ".aside", "old")
    assert durable.recover_swap(target, aside, lambda p: False) == "restored"
    assert _which(target) == "old" and not aside.exists()


def test_an_empty_target_left_by_mkdir_p_counts_as_missing(tmp_path: Path) -> None:
    target, aside = tmp_path / "target", _folder(tmp_path / ".aside", "old")
    target.mkdir()
    assert durable.recover_swap(target, aside, lambda p: False) == "restored"
    assert _which(target) == "old"


def test_a_crash_after_the_new_copy_came_in_removes_the_stale_one(tmp_path: Path) -> None:
    target = _folder(tmp_path / "target", "new")
    aside = _folder(tmp_path / ".aside", "old")
    checked = []
    assert durable.recover_swap(target, aside, lambda p: checked.append(p) or True) == "removed"
    assert checked == [target] and _which(target) == "new" and not aside.exists()


def test_a_target_holding_something_else_is_left_alone_with_the_copy_aside(
    tmp_path: Path,
) -> None:
    target, aside = tmp_path / "target", _folder(tmp_path / ".aside", "old")
    target.mkdir()
    (target / "notes.txt").write_text("mine")
    with pytest.raises(FileExistsError, match="holds something else"):
        durable.recover_swap(target, aside, lambda p: False)
    assert (target / "notes.txt").read_text() == "mine" and _which(aside) == "old"
    # A symlink to an empty folder is no empty folder of mkdir -p's: not replaced either.
    (tmp_path / "empty").mkdir()
    link = tmp_path / "link"
    link.symlink_to(tmp_path / "empty")
    with pytest.raises(FileExistsError):
        durable.recover_swap(link, aside, lambda p: False)
    assert link.is_symlink() and _which(aside) == "old"


def test_the_fallback_swap_interrupted_at_each_step_is_recovered_to_a_whole_copy(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The fallback run for real, stopped after its first rename (as a kill there would), then
    recovered; and run whole, then recovered: one whole copy at ``target`` either way."""
    monkeypatch.setattr(durable, "exchange", no_exchange)
    target, aside = tmp_path / "target", tmp_path / ".aside"

    _folder(target, "old")
    new = _folder(tmp_path / ".new", "new")
    with monkeypatch.context() as m:
        m.setattr(os, "rename", dies_after_renaming(target))
        with pytest.raises(Killed):
            durable.swap_in(new, target, aside)
    assert not target.exists() and _which(aside) == "old"
    assert durable.recover_swap(target, aside, lambda p: _which(p) == "new") == "restored"
    assert _which(target) == "old"

    assert durable.swap_in(new, target, aside) == aside  # the retry, whole this time
    assert durable.recover_swap(target, aside, lambda p: _which(p) == "new") == "removed"
    assert _which(target) == "new" and not aside.exists() and not new.exists()
