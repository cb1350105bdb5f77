"""Where the answers database is, and its URL as messages show it."""

from pathlib import Path

from legible_il.study.database import DATABASE_FILE, database_url, safe_url


def test_the_default_is_sqlite_in_the_study_folder_and_postgres_goes_through_psycopg(tmp_path):
    url = database_url(tmp_path, None)
    assert url == f"sqlite:///{(tmp_path / DATABASE_FILE).resolve()}"
    assert Path(url.removeprefix("sqlite:///")).parent == tmp_path.resolve()
    for plain in ("postgresql://u:p@h/db", "postgres://u:p@h/db"):
        assert database_url(tmp_path, plain) == "postgresql+psycopg://u:p@h/db"
    assert database_url(tmp_path, "sqlite:////elsewhere.db") == "sqlite:////elsewhere.db"


def test_a_password_never_reaches_a_message():
    shown = safe_url("postgresql+psycopg://alice:s3cret@db.example/study")
    assert "s3cret" not in shown and "alice" in shown and "db.example/study" in shown
    assert safe_url("not a url") == "<unparsable URL>"
