"""The answers database, through SQLAlchemy: SQLite (WAL) in the study folder by default,
PostgreSQL (psycopg) by URL for a study many people take online at once.

Its tables are :mod:`legible_il.study.tables`' (a clip answered twice, even by two requests
at once, fails in the database itself), its URL and SQLite's settings
:mod:`legible_il.study.database`'s. Every answer is committed before the reply, so a closed
tab loses nothing already answered. Every check runs before anything is written: a refused
request changes nothing.
"""

from __future__ import annotations

import contextlib
import json
import math
import secrets
import threading
import time
import uuid
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from sqlalchemy import (
    create_engine,
    func,
    inspect,
    select,
)
from sqlalchemy.engine import Engine, make_url
from sqlalchemy.exc import ArgumentError, IntegrityError, NoSuchModuleError, OperationalError
from sqlalchemy.orm import Session

from legible_il.errors import LegibleILError, UserError
from legible_il.study.database import READ_ONLY, database_url, safe_url, sqlite_setup
from legible_il.study.folder import Study
from legible_il.study.order import participant_order
from legible_il.study.tables import Answer, Base, Meta, Participant, add_missing_columns

__all__ = ["Store", "StoreError", "eq3_score"]

PAUSE_TOLERANCE = 0.1
"""Seconds past the video's end a reported pause may lie (the browser's clock granularity)."""


class StoreError(LegibleILError):
    """A refused request: ``status`` is its HTTP status (404, 409, 422)."""

    def __init__(self, status: int, message: str) -> None:
        super().__init__(message)
        self.status = status
        self.message = message


def eq3_score(t_pause: float | None, guess: str | None, t_video: float) -> float:
    """Eq. 3: ``(t_video - t_pause) / t_video`` for a right guess; 0 if wrong or never paused."""
    if t_pause is None or guess != "goal":
        return 0.0
    return min(1.0, max(0.0, (t_video - t_pause) / t_video))


@dataclass
class _Now:
    """The participant's place in their order."""

    order: list[str]
    answered: int


class Store:
    """The answers of one study in one database. ``connect()`` opens it; ``close()`` ends."""

    def __init__(self, study: Study, url: str | None = None, *, create: bool = True) -> None:
        self.study = study
        self.url = database_url(study.root, url)
        self.create = create
        """Make the database and its tables if missing (serve); False: they must exist
        (report, export, fit)."""
        self._engine: Engine | None = None
        self._reader: Engine | None = None
        # SQLite has one writer at a time: this process's writers queue here, in order,
        # rather than spin on the file lock (other processes still wait on the busy timeout).
        self._write_lock: threading.Lock | None = None

    # -- lifetime -------------------------------------------------------------------------

    def connect(self) -> Store:
        """Open the database, make the tables, bind it to this study.

        Raises:
            UserError: for a URL that names no usable database, one that cannot be reached,
                or one that holds another study's answers.
        """
        shown = safe_url(self.url)
        try:
            parsed = make_url(self.url)
            sqlite = parsed.get_backend_name() == "sqlite"
            if sqlite and not self.create and not Path(parsed.database or "").is_file():
                raise UserError(
                    f"--database {shown}: no such database, so no answers yet; serve the study "
                    "(legible-il study serve) and collect some first"
                )
            if sqlite:
                engine = create_engine(self.url, connect_args={"check_same_thread": False})
                sqlite_setup(engine)
            else:
                engine = create_engine(
                    self.url,
                    pool_size=10,
                    max_overflow=30,
                    pool_pre_ping=True,
                    connect_args={"connect_timeout": 10}
                    if make_url(self.url).get_backend_name() == "postgresql"
                    else {},
                )
        except (ArgumentError, NoSuchModuleError, ValueError) as err:
            raise UserError(
                f"--database {shown}: not a usable database URL ({err}); give sqlite:///FILE "
                "or postgresql://user:password@host/db"
            ) from None
        try:
            if self.create:
                Base.metadata.create_all(engine)
                add_missing_columns(engine)
            elif not inspect(engine).has_table(Answer.__tablename__):
                raise UserError(
                    f"--database {shown} holds no study answers (no {Answer.__tablename__} "
                    "table); give the database the study was served with"
                )
            with Session(engine) as s, s.begin():
                found = s.get(Meta, "study_id")
                if found is None and not self.create:
                    raise UserError(f"--database {shown} belongs to no study")
                if found is None:
                    s.add(Meta(key="study_id", value=self.study.id))
                elif found.value != self.study.id:
                    raise UserError(
                        f"--database {shown} holds the answers of another study (id "
                        f"{found.value}, this one is {self.study.id}); give a database of its own"
                    )
        except OperationalError as err:
            engine.dispose()
            reason = str(err.orig).strip().splitlines()[0] if err.orig else str(err)
            raise UserError(f"--database {shown}: cannot connect ({reason})") from None
        except BaseException:
            engine.dispose()
            raise
        self._engine = engine
        self._reader = engine.execution_options(**{READ_ONLY: True})
        self._write_lock = threading.Lock() if sqlite else None
        return self

    def close(self) -> None:
        if self._engine is not None:
            self._engine.dispose()
            self._engine = None
            self._reader = None

    def __enter__(self) -> Store:
        return self.connect()

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def engine(self) -> Engine:
        if self._engine is None:
            raise RuntimeError("Store.connect() first")
        return self._engine

    @contextlib.contextmanager
    def _write(self) -> Iterator[Session]:
        """A writing transaction, committed at the end (rolled back on an error)."""
        lock = self._write_lock or contextlib.nullcontext()
        with lock, Session(self.engine, expire_on_commit=False) as s, s.begin():
            yield s

    @contextlib.contextmanager
    def _read(self) -> Iterator[Session]:
        """A reading transaction."""
        if self._reader is None:
            raise RuntimeError("Store.connect() first")
        with Session(self._reader, expire_on_commit=False) as s, s.begin():
            yield s

    # -- tokens ---------------------------------------------------------------------------

    def tokens(self) -> tuple[str, str]:
        """The participant and the results URL tokens, made on first use and kept."""
        out = []
        with self._write() as s:
            for key in ("participant_token", "results_token"):
                row = s.get(Meta, key)
                if row is None:
                    row = Meta(key=key, value=secrets.token_urlsafe(18))
                    s.add(row)
                out.append(row.value)
        return out[0], out[1]

    # -- participants ---------------------------------------------------------------------

    def _participant(self, s: Session, pid: str) -> Participant:
        row = s.scalar(select(Participant).where(Participant.id == pid))
        if row is None:
            raise StoreError(
                404, "unknown participant: this page's saved progress is not in the study"
            )
        return row

    def _now(self, s: Session, row: Participant) -> _Now:
        answered = s.scalar(
            select(func.count()).select_from(Answer).where(Answer.participant_number == row.number)
        )
        return _Now(order=json.loads(row.order_json), answered=int(answered or 0))

    def _state(self, row: Participant, now: _Now) -> dict[str, Any]:
        n_practice = len(self.study.practice)
        total = len(now.order)
        state: dict[str, Any] = {
            "participant": row.id,
            "position": now.answered,
            "total": total,
            "practice_total": n_practice,
            "done": now.answered >= total,
            "clip": None,
        }
        if not state["done"]:
            clip = self.study.clip(now.order[now.answered])
            assert clip is not None
            state["clip"] = {
                "id": clip.id,
                "practice": clip.practice,
                "number": now.answered + 1 - (0 if clip.practice else n_practice),
                "of": n_practice if clip.practice else total - n_practice,
                "video": f"clips/{clip.id}.mp4",
                "width": clip.width,
                "height": clip.height,
                "duration": clip.duration,
                "objects": [
                    {"letter": letter, "box": clip.boxes[obj]}
                    for letter, obj in sorted(clip.letters.items())
                ],
                "started": row.started_position == now.answered,
            }
        return state

    def create_participant(
        self,
        *,
        simulated: bool = False,
        simulator: dict[str, Any] | None = None,
        prolific_pid: str | None = None,
        prolific_study_id: str | None = None,
        prolific_session_id: str | None = None,
        user_agent: str | None = None,
    ) -> dict[str, Any]:
        """A new participant (or, for a Prolific id already here, that participant: a return
        from the platform in another browser resumes); their state."""
        with self._write() as s:
            if prolific_pid:
                found = s.scalar(
                    select(Participant).where(
                        Participant.prolific_pid == prolific_pid, Participant.simulated == simulated
                    )
                )
                if found is not None:
                    return self._state(found, self._now(s, found))
            pid = uuid.uuid4().hex
            row = Participant(
                id=pid,
                created_at=time.time(),
                simulated=simulated,
                simulator=json.dumps(simulator) if simulator is not None else None,
                prolific_pid=prolific_pid,
                prolific_study_id=prolific_study_id,
                prolific_session_id=prolific_session_id,
                user_agent=(user_agent or "")[:512] or None,
            )
            s.add(row)
            s.flush()  # gives the number, which picks the Latin-square row
            order, latin_row = participant_order(self.study, row.number - 1, pid)
            row.order_json = json.dumps(order)
            row.latin_row = latin_row
            return self._state(row, _Now(order=order, answered=0))

    def state(self, pid: str) -> dict[str, Any]:
        with self._read() as s:
            row = self._participant(s, pid)
            return self._state(row, self._now(s, row))

    def start(self, pid: str, clip_id: str) -> dict[str, Any]:
        """Note that the participant's current clip started playing (a reload then skips it)."""
        with self._write() as s:
            row = self._participant(s, pid)
            now = self._now(s, row)
            self._current(now, clip_id)
            row.started_position = now.answered
            row.started_at = time.time()
            return self._state(row, now)

    def _current(self, now: _Now, clip_id: str) -> None:
        if now.answered >= len(now.order):
            raise StoreError(409, "the study is finished: no clip is waiting for an answer")
        if clip_id in now.order[: now.answered]:
            raise StoreError(409, "this clip is answered already; an answer cannot be changed")
        if clip_id != now.order[now.answered]:
            raise StoreError(
                409, f"clip {clip_id!r} is not your current clip (number {now.answered + 1})"
            )

    def answer(
        self,
        pid: str,
        clip_id: str,
        *,
        t_pause: float | None,
        letter: str | None,
        click: tuple[float, float] | None = None,
        interrupted: bool = False,
    ) -> dict[str, Any]:
        """Store the answer to the participant's current clip; return their next state.

        Raises:
            StoreError: 404 unknown participant; 409 not their current clip or answered
                already; 422 a pause outside the clip, or a choice that does not fit it.
        """
        with self._write() as s:
            row = self._participant(s, pid)
            now = self._now(s, row)
            self._current(now, clip_id)
            clip = self.study.clip(clip_id)
            assert clip is not None
            guess: str | None = None
            if row.started_position != now.answered:
                raise StoreError(
                    409,
                    f"clip {clip_id!r} was never started: an answer is taken only for a clip "
                    "whose start the server recorded (press Play first)",
                )
            if interrupted:
                if t_pause is not None or letter is not None:
                    raise StoreError(422, "an interrupted clip has no pause and no choice")
            elif t_pause is not None:
                if not (
                    math.isfinite(t_pause) and 0.0 <= t_pause <= clip.duration + PAUSE_TOLERANCE
                ):
                    raise StoreError(
                        422,
                        f"t_pause {t_pause} s is outside the clip (0 to {clip.duration:.3f} s)",
                    )
                if letter not in clip.letters:
                    raise StoreError(
                        422, f"choose one of the objects {', '.join(sorted(clip.letters))}"
                    )
                guess = clip.letters[letter]
            elif letter is not None:
                raise StoreError(422, "a clip that ended without a pause is answered 'not sure'")
            score = eq3_score(t_pause, guess, clip.t_video)
            answered_at = time.time()
            elapsed = None if row.started_at is None else answered_at - row.started_at
            watched = clip.duration if t_pause is None else t_pause  # what it must have lasted
            too_soon = (
                not interrupted and elapsed is not None and elapsed + PAUSE_TOLERANCE < watched
            )
            s.add(
                Answer(
                    participant_number=row.number,
                    position=now.answered,
                    clip_id=clip_id,
                    practice=clip.practice,
                    t_pause=t_pause,
                    guess=guess,
                    letter=letter,
                    click_x=None if click is None else float(click[0]),
                    click_y=None if click is None else float(click[1]),
                    correct=guess == "goal" and t_pause is not None,
                    score=score,
                    interrupted=interrupted,
                    elapsed=elapsed,
                    too_soon=too_soon,
                    answered_at=answered_at,
                )
            )
            row.started_position = None
            row.started_at = None
            now.answered += 1
            if now.answered >= len(now.order):
                row.completed_at = time.time()
            try:
                s.flush()
            except IntegrityError:
                raise StoreError(
                    409, "this clip is answered already; an answer cannot be changed"
                ) from None
            return self._state(row, now)

    # -- reading --------------------------------------------------------------------------

    def rows(self) -> list[dict[str, Any]]:
        """Every answer with its participant and clip: the rows of ``study export``."""
        with self._read() as s:
            result = s.execute(
                select(Answer, Participant)
                .join(Participant, Answer.participant_number == Participant.number)
                .order_by(Participant.number, Answer.position)
            ).all()
        out = []
        for a, p in result:
            clip = self.study.clip(a.clip_id)
            auto = clip.automatic if clip is not None else {}
            out.append(
                {
                    "participant": p.id,
                    "participant_number": p.number,
                    "simulated": bool(p.simulated),
                    "simulator": p.simulator or "",
                    "prolific_pid": p.prolific_pid or "",
                    "prolific_study_id": p.prolific_study_id or "",
                    "prolific_session_id": p.prolific_session_id or "",
                    "latin_row": p.latin_row,
                    "completed": p.completed_at is not None,
                    "position": a.position,
                    "clip": a.clip_id,
                    "practice": bool(a.practice),
                    "interrupted": bool(a.interrupted),
                    "too_soon": bool(a.too_soon),
                    "condition": clip.condition if clip else "",
                    "source": clip.source if clip else "",
                    "told": clip.told if clip else "",
                    "watched": clip.watched if clip else "",
                    "t_video": clip.t_video if clip else None,
                    "t_pause": a.t_pause,
                    "guess": a.guess or "",
                    # An interrupted clip was not answered: no score, not right or wrong.
                    "correct": None if a.interrupted else bool(a.correct),
                    "score": None if a.interrupted else a.score,
                    "click_x": a.click_x,
                    "click_y": a.click_y,
                    "auto_score": auto.get("score"),
                    "auto_t_pause": auto.get("t_pause"),
                    "auto_guess": auto.get("guess") or "",
                    "elapsed_s": a.elapsed,
                    "answered_at": a.answered_at,
                }
            )
        return out

    def progress(self) -> dict[str, Any]:
        """Counts for the results page."""
        with self._read() as s:
            people = s.scalar(
                select(func.count()).select_from(Participant).where(~Participant.simulated)
            )
            sims = s.scalar(
                select(func.count()).select_from(Participant).where(Participant.simulated)
            )
            done = s.scalar(
                select(func.count())
                .select_from(Participant)
                .where(Participant.completed_at.is_not(None))
            )
            answers = s.scalar(select(func.count()).select_from(Answer))
        return {
            "participants": int(people or 0),
            "simulated_participants": int(sims or 0),
            "completed": int(done or 0),
            "answers": int(answers or 0),
        }
