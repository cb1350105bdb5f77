"""The configs of ``legible-il generate`` and ``legible-il dataset validate|migrate``: light
(the command line parses them at once; nothing here imports MuJoCo, torch or LeRobot)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Literal

import tyro

from legible_il.task.views import ViewsConfig

__all__ = ["GenerateConfig", "MigrateConfig", "ValidateConfig"]


@dataclass(frozen=True)
class GenerateConfig:
    """Record scripted legible demonstrations into a LeRobotDataset."""

    dataset: Path
    """Dataset folder: created if missing, resumed if it is a legible-il dataset."""
    episodes: int = 60
    """Episodes to add, spread evenly over the viewpoints."""
    views: tyro.conf.OmitArgPrefixes[ViewsConfig] = field(default_factory=ViewsConfig)
    """The observer viewpoints, and where random ones come from."""
    seed: int = 0
    """Seed of the scenes and random views: episode k's come from (seed, k); a resumed run
    continues the same sequence."""
    video: bool = True
    """Record the observer's view as the video ``observation.images.observer``."""
    width: int = 320
    """Observer video width, pixels."""
    height: int = 240
    """Observer video height, pixels."""
    fps: int = 30
    """Control and recording rate."""
    max_seconds: float = 12.0
    """Time limit of an episode, s."""
    action_noise: float = 0.03
    """Std of Gaussian noise added to the joint targets the arm executes, rad; the dataset
    records the demonstrator's clean targets. This is DART (Laskey et al., 2017): behaviour
    cloning then sees states off the ideal path labelled with the way back, which it needs
    to recover from its own errors (docs/training.md). 0 records noise-free motion."""
    progress: bool = True
    """Show a progress bar."""


@dataclass(frozen=True)
class ValidateConfig:
    """Check a legible-il dataset: schema, indices, videos against data rows, stats."""

    dataset: Annotated[Path, tyro.conf.Positional]
    """Dataset folder (a LeRobotDataset v3.0)."""


@dataclass(frozen=True)
class MigrateConfig:
    """Write a copy of an older legible-il dataset, or of one lerobot-record recorded with the
    simulated xArm6, in the current legible-il layout (observation.environment_state added)."""

    source: Annotated[Path, tyro.conf.Positional]
    """Dataset folder to migrate (left unchanged)."""
    output: Annotated[Path, tyro.conf.Positional]
    """New dataset folder for the copy (must not exist or be empty)."""
    demonstrator: Literal["scripted", "human", "policy"] | None = None
    """Who drove the arm, for a lerobot-record dataset (it does not say): the scripted
    demonstrator (``--teleop.type=legible_il_scripted``), a human, or a policy."""
    progress: bool = True
    """Show a progress bar."""
