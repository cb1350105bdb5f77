"""Renames that go wrong on purpose: a file system without RENAME_EXCHANGE, and a process
killed right after one rename (for the tests of the swaps that must survive both)."""

from __future__ import annotations

import errno
import os
from collections.abc import Callable
from pathlib import Path


class Killed(Exception):
    """Raised where a kill would have stopped the process."""


def no_exchange(a: Path, b: Path) -> None:
    """A file system without RENAME_EXCHANGE (NFS, some overlays), as the kernel answers."""
    raise OSError(errno.EINVAL, "RENAME_EXCHANGE is not supported here", str(b))


def dies_after_renaming(source: Path) -> Callable[[str | Path, str | Path], None]:
    """``os.rename`` that renames, then raises :class:`Killed` once it has moved ``source``."""
    rename = os.rename

    def rename_then_die(a: str | Path, b: str | Path) -> None:
        rename(a, b)
        if Path(a) == source:
            raise Killed

    return rename_then_die
