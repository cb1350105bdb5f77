"""Shared parts of the study tests: a small eval output (the scripted demonstrator, cross-view),
a study made from it (160x120 clips), a running study server, headless Chromium, PostgreSQL."""

from __future__ import annotations

import json
import os
import shutil
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
from helpers import pg
from helpers.once import built_once

from legible_il.study.folder import Study, load_study
from legible_il.study.serve import StudyServer

CHROMIUM = "/usr/bin/chromium"


@pytest.fixture(scope="session")
def eval_demo(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """legible-il eval of the demonstrator: 3 episodes per told view, scored from both views."""
    from legible_il.eval.evaluate import EvalConfig, evaluate

    # The paper's scenes, the distractor on the way: every clip can be paused on, which the
    # fit needs (in a balanced scene whose goal is the nearer object nobody is sure early).
    def build(out: Path) -> None:
        evaluate(
            EvalConfig(
                output=out,
                demonstrator=True,
                episodes=3,
                cross_view=True,
                adaptation=False,
                scenes="between",
                progress=False,
            )
        )

    return built_once(tmp_path_factory, "eval_demo", build)[0]


@pytest.fixture(scope="session")
def study_template(eval_demo: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A study of 4 conditions x 2 clips and 1 practice clip, 160x120 videos, each clip at
    its recorded pace (the tests compare them with eval's own clips; the shared pace, the
    default, has a test of its own)."""
    from legible_il.study.config import CreateConfig
    from legible_il.study.create import create_study

    def build(folder: Path) -> None:
        summary = create_study(
            CreateConfig(
                eval=(eval_demo,),
                output=folder / "study",
                width=160,
                height=120,
                seed=3,
                pace="recorded",
                progress=False,
            )
        )
        # What create printed, for the tests of its summary (beside the folder, not in it).
        (folder / "summary.json").write_text(json.dumps(summary))

    return built_once(tmp_path_factory, "studies", build)[0] / "study"


@pytest.fixture
def study(study_template: Path, tmp_path: Path) -> Study:
    """A fresh copy of the study (its own empty database) for one test."""
    root = tmp_path / "study"
    shutil.copytree(study_template, root)
    return load_study(root)


@pytest.fixture(scope="session")
def postgres() -> Iterator[str]:
    """The URL of a throw-away PostgreSQL cluster (skips where PostgreSQL is absent)."""
    why = pg.available()
    if why:
        pytest.skip(why)
    with pg.cluster() as url:
        yield url


@pytest.fixture
def postgres_db(postgres: str) -> Iterator[str]:
    """A database of its own in the cluster, for one test."""
    import uuid

    import sqlalchemy

    name = f"t_{uuid.uuid4().hex[:12]}"
    admin = sqlalchemy.create_engine(
        postgres.replace("postgresql://", "postgresql+psycopg://"), isolation_level="AUTOCOMMIT"
    )
    with admin.connect() as c:
        c.exec_driver_sql(f"CREATE DATABASE {name}")
    url = postgres.rsplit("/", 1)[0] + f"/{name}"
    try:
        yield url
    finally:
        with admin.connect() as c:
            c.exec_driver_sql(f"DROP DATABASE IF EXISTS {name} WITH (FORCE)")
        admin.dispose()


@pytest.fixture
def serve() -> Iterator[Callable[..., StudyServer]]:
    """Starts study servers on 127.0.0.1 (a free port), stopped after the test."""
    servers: list[StudyServer] = []

    def start(study: Study | Path, **kwargs: object) -> StudyServer:
        server = StudyServer(study, **kwargs).start()  # type: ignore[arg-type]
        servers.append(server)
        return server

    yield start
    for server in servers:
        server.stop()


@pytest.fixture
def browser():
    """A headless Debian Chromium through Playwright, closed after the test."""
    if not os.path.exists(CHROMIUM):
        pytest.skip(f"{CHROMIUM} is missing: scripts/setup.sh installs Debian's chromium")
    from playwright.sync_api import sync_playwright

    from legible_il.study.simulate import CHROMIUM_FLAGS

    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_FLAGS, headless=True)
        yield b
        b.close()
