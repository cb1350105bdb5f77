"""What the panel's pages show, and the thread that redraws them at 5 Hz.

The control thread leaves a :class:`View` (a copy of the state) at the end of each tick; the
display thread draws every page from the latest one: the observer's view (with its own
renderer and state, so it never reads the simulation mid-step), the path, the posterior and
the legibility verdict. The status and the episode's state are plain text
(:func:`status_text`, :func:`episode_text`), worked out by whichever thread changed them.
Every write to a page is handed to viser's event loop (:mod:`legible_il.teleop.ui`). A
refresh that fails is told on the pages and the next one tries again: the display never ends
a session (the recorder renders the saved video in its own process).
"""

from __future__ import annotations

import contextlib
import re
import sys
import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import ArrayLike, NDArray
from PIL import Image, ImageDraw

from legible_il.legibility.episode import GUESS_NAMES, score_episode
from legible_il.legibility.observer import ObserverConfig
from legible_il.task.scene import SceneConfig
from legible_il.task.simulation import Simulation, SimulationConfig
from legible_il.task.viewpoint import Viewpoint
from legible_il.teleop.jog import JOG_KEYS
from legible_il.teleop.page import Page, blank_plot

__all__ = [
    "DRIVER_HINT",
    "WATCHER_HINT",
    "Display",
    "Frame",
    "View",
    "episode_text",
    "legibility",
    "show_status",
    "status_text",
]

_GOAL_RGB = (60, 170, 90)
DISPLAY_PERIOD_S = 0.2  # the observer's view, the plots and the status at 5 Hz


@dataclass(frozen=True)
class View:
    """The state the display thread draws, copied at the end of a control tick."""

    qpos: NDArray[np.float64]
    ee: NDArray[np.float64]
    goal: NDArray[np.float64]
    distractor: NDArray[np.float64]
    viewpoint: Viewpoint
    path: list[NDArray[np.float64]]


@dataclass(frozen=True)
class Frame:
    """What one refresh needs besides the view: the pages and what they should show."""

    view: View
    pages: Sequence[Page]
    show_joints: bool
    """Set the joint sliders (not while the operator's hand is on one)."""
    recording: bool


def pixel(
    points: ArrayLike, viewpoint: Viewpoint, scene: SceneConfig, size: tuple[int, int]
) -> NDArray[np.float64]:
    """Pixel coordinates (x right, y down) of world points in the observer's render of
    ``size`` (height, width)."""
    height, width = size
    scale = height / scene.camera_extent
    d = np.asarray(points, dtype=float) - np.asarray(scene.camera_target)
    x = width / 2 + scale * (d @ viewpoint.right)
    y = height / 2 - scale * (d @ viewpoint.up)
    return np.stack([x, y], axis=-1)


def overlay(
    image: NDArray[np.uint8],
    view: View,
    path: list[NDArray[np.float64]],
    scene: SceneConfig,
    ambiguity_radius: float,
) -> NDArray[np.uint8]:
    """The path so far, goal and distractor (and its ambiguity circle) on the render."""
    size = (image.shape[0], image.shape[1])
    scale = size[0] / scene.camera_extent
    vp = view.viewpoint
    pil = Image.fromarray(image)
    draw = ImageDraw.Draw(pil)
    beta1 = ambiguity_radius * scale
    (dx, dy) = pixel(view.distractor, vp, scene, size)
    (gx, gy) = pixel(view.goal, vp, scene, size)
    draw.ellipse((dx - beta1, dy - beta1, dx + beta1, dy + beta1), outline=(200, 60, 60))
    r = 4
    draw.ellipse((gx - r, gy - r, gx + r, gy + r), outline=_GOAL_RGB, width=2)
    draw.text((gx + 6, gy - 6), "goal", fill=(20, 110, 40))
    draw.text((dx + 6, dy - 6), "distractor", fill=(160, 40, 40))
    if len(path) >= 2:
        xy = [tuple(p) for p in pixel(np.stack(path), vp, scene, size).tolist()]
        draw.line(xy, fill=(30, 80, 220), width=2)
    ex, ey = pixel(view.ee, vp, scene, size)
    draw.ellipse((ex - 3, ey - 3, ex + 3, ey + 3), fill=(30, 80, 220))
    return np.asarray(pil)


def legibility(
    view: View, points: NDArray[np.float64], dt: float, observer: ObserverConfig
) -> tuple[tuple[NDArray[np.float64], ...], str]:
    """The posterior plot and the observer's verdict on the episode so far.

    The same observer and clip as ``eval`` and ``score``: it pauses at the first moment
    it is sure, not knowing what comes next, and the clip ends 0.5 s after arrival.
    """
    r = score_episode(points, view.goal, view.distractor, view.viewpoint, dt, observer)
    t = np.arange(len(r.posterior), dtype=np.float64) * dt
    plot = (t, r.posterior, np.full(len(t), observer.threshold))
    if r.t_pause is None:
        seen = "the observer is not yet sure which object the arm is reaching for"
    else:
        which = GUESS_NAMES.get(r.guess, "?")
        seen = f"the observer paused at {r.t_pause:.1f} s and guessed **the {which}**"
        if r.guess != 0:
            seen += " (wrong: this episode scores 0)"
    complete = r.clip.arrived and len(points) >= r.clip.n_samples
    if complete:
        verdict = (
            f"arrived at {r.clip.time_to_goal:.1f} s; pace-fair score "
            f"**{r.pace_fair_score:.2f}** (the path at the demonstrator's pace); observer "
            f"score {r.observer_score:.2f} over the {r.clip.t_video:.1f} s clip (Eq. 3; "
            "1 = sure of the goal at once)"
        )
    else:
        verdict = (
            f"score if the clip ended now: pace-fair **{r.pace_fair_score:.2f}**, "
            f"Eq. 3 {r.observer_score:.2f}"
        )
    return plot, f"P(goal) now **{r.posterior[-1]:.2f}**; {seen}; {verdict}"


def status_text(real_arm: str | None, clamp_note: str | None, message: str, watchers: int) -> str:
    """The status every page shows (the real arm, a clamped target, the latest message)."""
    lines = [real_arm] if real_arm is not None else []
    if clamp_note:
        lines.append(f"**Target clamped**: {clamp_note}")
    if message:
        lines.append(message)
    lines.append(f"{watchers} other tab(s) watching.")
    return "  \n".join(lines)


_KEY_PAIRS = ", ".join(  # the jog keys in their +/- pairs: W/S, A/D, E/Q
    f"{a[0]}/{b[0]}" for a, b in zip(JOG_KEYS[::2], JOG_KEYS[1::2], strict=True)
)
DRIVER_HINT = (
    f"**You drive.** Press Start, then drag the handle on the flange (or {_KEY_PAIRS}, "
    "or a gamepad's sticks) to the goal; the right arrow saves, the left re-records."
)
WATCHER_HINT = "**You watch**: another tab drives; your controls are greyed out."


def _task_label(task: str) -> str:
    """The viewpoint named in a task string (see :func:`task_string`)."""
    m = re.search(r"at the (.+?) view", task)
    return m.group(1) if m else task


def episode_text(
    viewpoint: Viewpoint,
    frames: int | None,
    fps: int,
    per_task: dict[str, int],
    writing: int,
    session: tuple[int, int] | None,
    writing_for: float | None = None,
) -> str:
    """The episode's state (``frames`` recorded, None when not recording), the episodes saved
    per viewpoint, those being written (the oldest for ``writing_for`` s) and the session's
    progress (saved, wanted)."""
    counts = ", ".join(f"{_task_label(task)}: {n}" for task, n in sorted(per_task.items()))
    if frames is not None:
        state = (
            f"**Recording** for the {viewpoint} observer: {frames / fps:.1f} s ({frames} frames)"
        )
    else:
        state = f"Not recording (observer: {viewpoint})"
    text = f"{state}  \nSaved per viewpoint: {counts or 'none yet'}"
    if writing > 0:
        since = f", {writing_for:.1f} s so far" if writing_for is not None else ""
        text += f" (**saving**: {writing} being written{since})"
    if session is not None:
        text += f"  \nSession: {session[0]} of {session[1]}"
    return text


def show_status(pages: Sequence[Page], status: str, episode: str, dead: bool) -> None:
    """Write the status and the episode's state on every page (``dead``: the recorder is
    gone, nothing can be recorded any more, so stop offering it)."""
    for page in pages:
        if dead:
            page.start.disabled = page.save.disabled = page.rerecord.disabled = True
        mine = f"{DRIVER_HINT if page.driving else WATCHER_HINT}  \n{status}"
        if page.status.content != mine:
            page.status.content = mine
        if page.episode.content != episode:
            page.episode.content = episode


class Display:
    """The display thread; the constructor only stores. ``frame`` gives the latest frame to
    draw, ``write`` runs a write to the pages (on viser's loop, waiting for it), ``after``
    runs after each refresh (the status), ``on_error`` hears of the error that ended the
    thread (only a first refresh that fails ends it: no renderer), ``on_problem`` of a later
    refresh that failed."""

    def __init__(
        self,
        size: tuple[int, int],
        dt: float,
        observer: ObserverConfig,
        ambiguity_radius: float,
        frame: Callable[[], Frame],
        after: Callable[[], None],
        on_error: Callable[[BaseException], None],
        write: Callable[[Callable[[], None]], None] = lambda fn: fn(),
        on_problem: Callable[[str], None] = lambda text: None,
    ) -> None:
        self.size = size
        """(height, width) of the observer's view, pixels."""
        self.dt = dt
        self.observer = observer
        self.ambiguity_radius = ambiguity_radius
        self._frame = frame
        self._after = after
        self._on_error = on_error
        self._write = write
        self._on_problem = on_problem
        self._plotted = False  # a path's belief is on the pages (cleared when it ends)
        self.failed_refreshes = 0
        """Refreshes that raised (each told; the display went on)."""
        self.legibility_text = ""
        """The live legibility feedback, as every page shows it."""
        self.ready = threading.Event()
        """Set once the first refresh is done (the renderer made, the shaders compiled)."""
        self._wake = threading.Event()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None

    def start(self, model: mujoco.MjModel, cfg: SimulationConfig) -> None:
        """Start the thread, rendering with its own state of ``model``."""
        self._thread = threading.Thread(
            target=self._run, args=(model, cfg), name="legible-il-display", daemon=True
        )
        self._thread.start()

    def wake(self) -> None:
        """Refresh now rather than at the next period."""
        self._wake.set()

    def stop(self) -> None:
        self._stop.set()
        self._wake.set()
        if self._thread is not None:
            self._thread.join()

    def _run(self, model: mujoco.MjModel, cfg: SimulationConfig) -> None:
        """Refresh the observer's view, the legibility feedback and the status at 5 Hz.

        Off the control thread: rendering (which releases the interpreter lock) and drawing
        would otherwise take 10 to 20 ms out of every sixth tick. It renders with its own
        state (sharing the compiled model), so it never reads the simulation mid-step.
        """
        sim = Simulation(model, cfg)
        try:
            # The first refresh makes the EGL context, compiles the shaders and imports what
            # drawing needs: up to a second holding the interpreter on a loaded machine, done
            # before the panel's start() returns, so it never stalls a recording or the real
            # arm's stream.
            self.refresh(sim)
            self.ready.set()
            # Not niced: a thread that holds the interpreter lock should get it back soon, or
            # the control loop, waiting for that lock, waits behind every other process too.
            while not self._stop.is_set():
                self._wake.wait(DISPLAY_PERIOD_S)
                self._wake.clear()
                if not self._stop.is_set():
                    self._refresh_or_tell(sim)
        except BaseException as err:  # handed over: start() or the main thread says it
            self._on_error(err)
        finally:
            sim.close()  # on the thread that made its EGL context

    def _refresh_or_tell(self, sim: Simulation) -> None:
        try:
            self.refresh(sim)
        except Exception as err:  # told, and the next refresh tries again
            self.failed_refreshes += 1
            text = f"display refresh failed ({type(err).__name__}: {err}); retrying"
            if self.failed_refreshes == 1 or self.failed_refreshes % 50 == 0:
                print(f"legible-il record: {text} [{self.failed_refreshes}]", file=sys.stderr)
            with contextlib.suppress(Exception):  # the pages may be what fails; stderr has it
                self._on_problem(text)

    def refresh(self, sim: Simulation) -> None:
        """One refresh of every page, from the latest frame."""
        frame = self._frame()
        view, pages = frame.view, frame.pages
        path = view.path[:]  # the control thread appends to it
        degrees = [round(float(q) * 2) / 2 for q in np.degrees(view.qpos)]
        height, width = self.size
        sim.reset(view.qpos, view.goal, view.distractor)
        image = sim.render(view.viewpoint, width, height)
        image = overlay(image, view, path, sim.cfg.scene, self.ambiguity_radius)
        plot = None
        if len(path) >= 2:
            plot, self.legibility_text = legibility(view, np.stack(path), self.dt, self.observer)
            self._plotted = True
        else:
            if self._plotted:  # the episode ended (saved or dropped): its belief goes too
                plot = blank_plot(self.observer.threshold)
                self._plotted = False
            if not frame.recording:
                self.legibility_text = "Start an episode to see how legible it is."
        text = self.legibility_text

        def write() -> None:
            for page in pages:
                if frame.show_joints:
                    for slider, q in zip(page.joints, degrees, strict=True):
                        slider.value = q
                page.observer.image = image
                if plot is not None:
                    page.posterior.data = plot
                if page.legibility.content != text:
                    page.legibility.content = text

        self._write(write)
        self._after()
