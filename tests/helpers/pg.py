"""A throw-away PostgreSQL cluster for the tests: Debian's postgresql 15 binaries, a temporary
folder, a free port on 127.0.0.1, trust authentication; stopped and removed afterwards."""

from __future__ import annotations

import contextlib
import os
import pwd
import shutil
import socket
import subprocess
import tempfile
from collections.abc import Iterator
from pathlib import Path

BIN = Path("/usr/lib/postgresql/15/bin")


def available() -> str | None:
    """None when a cluster can be started here, else why not."""
    if not (BIN / "initdb").is_file() or not (BIN / "pg_ctl").is_file():
        return (
            f"PostgreSQL is not installed ({BIN}/initdb missing): scripts/setup.sh installs "
            "postgresql"
        )
    if os.geteuid() == 0:
        try:
            pwd.getpwnam("postgres")
        except KeyError:
            return "running as root, and there is no postgres user to run PostgreSQL as"
    return None


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def cluster(fsync: bool = False) -> Iterator[str]:
    """Start a cluster; yield its URL (database ``postgres``, user ``postgres``).

    ``fsync=False`` (tests) skips flushing to disk; benchmarks keep PostgreSQL's default.
    """
    root = Path(tempfile.mkdtemp(prefix="legible-il-pg-"))
    as_user: list[str] = []
    if os.geteuid() == 0:  # PostgreSQL refuses to run as root: run it as its own user
        entry = pwd.getpwnam("postgres")
        os.chown(root, entry.pw_uid, entry.pw_gid)
        as_user = ["runuser", "-u", "postgres", "--"]
    data, port = root / "data", _free_port()

    def run(*cmd: str) -> None:
        subprocess.run([*as_user, *cmd], check=True, capture_output=True, timeout=120)

    try:
        run(str(BIN / "initdb"), "-D", str(data), "-A", "trust", "-U", "postgres", "-E", "UTF8")
        run(
            str(BIN / "pg_ctl"),
            "-D",
            str(data),
            "-l",
            str(root / "log"),
            "-w",
            "-t",
            "60",
            "-o",
            f"-k {root} -p {port} -c listen_addresses=127.0.0.1 "
            f"-c fsync={'on' if fsync else 'off'}",
            "start",
        )
        yield f"postgresql://postgres@127.0.0.1:{port}/postgres"
    finally:
        if (data / "postmaster.pid").exists():
            with contextlib.suppress(subprocess.SubprocessError):
                run(str(BIN / "pg_ctl"), "-D", str(data), "-m", "immediate", "-w", "stop")
        shutil.rmtree(root, ignore_errors=True)
