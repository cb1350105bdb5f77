"""Tests of legible_il.eval.score: the ``score`` command's function and its input checks."""

from __future__ import annotations

import dataclasses
import json
import math
import pathlib

import numpy as np
import pytest
from numpy.typing import NDArray

from legible_il.errors import UserError
from legible_il.eval.score import ScoreConfig, load_trajectory, score
from legible_il.legibility.episode import score_episode
from legible_il.task.viewpoint import Viewpoint

START = (0.2, 0.0, 0.05)
GOAL = (0.5, 0.0, 0.05)
DISTRACTOR = (0.35, 0.0, 0.05)
FPS = 30.0


def curve_y(n: int = 91, end: tuple[float, float, float] = GOAL) -> NDArray[np.float64]:
    """A reach around the distractor on the table (legible from the top), (n, 3)."""
    tau = np.linspace(0.0, 1.0, n)
    s = (10 * tau**3 - 15 * tau**4 + 6 * tau**5)[:, None]
    start, stop = np.array(START), np.array(end)
    return start + s * (stop - start) + np.sin(np.pi * s) * np.array([0.0, 0.1, 0.0])


def write_csv(path: pathlib.Path, t: NDArray[np.float64], xyz: NDArray[np.float64]) -> None:
    rows = zip(np.asarray(t).tolist(), xyz.tolist(), strict=True)
    lines = ["t,x,y,z", *(f"{a!r},{b!r},{c!r},{d!r}" for a, (b, c, d) in rows)]
    path.write_text("\n".join(lines) + "\n")


def config(path: pathlib.Path, **changes) -> ScoreConfig:
    return dataclasses.replace(
        ScoreConfig(trajectory=path, goal=GOAL, distractor=DISTRACTOR), **changes
    )


@pytest.fixture
def npy(tmp_path: pathlib.Path) -> pathlib.Path:
    path = tmp_path / "reach.npy"
    np.save(path, curve_y())
    return path


# -- results -----------------------------------------------------------------------------------


def test_score_npy_gives_json_ready_results(npy: pathlib.Path, tmp_path: pathlib.Path) -> None:
    result = score(config(npy))
    assert result["trajectory"] == str(npy)
    assert result["n_samples"] == 91
    assert result["duration_s"] == pytest.approx(3.0)
    assert list(result["viewpoints"]) == ["top", "side"]
    top, side = result["viewpoints"]["top"], result["viewpoints"]["side"]
    keys = {
        "pace_fair_score",
        "pace_fair_guess",
        "dragan_legibility",
        "observer_score",
        "t_pause",
        "guess",
        "min_clearance",
        "path_length",
        "time_to_goal",
        "t_video",
        "arrived",
        "samples",
    }
    assert set(top) == keys
    assert result["observer"] == {"beta": 20.0, "threshold": 0.8, "reaction_time": 0.25}
    assert result["clip"] == {"arrival_radius_m": 0.03, "hold_after_arrival_s": 0.5}
    assert top["pace_fair_guess"] == "goal" and 0.0 < top["pace_fair_score"] <= 1.0
    # The curve on the table: the top observer sees it and commits sooner than the side one.
    assert top["dragan_legibility"] > side["dragan_legibility"]
    assert top["observer_score"] > side["observer_score"] > 0.0
    assert top["guess"] == side["guess"] == "goal"
    assert 0.0 < top["t_pause"] < side["t_pause"] < 3.0
    assert top["min_clearance"] == pytest.approx(0.1, abs=1e-3)
    assert side["min_clearance"] == pytest.approx(0.0, abs=1e-9)
    assert top["path_length"] == side["path_length"] > 0.3
    assert 0.0 < top["time_to_goal"] < 3.0
    assert top["arrived"] and top["t_video"] == pytest.approx(top["time_to_goal"] + 0.5)
    # The same numbers as the library, and plain Python types throughout.
    ref = score_episode(curve_y(), GOAL, DISTRACTOR, Viewpoint.top(), 1 / FPS)
    assert top["dragan_legibility"] == pytest.approx(ref.dragan_legibility)
    assert top["observer_score"] == pytest.approx(ref.observer_score)
    assert all(type(v) in (float, str, bool, int) for v in top.values())
    # Round trip through a JSON file that forbids NaN.
    out = tmp_path / "score.json"
    out.write_text(json.dumps(result, allow_nan=False))
    assert json.loads(out.read_text()) == result


def test_score_csv_matches_npy(npy: pathlib.Path, tmp_path: pathlib.Path) -> None:
    xyz = curve_y()
    csv_path = tmp_path / "reach.csv"
    write_csv(csv_path, 10.0 + np.arange(len(xyz)) / FPS, xyz)  # times need not start at 0
    from_npy, from_csv = score(config(npy)), score(config(csv_path))
    assert from_csv["trajectory"] == str(csv_path)
    assert from_csv["n_samples"] == from_npy["n_samples"]
    assert from_csv["duration_s"] == pytest.approx(from_npy["duration_s"])
    for label, want in from_npy["viewpoints"].items():
        got = from_csv["viewpoints"][label]
        assert got["guess"] == want["guess"]
        for key in (
            "dragan_legibility",
            "observer_score",
            "t_pause",
            "min_clearance",
            "path_length",
            "time_to_goal",
        ):
            assert got[key] == pytest.approx(want[key], rel=1e-9), (label, key)


def test_csv_columns_in_any_order_with_extras(tmp_path: pathlib.Path) -> None:
    xyz = curve_y(31)
    path = tmp_path / "reach.csv"
    rows = [" Z , gripper, X,Y,T"]
    rows += [f"{z},1,{x},{y},{i / 10}" for i, (x, y, z) in enumerate(xyz.tolist())]
    path.write_text("\n".join(rows) + "\n\n")  # a trailing blank line is harmless
    loaded, dt = load_trajectory(path)
    np.testing.assert_allclose(loaded, xyz)
    assert dt == pytest.approx(0.1)


def test_csv_with_jittered_times_is_resampled(tmp_path: pathlib.Path) -> None:
    rng = np.random.default_rng(3)
    n = 91
    t = np.arange(n) / FPS + np.r_[0.0, rng.uniform(-0.004, 0.004, n - 2), 0.0]
    xyz = curve_y(n)
    path = tmp_path / "jitter.csv"
    write_csv(path, t, xyz)
    loaded, dt = load_trajectory(path)
    assert len(loaded) == n
    assert dt == pytest.approx(1 / FPS)
    np.testing.assert_allclose(loaded[[0, -1]], xyz[[0, -1]])
    np.testing.assert_allclose(
        loaded, np.stack([np.interp(np.linspace(0, 3, n), t, xyz[:, d]) for d in range(3)], axis=1)
    )
    result = score(config(path))
    want = score_episode(xyz, GOAL, DISTRACTOR, Viewpoint.top(), 1 / FPS).dragan_legibility
    assert result["viewpoints"]["top"]["dragan_legibility"] == pytest.approx(want, abs=0.01)
    # A dropped frame is fine too.
    write_csv(path, np.delete(np.arange(n) / FPS, 40), np.delete(xyz, 40, axis=0))
    loaded, dt = load_trajectory(path)
    assert (len(loaded), dt) == (n, pytest.approx(1 / FPS))


def test_path_ending_at_distractor_and_never_confident(tmp_path: pathlib.Path) -> None:
    # Objects side by side; the reach ends at the distractor: a confident, wrong observer.
    path = tmp_path / "wrong.npy"
    np.save(path, curve_y(end=(0.45, -0.1, 0.05)))
    result = score(
        config(path, goal=(0.45, 0.1, 0.05), distractor=(0.45, -0.1, 0.05), viewpoints=("top",))
    )
    top = result["viewpoints"]["top"]
    assert (top["guess"], top["observer_score"]) == ("distractor", 0.0)
    assert top["t_pause"] is not None
    assert top["time_to_goal"] is None
    # Seen from the side, the y-curve to a point on the x axis never settles: null, not NaN.
    np.save(path, curve_y(end=DISTRACTOR))
    side = score(config(path, viewpoints=("side", "-45,30")))["viewpoints"]
    assert set(side) == {"side", "az-45_el30"}
    assert side["side"]["guess"] is None
    assert side["side"]["t_pause"] is None
    assert side["side"]["observer_score"] == 0.0
    json.dumps(side, allow_nan=False)


def test_fps_sets_npy_clock_and_defaults(npy: pathlib.Path) -> None:
    slow = score(config(npy, fps=10.0, viewpoints=("top",)))
    assert slow["duration_s"] == pytest.approx(9.0)
    fast = score(config(npy, viewpoints=("top",)))
    # The same shape at a third of the speed: the moment the observer is sure scales (its
    # reaction time, 0.25 s, does not), and the pace-fair score stays.
    rt = slow["observer"]["reaction_time"]
    assert slow["viewpoints"]["top"]["t_pause"] - rt == pytest.approx(
        3 * (fast["viewpoints"]["top"]["t_pause"] - rt)
    )
    assert slow["viewpoints"]["top"]["pace_fair_score"] == pytest.approx(
        fast["viewpoints"]["top"]["pace_fair_score"], abs=0.01
    )
    # The clip holds 0.5 s after arrival in seconds, whatever the rate: Eq. 3 on it.
    top = slow["viewpoints"]["top"]
    assert top["t_video"] == pytest.approx(top["time_to_goal"] + 0.5)
    assert top["observer_score"] == pytest.approx(
        (top["t_video"] - top["t_pause"]) / top["t_video"]
    )
    cfg = ScoreConfig(trajectory=npy, goal=GOAL, distractor=DISTRACTOR)
    assert set(score(cfg)["viewpoints"]) == {"top", "side"}  # none given: both named views
    assert (cfg.viewpoints, cfg.fps, cfg.observer) == ((), 30.0, None)
    with pytest.raises(dataclasses.FrozenInstanceError):
        cfg.fps = 10.0  # type: ignore[misc]


# -- bad input ---------------------------------------------------------------------------------


def test_one_viewpoint_as_a_bare_string(npy: pathlib.Path) -> None:
    result = score(config(npy, viewpoints="-45,30"))
    assert list(result["viewpoints"]) == ["az-45_el30"]


def test_npz_archive_named_npy_is_rejected(tmp_path: pathlib.Path) -> None:
    path = tmp_path / "archive.npy"
    with path.open("wb") as fh:
        np.savez(fh, positions=curve_y())
    with pytest.raises(UserError, match=r"archive\.npy: holds an archive, not one array"):
        score(config(path))


def _csv(text: str):
    def make(tmp: pathlib.Path) -> pathlib.Path:
        path = tmp / "bad.csv"
        path.write_text(text)
        return path

    return make


def _npy(array):
    def make(tmp: pathlib.Path) -> pathlib.Path:
        path = tmp / "bad.npy"
        np.save(path, array)
        return path

    return make


def _raw(name: str, data: bytes):
    def make(tmp: pathlib.Path) -> pathlib.Path:
        path = tmp / name
        path.write_bytes(data)
        return path

    return make


GOOD_ROWS = "0,0.2,0,0.05\n0.1,0.3,0,0.05\n0.2,0.4,0,0.05\n"


@pytest.mark.parametrize(
    ("make", "match"),
    [
        (lambda tmp: tmp / "missing.npy", r"missing\.npy: no such file; give the path"),
        (lambda tmp: tmp, r"is not a file; give a \.npy or \.csv"),
        (_raw("reach.txt", b"1 2 3\n"), r"reach\.txt: unknown file type '\.txt'; use \.npy"),
        (_raw("bad.npy", b"not an array"), r"bad\.npy: cannot read it as a NumPy \.npy file"),
        (_npy(np.zeros((10, 2))), r"bad\.npy: has shape \(10, 2\), expected \(T, 3\)"),
        (_npy(np.zeros(3)), r"has shape \(3,\), expected \(T, 3\)"),
        (_npy(np.zeros((1, 3))), r"bad\.npy: has 1 sample\(s\); .* at least 2"),
        (_npy(np.array([[0, 0, 0], [0, np.nan, 0]])), r"bad\.npy: row 1 has y = nan; .* finite"),
        (_npy(np.array([["a", "b", "c"]] * 3)), r"has dtype <U1, not numbers"),
        (_npy(np.array([None] * 6, dtype=object).reshape(2, 3)), r"cannot read it as a NumPy"),
        (_csv(""), r"bad\.csv: is empty; expected a header line t,x,y,z"),
        (_csv("t,x,y\n0,0,0\n1,1,1\n"), r"bad\.csv, line 1: header .* lacks column\(s\) z"),
        (_csv("x,y,z\n0,0,0\n"), r"lacks column\(s\) t; the first line must name"),
        (_csv("t,x,y,z,x\n0,0,0,0,0\n"), r"names column\(s\) x more than once"),
        (
            _csv("t,x,y,z\n" + GOOD_ROWS + "0.3,0.5,oops,0.05\n"),
            r"bad\.csv, line 5: column 'y' is 'oops', not a number",
        ),
        (_csv("t,x,y,z\n" + GOOD_ROWS + "0.3,0.5,0\n"), r"line 5: has 3 cell\(s\) but the header"),
        (_csv("t,x,y,z\n" + GOOD_ROWS + "0.3,nan,0,0.05\n"), r"line 5: x is nan; every time"),
        (_csv("t,x,y,z\n0,0.2,0,0.05\n"), r"bad\.csv: has 1 sample\(s\); .* at least 2 rows"),
        (_csv("t,x,y,z\n"), r"has 0 sample\(s\)"),
        (
            _csv("t,x,y,z\n" + GOOD_ROWS + "0.2,0.5,0,0.05\n"),
            r"line 5: time 0\.2 s does not come after 0\.2 s on line 4; .* strictly increasing",
        ),
        (_csv("t,x,y,z\n" + GOOD_ROWS + "0.1,0.5,0,0.05\n"), r"strictly increasing"),
        (
            _csv("t,x,y,z\n" + GOOD_ROWS + "0.3,0.5,0,0.05\n5,0.6,0,0.05\n"),
            r"line 6: a gap of 4\.7 s .* roughly uniform",
        ),
        (_raw("bad.csv", b"t,x,y,z\n\xff\xfe0,1,2,3\n"), r"bad\.csv: cannot read it as a UTF-8"),
    ],
)
def test_bad_trajectory_files_raise_user_error(make, match: str, tmp_path: pathlib.Path) -> None:
    path = make(tmp_path)
    with pytest.raises(UserError, match=match):
        score(config(path))


@pytest.mark.parametrize(
    ("changes", "match"),
    [
        ({"viewpoints": ("top", "front")}, r"viewpoints: unknown viewpoint 'front': use 'top'"),
        ({"viewpoints": ("0,100",)}, r"viewpoints: viewpoint elevation 100.0 is out of range"),
        ({"viewpoints": ("a,b",)}, r"viewpoints: .* must be two numbers"),
        ({"viewpoints": (90,)}, r"viewpoints: 90 is not text"),
        ({"viewpoints": ("top", " TOP")}, r"viewpoints: ' TOP' is given twice"),
        ({"fps": 0.0}, r"fps is 0\.0; it must be a number > 0"),
        ({"fps": -30.0}, r"fps is -30\.0"),
        ({"fps": math.nan}, r"fps is nan"),
        ({"observer": pathlib.Path("/nonexistent/o.json")}, r"--observer .*: no such file"),
        ({"goal": (0.1, 0.2)}, r"goal is \(0\.1, 0\.2\); give three finite numbers x y z"),
        ({"distractor": (0.1, math.inf, 0.0)}, r"distractor is \(0\.1, inf, 0\.0\)"),
        ({"distractor": GOAL}, r"goal .* and distractor .* are the same point"),
    ],
)
def test_bad_fields_raise_user_error(changes: dict, match: str, npy: pathlib.Path) -> None:
    with pytest.raises(UserError, match=match) as info:
        score(config(npy, **changes))
    # Viewpoint errors come out as UserError only, not as their ValueError subclass.
    assert not isinstance(info.value, ValueError)
