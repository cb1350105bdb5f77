"""The answers database on real SQLite (WAL, in the study folder) and a real PostgreSQL: an answer
is stored once, in order; a refused request changes nothing; a participant resumes."""

from __future__ import annotations

import sqlite3
import threading

import pytest

from legible_il.errors import UserError
from legible_il.study.database import DATABASE_FILE
from legible_il.study.store import Store, StoreError, eq3_score


@pytest.fixture(params=["sqlite", "postgresql"])
def store(request: pytest.FixtureRequest, study):
    url = None if request.param == "sqlite" else request.getfixturevalue("postgres_db")
    s = Store(study, url).connect()
    yield s
    s.close()


def watched(store: Store, pid: str, clip: str, **answer: object) -> dict:
    """Start the clip, then answer it, as the page does (the server needs the start)."""
    store.start(pid, clip)
    return store.answer(pid, clip, **answer)  # type: ignore[arg-type]


def test_sqlite_is_in_the_study_folder_in_wal_mode(study):
    with Store(study) as s:
        s.create_participant()
    path = study.root / DATABASE_FILE
    assert path.is_file()
    with sqlite3.connect(path) as con:
        assert con.execute("PRAGMA journal_mode").fetchone()[0] == "wal"


def test_answers_in_order_once_each(store: Store):
    state = store.create_participant()
    pid = state["participant"]
    clips = []
    while not state["done"]:
        clip = state["clip"]
        clips.append(clip["id"])
        sure = len(clips) % 3 != 0
        state = watched(
            store, pid, clip["id"], t_pause=0.5 if sure else None, letter="A" if sure else None
        )
    assert state["position"] == state["total"] == len(store.study.clips)
    rows = store.rows()
    assert [r["clip"] for r in rows] == clips
    assert [r["position"] for r in rows] == list(range(len(clips)))
    for r in rows:
        clip = store.study.clip(r["clip"])
        assert clip is not None
        assert r["guess"] == ("" if r["t_pause"] is None else clip.letters["A"])
        assert r["score"] == pytest.approx(
            eq3_score(r["t_pause"], r["guess"] or None, clip.t_video)
        )
    assert rows[0]["practice"] and not any(r["practice"] for r in rows[1:])
    assert all(r["completed"] for r in rows)


def test_refused_requests_change_nothing(store: Store):
    state = store.create_participant()
    pid, first = state["participant"], state["clip"]["id"]
    watched(store, pid, first, t_pause=1.0, letter="B")
    current = store.state(pid)["clip"]
    never = {"t_pause": None, "letter": None, "interrupted": True}
    for kwargs in ({"t_pause": 1.0, "letter": "A"}, never):  # a bot that never pressed Play
        with pytest.raises(StoreError, match="was never started") as err:
            store.answer(pid, current["id"], **kwargs)  # type: ignore[arg-type]
        assert err.value.status == 409
    store.start(pid, current["id"])
    before = store.rows()
    other = next(c.id for c in store.study.trials if c.id != current["id"])
    cases = [
        ((pid, first), {"t_pause": 1.0, "letter": "A"}, 409, "answered already"),  # double submit
        ((pid, other), {"t_pause": 1.0, "letter": "A"}, 409, "not your current clip"),
        (
            (pid, current["id"]),
            {"t_pause": current["duration"] + 1, "letter": "A"},
            422,
            "outside the clip",
        ),
        ((pid, current["id"]), {"t_pause": -0.1, "letter": "A"}, 422, "outside the clip"),
        ((pid, current["id"]), {"t_pause": float("nan"), "letter": "A"}, 422, "outside the clip"),
        ((pid, current["id"]), {"t_pause": 1.0, "letter": "C"}, 422, "choose one of"),
        ((pid, current["id"]), {"t_pause": None, "letter": "A"}, 422, "not sure"),
        (
            (pid, current["id"]),
            {"t_pause": 0.3, "letter": "A", "interrupted": True},
            422,
            "no pause and no choice",
        ),
        (("nobody", current["id"]), {"t_pause": 1.0, "letter": "A"}, 404, "unknown participant"),
    ]
    for args, kwargs, status, message in cases:
        with pytest.raises(StoreError, match=message) as err:
            store.answer(*args, **kwargs)
        assert err.value.status == status
    assert store.rows() == before
    assert store.state(pid)["position"] == 1


def test_two_submits_at_once_store_one(store: Store):
    state = store.create_participant()
    pid, clip = state["participant"], state["clip"]["id"]
    store.start(pid, clip)
    results: list[object] = []
    barrier = threading.Barrier(4)

    def submit() -> None:
        barrier.wait()
        try:
            results.append(store.answer(pid, clip, t_pause=0.7, letter="A"))
        except StoreError as err:
            results.append(err.status)

    threads = [threading.Thread(target=submit) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert sorted(r for r in results if isinstance(r, int)) == [409, 409, 409]
    assert len([r for r in store.rows() if r["participant"] == pid]) == 1


def test_resume_and_interrupted_clip(store: Store):
    pid = store.create_participant()["participant"]
    state = store.state(pid)
    watched(store, pid, state["clip"]["id"], t_pause=0.4, letter="A")
    state = store.state(pid)  # as a reload asks
    assert state["position"] == 1 and not state["clip"]["started"]
    store.start(pid, state["clip"]["id"])
    assert store.state(pid)["clip"]["started"]  # a reload now skips the clip
    after = store.answer(pid, state["clip"]["id"], t_pause=None, letter=None, interrupted=True)
    assert after["position"] == 2
    rows = store.rows()
    # Not answered: no score, neither right nor wrong (the CSV's cells are empty).
    assert rows[-1]["interrupted"] and rows[-1]["score"] is None and rows[-1]["correct"] is None


def test_prolific_ids_are_kept_and_resume(store: Store):
    a = store.create_participant(
        prolific_pid="PID1", prolific_study_id="S1", prolific_session_id="X1"
    )
    watched(store, a["participant"], a["clip"]["id"], t_pause=0.3, letter="A")
    again = store.create_participant(
        prolific_pid="PID1", prolific_study_id="S1", prolific_session_id="X2"
    )
    assert again["participant"] == a["participant"] and again["position"] == 1
    row = store.rows()[0]
    assert (row["prolific_pid"], row["prolific_study_id"], row["prolific_session_id"]) == (
        "PID1",
        "S1",
        "X1",
    )
    other = store.create_participant(prolific_pid="PID2")
    assert other["participant"] != a["participant"]


def test_tokens_are_random_distinct_and_kept(store: Store):
    p, r = store.tokens()
    assert p != r and len(p) >= 20 and len(r) >= 20
    assert store.tokens() == (p, r)


def test_a_database_of_another_study_is_refused(study, store: Store):
    store.create_participant()
    from dataclasses import replace

    other = replace(study, id="another-study")
    with pytest.raises(UserError, match="another study"):
        Store(other, None if store.url.startswith("sqlite") else store.url).connect()
    assert len(store.rows()) == 0 and store.progress()["simulated_participants"] == 0


def test_unreachable_or_absent_databases_are_refused(study):
    with pytest.raises(UserError, match="cannot connect"):
        Store(study, "postgresql://nobody:secret@127.0.0.1:9/none").connect()
    with pytest.raises(UserError) as err:
        Store(study, "postgresql://nobody:secret@127.0.0.1:9/none").connect()
    assert "secret" not in str(err.value)
    with pytest.raises(UserError, match="not a usable database URL"):
        Store(study, "nosuchdb://x").connect()
    with pytest.raises(UserError, match="no answers yet"):
        Store(study, create=False).connect()


def test_an_answer_sooner_than_its_pause_is_flagged_and_never_analysed(store: Store):
    """Caused: ``t_pause`` 1.0 sent at once after the start (a bot that did not watch) was
    stored as a person's answer and scored. The server's clock now measures the time from
    the start to the answer."""
    import time

    from legible_il.study.analysis import analysed_rows

    pid = store.create_participant()["participant"]
    practice = store.state(pid)["clip"]["id"]
    watched(store, pid, practice, t_pause=None, letter=None, interrupted=True)
    first = store.state(pid)["clip"]
    watched(store, pid, first["id"], t_pause=1.0, letter="A")  # at once: too soon
    second = store.state(pid)["clip"]
    store.start(pid, second["id"])
    time.sleep(0.3)  # as long as the pause below, and the tolerance's margin
    store.answer(pid, second["id"], t_pause=0.25, letter="A")
    third = store.state(pid)["clip"]
    watched(store, pid, third["id"], t_pause=None, letter=None)  # "not sure" at once
    rows = {r["clip"]: r for r in store.rows()}
    assert rows[first["id"]]["too_soon"] and rows[first["id"]]["elapsed_s"] < 0.5
    assert not rows[second["id"]]["too_soon"] and rows[second["id"]]["elapsed_s"] >= 0.3
    assert rows[third["id"]]["too_soon"]  # a clip that "ended" before it could have
    assert not rows[practice]["too_soon"]  # an interrupted clip is not an answer at all
    assert [r["clip"] for r in analysed_rows(list(rows.values()), simulated=False)] == [
        second["id"]
    ]


def test_a_database_of_an_earlier_version_gets_the_new_columns(store: Store):
    """``create_all`` never adds a column to a table that exists: a database served by an
    earlier legible-il lacked the start time, and every request failed on it."""
    from sqlalchemy import text

    pid = store.create_participant()["participant"]
    watched(store, pid, store.state(pid)["clip"]["id"], t_pause=0.2, letter="A")
    with store.engine.begin() as conn:  # the tables as the earlier version made them
        conn.execute(text("ALTER TABLE participants DROP COLUMN started_at"))
        conn.execute(text("ALTER TABLE answers DROP COLUMN elapsed"))
        conn.execute(text("ALTER TABLE answers DROP COLUMN too_soon"))
    url = store.url
    store.close()
    with Store(store.study, url) as again:
        (old,) = again.rows()
        assert old["elapsed_s"] is None and old["too_soon"] is False and old["t_pause"] == 0.2
        clip = again.state(pid)["clip"]["id"]
        watched(again, pid, clip, t_pause=None, letter=None, interrupted=True)
        assert [r["position"] for r in again.rows()] == [0, 1]
