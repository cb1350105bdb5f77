"""What the panel's inputs do: tabs connecting and leaving, the page's controls, the gizmos.

These run on viser's threads. They never touch the simulation, the IK or the recorder: they
check who sent the event (only the driving tab drives; a watcher's drag of the one shared
3D scene is undone) and hand an operation to the control thread (``host.submit``).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from concurrent.futures import Future
from typing import Any, Protocol

import numpy as np
import viser

from legible_il.task.simulation import Simulation
from legible_il.task.viewpoint import Viewpoint
from legible_il.teleop.config import RecordConfig
from legible_il.teleop.display import Display
from legible_il.teleop.gizmos import Gizmos, look_from
from legible_il.teleop.jog import JOG_KEYS, JOG_STEP_M
from legible_il.teleop.motion import Motion
from legible_il.teleop.page import RANDOM_CHOICE, ArmControls, Page, PageActions, build_page
from legible_il.teleop.scenes import Scenes
from legible_il.teleop.session import Tabs

__all__ = ["Host", "PanelEvents"]

Callback = Callable[[Any], None]


class _RealArm(Protocol):
    robot: Any

    def controls(self, gui: viser.GuiApi) -> ArmControls: ...


class Host(Protocol):
    """What the events need of the panel: its operations, and the parts it owns."""

    @property
    def cfg(self) -> RecordConfig: ...
    @property
    def observer_threshold(self) -> float: ...
    @property
    def server(self) -> viser.ViserServer: ...
    @property
    def sim(self) -> Simulation: ...
    @property
    def real(self) -> _RealArm | None: ...
    @property
    def tabs(self) -> Tabs[Page]: ...
    @property
    def scenes(self) -> Scenes: ...
    @property
    def motion(self) -> Motion: ...
    @property
    def gizmos(self) -> Gizmos: ...
    @property
    def display(self) -> Display: ...

    def submit(self, op: Callable[[], Any]) -> Future[Any]: ...
    def say(self, text: str) -> None: ...
    def driver_lost(self) -> None: ...
    def start_episode(self) -> object: ...
    def save_episode(self) -> object: ...
    def discard_episode(self) -> object: ...
    def rerecord(self) -> object: ...
    def stop_session(self) -> object: ...
    def new_scene(self) -> object: ...
    def home(self) -> object: ...
    def nudge(self, step: Any) -> None: ...


class PanelEvents(PageActions):
    """The callbacks viser calls, and what each page's controls do; the constructor only
    stores."""

    def __init__(self, host: Host) -> None:
        self.host = host

    # The page's buttons: the panel's operations, on the control thread (see driven).

    def start_episode(self) -> object:
        return self.host.start_episode()

    def save_episode(self) -> object:
        return self.host.save_episode()

    def discard_episode(self) -> object:
        return self.host.discard_episode()

    def rerecord(self) -> object:
        return self.host.rerecord()

    def new_scene(self) -> object:
        return self.host.new_scene()

    def home(self) -> object:
        return self.host.home()

    def hotkeys(self) -> tuple[tuple[str, str, Callable[[], Any]], ...]:
        """The keyboard shortcuts of ``lerobot-record``, and the flange's jog keys."""
        host = self.host
        jogs = tuple(
            (
                f"Move the flange {what}",
                key,
                lambda d=direction: host.nudge(tuple(JOG_STEP_M * c for c in d)),
            )
            for key, what, direction in JOG_KEYS
        )
        return (
            ("Save episode", "arrowright", host.save_episode),
            ("Re-record episode", "arrowleft", host.rerecord),
            ("Stop recording (finalise the dataset)", "escape", host.stop_session),
            *jogs,
        )

    # -- who drives ------------------------------------------------------------------------

    def on_connect(self, client: viser.ClientHandle) -> None:
        host = self.host
        drives = host.tabs.connect(client.client_id)
        real = host.real
        page = build_page(
            client,
            self,
            viewpoint=host.scenes.viewpoint,
            image_shape=(host.cfg.height, host.cfg.width),
            real_arm=real.controls if real is not None else None,
            drives=drives,
            threshold=host.observer_threshold,
        )
        page.show_objects(host.sim.goal, host.sim.distractor)
        if not host.tabs.attach(client.client_id, page):  # gone while its page was built
            return
        # The viewpoint may have changed meanwhile.
        page.show_viewpoint(host.scenes.viewpoint, host.scenes.random_views)
        if page.driving:
            client.add_notification(
                "You drive the robot", "Other tabs can watch but not drive.", auto_close_seconds=5
            )
        else:
            client.add_notification(
                "Watching",
                "Another tab drives the robot; your controls are greyed out.",
                color="yellow",
            )
        host.display.wake()

    def on_disconnect(self, client: viser.ClientHandle) -> None:
        host = self.host
        # A change of driver disables motion before the new driver is named (the stream stops
        # sending before the control thread hears of it): whoever drives next, and anyone
        # watching the driver change, finds it disabled.
        disable = host.real.robot.disable_motion if host.real is not None else None
        # The tab connected longest takes over; the arm holds until it moves it.
        lost, heir = host.tabs.disconnect(client.client_id, before_handover=disable)
        if lost:
            host.submit(host.driver_lost)
        if heir is not None:
            heir_client = host.server.get_clients().get(heir.client_id)
            if heir_client is not None:
                body = "The driving tab disconnected; the arm holds still until you move it."
                if host.real is not None:
                    body += " Motion is disabled (shadow mode): press Enable motion to drive it."
                heir_client.add_notification("You drive the robot now", body, auto_close_seconds=8)
        host.display.wake()

    def driven(self, op: Callable[[], Any]) -> Callback:
        """The callback of a control: ``op`` runs on the control thread if the driving tab
        sent the event (a watcher's controls are greyed out, but an event may still come)."""
        host = self.host

        def callback(event: Any) -> None:
            if host.tabs.may_drive(event.client_id):
                host.submit(op)
            else:
                host.submit(lambda: host.say("only the driving tab can do that"))

        return callback

    # -- the page's controls ---------------------------------------------------------------

    def on_jog(self, page: Page, joint: int) -> Callback:
        host = self.host

        def callback(event: viser.GuiEvent) -> None:
            if event.client_id is None:  # the panel showing the joints: no motion
                return
            if host.tabs.may_drive(event.client_id):
                angle = math.radians(float(page.joints[joint].value))
                host.submit(lambda: host.motion.jog(joint, angle))

        return callback

    def on_place(self, page: Page) -> Callback:
        """Place objects: at the coordinates typed in the page that pressed it."""

        def place() -> None:
            self.host.scenes.place_typed(page.goal_xy.value, page.distractor_xy.value)

        return self.driven(place)

    def on_view_change(self, page: Page) -> Callback:
        host = self.host

        def callback(event: viser.GuiEvent) -> None:
            scenes = host.scenes
            if event.client_id is None:  # the panel itself showing its viewpoint
                return
            if not host.tabs.may_drive(event.client_id):
                host.submit(scenes.show_viewpoint)
                return
            choice = page.view.value
            if choice == RANDOM_CHOICE:  # the sliders only show the view drawn
                host.submit(
                    scenes.show_viewpoint if scenes.random_views else scenes.set_random_views
                )
                return
            custom = choice == "custom"
            page.azimuth.visible = page.elevation.visible = custom
            if choice == "top":
                vp = Viewpoint.top()
            elif choice == "side":
                vp = Viewpoint.side()
            else:
                vp = Viewpoint(float(page.azimuth.value), float(page.elevation.value))
            host.submit(lambda: scenes.set_viewpoint(vp))

        return callback

    def on_look(self, page: Page) -> Callback:
        del page  # the event names the tab
        return self._look

    def _look(self, event: viser.GuiEvent) -> None:
        """Move the clicking tab's camera to the observer's view (anyone may look)."""
        if event.client is not None:
            look_from(event.client, self.host.scenes.viewpoint, self.host.sim.cfg.scene)

    # -- the gizmos ------------------------------------------------------------------------

    def on_target_drag(self, event: viser.TransformControlsEvent) -> None:
        """The end-effector gizmo's callback: the driver's drag sets the IK target."""
        host = self.host
        position = np.array(event.target.position, dtype=float)
        if not host.tabs.may_drive(event.client_id):
            host.submit(host.motion.snap_back)
            return
        host.submit(lambda: host.motion.set_target(position, snap=event.phase == "end"))

    def on_object_drag(self, event: viser.TransformControlsEvent) -> None:
        """The goal's and distractor's gizmo callback: places them when the drag ends."""
        host = self.host
        if event.phase != "end":
            return
        position = np.array(event.target.position, dtype=float)
        if not host.tabs.may_drive(event.client_id):
            host.submit(host.scenes.put_back)
            return
        if event.target is host.gizmos.goal:
            host.submit(lambda: host.scenes.set_objects(goal=position))
        else:
            host.submit(lambda: host.scenes.set_objects(distractor=position))
