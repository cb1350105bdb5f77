"""The answers database's tables (SQLAlchemy's ORM), and the upgrade of a database an earlier
legible-il made.

Three tables: ``study_meta`` (which study the database belongs to, and the two URL tokens,
so the links survive a restart), ``participants`` (an anonymous random id, the platform ids
of Prolific if given, whether simulated, the counterbalanced clip order, where they stand)
and ``answers`` (one row per answer). A participant's clip is answered once: the position of
an answer is the number of answers before it and ``(participant, position)`` and
``(participant, clip)`` are unique, so a double submit, even two at once, fails in the
database itself.
"""

from __future__ import annotations

from sqlalchemy import Boolean, Float, ForeignKey, Integer, String, Text, UniqueConstraint, inspect
from sqlalchemy.engine import Engine
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column

__all__ = ["Answer", "Base", "Meta", "Participant", "add_missing_columns"]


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


def add_missing_columns(engine: Engine) -> None:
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
