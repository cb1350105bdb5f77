"""``legible-il study ...`` as a user runs it: real subprocesses, one-line errors, exit codes."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest

CLI = [sys.executable, "-m", "legible_il.cli"]
ENV = {**os.environ, "MUJOCO_GL": "egl"}


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([*CLI, *args], capture_output=True, text=True, timeout=120, env=ENV)


def test_help_imports_no_web_or_database_module():
    code = (
        "import sys; from legible_il.cli import main\n"
        "try: main(['study', '--help'])\nexcept SystemExit: pass\n"
        "mods = ('fastapi', 'uvicorn', 'sqlalchemy', 'psycopg', 'playwright', 'scipy', 'mujoco')\n"
        "print([m for m in mods if m in sys.modules])"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip().endswith("[]")
    for command in ("create", "serve", "simulate", "report", "export", "fit"):
        assert command in out.stdout


def _serve(*args: str) -> subprocess.Popen:
    return subprocess.Popen(
        [*CLI, "study", "serve", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=ENV,
    )


def _urls(proc: subprocess.Popen, timeout: float = 90) -> dict[str, str]:
    urls: dict[str, str] = {}
    deadline = time.monotonic() + timeout
    assert proc.stdout is not None
    while len(urls) < 2 and time.monotonic() < deadline:
        line = proc.stdout.readline()
        if not line:
            break
        if "URL:" in line:
            name, url = line.split("URL:")
            urls[name.strip()] = url.strip()
    return urls


@pytest.mark.parametrize("host", ["127.0.0.1", "0.0.0.0"])
def test_serve_prints_two_urls_and_stops_on_sigterm(study, host):
    proc = _serve(str(study.root), "--host", host, "--port", "0")
    try:
        urls = _urls(proc)
        assert set(urls) == {"participant", "results"}, proc.stderr.read() if proc.stderr else ""
        participant, results = urls["participant"], urls["results"]
        assert "/s/" in participant and "/r/" in results
        assert participant.split("/")[-2] != results.split("/")[-2]  # two tokens
        assert httpx.get(participant, timeout=20).status_code == 200
        assert httpx.get(results, timeout=20).status_code == 200
        proc.send_signal(signal.SIGTERM)
        out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 0, err
    assert json.loads(out[out.index("{") :])["served"]["participants"] == 0
    warned = "warning" in err and "other machines" in err
    assert warned == (host != "127.0.0.1")


def test_tokens_survive_a_restart(study):
    from legible_il.study.serve import StudyServer

    seen = []
    for _ in range(2):
        with StudyServer(study.root) as server:
            seen.append((server.participant_token, server.results_token))
            assert httpx.get(server.participant_url, timeout=20).status_code == 200
    assert seen[0] == seen[1]


def test_bad_input_exits_2_with_one_line(study, tmp_path: Path):
    """A real process: the exit status and the one line."""
    out = run("study", "serve", str(tmp_path))
    assert out.returncode == 2
    assert out.stderr.strip().splitlines() == [
        f"legible-il: error: {tmp_path} is not a study folder (no study.json); make one with "
        "legible-il study create --eval DIR --output STUDY"
    ]


def test_bad_input_is_one_clear_line(study, eval_demo, tmp_path: Path, capsys):
    from legible_il.cli import main

    (tmp_path / "old_eval").mkdir()
    (tmp_path / "old_eval" / "eval.json").write_text((eval_demo / "eval.json").read_text())
    old = str(tmp_path / "old_eval")
    cases = [
        (
            ["study", "serve", str(study.root), "--database", "postgresql://u:pw@127.0.0.1:9/db"],
            "cannot connect",
        ),
        (["study", "serve", str(study.root), "--port", "70000"], "--port 70000"),
        (
            ["study", "create", "--eval", old, "--output", str(tmp_path / "s")],
            "re-run legible-il eval",
        ),
        (["study", "report", str(study.root)], "no answers yet"),
        (
            ["study", "export", str(study.root), "--output", str(tmp_path / "x.txt")],
            ".csv or a .parquet",
        ),
        (["study", "fit", str(study.root), "--output", str(tmp_path / "o.json")], "no answers yet"),
        (["study", "simulate", str(study.root), "--url", "http://127.0.0.1:9/"], "participant URL"),
    ]
    for args, message in cases:
        assert main(args) == 2, args
        err = capsys.readouterr().err
        lines = err.strip().splitlines()
        assert len(lines) == 1 and message in lines[0], (args, err)
        assert "Traceback" not in err and "pw@" not in err
    assert not (tmp_path / "s").exists()
