"""legible-il rl sweep on a real local Ray: two tiny trials, one run folder each, resumed
after a kill -9 (only the unfinished trial runs again), the summary; bad input refused. (The
spec file on its own: test_sweep_spec.py.)"""

import json
import os
import signal
import socket
import subprocess
import sys
import time

import pytest
import yaml
from helpers.sweep import TINY_BASE, TINY_EVAL, write_spec

from legible_il.errors import UserError
from legible_il.rl.config import RLSweepConfig
from legible_il.sweep.runner import sweep

CLI = [sys.executable, "-m", "legible_il.cli"]


def cli(*args, timeout=120):
    env = {**os.environ, "MUJOCO_GL": "egl"}
    return subprocess.run([*CLI, *args], capture_output=True, text=True, timeout=timeout, env=env)


def stamps(folder):
    """mtime_ns of every file under ``folder`` (what a rerun must leave alone)."""
    return {
        str(p.relative_to(folder)): p.stat().st_mtime_ns for p in folder.rglob("*") if p.is_file()
    }


def test_sweep_resumes_after_kill_and_summarises(tmp_path):
    spec = write_spec(tmp_path / "spec.yaml")
    out = tmp_path / "sweep"
    trials = out / "trials"
    first, second = trials / "bonus10__seed0", trials / "bonus30__seed0"
    # One trial at a time, killed (the driver and the Ray it started: its process group)
    # as soon as the first trial's done.json exists.
    proc = subprocess.Popen(
        [*CLI, "rl", "sweep", str(spec), "--output", str(out), "--max-concurrent", "1"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        env={**os.environ, "MUJOCO_GL": "egl"},
        start_new_session=True,
    )
    try:
        deadline = time.monotonic() + 300
        while not (first / "done.json").is_file():
            assert proc.poll() is None, proc.stderr.read().decode()  # type: ignore[union-attr]
            assert time.monotonic() < deadline, "the first trial never finished"
            time.sleep(0.1)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    assert not (second / "done.json").exists()
    assert not (out / "summary.md").exists()
    before = stamps(first)

    assert sweep(RLSweepConfig(spec=spec, output=out, progress=False)) == out.resolve()

    assert stamps(first) == before  # the finished trial was not run again
    for run in (first, second):
        for name in ("done.json", "train_config.json", "episodes.csv", "progress.csv"):
            assert (run / name).is_file(), (run, name)
        assert (run / "policy" / "model.safetensors").is_file()
        assert (run / "eval" / "eval.json").is_file()
        assert json.loads((run / "train_config.json").read_text())["steps"] == 240
    assert json.loads((second / "train_config.json").read_text())["shaping"]["success_bonus"] == 30
    summary = json.loads((out / "summary.json").read_text())
    assert summary["trials_done"] == summary["trials_total"] == 2
    assert {r["trial"] for r in summary["trials"]} == {"bonus10__seed0", "bonus30__seed0"}
    assert summary["varied"] == ["success_bonus"]
    assert {r["variant"]: r["settings"]["success_bonus"] for r in summary["trials"]} == {
        "bonus10": 10.0,
        "bonus30": 30.0,
    }
    row = summary["trials"][0]
    assert set(row["eval_success"]) == {"top", "side"}
    assert all(0.0 <= v <= 1.0 for v in row["eval_success"].values())
    assert row["wall_s"] > 0
    assert len(summary["variants"]) == 2
    text = (out / "summary.md").read_text()
    assert "Sorted by worst view's eval success" in text
    assert "| bonus10 | 0 | 10.0 |" in text and "| bonus30 | 0 | 30.0 |" in text
    assert (out / "curves.png").stat().st_size > 5000

    # Everything done: a third run trains nothing, starts no Ray, and rewrites the summary.
    done_before = stamps(second)
    (out / "summary.md").unlink()
    assert sweep(RLSweepConfig(spec=spec, output=out, progress=False)) == out.resolve()
    assert stamps(second) == done_before and (out / "summary.md").is_file()

    # The same folder with another spec: refused, nothing in it touched.
    other = write_spec(tmp_path / "other.yaml", seeds=[0, 1])
    everything = stamps(out)
    res = cli("rl", "sweep", str(other), "--output", str(out))
    assert res.returncode == 2, res.stderr
    assert "holds another sweep" in res.stderr and "Traceback" not in res.stderr
    assert stamps(out) == everything


def closed_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]  # closed again on leaving: nothing listens there


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ({"base": {**TINY_BASE, "reach_3d": 1}}, "unknown setting 'reach_3d'; valid settings: "),
        ({"grid": {}, "variants": None}, "grid is empty"),
        ({"variants": []}, "variants is empty"),
        ({"grid": {"success_bonus": []}, "variants": None}, "grid.success_bonus: give a non-empty"),
        ({"base": {**TINY_BASE, "steps": "many"}}, "base.steps: 'many': Input should be"),
        ({"base": {**TINY_BASE, "steps": 0}}, "--steps 0: it must be >= 1"),
        ({"eval": {"episodes": 2, "crossview": True}}, "eval: unknown key 'crossview'"),
        ({"seeds": []}, "seeds: give a non-empty list"),
        ({"base": {**TINY_BASE, "seed": 3}}, "unknown setting 'seed' (the sweep sets it"),
    ],
)
def test_bad_spec_is_refused_naming_file_and_field_and_writes_nothing(tmp_path, spec, message):
    path = tmp_path / "spec.yaml"
    raw = {
        "base": TINY_BASE,
        "variants": [{"name": "a", "success_bonus": 10}],
        "seeds": [0],
        "eval": TINY_EVAL,
        **spec,
    }
    path.write_text(yaml.safe_dump({k: v for k, v in raw.items() if v is not None}))
    with pytest.raises(UserError) as err:
        sweep(RLSweepConfig(spec=path, output=tmp_path / "out", progress=False))
    assert message in str(err.value) and str(path) in str(err.value)
    assert "\n" not in str(err.value)
    assert not (tmp_path / "out").exists()


def test_bad_spec_on_the_command_line_is_one_line_exit_2(tmp_path):
    path = write_spec(tmp_path / "spec.yaml", grid={})
    res = cli("rl", "sweep", str(path), "--output", str(tmp_path / "out"))
    assert res.returncode == 2
    assert res.stderr.strip() == (
        f"legible-il: error: spec {path}: grid is empty; give setting: [values], e.g. grid: "
        "{success_bonus: [10, 30]}"
    )
    assert not (tmp_path / "out").exists()


def test_unreachable_address_fails_fast_and_writes_nothing(tmp_path):
    spec = write_spec(tmp_path / "spec.yaml")
    port = closed_port()
    # The timeout is the failure mode this guards against (Ray retries for a minute).
    address = f"127.0.0.1:{port}"
    res = cli(
        "rl",
        "sweep",
        str(spec),
        "--output",
        str(tmp_path / "out"),
        "--address",
        address,
        timeout=40,
    )
    assert res.returncode == 2
    assert f"--address {address}: nothing answers at" in res.stderr, res.stderr
    assert "Traceback" not in res.stderr
    with pytest.raises(UserError, match="nothing answers at"):
        sweep(RLSweepConfig(spec=spec, output=tmp_path / "out", address=f"ray://{address}"))
    assert not (tmp_path / "out").exists()


def test_output_holding_something_else_is_refused(tmp_path):
    spec = write_spec(tmp_path / "spec.yaml")
    out = tmp_path / "out"
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    with pytest.raises(UserError, match=r"not a sweep's \(notes.txt\)"):
        sweep(RLSweepConfig(spec=spec, output=out))
    assert [p.name for p in out.iterdir()] == ["notes.txt"]


def test_without_ray_installed_says_how_to_install_it(tmp_path):
    spec = write_spec(tmp_path / "spec.yaml")
    out = tmp_path / "out"
    # As if the cluster extra were not installed: `import ray` raises ImportError.
    code = (
        "import sys; sys.modules['ray'] = None\n"
        "from legible_il.cli import main\n"
        f"sys.exit(main(['rl', 'sweep', {str(spec)!r}, '--output', {str(out)!r}]))"
    )
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert res.returncode == 2
    assert "uv sync --extra cluster" in res.stderr and "Traceback" not in res.stderr, res.stderr
    assert not out.exists()
