"""``legible-il study export``: every answer, one row each, to CSV or Parquet.

A row is an answer with its participant (anonymous id, Prolific ids, whether simulated and
with which parameters, the Latin-square row) and its clip (condition, t_video, the automatic
observer's score, pause and guess on it). Practice and interrupted answers are included and
marked, so the report's numbers can be recomputed from the file alone.

In CSV, a text cell that a spreadsheet would read as a formula (it begins with ``=``, ``+``,
``-``, ``@``, a tab or a carriage return: OWASP's CSV-injection rule) gets a leading ``'``,
which spreadsheets show as text; a plain number or a viewpoint such as ``-45,30`` is left as
it is. Parquet keeps every value as given.
"""

from __future__ import annotations

import csv
import re
from pathlib import Path
from typing import Any

from legible_il.errors import UserError
from legible_il.study.config import ExportConfig
from legible_il.study.folder import load_study
from legible_il.study.store import Store

__all__ = ["COLUMNS", "export", "neutralised", "write_rows"]

COLUMNS = [
    "participant",
    "participant_number",
    "simulated",
    "simulator",
    "prolific_pid",
    "prolific_study_id",
    "prolific_session_id",
    "latin_row",
    "completed",
    "position",
    "clip",
    "practice",
    "interrupted",
    "too_soon",
    "condition",
    "source",
    "told",
    "watched",
    "t_video",
    "t_pause",
    "guess",
    "correct",
    "score",
    "click_x",
    "click_y",
    "auto_score",
    "auto_t_pause",
    "auto_guess",
    "elapsed_s",
    "answered_at",
]
"""The columns, in order. ``t_pause`` is empty where the clip ended unpaused; ``guess`` is
``goal``, ``distractor`` or empty; ``correct`` and ``score`` are empty for an interrupted
clip (it was not answered). ``elapsed_s`` is the time from the clip's start to the answer by
the server's clock; ``too_soon`` marks an answer that came back sooner than its pause (or the
clip, for "not sure") lasts, which cannot have been watched and is never analysed."""


_FORMULA_START = ("=", "+", "-", "@", "\t", "\r")
_PLAIN = re.compile(r"-?\d+(\.\d+)?(,-?\d+(\.\d+)?)?")  # a number, or AZ,EL


def neutralised(value: Any) -> Any:
    """``value`` as a CSV cell no spreadsheet runs as a formula."""
    if isinstance(value, str) and value.startswith(_FORMULA_START) and not _PLAIN.fullmatch(value):
        return "'" + value
    return value


def write_rows(rows: list[dict[str, Any]], output: Path) -> None:
    """Write the rows as CSV or Parquet, by the file's suffix."""
    suffix = output.suffix.lower()
    if suffix == ".csv":
        with output.open("w", newline="") as fh:
            writer = csv.DictWriter(fh, fieldnames=COLUMNS, extrasaction="ignore")
            writer.writeheader()
            writer.writerows({k: neutralised(v) for k, v in r.items()} for r in rows)
    elif suffix == ".parquet":
        import pyarrow as pa
        import pyarrow.parquet as pq

        types = {
            "participant_number": pa.int64(),
            "latin_row": pa.int64(),
            "position": pa.int64(),
            "simulated": pa.bool_(),
            "completed": pa.bool_(),
            "practice": pa.bool_(),
            "interrupted": pa.bool_(),
            "too_soon": pa.bool_(),
            "correct": pa.bool_(),
            **{
                k: pa.float64()
                for k in (
                    "t_video",
                    "t_pause",
                    "score",
                    "click_x",
                    "click_y",
                    "auto_score",
                    "auto_t_pause",
                    "elapsed_s",
                    "answered_at",
                )
            },
        }
        schema = pa.schema([(c, types.get(c, pa.string())) for c in COLUMNS])
        table = pa.Table.from_pylist([{c: r.get(c) for c in COLUMNS} for r in rows], schema=schema)
        pq.write_table(table, output)
    else:
        raise UserError(f"--output {output}: name a .csv or a .parquet file")


def export(cfg: ExportConfig) -> dict[str, Any]:
    if cfg.output.suffix.lower() not in (".csv", ".parquet"):
        raise UserError(f"--output {cfg.output}: name a .csv or a .parquet file")
    if not cfg.output.parent.is_dir():
        raise UserError(f"--output {cfg.output}: folder {cfg.output.parent} does not exist")
    study = load_study(cfg.study, check_videos=False)
    with Store(study, cfg.database, create=False) as store:
        rows = store.rows()
    write_rows(rows, cfg.output)
    return {
        "output": str(cfg.output),
        "answers": len(rows),
        "participants": len({r["participant"] for r in rows}),
    }
