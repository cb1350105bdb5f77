"""``legible-il record``: record legible demonstrations by teleoperating the arm from a web page.

This module is light (no MuJoCo, viser, torch or LeRobot import), so the command line can
parse its options at once; :func:`record` imports the panel itself
(:mod:`legible_il.teleop.panel_app`) when it runs.
"""

from __future__ import annotations

import contextlib
import signal
import sys
import threading
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from legible_il.errors import UserError

__all__ = ["LOCAL_HOSTS", "RecordConfig", "record", "validate", "validate_real_arm"]

LOCAL_HOSTS = ("127.0.0.1", "localhost", "::1")
"""Hosts only this machine can reach; binding any other prints a warning."""


@dataclass(frozen=True)
class RecordConfig:
    """Record legible demonstrations into a LeRobotDataset by driving the arm from a browser."""

    robot: str = "sim"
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
    viewpoint: str = "top"
    """Observer viewpoint the panel opens on: 'top', 'side' or 'AZ,EL' in degrees."""
    video: bool = True
    """Record the observer's view as the video ``observation.images.observer``."""
    width: int = 320
    """Observer video width, pixels."""
    height: int = 240
    """Observer video height, pixels."""
    fps: int = 30
    """Control and recording rate."""
    observer: Path | None = None
    """JSON file of the automatic observer whose pause and guess the panel shows (beta,
    threshold, reaction_time; as ``legible-il study fit`` writes); default: the built-in one."""
    realtime: bool = True
    """Run the control loop at real-time priority (SCHED_FIFO) when the OS allows it (root,
    CAP_SYS_NICE or an rtprio limit), so a busy machine cannot make it wait; otherwise it
    says so and runs at normal priority."""


def validate(cfg: RecordConfig) -> None:
    """Raise UserError, naming the option and its range, for bad settings."""
    from legible_il.task.viewpoint import Viewpoint, ViewpointError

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
    try:
        Viewpoint.parse(cfg.viewpoint)
    except ViewpointError as err:
        raise UserError(f"--viewpoint: {err}") from None


def validate_real_arm(ip: str | None, max_joint_speed: float, stream_hz: float) -> None:
    """Raise UserError for settings the real arm must not run with."""
    if not ip:
        raise UserError("--robot xarm6 needs --robot-ip, the controller's address")
    if not 0 < max_joint_speed <= 180:
        raise UserError(
            f"--max-joint-speed {max_joint_speed}: it must lie in (0, 180] deg/s "
            "(the xArm's cap; the default 30 is a safe start)"
        )
    if not 0 < stream_hz <= 250:
        raise UserError(
            f"--stream-hz {stream_hz}: it must lie in (0, 250] Hz (the servo mode's limit)"
        )


def exposure_warning(host: str) -> str | None:
    """The warning printed when the panel is reachable from other machines."""
    if host in LOCAL_HOSTS:
        return None
    return (
        f"warning: serving on {host}: anyone who can reach this address on the network can "
        "drive the robot; use --host 127.0.0.1 to keep the panel on this machine"
    )


@contextlib.contextmanager
def _stop_on_sigterm(stop: Callable[[], None]) -> Iterator[threading.Event]:
    """While inside, SIGTERM (a service manager's stop) calls ``stop`` instead of killing
    the process, so the session ends as Escape ends it and the dataset is finalised; the
    event says whether it came. Only the main thread may set handlers; elsewhere, nothing."""
    came = threading.Event()
    if threading.current_thread() is not threading.main_thread():
        yield came
        return

    def on_sigterm(signum: int, frame: object) -> None:
        if not came.is_set():
            print(
                "legible-il record: SIGTERM: stopping; the unsaved episode is discarded and "
                "the dataset finalised",
                file=sys.stderr,
                flush=True,
            )
        came.set()
        stop()

    previous = signal.signal(signal.SIGTERM, on_sigterm)
    try:
        yield came
    finally:
        signal.signal(signal.SIGTERM, previous)


def record(cfg: RecordConfig) -> Path:
    """Serve the panel until ``cfg.episodes`` are saved, Escape in the panel, Ctrl-C or
    SIGTERM; the dataset is finalised on every way out. Returns the dataset folder."""
    validate(cfg)
    from legible_il.datasets.process_recorder import RecorderProcessError
    from legible_il.eval.observer import load_observer
    from legible_il.teleop.panel_app import Panel

    observer = load_observer(cfg.observer)

    warning = exposure_warning(cfg.host)
    if warning:
        print(f"legible-il: {warning}", file=sys.stderr)
    panel = Panel(cfg, observer=observer)
    with _stop_on_sigterm(panel.request_stop) as terminated:
        panel.start()
        try:
            if not terminated.is_set():
                _serve(cfg, panel)
        except RecorderProcessError as err:  # told in the panel and above already
            raise UserError(f"the recording stopped: {err}") from None
        finally:
            panel.stop()
    return Path(cfg.dataset)


def _serve(cfg: RecordConfig, panel: Any) -> None:
    print(f"legible-il record: open {panel.url} in a browser (Ctrl-C to stop)", flush=True)
    if panel.priority_note:
        print(f"legible-il record: {panel.priority_note}", file=sys.stderr, flush=True)
    if cfg.robot == "xarm6":
        mode = "shadow mode: nothing moves until" if cfg.shadow else "live mode, see"
        print(
            f"legible-il record: xArm6 at {cfg.robot_ip} in {mode} 'Enable motion' in the "
            f"panel; joints at most {cfg.max_joint_speed:g} deg/s; keep the arm's own "
            "emergency stop in reach (the panel has one too)",
            flush=True,
        )
    panel.wait_finished()
