"""Where a command writes: an output folder checked once, where it enters, so that a path
through a file (``FILE/x``) or into a place nothing may write (``/proc/x``) is one clear line
before any work is done, not a traceback after it."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from legible_il.errors import UserError

__all__ = ["check_output_folder"]


def check_output_folder(path: Path | str, flag: str) -> None:
    """Raise UserError unless ``path`` is a folder, or can be made one: the nearest part of
    it that exists must be a folder this process may write into, and ``path`` itself, if it
    exists, a folder."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise UserError(f"{flag} {path}: it is a file; give a folder (a new or existing one)")
    parent = path
    while not parent.exists():
        if parent.parent == parent:
            break
        parent = parent.parent
    if parent.exists() and not parent.is_dir():
        raise UserError(
            f"{flag} {path}: {parent} is a file, so no folder can be made inside it; choose "
            "another path"
        )
    if parent != path:  # it will be made inside parent: try, as root's access() says yes
        try:
            os.rmdir(tempfile.mkdtemp(prefix=".legible-il-probe-", dir=parent))
        except OSError as err:
            raise UserError(
                f"{flag} {path}: {parent} cannot be written into ({err.strerror}: no "
                "permission, a read-only or system folder such as /proc); choose another path"
            ) from None
