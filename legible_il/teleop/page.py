"""One browser tab's page of the teleop panel: its controls and what it shows.

viser builds a GUI per client (``client.gui``), and the panel gives every tab a page of its
own, so that a watching tab's controls are greyed out while the driving tab's work. (The
server still refuses a watcher's input, should one arrive.) What the pages show is the same
in every tab: the panel writes it to each page.

The page only builds and holds the handles; what a click does is the panel's
(:class:`PageActions`), so this module knows nothing of the robot or the recorder.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Literal, Protocol

import numpy as np
import viser
import viser.uplot
from numpy.typing import NDArray

from legible_il.arm.xarm6 import HOME_QPOS, JOINT_LIMITS, JOINT_NAMES
from legible_il.legibility.observer import DEFAULT_OBSERVER
from legible_il.task.viewpoint import Viewpoint

__all__ = [
    "RANDOM_CHOICE",
    "ArmControls",
    "Page",
    "PageActions",
    "ViewChoice",
    "blank_plot",
    "build_page",
    "view_choice",
]

ViewChoice = Literal["top", "side", "custom", "random per episode"]
RANDOM_CHOICE: ViewChoice = "random per episode"
"""The dropdown entry that draws a fresh view for every episode (the sliders show it)."""
Callback = Callable[[Any], None]


def view_choice(vp: Viewpoint) -> ViewChoice:
    """The dropdown entry that shows ``vp``."""
    return "top" if vp.name == "top" else "side" if vp.name else "custom"


class PageActions(Protocol):
    """What the page's controls do: each returns the callback viser calls with its event."""

    def driven(self, op: Callable[[], Any]) -> Callback:
        """Runs ``op`` on the control thread if the event came from the driving tab."""
        ...

    def on_view_change(self, page: Page) -> Callback: ...

    def on_look(self, page: Page) -> Callback: ...

    def on_jog(self, page: Page, joint: int) -> Callback: ...

    def on_place(self, page: Page) -> Callback: ...

    def hotkeys(self) -> tuple[tuple[str, str, Callable[[], Any]], ...]:
        """(label, key, operation) of each keyboard shortcut."""
        ...

    def start_episode(self) -> object: ...

    def save_episode(self) -> object: ...

    def discard_episode(self) -> object: ...

    def rerecord(self) -> object: ...

    def new_scene(self) -> object: ...

    def home(self) -> object: ...


@dataclass(eq=False)
class ArmControls:
    """The real arm's folder of one page."""

    stop: viser.GuiButtonHandle
    """The emergency stop: any tab may press it, watching or not."""
    enable: viser.GuiButtonHandle
    shadow: viser.GuiButtonHandle
    clear: viser.GuiButtonHandle
    state: viser.GuiMarkdownHandle


@dataclass(eq=False)
class Page:
    """The handles of one tab's page."""

    client_id: int
    status: viser.GuiMarkdownHandle
    start: viser.GuiButtonHandle
    save: viser.GuiButtonHandle
    discard: viser.GuiButtonHandle
    rerecord: viser.GuiButtonHandle
    episode: viser.GuiMarkdownHandle
    commands: tuple[viser.CommandHandle, ...]
    view: viser.GuiDropdownHandle[ViewChoice]
    azimuth: viser.GuiSliderHandle[float]
    elevation: viser.GuiSliderHandle[float]
    look: viser.GuiButtonHandle
    observer: viser.GuiImageHandle
    posterior: viser.GuiUplotHandle
    legibility: viser.GuiMarkdownHandle
    joints: tuple[viser.GuiSliderHandle[float], ...]
    new_scene: viser.GuiButtonHandle
    home: viser.GuiButtonHandle
    goal_xy: viser.GuiVector2Handle
    distractor_xy: viser.GuiVector2Handle
    place: viser.GuiButtonHandle
    arm: ArmControls | None = None

    def controls(self) -> list[Any]:
        """Every control that drives: greyed out while the tab watches. Looking from the
        observer and the emergency stop stay live in every tab."""
        handles: list[Any] = [
            self.start,
            self.save,
            self.discard,
            self.rerecord,
            *self.commands,
            self.view,
            self.azimuth,
            self.elevation,
            *self.joints,
            self.new_scene,
            self.home,
            self.goal_xy,
            self.distractor_xy,
            self.place,
        ]
        if self.arm is not None:
            handles += [self.arm.enable, self.arm.shadow, self.arm.clear]
        return handles

    def set_driving(self, drives: bool) -> None:
        for handle in self.controls():
            handle.disabled = not drives

    @property
    def driving(self) -> bool:
        return not self.start.disabled

    def show_viewpoint(self, vp: Viewpoint, random: bool = False) -> None:
        """Put the viewpoint controls on ``vp`` (the callbacks ignore the server's own sets);
        ``random``: on the random-per-episode entry, its sliders showing the view drawn."""
        choice = RANDOM_CHOICE if random else view_choice(vp)
        self.azimuth.value = vp.azimuth
        self.elevation.value = vp.elevation
        self.view.value = choice
        self.azimuth.visible = self.elevation.visible = choice in ("custom", RANDOM_CHOICE)

    def show_objects(self, goal: NDArray[np.float64], distractor: NDArray[np.float64]) -> None:
        self.goal_xy.value = (round(float(goal[0]), 4), round(float(goal[1]), 4))
        self.distractor_xy.value = (round(float(distractor[0]), 4), round(float(distractor[1]), 4))


def blank_plot(threshold: float) -> tuple[NDArray[np.float64], ...]:
    """The belief plot before an episode has a path: a page starts with it, and the display
    puts it back once an episode ends."""
    return (np.zeros(1), np.full(1, 0.5), np.full(1, threshold))


def build_page(
    client: viser.ClientHandle,
    actions: PageActions,
    *,
    viewpoint: Viewpoint,
    image_shape: tuple[int, int],
    real_arm: Callable[[viser.GuiApi], ArmControls] | None = None,
    drives: bool,
    threshold: float = DEFAULT_OBSERVER.threshold,
) -> Page:
    """Build one tab's page (``real_arm`` adds the real arm's folder first; ``threshold``
    is the automatic observer's, drawn under its belief)."""
    gui = client.gui
    arm = real_arm(gui) if real_arm is not None else None
    status = gui.add_markdown("")
    with gui.add_folder("Episode"):
        start = gui.add_button("Start", color="green", hint="Record from home")
        save = gui.add_button("Save", color="blue", hint="Right arrow")
        discard = gui.add_button("Discard", color="red")
        rerecord = gui.add_button("Re-record", hint="Left arrow")
        episode = gui.add_markdown("")
    for button, op in (
        (start, actions.start_episode),
        (save, actions.save_episode),
        (discard, actions.discard_episode),
        (rerecord, actions.rerecord),
    ):
        button.on_click(actions.driven(op))
    commands = []
    for label, key, op in actions.hotkeys():
        command = gui.add_command(label, hotkey=key)  # type: ignore[arg-type]
        command.on_trigger(actions.driven(op))  # type: ignore[arg-type]
        commands.append(command)

    with gui.add_folder("Observer"):
        choice = view_choice(viewpoint)
        custom = choice == "custom"
        view = gui.add_dropdown(
            "Viewpoint", ("top", "side", "custom", RANDOM_CHOICE), initial_value=choice
        )
        azimuth = gui.add_slider("Azimuth", -180.0, 180.0, 1.0, viewpoint.azimuth, visible=custom)
        elevation = gui.add_slider("Elevation", 0.0, 90.0, 1.0, viewpoint.elevation, visible=custom)
        look = gui.add_button("Look from the observer")
        observer = gui.add_image(
            np.zeros((*image_shape, 3), np.uint8), label="What the observer sees"
        )
        posterior = gui.add_uplot(
            blank_plot(threshold),
            (
                viser.uplot.Series(label="t (s)"),
                viser.uplot.Series(label="P(goal)", stroke="green", width=2),
                viser.uplot.Series(label="observer's threshold", stroke="gray", dash=(4.0, 4.0)),
            ),
            title="Observer's belief in the goal",
            scales={"x": viser.uplot.Scale(time=False), "y": viser.uplot.Scale(range=(0, 1))},
            aspect=2.0,
        )
        legibility = gui.add_markdown("")

    with gui.add_folder("Joints", expand_by_default=False):
        joints = []
        for i, name in enumerate(JOINT_NAMES):
            lo, hi = np.degrees(JOINT_LIMITS[i])
            joints.append(
                gui.add_slider(
                    f"{name} (deg)", float(lo), float(hi), 0.5, float(np.degrees(HOME_QPOS[i]))
                )
            )

    with gui.add_folder("Scene"):
        new_scene = gui.add_button("New scene", hint="Ambiguous for the observer")
        home = gui.add_button("Home")
    new_scene.on_click(actions.driven(actions.new_scene))
    home.on_click(actions.driven(actions.home))

    # The operator measures where the physical objects stand and types them (either robot).
    with gui.add_folder("Objects (m)"):
        goal_xy = gui.add_vector2("Goal x, y", (0.4, 0.1), step=0.005)
        distractor_xy = gui.add_vector2("Distractor x, y", (0.4, -0.1), step=0.005)
        place = gui.add_button("Place objects", hint="At the coordinates typed above")

    page = Page(
        client.client_id,
        status,
        start,
        save,
        discard,
        rerecord,
        episode,
        tuple(commands),
        view,
        azimuth,
        elevation,
        look,
        observer,
        posterior,
        legibility,
        tuple(joints),
        new_scene,
        home,
        goal_xy,
        distractor_xy,
        place,
        arm,
    )
    for handle in (view, azimuth, elevation):
        handle.on_update(actions.on_view_change(page))
    look.on_click(actions.on_look(page))
    for i, slider in enumerate(joints):
        slider.on_update(actions.on_jog(page, i))
    place.on_click(actions.on_place(page))
    page.set_driving(drives)
    return page
