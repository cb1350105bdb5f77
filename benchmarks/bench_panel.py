"""The teleop panel's control tick with a browser connected, and saving while it runs.

    uv run python benchmarks/bench_panel.py [--seconds 10] [--no-browser]

A real panel (viser server, simulation, recorder into a temporary folder) is driven by a
target moving around a circle, with headless Chromium (Debian's ``chromium``) showing the
page, the 3D view included. Reported, per phase: the work of a control tick (IK, physics,
recording, mirroring the scene, the panel's 5 Hz refresh) as median, p99 and worst, and the
rate achieved against the 30 Hz asked for:

- *idle*: not recording;
- *recording*: recording with the observer video (a 320x240 render every tick) or without;
- *saving*: the ticks while that episode is written in the background (``wait=False``),
  and the time until it is durable.
"""

from __future__ import annotations

import argparse
import math
import socket
import tempfile
import time
from contextlib import ExitStack
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

import legible_il  # noqa: F401  (sets MUJOCO_GL before MuJoCo loads)
from legible_il.teleop.panel import RecordConfig
from legible_il.teleop.panel_app import Panel

if TYPE_CHECKING:
    from playwright.sync_api import Browser

CHROMIUM = "/usr/bin/chromium"
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _move(panel: Panel, seconds: float, until: object = None) -> list[float]:
    """Drive the target round a circle for ``seconds`` (or while ``until()`` holds); the
    tick times (ms) of that stretch."""
    first = len(panel.tick_seconds)
    t0 = time.perf_counter()
    while True:
        t = time.perf_counter() - t0
        if callable(until):
            if not until():
                break
        elif t >= seconds:
            break
        p = [0.42 + 0.1 * math.cos(t), 0.15 * math.sin(t), 0.15 + 0.05 * math.sin(2 * t)]
        panel.submit(lambda p=p: panel.set_target(p))
        time.sleep(0.05)
    ticks = list(panel.tick_seconds)[first:]
    return [1e3 * x for x in ticks]


def _report(what: str, ms: list[float], seconds: float) -> None:
    a = np.asarray(ms)
    print(
        f"{what:<34} ticks {len(a):5d}  median {np.median(a):6.2f} ms  "
        f"p99 {np.percentile(a, 99):6.2f} ms  worst {a.max():6.2f} ms  "
        f"rate {len(a) / seconds:5.1f} Hz"
    )


def bench(video: bool, seconds: float, browser: Browser | None) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        panel = Panel(RecordConfig(dataset=Path(tmp) / "demos", port=_free_port(), video=video))
        panel.start()
        page = None
        try:
            if browser is not None:
                page = browser.new_page(viewport={"width": 1280, "height": 800})
                page.goto(panel.url, wait_until="commit")
                page.get_by_role("button", name="Start", exact=True).wait_for(timeout=60_000)
            label = "video" if video else "no video"
            _report(f"idle, arm moving ({label})", _move(panel, seconds / 2), seconds / 2)
            panel.submit(panel.start_episode).result()
            _report(f"recording {seconds:g} s ({label})", _move(panel, seconds), seconds)
            frames = panel.recorder.frames_in_episode
            t0 = time.perf_counter()
            panel.submit(panel.save_episode).result()
            panel.wait_until(lambda: panel.saving, 5.0)
            ms = _move(panel, 0, until=lambda: panel.saving)
            took = time.perf_counter() - t0
            _report(f"while saving ({label})", ms, took)
            print(f"  save of {frames} frames ({label}): durable after {took:.2f} s")
        finally:
            if page is not None:
                page.close()
            panel.stop()


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--seconds", type=float, default=10.0, help="episode length, s")
    parser.add_argument("--no-browser", action="store_true", help="no Chromium connected")
    args = parser.parse_args()
    with ExitStack() as stack:
        browser = None
        if not args.no_browser:
            from playwright.sync_api import sync_playwright

            pw = stack.enter_context(sync_playwright())
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
            stack.callback(browser.close)
        print(f"browser connected: {browser is not None}")
        for video in (True, False):
            bench(video, args.seconds, browser)


if __name__ == "__main__":
    main()
