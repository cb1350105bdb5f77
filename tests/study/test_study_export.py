"""study export's CSV: a cell a spreadsheet would run as a formula is written as text."""

from __future__ import annotations

import csv

from legible_il.study.export import COLUMNS, write_rows


def test_formula_cells_are_neutralised_and_plain_values_kept(tmp_path):
    evil = '=HYPERLINK("http://evil.example","x")'
    row: dict = dict.fromkeys(COLUMNS)
    row |= {
        "participant": "p1",
        "prolific_pid": evil,
        "prolific_study_id": "+SUM(A1:A9)",
        "prolific_session_id": "@cmd",
        "told": "-45,30",
        "watched": "top",
        "condition": "-bad",
        "t_pause": -0.0,
        "score": 0.25,
    }
    out = tmp_path / "answers.csv"
    write_rows([row], out)
    (read,) = list(csv.DictReader(out.open()))
    assert read["prolific_pid"] == "'" + evil
    assert read["prolific_study_id"] == "'+SUM(A1:A9)"
    assert read["prolific_session_id"] == "'@cmd"
    assert read["condition"] == "'-bad"
    assert read["told"] == "-45,30" and read["watched"] == "top"  # a viewpoint stays itself
    assert read["t_pause"] == "-0.0" and read["score"] == "0.25"  # numbers are not text
    parquet = tmp_path / "answers.parquet"
    write_rows([row], parquet)
    import pyarrow.parquet as pq

    assert pq.read_table(parquet).column("prolific_pid").to_pylist() == [evil]  # as given
