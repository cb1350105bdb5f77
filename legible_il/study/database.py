"""Where the answers database is: the study folder's SQLite by default, any SQLAlchemy URL
(``postgresql://`` through psycopg) otherwise; and SQLite's settings: WAL, a full sync per
answer, foreign keys, and writing transactions that take the write lock at their start."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from sqlalchemy import event
from sqlalchemy.engine import Engine, make_url
from sqlalchemy.exc import ArgumentError

__all__ = ["DATABASE_FILE", "READ_ONLY", "database_url", "safe_url", "sqlite_setup"]

DATABASE_FILE = "responses.db"
"""The default database: SQLite in the study folder."""


def database_url(study_root: Path, url: str | None) -> str:
    """The SQLAlchemy URL: the study folder's SQLite by default; ``postgresql://`` via psycopg."""
    if url is None:
        return f"sqlite:///{(study_root / DATABASE_FILE).resolve()}"
    for plain in ("postgresql://", "postgres://"):
        if url.startswith(plain):
            return "postgresql+psycopg://" + url[len(plain) :]
    return url


def safe_url(url: str) -> str:
    """The URL with any password hidden, for messages."""
    try:
        return make_url(url).render_as_string(hide_password=True)
    except ArgumentError:
        return "<unparsable URL>"


READ_ONLY = "legible_il_read_only"
"""The execution option of the store's reading connections (their transactions are deferred)."""


def sqlite_setup(engine: Engine) -> None:
    @event.listens_for(engine, "connect")
    def _connect(dbapi_connection: Any, _record: Any) -> None:
        # SQLAlchemy opens the transactions (below), not the driver.
        dbapi_connection.isolation_level = None
        cursor = dbapi_connection.cursor()
        cursor.execute("PRAGMA journal_mode=WAL")
        cursor.execute("PRAGMA synchronous=FULL")  # an answered clip survives a power cut
        cursor.execute("PRAGMA foreign_keys=ON")
        cursor.execute("PRAGMA busy_timeout=30000")  # another process writing (report, fit)
        cursor.close()

    @event.listens_for(engine, "begin")
    def _begin(conn: Any) -> None:
        # A writing transaction takes the write lock at its start (IMMEDIATE): a
        # read-then-write one never fails to upgrade its lock while another one writes. A
        # reading one is deferred: in WAL mode it waits for nobody.
        reading = conn.get_execution_options().get(READ_ONLY, False)
        conn.exec_driver_sql("BEGIN" if reading else "BEGIN IMMEDIATE")
