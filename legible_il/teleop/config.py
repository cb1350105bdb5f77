"""The options of ``legible-il record`` and their checks.

The lowest layer of the panel: no MuJoCo, viser, torch or LeRobot import, so the command line
parses and checks its options at once, and every panel module (and ``rollout``) can import it
without importing the panel.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from legible_il.errors import UserError
from legible_il.legibility.flags import ObserverFileArg
from legible_il.robots.settings import validate_real_arm
from legible_il.task.views import TOP, ViewpointArg

__all__ = ["RecordConfig", "validate", "validate_real_arm"]


@dataclass(frozen=True)
class RecordConfig:
    """Record legible demonstrations into a LeRobotDataset by driving the arm from a browser."""

    robot: Literal["sim", "xarm6"] = "sim"
    """Robot to drive: 'sim' (the simulated xArm6) or 'xarm6' (a real one, at --robot-ip)."""
    robot_ip: str | None = None
    """The real xArm6 controller's address (--robot xarm6)."""
    camera: str | None = None
    """Observer camera for the real arm: an OpenCV index (0) or a device or video path; its
    frames are the dataset's observer video (default: the digital twin rendered)."""
    shadow: bool = True
    """Real arm: start in shadow mode (the commanded arm is a ghost, nothing moves until
    'Enable motion' is pressed in the panel)."""
    max_joint_speed: float = 30.0
    """Real arm: fastest any joint is commanded to move, deg/s (the arm allows 180)."""
    stream_hz: float = 100.0
    """Real arm: servo command rate, Hz (at most 250); targets are interpolated between."""
    clear_errors: bool = False
    """Real arm: clear the controller's standing errors and warnings at connect."""
    max_late: float = 0.05
    """Real arm: a servo command later than this (s) is a missed deadline and stops the arm."""
    dataset: Path = Path("outputs/demos")
    """Dataset folder: created if missing, resumed if it is a legible-il dataset."""
    episodes: int | None = None
    """Stop after this many episodes are saved (default: run until Ctrl-C or Escape)."""
    host: str = "127.0.0.1"
    """Address to serve the panel on. Anything but this machine lets others drive the robot."""
    port: int = 8080
    """Port to serve the panel on."""
    seed: int = 0
    """Seed of the sampled scenes: scene k of a session comes from (seed, k)."""
    viewpoint: ViewpointArg = TOP
    """Observer viewpoint the panel opens on: 'top', 'side' or 'AZ,EL' in degrees."""
    video: bool = True
    """Record the observer's view as the video ``observation.images.observer``."""
    width: int = 320
    """Observer video width, pixels."""
    height: int = 240
    """Observer video height, pixels."""
    fps: int = 30
    """Control and recording rate."""
    observer: ObserverFileArg = None  # the observer whose pause and guess the panel shows
    realtime: bool = True
    """Run the control loop at real-time priority (SCHED_FIFO) when the OS allows it (root,
    CAP_SYS_NICE or an rtprio limit), so a busy machine cannot make it wait; otherwise it
    says so and runs at normal priority."""


def validate(cfg: RecordConfig) -> None:
    """Raise UserError, naming the option and its range, for bad settings."""
    if cfg.robot not in ("sim", "xarm6"):
        raise UserError(f"--robot {cfg.robot!r}: choose 'sim' or 'xarm6' (a real arm)")
    if cfg.robot == "xarm6":
        validate_real_arm(cfg.robot_ip, cfg.max_joint_speed, cfg.stream_hz)
    elif cfg.robot_ip is not None or cfg.camera is not None:
        raise UserError("--robot-ip and --camera are for the real arm: add --robot xarm6")
    if cfg.episodes is not None and cfg.episodes < 1:
        raise UserError(f"--episodes {cfg.episodes}: record at least 1 episode")
    if not 0 <= cfg.port <= 65535:
        raise UserError(f"--port {cfg.port}: it must lie in [0, 65535]")
    if not 1 <= cfg.fps <= 60:
        raise UserError(f"--fps {cfg.fps}: it must lie in [1, 60] (a browser-driven arm)")
    for name, value in (("width", cfg.width), ("height", cfg.height)):
        if not 16 <= value <= 1920:
            raise UserError(f"--{name} {value}: it must lie in [16, 1920] pixels")
