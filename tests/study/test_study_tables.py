"""The tables, and a database made before a column was added brought up to them."""

from sqlalchemy import create_engine, inspect, text

from legible_il.study.tables import Answer, Base, Participant, add_missing_columns


def test_missing_columns_are_added_and_the_rows_keep_their_values(tmp_path):
    engine = create_engine(f"sqlite:///{tmp_path / 'old.db'}")
    Base.metadata.create_all(engine)
    with engine.begin() as conn:  # as an earlier version made them, with a row in it
        conn.execute(text("ALTER TABLE participants DROP COLUMN started_at"))
        conn.execute(
            text(
                "INSERT INTO participants (id, created_at, simulated, latin_row, order_json) "
                "VALUES ('p1', 1.0, 0, 0, '[]')"
            )
        )
    assert "started_at" not in {c["name"] for c in inspect(engine).get_columns("participants")}
    add_missing_columns(engine)
    add_missing_columns(engine)  # nothing left to add: a second call changes nothing
    names = {c["name"] for c in inspect(engine).get_columns(Participant.__tablename__)}
    assert names == {c.name for c in Participant.__table__.columns}
    with engine.connect() as conn:
        row = conn.execute(text("SELECT id, started_at FROM participants")).one()
    assert tuple(row) == ("p1", None)
    assert {c["name"] for c in inspect(engine).get_columns(Answer.__tablename__)} == {
        c.name for c in Answer.__table__.columns
    }
    engine.dispose()
