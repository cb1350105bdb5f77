"""The study server under 30 participants at once, on SQLite and on PostgreSQL.

    uv run python benchmarks/bench_study.py [--study STUDY] [--participants 30] [--browsers 3]
        [--pace 1]

For each database: ``legible-il study serve`` runs as its own process; 30 participants take
the whole study at once, each a thread with a lightweight HTTP client (httpx) making the
page's requests (consent, then per clip: start, answer), answering each clip after a
person's pace (a pause between 30% and 100% of the clip's length; ``--pace 4`` compresses
it 4x, the load of four times as many people); the answer-write latency is timed at the
client. Then, with the server still up, a few headless Chromium pages (Debian's chromium)
open the participant page and time it to the first clip ready to play (consent and Begin
clicked at once). They run after the crowd, not during it: a participant's browser runs on
the participant's machine, and on this one it would take the server's CPU. The baseline is
the same writes without the app: ``Store.answer`` straight into a fresh database of the same
kind, from 30 threads at the same pace. A last row, "flat out", sends the answers with no
pause at all (a stress test, not a study). PostgreSQL is a throw-away cluster of Debian's
postgresql 15 (fsync on) unless ``--postgres URL`` is given. Without ``--study`` a small
study is made first (the demonstrator, 3 episodes per view, 4 conditions x 2 clips,
160x120).
"""

from __future__ import annotations

import argparse
import contextlib
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np

import legible_il  # noqa: F401  (sets MUJOCO_GL before MuJoCo loads)

ROOT = Path(__file__).resolve().parents[1]
BUSY: list[int] = []  # answers the server refused with 503 (database busy) before a retry


def make_study(out: Path) -> Path:
    from legible_il.eval.evaluate import EvalConfig, evaluate
    from legible_il.study.config import CreateConfig
    from legible_il.study.create import create_study

    evaluate(
        EvalConfig(
            output=out / "eval", demonstrator=True, episodes=3, cross_view=True, progress=False
        )
    )
    create_study(
        CreateConfig(
            eval=(out / "eval",), output=out / "study", width=160, height=120, progress=False
        )
    )
    return out / "study"


@contextlib.contextmanager
def postgres(url: str | None) -> Iterator[str]:
    if url:
        yield url
        return
    import importlib.util

    # The tests' throw-away cluster (tests/helpers/pg.py), loaded by path.
    spec = importlib.util.spec_from_file_location("pg", ROOT / "tests" / "helpers" / "pg.py")
    assert spec is not None and spec.loader is not None
    pg: Any = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(pg)

    why = pg.available()
    if why:
        raise SystemExit(f"no PostgreSQL: {why} (or give --postgres URL)")
    with pg.cluster(fsync=True) as cluster:
        yield cluster


def fresh_database(kind: str, pg_url: str, tag: str) -> str | None:
    """None (the study folder's SQLite, removed first by the caller) or a new PG database."""
    if kind == "sqlite":
        return None
    import sqlalchemy

    admin = sqlalchemy.create_engine(
        pg_url.replace("postgresql://", "postgresql+psycopg://"), isolation_level="AUTOCOMMIT"
    )
    with admin.connect() as c:
        c.exec_driver_sql(f"DROP DATABASE IF EXISTS {tag} WITH (FORCE)")
        c.exec_driver_sql(f"CREATE DATABASE {tag}")
    admin.dispose()
    return pg_url.rsplit("/", 1)[0] + f"/{tag}"


@contextlib.contextmanager
def served(study: Path, database: str | None) -> Iterator[str]:
    args = [sys.executable, "-m", "legible_il.cli", "study", "serve", str(study), "--port", "0"]
    if database:
        args += ["--database", database]
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        url = ""
        assert proc.stdout is not None
        for line in proc.stdout:
            if line.startswith("participant URL:"):
                url = line.split("URL:")[1].strip()
                break
        if not url:
            raise SystemExit(f"serve did not start: {proc.stderr.read() if proc.stderr else ''}")
        yield url
    finally:
        proc.terminate()
        proc.wait(timeout=30)


def pace(duration: float, rng: random.Random, speedup: float) -> float:
    """A person's pause on a clip, ``speedup`` times shorter (infinite: flat out)."""
    return rng.uniform(0.3, 1.0) * duration / speedup


def http_participant(url: str, seed: int, latencies: list[float], speedup: float) -> None:
    import httpx

    rng = random.Random(seed)
    api = url + "api"
    with httpx.Client(timeout=60) as http:
        state = http.post(f"{api}/participants", json={}).raise_for_status().json()
        pid = state["participant"]
        while not state["done"]:
            clip = state["clip"]
            http.post(
                f"{api}/participants/{pid}/start", json={"clip": clip["id"]}
            ).raise_for_status()
            time.sleep(pace(clip["duration"], rng, speedup))
            body = {
                "clip": clip["id"],
                "t_pause": rng.uniform(0.2, clip["duration"] - 0.2),
                "letter": rng.choice("AB"),
            }
            t0 = time.perf_counter()
            r = http.post(f"{api}/participants/{pid}/answers", json=body)
            for wait in (0.5, 1.0, 2.0, 4.0):  # as the page does: 503 means nothing stored
                if r.status_code != 503:
                    break
                BUSY.append(1)
                time.sleep(wait)
                r = http.post(f"{api}/participants/{pid}/answers", json=body)
            latencies.append(time.perf_counter() - t0)
            state = r.raise_for_status().json()


def store_participant(store: Any, seed: int, latencies: list[float], speedup: float) -> None:
    rng = random.Random(seed)
    state = store.create_participant()
    pid = state["participant"]
    while not state["done"]:
        clip = state["clip"]
        store.start(pid, clip["id"])
        time.sleep(pace(clip["duration"], rng, speedup))
        t0 = time.perf_counter()
        state = store.answer(
            pid,
            clip["id"],
            t_pause=rng.uniform(0.2, clip["duration"] - 0.2),
            letter=rng.choice("AB"),
        )
        latencies.append(time.perf_counter() - t0)


def crowd(n: int, work: Callable[[int, list[float]], None]) -> tuple[list[float], float]:
    latencies: list[float] = []
    errors: list[BaseException] = []

    def one(i: int) -> None:
        try:
            work(i, latencies)
        except BaseException as err:  # reported below
            errors.append(err)

    threads = [threading.Thread(target=one, args=(i,)) for i in range(n)]
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    if errors:
        raise errors[0]
    return latencies, time.perf_counter() - t0


def first_clip_times(url: str, n: int) -> list[float]:
    from playwright.sync_api import sync_playwright

    from legible_il.study.simulate import CHROMIUM_FLAGS

    out = []
    with sync_playwright() as pw:
        browser = pw.chromium.launch(
            executable_path="/usr/bin/chromium", args=CHROMIUM_FLAGS, headless=True
        )
        try:
            for _ in range(n):
                page = browser.new_context().new_page()
                page.set_default_timeout(120_000)
                t0 = time.perf_counter()
                page.goto(url, wait_until="commit")
                page.locator("#agree").click()
                page.locator("#begin").click()
                page.wait_for_function(
                    "() => document.getElementById('stage').dataset.phase === 'ready'"
                )
                out.append(time.perf_counter() - t0)
                page.context.close()
        finally:
            browser.close()
    return out


def ms(values: list[float], q: float) -> str:
    return f"{np.percentile(values, q) * 1e3:.1f}"


def main() -> None:
    parser = argparse.ArgumentParser(
        description="study server: answer-write latency with many participants"
    )
    parser.add_argument("--study", type=Path, default=None)
    parser.add_argument("--participants", type=int, default=30)
    parser.add_argument("--browsers", type=int, default=3)
    parser.add_argument(
        "--pace", type=float, default=1.0, help="answer this many times faster than people"
    )
    parser.add_argument(
        "--postgres", default=None, help="a PostgreSQL URL (default: a throw-away cluster)"
    )
    args = parser.parse_args()

    from legible_il.study.database import DATABASE_FILE
    from legible_il.study.folder import load_study
    from legible_il.study.store import Store

    print(f"load average before: {os.getloadavg()}")
    with tempfile.TemporaryDirectory() as tmp, postgres(args.postgres) as pg_url:
        source = args.study or make_study(Path(tmp) / "made")
        study_dir = Path(tmp) / "study"
        shutil.copytree(source, study_dir, ignore=shutil.ignore_patterns("responses.db*"))
        n = args.participants
        rows = []
        for kind in ("sqlite", "postgresql"):
            for flat_out in (False, True):
                speedup = math.inf if flat_out else args.pace
                label = f"{kind}{', flat out' if flat_out else ''}"
                for stale in study_dir.glob(DATABASE_FILE + "*"):
                    stale.unlink()
                database = fresh_database(kind, pg_url, f"bench_app_{int(flat_out)}")
                with served(study_dir, database) as url:
                    app, seconds = crowd(
                        n, lambda i, lat, u=url, f=speedup: http_participant(u, i, lat, f)
                    )
                    timed = not flat_out and args.browsers > 0
                    ttfc = first_clip_times(url, args.browsers) if timed else []
                for stale in study_dir.glob(DATABASE_FILE + "*"):
                    stale.unlink()
                database = fresh_database(kind, pg_url, f"bench_base_{int(flat_out)}")
                with Store(load_study(study_dir), database) as store:
                    base, _ = crowd(
                        n, lambda i, lat, s=store, f=speedup: store_participant(s, i, lat, f)
                    )
                rows.append((label, app, base, seconds, ttfc))
        print(f"load average after: {os.getloadavg()}; 503 retries: {len(BUSY)}")
        clips = len(load_study(study_dir).clips)
        print(f"\n{n} participants at once, {clips} clips each, {args.pace:g}x people's pace\n")
        print(
            "| database | answers | app p50 (ms) | app p99 (ms) | straight into the database "
            "p50 / p99 (ms) | p99 ratio | time to first clip (s) |"
        )
        print("| --- | --- | --- | --- | --- | --- | --- |")
        for label, app, base, seconds, ttfc in rows:
            first = f"{np.median(ttfc):.2f} median, {max(ttfc):.2f} max" if ttfc else "-"
            ratio = np.percentile(app, 99) / np.percentile(base, 99)
            print(
                f"| {label} | {len(app)} in {seconds:.1f} s | {ms(app, 50)} | {ms(app, 99)} | "
                f"{ms(base, 50)} / {ms(base, 99)} | {ratio:.1f} | {first} |"
            )


if __name__ == "__main__":
    main()
