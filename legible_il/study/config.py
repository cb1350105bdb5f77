"""The ``legible-il study`` commands' configurations: light (no web, database or MuJoCo import),
so ``legible-il --help`` stays instant."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Literal

import tyro

from legible_il.study.model import NoisyObserver

__all__ = [
    "CreateConfig",
    "ExportConfig",
    "FitConfig",
    "ReportConfig",
    "ServeConfig",
    "SimulateConfig",
]

DEFAULT_PORT = 8090


@dataclass(frozen=True)
class CreateConfig:
    """Make a study folder (clips + study.json) from one or more `legible-il eval` outputs."""

    eval: tuple[Path, ...]
    """`legible-il eval` output folders (each with eval.json and runs.jsonl): a policy, the
    demonstrator, a dataset; with --cross-view for the told/watched conditions."""
    output: Path
    """The study folder to make (must not exist yet)."""
    clips_per_condition: int = 2
    """Clips per condition (source, told viewpoint, watched viewpoint)."""
    practice: int = 1
    """Practice clips shown first (not scored), from episodes not used as trials."""
    pace: Literal["shared", "recorded"] = "shared"
    """shared: every clip re-timed along its own path to one pace, the scripted
    demonstrator's (what the pace-fair score watches), so that people judge the way the arm
    went and not how fast it went (an RL policy's 0.4 s reach is then as long as a
    demonstration's); recorded: each clip as its source moved."""
    seed: int = 0
    """Seed of the clip choice and of the on-screen object letters."""
    width: int = 640
    """Video width, pixels (even)."""
    height: int = 480
    """Video height, pixels (even)."""
    title: str = "Which object is the robot reaching for?"
    """Title of the participant page (editable later in study.json)."""
    completion_url: str | None = None
    """Where a participant is sent at the end (an online platform's completion link, e.g.
    Prolific's https://app.prolific.com/submissions/complete?cc=CODE); editable later."""
    progress: bool = True
    """Show a progress bar while rendering."""


@dataclass(frozen=True)
class ServeConfig:
    """Serve the participant web app of a study and print its participant and results URLs."""

    study: Annotated[Path, tyro.conf.Positional]
    """The study folder (from `legible-il study create`)."""
    host: str = "127.0.0.1"
    """Address to bind; any other than loopback is reachable from other machines (warned)."""
    port: int = DEFAULT_PORT
    """Port to bind (0: any free one)."""
    database: str | None = None
    """SQLAlchemy URL of the answers database; default: SQLite (WAL) in the study folder.
    A study many people take online at once: postgresql://user:password@host/db."""
    public_url: str | None = None
    """The address participants use, when it differs from host:port (behind a proxy);
    printed in the URLs and accepted as an Origin."""


@dataclass(frozen=True)
class SimulateConfig:
    """Pilot a served study with simulated participants in headless Chromium (flagged simulated)."""

    study: Annotated[Path, tyro.conf.Positional]
    """The study folder the server serves (the simulated observers read the clips' motion)."""
    url: str
    """The participant URL `legible-il study serve` printed."""
    participants: int = 10
    """Simulated participants, all at once (one browser context each)."""
    observer: tyro.conf.OmitArgPrefixes[NoisyObserver] = field(default_factory=NoisyObserver)
    """What every simulated participant is: the automatic observer with a person's noise."""
    seed: int = 0
    """Seed of the simulated participants (participant i draws from (seed, i))."""
    browser: Path = Path("/usr/bin/chromium")
    """The Chromium executable (Debian's chromium)."""
    timeout: float = 600.0
    """Seconds a simulated participant may take in all before it is given up."""


@dataclass(frozen=True)
class ReportConfig:
    """Write report.md, results.json and scores.png of a study's answers into its folder."""

    study: Annotated[Path, tyro.conf.Positional]
    """The study folder."""
    database: str | None = None
    """The answers database (default: the study folder's SQLite)."""
    bootstrap: int = 2000
    """Bootstrap resamples of the clips for the rank correlation's confidence interval."""
    completed_only: bool = False
    """Leave out the participants who did not finish the study (all their answers)."""


@dataclass(frozen=True)
class ExportConfig:
    """Export every answer, one row each, with its participant and clip, to CSV or Parquet."""

    study: Annotated[Path, tyro.conf.Positional]
    """The study folder."""
    output: Path
    """responses.csv or responses.parquet."""
    database: str | None = None
    """The answers database (default: the study folder's SQLite)."""


@dataclass(frozen=True)
class FitConfig:
    """Fit the observer (beta, threshold, reaction time) to the recorded pauses and guesses."""

    study: Annotated[Path, tyro.conf.Positional]
    """The study folder."""
    output: Path
    """observer.json to write (the file `--observer` of eval, score and dataset info reads)."""
    database: str | None = None
    """The answers database (default: the study folder's SQLite)."""
    simulated: bool = False
    """Fit the simulated participants instead of the people (never both together)."""
    completed_only: bool = False
    """Leave out the participants who did not finish the study (all their answers)."""
    bootstrap: int = 100
    """Bootstrap resamples of the participants for the uncertainty (0: none); each is a
    refit (a few tenths of a second on a free core)."""
    seed: int = 0
    """Seed of the bootstrap."""
    progress: bool = True
    """Show a progress bar over the bootstrap."""
