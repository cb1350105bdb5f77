"""The answers database, through SQLAlchemy: SQLite (WAL) in the study folder by default,
PostgreSQL (psycopg) by URL for a study many people take online at once.

Three tables: ``study_meta`` (which study the database belongs to, and the two URL tokens,
so the links survive a restart), ``participants`` (an anonymous random id, the platform ids
of Prolific if given, whether simulated, the counterbalanced clip order, where they stand)
and ``answers`` (one row per answer). A participant's clip is answered once: the position of
an answer is the number of answers before it and ``(participant, position)`` and
``(participant, clip)`` are unique, so a double submit, even two at once, fails in the
database itself; every answer is committed before the reply, so a closed tab loses nothing
already answered. Every check runs before anything is written: a refused request changes
nothing.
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
    Boolean,
    Float,
    ForeignKey,
    Integer,
    String,
    Text,
    UniqueConstraint,
    create_engine,
    event,
    func,
    inspect,
    select,
)
from sqlalchemy.engine import Engine, make_url
from sqlalchemy.exc import ArgumentError, IntegrityError, NoSuchModuleError, OperationalError
from sqlalchemy.orm import DeclarativeBase, Mapped, Session, mapped_column

from legible_il.errors import LegibleILError, UserError
from legible_il.study.folder import Study
from legible_il.study.order import participant_order

__all__ = [
    "DATABASE_FILE",
    "Store",
    "StoreError",
    "database_url",
    "eq3_score",
    "safe_url",
]

DATABASE_FILE = "responses.db"
"""The default database: SQLite in the study folder."""
PAUSE_TOLERANCE = 0.1
"""Seconds past the video's end a reported pause may lie (the browser's clock granularity)."""


class Base(DeclarativeBase):
    pass


class Meta(Base):
    __tablename__ = "study_meta"
    key: Mapped[str] = mapped_column(String(64), primary_key=True)
    value: Mapped[str] = mapped_column(Text)


class Participant(Base):
    __tablename__ = "participants"
    number: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    """1 for the first to consent: the counterbalancing uses ``number - 1``."""
    id: Mapped[str] = mapped_column(String(32), unique=True, index=True)
    created_at: Mapped[float] = mapped_column(Float)
    simulated: Mapped[bool] = mapped_column(Boolean, default=False)
    simulator: Mapped[str | None] = mapped_column(Text, nullable=True)
    """JSON of a simulated participant's observer parameters."""
    prolific_pid: Mapped[str | None] = mapped_column(String(128), nullable=True, index=True)
    prolific_study_id: Mapped[str | None] = mapped_column(String(128), nullable=True)
    prolific_session_id: Mapped[str | None] = mapped_column(String(128), nullable=True)
    user_agent: Mapped[str | None] = mapped_column(String(512), nullable=True)
    latin_row: Mapped[int] = mapped_column(Integer, default=0)
    order_json: Mapped[str] = mapped_column(Text, default="[]")
    started_position: Mapped[int | None] = mapped_column(Integer, nullable=True)
    """Position of the clip whose video was started and not yet answered."""
    started_at: Mapped[float | None] = mapped_column(Float, nullable=True)
    """When that clip's start reached the server, by the server's clock (time.time())."""
    completed_at: Mapped[float | None] = mapped_column(Float, nullable=True)


class Answer(Base):
    __tablename__ = "answers"
    __table_args__ = (
        UniqueConstraint("participant_number", "position", name="one_answer_per_position"),
        UniqueConstraint("participant_number", "clip_id", name="one_answer_per_clip"),
    )
    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    participant_number: Mapped[int] = mapped_column(ForeignKey("participants.number"), index=True)
    position: Mapped[int] = mapped_column(Integer)
    clip_id: Mapped[str] = mapped_column(String(32))
    practice: Mapped[bool] = mapped_column(Boolean)
    t_pause: Mapped[float | None] = mapped_column(Float, nullable=True)
    """The video's currentTime at the press, s; None: no pause ("not sure")."""
    guess: Mapped[str | None] = mapped_column(String(16), nullable=True)
    """``goal``, ``distractor`` or None."""
    letter: Mapped[str | None] = mapped_column(String(4), nullable=True)
    click_x: Mapped[float | None] = mapped_column(Float, nullable=True)
    click_y: Mapped[float | None] = mapped_column(Float, nullable=True)
    correct: Mapped[bool] = mapped_column(Boolean)
    score: Mapped[float] = mapped_column(Float)
    interrupted: Mapped[bool] = mapped_column(Boolean, default=False)
    """The page was left or reloaded while the clip played: not shown again, not analysed."""
    elapsed: Mapped[float | None] = mapped_column(Float, nullable=True)
    """Seconds from the clip's start to its answer, by the server's clock."""
    too_soon: Mapped[bool | None] = mapped_column(Boolean, nullable=True)
    """The answer came back sooner than its pause (or, for "not sure", the clip) lasts: it
    cannot have been watched. Kept and exported, never analysed."""
    answered_at: Mapped[float] = mapped_column(Float)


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


_READ_ONLY = "legible_il_read_only"


def _sqlite_setup(engine: Engine) -> None:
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
        reading = conn.get_execution_options().get(_READ_ONLY, False)
        conn.exec_driver_sql("BEGIN" if reading else "BEGIN IMMEDIATE")


@dataclass
class _Now:
    """The participant's place in their order."""

    order: list[str]
    answered: int


def _add_missing_columns(engine: Engine) -> None:
    """Bring a database made by an earlier legible-il up to the tables here: ``create_all``
    makes missing tables but never adds a column to one that exists. Every column added
    since is nullable, so the rows already there keep their values and read as unknown."""
    have = inspect(engine)
    for table in Base.metadata.sorted_tables:
        if not have.has_table(table.name):
            continue
        present = {c["name"] for c in have.get_columns(table.name)}
        for column in table.columns:
            if column.name in present:
                continue
            assert column.nullable, f"{table.name}.{column.name} must be nullable to be added"
            kind = column.type.compile(dialect=engine.dialect)
            with engine.begin() as conn:
                conn.exec_driver_sql(
                    f'ALTER TABLE "{table.name}" ADD COLUMN "{column.name}" {kind}'
                )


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
                _sqlite_setup(engine)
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
                _add_missing_columns(engine)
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
        self._reader = engine.execution_options(**{_READ_ONLY: True})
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
