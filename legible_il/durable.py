"""Making a folder survive a crash or a power cut: fsync, and swapping a finished folder in
for another in one rename, with a crash-safe fallback where names cannot be exchanged.

Used by the dataset recorder (every saved episode) and by Hub pulls (every download). The
order that makes a swap durable: every file and directory of the new folder is fsynced
*before* the swap (else a power cut can leave a published name pointing at empty files),
and the parent directory *after* it (else the swap itself can be undone by a power cut).
"""

from __future__ import annotations

import ctypes
import errno
import os
import shutil
import stat
from collections.abc import Callable
from pathlib import Path

__all__ = [
    "exchange",
    "fsync_dir",
    "fsync_file",
    "fsync_tree",
    "make_dirs",
    "recover_swap",
    "swap_in",
]

_AT_FDCWD = -100
_RENAME_EXCHANGE = 2
# What renameat2 answers where the kernel or the file system cannot exchange two names
# (network and some overlay file systems): the fallback then runs. Anything else is raised.
_NO_EXCHANGE = {errno.EINVAL, errno.ENOSYS, errno.ENOTSUP, errno.EOPNOTSUPP}


def _fsync(path: str | Path, flags: int = os.O_RDONLY) -> None:
    fd = os.open(path, flags | os.O_CLOEXEC)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def fsync_file(path: str | Path) -> None:
    """Make a file's contents durable."""
    _fsync(path)


def fsync_dir(path: str | Path) -> None:
    """Make a directory's entries (creations, renames, removals in it) durable."""
    _fsync(path, os.O_RDONLY | os.O_DIRECTORY)


def fsync_tree(
    root: Path,
    synced: set[tuple[int, int]] | None = None,
    remember: Callable[[Path], bool] | None = None,
) -> int:
    """fsync every file and directory under ``root`` (files first, then their directory,
    ``root`` last); returns how many fsyncs it took.

    ``synced`` holds the (device, inode) of files known durable and never written again
    (hard links of closed files): they are skipped, and the files for which ``remember``
    (given the path relative to ``root``) is true are added to it. Only files that stay
    linked somewhere belong there, or a freed inode number could be reused by a new file.
    """
    count = 0
    for dirpath, _dirnames, filenames in os.walk(root, topdown=False):
        for name in filenames:
            path = os.path.join(dirpath, name)
            st = os.lstat(path)
            if not stat.S_ISREG(st.st_mode):
                continue  # a symlink's entry is made durable with its directory
            key = (st.st_dev, st.st_ino)
            if synced is not None and key in synced:
                continue
            _fsync(path)
            count += 1
            if (
                synced is not None
                and remember is not None
                and remember(Path(path).relative_to(root))
            ):
                synced.add(key)
        fsync_dir(dirpath)
        count += 1
    return count


def make_dirs(path: Path) -> None:
    """``mkdir -p`` whose new directories survive a power cut (each parent fsynced)."""
    missing = []
    p = path
    while not p.exists():
        missing.append(p)
        p = p.parent
    for d in reversed(missing):
        d.mkdir(exist_ok=True)
        fsync_dir(d.parent)


def exchange(a: Path, b: Path) -> None:
    """Atomically swap two names (Linux ``renameat2(RENAME_EXCHANGE)``); OSError where the
    kernel or the file system cannot."""
    libc = ctypes.CDLL(None, use_errno=True)
    fn = getattr(libc, "renameat2", None)
    if fn is None:
        raise OSError(errno.ENOSYS, "renameat2 is not available")
    if fn(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE) != 0:
        err = ctypes.get_errno()
        raise OSError(err, os.strerror(err), str(b))


def _fsync_parents(*paths: Path) -> None:
    for parent in dict.fromkeys(p.parent for p in paths):
        fsync_dir(parent)


def swap_in(new: Path, target: Path, aside: Path) -> Path | None:
    """Put the finished, fsynced folder ``new`` at ``target``; returns where the previous
    ``target`` now is (for the caller to delete), or None if there was none.

    With ``renameat2(RENAME_EXCHANGE)`` the swap is one atomic step. Without it, ``target``
    is first renamed to ``aside`` and ``new`` then renamed to ``target``: a crash between
    the two leaves no ``target`` but the complete previous copy at ``aside``, which
    :func:`recover_swap` puts back. Either way the parents are fsynced after each rename.
    """
    if not os.path.lexists(target):
        os.rename(new, target)
        _fsync_parents(target, new)
        return None
    try:
        exchange(new, target)
    except OSError as err:
        if err.errno not in _NO_EXCHANGE:
            raise
    else:
        _fsync_parents(target, new)
        return new
    # ``target`` exists and is complete, so whatever is left at ``aside`` is older: stale.
    if os.path.lexists(aside):
        shutil.rmtree(aside)
    os.rename(target, aside)
    _fsync_parents(target, aside)
    os.rename(new, target)
    _fsync_parents(target, new)
    return aside


def recover_swap(target: Path, aside: Path, complete: Callable[[Path], bool]) -> str | None:
    """Finish what a crash interrupted in :func:`swap_in`'s fallback.

    Returns None when there is nothing at ``aside``; "restored" when ``target`` was missing
    (or is an empty folder, as a ``mkdir -p`` recreates it) and ``aside`` was moved back;
    "removed" when ``target`` is ``complete`` (the newer copy made it in) and the stale
    ``aside`` was deleted. Raises FileExistsError when ``target`` holds something else: then
    neither is touched.
    """
    if not os.path.lexists(aside):
        return None
    empty = target.is_dir() and not target.is_symlink() and not any(target.iterdir())
    if not os.path.lexists(target) or empty:
        if empty:
            target.rmdir()
        os.rename(aside, target)
        _fsync_parents(target, aside)
        return "restored"
    if complete(target):
        shutil.rmtree(aside)
        return "removed"
    raise FileExistsError(
        errno.EEXIST, f"{target} holds something else and a previous copy is at {aside}"
    )
