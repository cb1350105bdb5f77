"""``study simulate`` (10 simulated participants at once in headless Chromium, against a real
server), then ``fit`` recovers their parameters, and ``report``'s numbers are recomputed here
from ``export``'s CSV, independently."""

from __future__ import annotations

import csv
import json
import math
import os
import statistics
from collections import defaultdict
from pathlib import Path
from typing import Any, cast

import pyarrow.parquet as pq
import pytest
from helpers.once import built_once

from legible_il.errors import UserError
from legible_il.legibility.observer import load_observer
from legible_il.study.config import ExportConfig, FitConfig, ReportConfig, SimulateConfig
from legible_il.study.export import export
from legible_il.study.fit import fit
from legible_il.study.model import NoisyObserver
from legible_il.study.report import report
from legible_il.study.simulate import simulate

CHROMIUM = Path("/usr/bin/chromium")
# Far from the automatic observer's defaults (beta 20, threshold 0.8), so a fit that returned
# them would fail.
TRUE = {"beta": 45.0, "threshold": 0.9, "reaction_time": 0.25, "reaction_sd": 0.05, "noise": 0.01}
# Tolerances. With 10 participants x 8 clips, offline fits of the same simulated observer over
# 40 seeds spread (1 sd, worst): threshold 0.034 (0.063), decision distance 8% (22%),
# reaction time 0.020 s (0.051 s), beta 20% (59%): beta is told from the threshold only
# through the share of wrong names at a pause (legible_il.study.model), so it is the loosest.
# The recorded pauses lag the planned presses by the page's timer (a few ms on a free machine,
# tens of ms on a loaded one): simulate measures that lag per answer, and the reaction time the
# answers hold is the simulated one plus it.
TOLERANCE = {"threshold": 0.08, "decision_distance": 0.30, "reaction_time": 0.07, "beta": 0.65}


@pytest.fixture(scope="module")
def piloted(study_template: Path, tmp_path_factory: pytest.TempPathFactory):
    """The study served on SQLite, taken by 10 simulated participants at once: taken once
    for the run (the workers share it), then copied, so each module has its own to write
    reports into."""
    import shutil

    from legible_il.study.serve import StudyServer

    if not CHROMIUM.exists():
        pytest.skip(f"{CHROMIUM} is missing: scripts/setup.sh installs Debian's chromium")

    def build(folder: Path) -> dict[str, Any]:
        root = folder / "study"
        shutil.copytree(study_template, root)
        with StudyServer(root) as server:
            return simulate(
                SimulateConfig(
                    study=root,
                    url=server.participant_url,
                    participants=10,
                    observer=NoisyObserver(**TRUE),
                    seed=0,
                    timeout=400,
                )
            )

    shared, done = built_once(tmp_path_factory, "piloted", build)
    root = tmp_path_factory.mktemp("piloted") / "study"
    shutil.copytree(shared / "study", root)  # the server has stopped: its database is whole
    return root, done


def test_simulated_participants_take_the_study(piloted):
    _root, done = piloted
    assert done["participants"] == 10 and done["clips_answered"] == 90 and done["simulated"]
    # The page presses when its video reaches the planned moment, never before it.
    assert done["press_lag_s"]["min"] >= 0
    assert done["press_lag_s"]["median"] < 0.25


def test_fit_recovers_the_simulated_observer(piloted, tmp_path):
    root, done = piloted
    with pytest.raises(UserError, match="add --simulated"):
        fit(FitConfig(study=root, output=tmp_path / "people.json", bootstrap=0, progress=False))
    out = tmp_path / "observer.json"
    result = fit(FitConfig(study=root, output=out, simulated=True, bootstrap=8, progress=False))
    est = result["fit"]["estimates"]
    assert result["fit"]["fitted"] == "simulated participants" and result["fit"]["answers"] == 80
    c_true = math.log(TRUE["threshold"] / (1 - TRUE["threshold"])) / TRUE["beta"]
    assert abs(est["threshold"]["value"] - TRUE["threshold"]) <= TOLERANCE["threshold"]
    assert abs(est["decision_distance"]["value"] / c_true - 1) <= TOLERANCE["decision_distance"]
    recorded_reaction = TRUE["reaction_time"] + done["press_lag_s"]["mean"]
    assert abs(est["reaction_time"]["value"] - recorded_reaction) <= TOLERANCE["reaction_time"]
    assert abs(est["beta"]["value"] / TRUE["beta"] - 1) <= TOLERANCE["beta"]
    for name in ("beta", "threshold", "reaction_time"):
        # A percentile interval from a few resamples need not hold the estimate itself (a
        # skewed bootstrap distribution): it must be a real interval, and near it.
        lo, hi = est[name]["ci95"]
        se = est[name]["se"]
        assert lo < hi and se > 0
        assert lo - 2 * se <= est[name]["value"] <= hi + 2 * se
    # The file is the observer config every --observer reads.
    assert result["fit"]["warnings"] == []  # 10 participants, 80 answers: pinned down
    observer = load_observer(out)
    assert observer.to_dict() == pytest.approx(
        {k: est[k]["value"] for k in ("beta", "threshold", "reaction_time")}, rel=1e-5
    )


def _read_csv(path: Path) -> list[dict[str, str]]:
    with path.open() as fh:
        return list(csv.DictReader(fh))


def test_report_numbers_recomputed_from_the_export(piloted, tmp_path):
    root, _ = piloted
    summary = report(ReportConfig(study=root, bootstrap=200))
    assert summary["people"] is None and summary["simulated"]["participants"] == 10
    results = json.loads((root / "results.json").read_text())
    assert results["people"] is None  # simulated participants are never counted as people
    assert "Simulated participants (not people" in (root / "report.md").read_text()
    assert (root / "scores.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"

    export(ExportConfig(study=root, output=tmp_path / "responses.csv"))
    rows = _read_csv(tmp_path / "responses.csv")
    assert len(rows) == 90 and all(r["simulated"] == "True" for r in rows)
    # The page starts each clip before it plays: by the server's clock no answer came back
    # sooner than its pause, and each took at least that long.
    assert all(r["too_soon"] == "False" for r in rows)
    for r in rows:
        assert float(r["elapsed_s"]) + 0.1 >= float(r["t_pause"] or r["t_video"])
    assert all(json.loads(r["simulator"])["beta"] == TRUE["beta"] for r in rows)
    trials = [r for r in rows if r["practice"] == "False" and r["interrupted"] == "False"]
    groups = results["simulated"]
    by_key = {c["key"]: c for c in groups["conditions"]}
    assert len(by_key) == 4
    for key, cond in by_key.items():
        mine = [r for r in trials if r["condition"] == key]
        per_person = defaultdict(list)
        for r in mine:
            per_person[r["participant"]].append(float(r["score"]))
        means = [statistics.fmean(v) for v in per_person.values()]
        assert cond["n_participants"] == len(means) == 10
        assert cond["score"]["mean"] == pytest.approx(statistics.fmean(means))
        assert cond["score"]["sem"] == pytest.approx(
            statistics.stdev(means) / math.sqrt(len(means))
        )
        assert cond["correct_share"] == pytest.approx(
            sum(r["guess"] == "goal" for r in mine) / len(mine)
        )
        paused = [float(r["t_pause"]) for r in mine if r["t_pause"]]
        assert cond["t_pause_s"]["mean"] == pytest.approx(statistics.fmean(paused))
        clips = {r["clip"]: float(r["auto_score"]) for r in mine}
        assert cond["automatic_score"]["mean"] == pytest.approx(statistics.fmean(clips.values()))
        assert cond["guess_agreement"] == pytest.approx(
            sum(r["guess"] == r["auto_guess"] for r in mine) / len(mine)
        )
    # Per clip, and the rank correlation between people's and the automatic observer's scores.
    from scipy.stats import spearmanr

    per_clip = defaultdict(list)
    for r in trials:
        per_clip[r["clip"]].append(float(r["score"]))
    ids = sorted(per_clip)
    human = [statistics.fmean(per_clip[i]) for i in ids]
    auto = [float(next(r["auto_score"] for r in trials if r["clip"] == i)) for i in ids]
    rank = groups["agreement"]["rank"]
    assert rank["clips"] == 8
    assert rank["spearman"] == pytest.approx(float(cast(Any, spearmanr(human, auto)).statistic))
    lo, hi = rank["ci95"]
    assert -1 <= lo <= hi <= 1
    # The Parquet export holds the same rows.
    export(ExportConfig(study=root, output=tmp_path / "responses.parquet"))
    table = pq.read_table(tmp_path / "responses.parquet").to_pylist()
    assert [r["clip"] for r in table] == [r["clip"] for r in rows]
    assert [r["t_pause"] for r in table] == [
        float(r["t_pause"]) if r["t_pause"] else None for r in rows
    ]


def test_simulate_refuses_a_wrong_url(study_template: Path):
    if not os.path.exists(CHROMIUM):
        pytest.skip("no chromium")
    with pytest.raises(UserError, match="participant URL"):
        simulate(SimulateConfig(study=study_template, url="http://127.0.0.1:9/nothing"))
    with pytest.raises(UserError, match="cannot open it"):
        simulate(
            SimulateConfig(study=study_template, url="http://127.0.0.1:9/s/abc/", participants=1)
        )


def test_completed_only_leaves_out_who_did_not_finish(piloted, tmp_path):
    """Caused: report and fit took in participants who left half-way, with no way out."""
    import shutil

    from legible_il.study.folder import load_study
    from legible_il.study.store import Store

    root = tmp_path / "study"
    shutil.copytree(piloted[0], root)
    with Store(load_study(root, check_videos=False)) as store:
        pid = store.create_participant(simulated=True)["participant"]
        for _ in range(3):  # the practice clip and two trials, then gone
            clip = store.state(pid)["clip"]["id"]
            store.start(pid, clip)
            store.answer(pid, clip, t_pause=0.05, letter="A")
    everyone = fit(FitConfig(study=root, output=tmp_path / "a.json", simulated=True, bootstrap=0))
    finished = fit(
        FitConfig(
            study=root, output=tmp_path / "b.json", simulated=True, bootstrap=0, completed_only=True
        )
    )
    assert (everyone["fit"]["participants"], everyone["fit"]["answers"]) == (11, 82)
    assert (finished["fit"]["participants"], finished["fit"]["answers"]) == (10, 80)
    summary = report(ReportConfig(study=root, bootstrap=0, completed_only=True))
    assert summary["simulated"]["participants"] == 10
    results = json.loads((root / "results.json").read_text())
    assert results["excluded"]["unfinished_participants"] == 1
    assert "1 participants who did not finish" in (root / "report.md").read_text()


def test_an_under_determined_fit_is_said_with_its_counts():
    from legible_il.study.fit import fit_warnings

    (warning,) = fit_warnings(participants=2, answers=9, paused=9)
    assert "2 participant(s), 9 answer(s) and 9 paused answer(s)" in warning
    assert "under-determined" in warning
    assert fit_warnings(participants=10, answers=80, paused=60) == []
