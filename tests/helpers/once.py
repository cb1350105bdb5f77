"""Test fixtures built once for a whole run, shared by the pytest-xdist workers."""

from __future__ import annotations

import fcntl
import json
import os
import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest


def built_once(
    tmp_path_factory: pytest.TempPathFactory, name: str, build: Callable[[Path], Any]
) -> tuple[Path, Any]:
    """``build(folder)`` run once for the whole test run, and what it returned (JSON).

    Under pytest-xdist each worker has its own session, so a session fixture is built once
    per worker: the two workers would each spend a core on the same folder. The first to
    need it builds it under a file lock in the run's shared temporary folder; the other
    waits for the lock and reads it. A build that fails leaves no mark, so each asker fails
    alike."""
    base = tmp_path_factory.getbasetemp()
    shared = base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base
    folder, done = shared / name, shared / f"{name}.json"
    with open(shared / f"{name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file closes, or its holder dies
        if not done.is_file():
            shutil.rmtree(folder, ignore_errors=True)  # a build that died half-way
            result = build(folder)
            done.write_text(json.dumps(result))
    return folder, json.loads(done.read_text())
