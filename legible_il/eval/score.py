"""The ``score`` command as a plain function: legibility of one recorded trajectory.

:func:`score` reads a trajectory file, scores it from each requested viewpoint with
:func:`legible_il.legibility.metrics.score_trajectories` and returns a JSON-ready dict. Every
problem with the input raises :class:`legible_il.errors.UserError` naming the file or field,
what is wrong and how to fix it.
"""

from __future__ import annotations

import csv
import math
import pathlib
from typing import Any

import numpy as np
from numpy.typing import NDArray

from legible_il.errors import UserError
from legible_il.eval.config import ScoreConfig
from legible_il.legibility.clip import ARRIVAL_RADIUS, HOLD_AFTER_ARRIVAL
from legible_il.legibility.episode import score_episode
from legible_il.legibility.observer import load_observer
from legible_il.task.viewpoint import Viewpoint, ViewpointError

__all__ = ["CSV_COLUMNS", "MAX_STEP_RATIO", "ScoreConfig", "load_trajectory", "score"]

CSV_COLUMNS = ("t", "x", "y", "z")
"""Columns a ``.csv`` trajectory must have (in any order; other columns are ignored)."""
MAX_STEP_RATIO = 5.0
"""Largest step between ``.csv`` times, as a multiple of the median step, that is resampled.

Jitter and a few dropped frames are fine; a longer gap means the path across it is unknown,
and straight-line interpolation would invent it.
"""
_UNIFORM_RTOL = 1e-6
DEFAULT_VIEWPOINTS = ("top", "side")
"""Viewpoints scored when none are given."""


# -- loading ---------------------------------------------------------------------------------


def _load_npy(path: pathlib.Path, fps: float) -> tuple[NDArray[np.float64], float]:
    try:
        raw = np.load(path, allow_pickle=False)
    except (OSError, ValueError, EOFError) as exc:
        raise UserError(
            f"trajectory {path}: cannot read it as a NumPy .npy file ({exc}); save the path with "
            "numpy.save(path, positions) where positions has shape (T, 3)"
        ) from None
    if not isinstance(raw, np.ndarray):  # an .npz archive loads as a mapping
        raw.close()
        raise UserError(
            f"trajectory {path}: holds an archive, not one array; save a single (T, 3) array "
            "with numpy.save"
        )
    if not (np.issubdtype(raw.dtype, np.integer) or np.issubdtype(raw.dtype, np.floating)):
        raise UserError(
            f"trajectory {path}: has dtype {raw.dtype}, not numbers; save float positions in "
            "metres, shape (T, 3)"
        )
    if raw.ndim != 2 or raw.shape[1] != 3:
        raise UserError(
            f"trajectory {path}: has shape {raw.shape}, expected (T, 3): one row (x, y, z) in "
            "metres per sample"
        )
    return raw.astype(np.float64), 1.0 / fps


def _parse_float(path: pathlib.Path, line: int, column: str, text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise UserError(
            f"trajectory {path}, line {line}: column {column!r} is {text!r}, not a number; "
            "every t, x, y, z cell must be a number"
        ) from None


def _load_csv(path: pathlib.Path) -> tuple[NDArray[np.float64], float]:
    try:
        # utf-8-sig: spreadsheets often start the file with a byte-order mark.
        with path.open(newline="", encoding="utf-8-sig") as fh:
            reader = csv.reader(fh)
            # Keep each row's line number in the file, for messages that point at it.
            rows = [(reader.line_num, r) for r in reader if any(cell.strip() for cell in r)]
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise UserError(
            f"trajectory {path}: cannot read it as a UTF-8 CSV file ({exc}); write a text file "
            "with a header line t,x,y,z and one row per sample"
        ) from None
    if not rows:
        raise UserError(f"trajectory {path}: is empty; expected a header line t,x,y,z and rows")
    header_line, header_row = rows[0]
    header = [cell.strip().lower() for cell in header_row]
    missing = [c for c in CSV_COLUMNS if c not in header]
    if missing:
        raise UserError(
            f"trajectory {path}, line {header_line}: header {header_row} lacks column(s) "
            f"{', '.join(missing)}; the first line must name the columns t,x,y,z (time in "
            "seconds, position in metres)"
        )
    dupes = sorted({c for c in CSV_COLUMNS if header.count(c) > 1})
    if dupes:
        raise UserError(
            f"trajectory {path}, line {header_line}: header {header_row} names column(s) "
            f"{', '.join(dupes)} more than once; keep one of each of t,x,y,z"
        )
    index = [header.index(c) for c in CSV_COLUMNS]
    lines = np.array([line for line, _ in rows[1:]], dtype=np.int64)
    data = np.empty((len(rows) - 1, 4))
    for i, (line, row) in enumerate(rows[1:]):
        if len(row) != len(header):
            raise UserError(
                f"trajectory {path}, line {line}: has {len(row)} cell(s) but the header has "
                f"{len(header)}; every row needs one value per column"
            )
        for j, (col, idx) in enumerate(zip(CSV_COLUMNS, index, strict=True)):
            data[i, j] = _parse_float(path, line, col, row[idx])
    bad = ~np.isfinite(data)
    if bad.any():
        r, c = (int(v) for v in np.argwhere(bad)[0])
        raise UserError(
            f"trajectory {path}, line {lines[r]}: {CSV_COLUMNS[c]} is {data[r, c]}; every time "
            "and position must be a finite number (drop or fill in the missing samples)"
        )
    if len(data) < 2:
        raise UserError(
            f"trajectory {path}: has {len(data)} sample(s); a trajectory needs at least 2 rows"
        )
    return _uniform(path, data[:, 0], data[:, 1:], lines)


def _uniform(
    path: pathlib.Path, t: NDArray[np.float64], xyz: NDArray[np.float64], lines: NDArray[np.int64]
) -> tuple[NDArray[np.float64], float]:
    """Positions on a uniform time grid and its step; resampled when the times are not uniform."""
    step = np.diff(t)
    if (step <= 0).any():
        i = int(np.argmax(step <= 0))
        raise UserError(
            f"trajectory {path}, line {lines[i + 1]}: time {t[i + 1]:g} s does not come after "
            f"{t[i]:g} s on line {lines[i]}; times in column t must be strictly increasing "
            "(sort the rows or remove duplicates)"
        )
    median = float(np.median(step))
    if step.max() > MAX_STEP_RATIO * median:
        i = int(np.argmax(step))
        raise UserError(
            f"trajectory {path}, line {lines[i + 1]}: a gap of {step[i]:g} s after time "
            f"{t[i]:g} s, over {MAX_STEP_RATIO:g} times the median step of {median:g} s; the "
            "times must be roughly uniform: record without dropouts or split the file at the gap"
        )
    if np.allclose(step, median, rtol=_UNIFORM_RTOL, atol=0.0):
        return xyz, median
    # Resample at about the median rate, keeping both ends: scores assume a uniform clock.
    duration = float(t[-1] - t[0])
    n = max(2, round(duration / median) + 1)  # <= MAX_STEP_RATIO * len(t): bounded
    grid = np.linspace(t[0], t[-1], n)
    out = np.stack([np.interp(grid, t, xyz[:, d]) for d in range(3)], axis=1)
    return out, duration / (n - 1)


def load_trajectory(path: pathlib.Path, fps: float = 30.0) -> tuple[NDArray[np.float64], float]:
    """Read a ``.npy`` or ``.csv`` trajectory: (T, 3) positions on a uniform clock, and its dt.

    ``.npy`` samples are ``1 / fps`` apart; ``.csv`` times come from column t and are resampled
    onto a uniform grid (np.interp, at about the median rate) when not exactly uniform.

    Raises:
        UserError: naming the file, the problem and the fix.
    """
    path = pathlib.Path(path)
    if not path.exists():
        raise UserError(
            f"trajectory {path}: no such file; give the path to a .npy (T, 3) or .csv "
            "(t,x,y,z) trajectory"
        )
    if not path.is_file():
        raise UserError(f"trajectory {path}: is not a file; give a .npy or .csv trajectory file")
    suffix = path.suffix.lower()
    if suffix == ".npy":
        xyz, dt = _load_npy(path, fps)
        bad = ~np.isfinite(xyz)
        if bad.any():
            r, c = (int(v) for v in np.argwhere(bad)[0])
            raise UserError(
                f"trajectory {path}: row {r} has {'xyz'[c]} = {xyz[r, c]}; every position must "
                "be a finite number of metres (drop or fill in the missing samples)"
            )
        if len(xyz) < 2:
            raise UserError(
                f"trajectory {path}: has {len(xyz)} sample(s); a trajectory needs at least 2"
            )
        return xyz, dt
    if suffix == ".csv":
        return _load_csv(path)
    raise UserError(
        f"trajectory {path}: unknown file type {path.suffix or '(none)'!r}; use .npy (an array "
        "of shape (T, 3)) or .csv (header t,x,y,z)"
    )


# -- configuration ---------------------------------------------------------------------------


def _point(field: str, value: Any) -> NDArray[np.float64]:
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        arr = None
    if arr is None or arr.shape != (3,) or not np.isfinite(arr).all():
        raise UserError(f"{field} is {value!r}; give three finite numbers x y z in metres")
    return arr


def _positive(field: str, value: Any, fix: str) -> float:
    try:
        out = float(value)
    except (TypeError, ValueError):
        out = math.nan
    if not (math.isfinite(out) and out > 0):
        raise UserError(f"{field} is {value!r}; it must be a number > 0 ({fix})")
    return out


def _viewpoints(given: tuple[Viewpoint | str, ...]) -> list[Viewpoint]:
    """The command line gives viewpoints; a caller in Python may give their text."""
    out: list[Viewpoint] = []
    for text in given:
        if isinstance(text, Viewpoint):
            vp = text
        elif not isinstance(text, str):
            raise UserError(f"viewpoints: {text!r} is not text; use 'top', 'side' or 'AZ,EL'")
        else:
            try:
                vp = Viewpoint.parse(text)
            except ViewpointError as exc:
                raise UserError(f"viewpoints: {exc}") from None
        if any(v.label == vp.label for v in out):
            shown = text if isinstance(text, str) else str(vp)
            raise UserError(f"viewpoints: {shown!r} is given twice; list each viewpoint once")
        out.append(vp)
    return out


# -- the command -----------------------------------------------------------------------------


def score(cfg: ScoreConfig) -> dict[str, Any]:
    """Score ``cfg.trajectory`` from each viewpoint; a JSON-ready dict (null, never NaN).

    Returns ``{"trajectory", "n_samples", "duration_s", "observer", "clip", "viewpoints":
    {label: {...}}}``, where ``n_samples`` counts the samples read (after resampling a
    non-uniform ``.csv``), ``observer`` the observer's parameters and ``clip`` the clip rule.
    Each viewpoint holds what :meth:`EpisodeLegibility.to_dict` gives for the clip watched:
    ``observer_score``, ``t_pause`` (seconds or None), ``guess`` ("goal", "distractor" or
    None), ``dragan_legibility``, ``min_clearance`` (image plane, metres), ``path_length``
    (3D, metres, of the clip), ``t_video``, ``arrived``, ``time_to_goal`` (seconds or None)
    and ``samples`` (in the clip).

    Raises:
        UserError: for a missing or malformed file or an invalid field, naming it and the fix.
    """
    fps = _positive("fps", cfg.fps, "samples per second of the .npy trajectory, e.g. 30")
    observer = load_observer(cfg.observer)
    goal = _point("goal", cfg.goal)
    distractor = _point("distractor", cfg.distractor)
    if np.linalg.norm(goal - distractor) < 1e-6:
        raise UserError(
            f"goal {cfg.goal} and distractor {cfg.distractor} are the same point; give the two "
            "objects' distinct positions"
        )
    # One bare string is one viewpoint, not a sequence of one-letter ones.
    texts = (cfg.viewpoints,) if isinstance(cfg.viewpoints, str) else tuple(cfg.viewpoints)
    texts = texts or DEFAULT_VIEWPOINTS
    viewpoints = _viewpoints(texts)
    xyz, dt = load_trajectory(cfg.trajectory, fps)

    per_view = {
        vp.label: score_episode(xyz, goal, distractor, vp, dt, observer).to_dict()
        for vp in viewpoints
    }
    return {
        "trajectory": str(cfg.trajectory),
        "n_samples": len(xyz),
        "duration_s": dt * (len(xyz) - 1),
        "observer": observer.to_dict(),
        "clip": {"arrival_radius_m": ARRIVAL_RADIUS, "hold_after_arrival_s": HOLD_AFTER_ARRIVAL},
        "viewpoints": per_view,
    }
