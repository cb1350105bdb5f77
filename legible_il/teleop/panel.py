"""``legible-il record``: record legible demonstrations by teleoperating the arm from a web page.

The options live in :mod:`legible_il.teleop.config` (re-exported here), which the command
line imports to parse them at once; the command line imports this module, and with it the
panel itself (:mod:`legible_il.teleop.panel_app`), only when ``record`` runs.
"""

from __future__ import annotations

import contextlib
import signal
import sys
import threading
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from legible_il.datasets.process_recorder import RecorderProcessError
from legible_il.errors import UserError
from legible_il.legibility.observer import load_observer
from legible_il.teleop.config import RecordConfig, validate, validate_real_arm
from legible_il.teleop.panel_app import Panel

__all__ = ["LOCAL_HOSTS", "RecordConfig", "record", "validate", "validate_real_arm"]

LOCAL_HOSTS = ("127.0.0.1", "localhost", "::1")
"""Hosts only this machine can reach; binding any other prints a warning."""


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
        except RuntimeError as err:  # the panel ended itself: say what it cost
            cause = err.__cause__ or err
            raise UserError(
                f"the panel stopped by itself ({type(cause).__name__}: {cause}); lost: "
                f"{panel.lost_on_failure}; the saved episodes are in {cfg.dataset}"
            ) from None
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
