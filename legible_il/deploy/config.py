"""The config of ``legible-il rollout``: light (the command line parses it at once; nothing
here imports MuJoCo, torch, LeRobot or the xArm SDK)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from legible_il.task.views import TOP, ViewpointArg

__all__ = ["RolloutConfig"]


@dataclass(frozen=True)
class RolloutConfig:
    """Run a trained policy on the real xArm6 or the simulated one (the paper's real-world
    IL run), after a confirmation on the real arm."""

    policy: Path
    """Policy folder (holding config.json and model.safetensors, e.g. outputs/bc/policy, or a
    train run folder), or a Hub repo id (user/name), pulled on demand."""
    robot: Literal["sim", "xarm6"] = "sim"
    """'sim' (the simulated xArm6) or 'xarm6' (a real one, at --robot-ip)."""
    robot_ip: str | None = None
    """The real xArm6 controller's address."""
    viewpoint: ViewpointArg = TOP
    """Observer viewpoint the policy is told: 'top', 'side' or 'AZ,EL' in degrees."""
    goal: tuple[float, float, float] | None = None
    """Where the goal object stands, m (world frame: base on the table, x forward). Needed on
    the real arm; in simulation a scene is sampled when it is not given."""
    distractor: tuple[float, float, float] | None = None
    """Where the distractor stands, m."""
    episodes: int = 1
    """How many runs (each from home)."""
    seed: int = 0
    """Seed of the sampled simulation scenes."""
    max_seconds: float = 8.0
    """Length of a run, s."""
    dataset: Path | None = None
    """Record every run as an episode (source: policy) of this dataset (no video)."""
    yes: bool = False
    """Skip the confirmation on the real arm (needed without a terminal)."""
    max_joint_speed: float = 30.0
    """Real arm: fastest any joint is commanded to move, deg/s."""
    stream_hz: float = 100.0
    """Real arm: servo command rate, Hz (at most 250)."""
    clear_errors: bool = False
    """Real arm: clear the controller's standing errors and warnings at connect."""
    max_late: float = 0.05
    """Real arm: a stream cycle later than this (s) stops the arm (as record's --max-late)."""
