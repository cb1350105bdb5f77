"""The teleop panel's control tick with a browser connected, and saving while it runs.

    uv run python benchmarks/bench_panel.py [--seconds 10] [--no-browser]

A real panel (viser server, simulation, recorder into a temporary folder) is driven by a
target moving around a circle, with headless Chromium (Debian's ``chromium``) showing the
page, the 3D view included. Reported, per phase: the work of a control tick (IK, physics,
recording, mirroring the scene, the panel's 5 Hz refresh) as median, p99 and worst, both in
wall time and in the control thread's CPU time (the tick's own work, which other load on a
shared machine does not inflate), and the rate achieved against the 30 Hz asked for:

- *idle*: not recording;
- *recording*: recording with the observer video (a 320x240 render every tick) or without;
- *saving*: the ticks while that episode is written in the background (``wait=False``),
  and the time until it is durable.

Each phase runs three times: as the panel runs (:class:`ProcessRecorder`: the observer
video rendered and the episode written in a child process; the control thread at real-time
priority when the OS allows it), the same at normal priority (``--no-realtime``), and, as
the baseline, with the in-process :class:`Recorder` at normal priority (the video frame
rendered in the control tick, the episode written on a background thread of the panel's
interpreter, as the panel did before); the ratios of the worst ticks while saving are
printed.
"""

from __future__ import annotations

import argparse
import gc
import math
import os
import socket
import tempfile
import time
from contextlib import ExitStack
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from host_stalls import HostStalls, overlaps  # a sibling script: its folder is on sys.path

import legible_il  # noqa: F401  (sets MUJOCO_GL before MuJoCo loads)
from legible_il.arm.xarm6 import JOINT_NAMES
from legible_il.datasets.recorder import Recorder, RecorderConfig
from legible_il.task.simulation import Simulation, SimulationConfig
from legible_il.teleop import panel_app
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


Ticks = tuple[list[float], list[float], list[float]]


def _move(panel: Panel, seconds: float, until: object = None) -> Ticks:
    """Drive the target round a circle for ``seconds`` (or while ``until()`` holds); the
    wall and CPU times (ms) of that stretch's ticks, and when each started."""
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
    wall = list(panel.tick_seconds)[first:]
    n = len(wall)
    cpu = list(panel.tick_cpu_seconds)[first : first + n]
    started = list(panel.tick_started)[first : first + n]
    return [1e3 * x for x in wall], [1e3 * x for x in cpu], started


def _report(what: str, ticks: Ticks, seconds: float) -> None:
    wall, cpu = np.asarray(ticks[0]), np.asarray(ticks[1])
    print(
        f"{what:<36} ticks {len(wall):4d}  wall median {np.median(wall):5.1f} p99 "
        f"{np.percentile(wall, 99):6.1f} worst {wall.max():6.1f} ms | CPU median "
        f"{np.median(cpu):5.1f} p99 {np.percentile(cpu, 99):5.1f} worst {cpu.max():5.1f} ms"
        f" | {len(wall) / seconds:4.1f} Hz"
    )
    if STALLS is None or STALLS.error is not None:
        return
    machine = STALLS.machine
    any_cpu = sorted(i for v in STALLS.per_cpu.values() for i in list(v))
    spans = [(t, t + w / 1e3) for t, w in zip(ticks[2], ticks[0], strict=True)]
    # The ticks during which the host stopped the whole machine; those during which it
    # stopped either CPU (the control thread's among them, or not); and the rest.
    whole = np.array([overlaps(a, b, machine) for a, b in spans], dtype=bool)
    either = np.array([overlaps(a, b, any_cpu) for a, b in spans], dtype=bool)
    clean = wall[~either]
    worst_whole = f"{wall[whole].max():.1f}" if whole.any() else "-"
    tail = (
        f"p99 {np.percentile(clean, 99):.1f} worst {clean.max():.1f} ms" if len(clean) else "none"
    )
    print(
        f"{'':<36} host stopped: the whole machine in {int(whole.sum())} ticks (worst "
        f"{worst_whole} ms), a CPU in {int(either.sum())}; the {len(clean)} ticks it did not "
        f"touch: {tail}"
    )


class _InProcessRecorder(Recorder):
    """The baseline: the recorder on the panel's interpreter, rendering in the caller's tick."""

    def __init__(self, cfg: RecorderConfig, render: SimulationConfig | None = None) -> None:
        super().__init__(cfg)
        self.sim: Simulation | None = None
        self.render = render

    def add_frame(self, obs: dict, action: dict, image: np.ndarray | None = None) -> None:
        if image is None and self.cfg.image_size is not None:
            assert self._episode is not None and self.render is not None
            if self.sim is None:
                self.sim = Simulation.build(self.render)
            q = [obs[f"{j}.pos"] for j in JOINT_NAMES]
            self.sim.reset(q, self._episode.info.goal, self._episode.info.distractor)
            h, w = self.cfg.image_size
            image = self.sim.render(self._episode.info.viewpoint, w, h)
        super().add_frame(obs, action, image)


class _GCPauses:
    """Durations of the interpreter's garbage collections (they stop every thread)."""

    def __init__(self) -> None:
        self.ms: list[float] = []
        self.at: list[tuple[float, float, int]] = []
        """(start, ms, generation) of each collection."""
        self._t0 = 0.0
        gc.callbacks.append(self)

    def __call__(self, phase: str, info: dict) -> None:
        if phase == "start":
            self._t0 = time.perf_counter()
        else:
            ms = 1e3 * (time.perf_counter() - self._t0)
            self.ms.append(ms)
            self.at.append((self._t0, ms, int(info.get("generation", -1))))

    def since(self, t0: float) -> str:
        """The collections since ``t0`` over 5 ms: how many, the worst, its generation."""
        long = [(ms, g) for t, ms, g in self.at if t >= t0 and ms > 5.0]
        if not long:
            return "none over 5 ms"
        ms, g = max(long)
        return f"{len(long)} over 5 ms, worst {ms:.1f} ms (generation {g})"


GC = _GCPauses()
STALLS: HostStalls | None = None
"""The host-stall probes of the run."""


def bench(
    video: bool, seconds: float, browser: Browser | None, baseline: bool, realtime: bool
) -> float:
    """One session; the worst tick (ms) while saving."""
    real_recorder = panel_app.ProcessRecorder
    with tempfile.TemporaryDirectory() as tmp:
        cfg = RecordConfig(
            dataset=Path(tmp) / "demos", port=_free_port(), video=video, realtime=realtime
        )
        panel = Panel(cfg)
        if baseline:  # the in-process recorder, same interface
            panel_app.ProcessRecorder = _InProcessRecorder  # type: ignore[misc]
        try:
            panel.start()
        finally:
            panel_app.ProcessRecorder = real_recorder  # type: ignore[misc]
        page = None
        try:
            if browser is not None:
                page = browser.new_page(viewport={"width": 1280, "height": 800})
                page.goto(panel.url, wait_until="commit")
                page.get_by_role("button", name="Start", exact=True).wait_for(timeout=60_000)
            label = ("video" if video else "no video") + (", thread" if baseline else "")
            label += ", real-time" if panel.realtime else ""
            if realtime and not panel.realtime:
                print(f"  {panel.priority_note}")
            _move(panel, 2.0)  # warm-up: first IK solves, first frames to the page
            measured = time.perf_counter()
            _report(f"idle, arm moving ({label})", _move(panel, seconds / 2), seconds / 2)
            panel.submit(panel.start_episode).result()
            _report(f"recording {seconds:g} s ({label})", _move(panel, seconds), seconds)
            frames = panel.recorder.frames_in_episode
            t0 = time.perf_counter()
            panel.submit(panel.save_episode).result()
            panel.wait_until(lambda: panel.saving, 5.0)
            ticks = _move(panel, 0, until=lambda: panel.saving)
            took = time.perf_counter() - t0
            _report(f"while saving ({label})", ticks, took)
            print(f"  save of {frames} frames ({label}): durable after {took:.2f} s")
            print(f"  garbage collections while measured: {GC.since(measured)}")
            return max(ticks[0])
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
        load = ", ".join(f"{x:.1f}" for x in os.getloadavg())
        print(f"browser connected: {browser is not None}; load average {load}")
        global STALLS
        STALLS = stack.enter_context(HostStalls())
        t0 = time.perf_counter()
        stack.callback(lambda: print(STALLS.summary(t0, time.perf_counter()) if STALLS else ""))
        for video in (True, False):
            worst = bench(video, args.seconds, browser, baseline=False, realtime=True)
            normal = bench(video, args.seconds, browser, baseline=False, realtime=False)
            base = bench(video, args.seconds, browser, baseline=True, realtime=False)
            label = "video" if video else "no video"
            print(
                f"worst tick while saving ({label}): panel {worst:.1f} ms, at normal priority "
                f"{normal:.1f} ms, old design (thread) {base:.1f} ms; ratios "
                f"{worst / base:.2f} and {normal / base:.2f} of the old design\n"
            )


if __name__ == "__main__":
    main()
