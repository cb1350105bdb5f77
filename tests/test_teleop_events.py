"""What the panel's inputs do (legible_il.teleop.events): only the driving tab drives, a
watcher's input is undone or answered, and each control hands the right operation to the
control thread. The tabs are the panel's own (legible_il.teleop.session.Tabs); the rest of
the panel is a Host (the Protocol the events are written against) that records what it is
handed and runs nothing, as the control thread would run it later."""

from __future__ import annotations

import math
from collections.abc import Callable
from concurrent.futures import Future
from types import SimpleNamespace
from typing import Any, cast

import numpy as np
import pytest

from legible_il.task.viewpoint import Viewpoint
from legible_il.teleop.events import Host, PanelEvents
from legible_il.teleop.jog import JOG_STEP_M
from legible_il.teleop.page import RANDOM_CHOICE
from legible_il.teleop.session import Tabs

DRIVER, WATCHER = 1, 2


class Recorder:
    """Records each call made on it, by name (the scenes, the motion: the control thread's)."""

    random_views: bool

    def __init__(self, **attrs: Any) -> None:
        self.calls: list[tuple[str, tuple[Any, ...], dict[str, Any]]] = []
        self.__dict__.update(attrs)

    def __getattr__(self, name: str) -> Callable[..., None]:
        def call(*args: Any, **kwargs: Any) -> None:
            self.calls.append((name, args, kwargs))

        call.__name__ = name
        return call


class PageStub:
    """The parts of a tab's page (legible_il.teleop.page.Page) the events read."""

    def __init__(self, client_id: int = 0) -> None:
        self.client_id = client_id
        self.driving = False
        self.joints = [SimpleNamespace(value=v) for v in (0.0, 10.0, -20.0, 0.0, 45.0, 90.0)]
        self.view = SimpleNamespace(value="top")
        self.azimuth = SimpleNamespace(value=30.0, visible=False)
        self.elevation = SimpleNamespace(value=40.0, visible=False)

    def set_driving(self, drives: bool) -> None:
        self.driving = drives


class TestHost:
    """The panel as the events see it; ``submitted`` is what the control thread would run."""

    __test__ = False

    def __init__(self) -> None:
        self.tabs: Tabs[PageStub] = Tabs()
        self.motion = Recorder()
        self.scenes = Recorder(random_views=False)
        self.gizmos = SimpleNamespace(goal=object(), distractor=object())
        self.display = Recorder()
        self.real = None
        self.server: Any = None
        self.submitted: list[Callable[[], Any]] = []
        self.said: list[str] = []
        self.nudged: list[Any] = []
        self.ops: list[str] = []

    def submit(self, op: Callable[[], Any]) -> Future[Any]:
        self.submitted.append(op)
        return Future()

    def run_submitted(self) -> None:
        ops, self.submitted = self.submitted, []
        for op in ops:
            op()

    def say(self, text: str) -> None:
        self.said.append(text)

    def nudge(self, step: Any) -> None:
        self.nudged.append(step)

    def __getattr__(self, name: str) -> Callable[[], str]:
        def op() -> str:
            self.ops.append(name)
            return name

        return op


@pytest.fixture
def host() -> TestHost:
    h = TestHost()
    assert h.tabs.connect(DRIVER) and not h.tabs.connect(WATCHER)
    return h


def _events(host: TestHost) -> PanelEvents:
    return PanelEvents(cast(Host, host))


def _event(client_id: int | None, **kw: Any) -> Any:
    return SimpleNamespace(client_id=client_id, client=None, **kw)


def test_the_page_buttons_are_the_panels_operations(host: TestHost) -> None:
    events = _events(host)
    for name in ("start_episode", "save_episode", "discard_episode", "rerecord", "new_scene"):
        assert getattr(events, name)() == name
    assert events.home() == "home"
    want = ["start_episode", "save_episode", "discard_episode", "rerecord", "new_scene", "home"]
    assert host.ops == want


def test_a_driven_control_runs_for_the_driver_and_is_answered_for_a_watcher(
    host: TestHost,
) -> None:
    ran: list[str] = []
    callback = _events(host).driven(lambda: ran.append("op"))
    callback(_event(DRIVER))
    callback(_event(None))  # the server's own input drives too
    host.run_submitted()
    assert ran == ["op", "op"] and host.said == []
    callback(_event(WATCHER))
    host.run_submitted()
    assert ran == ["op", "op"] and host.said == ["only the driving tab can do that"]
    assert host.tabs.ignored_inputs == 1


def test_hotkeys_are_lerobots_recording_keys_and_the_jog_keys(host: TestHost) -> None:
    keys = {key: op for _, key, op in _events(host).hotkeys()}
    assert {"arrowright", "arrowleft", "escape", "W", "S", "A", "D", "E", "Q"} == set(keys)
    keys["arrowright"]()
    keys["escape"]()
    assert host.ops == ["save_episode", "stop_session"]
    keys["W"]()
    keys["Q"]()
    np.testing.assert_allclose(host.nudged, [(JOG_STEP_M, 0, 0), (0, 0, -JOG_STEP_M)])


def test_a_joint_slider_jogs_that_joint_in_radians_for_the_driver_only(host: TestHost) -> None:
    page = PageStub()
    callback = _events(host).on_jog(cast(Any, page), 4)
    callback(_event(None))  # the panel showing the joints: no motion
    callback(_event(WATCHER))
    assert host.submitted == []
    callback(_event(DRIVER))
    host.run_submitted()
    assert host.motion.calls == [("jog", (4, math.radians(45.0)), {})]


def test_a_drag_of_the_flange_gizmo_sets_the_target_and_a_watchers_snaps_back(
    host: TestHost,
) -> None:
    events = _events(host)
    target = SimpleNamespace(position=(0.4, 0.1, 0.2))
    events.on_target_drag(_event(DRIVER, target=target, phase="update"))
    events.on_target_drag(_event(DRIVER, target=target, phase="end"))
    events.on_target_drag(_event(WATCHER, target=target, phase="update"))
    host.run_submitted()
    (n1, a1, k1), (n2, _, k2), (n3, a3, _) = host.motion.calls
    assert (n1, n2, n3) == ("set_target", "set_target", "snap_back") and a3 == ()
    np.testing.assert_array_equal(a1[0], [0.4, 0.1, 0.2])
    assert k1 == {"snap": False} and k2 == {"snap": True}  # snapped when the drag ends


def test_objects_are_placed_when_their_drag_ends_and_a_watchers_is_put_back(
    host: TestHost,
) -> None:
    events = _events(host)
    goal = SimpleNamespace(position=(0.5, 0.2, 0.05))
    host.gizmos.goal = goal
    other = SimpleNamespace(position=(0.5, -0.2, 0.05))
    events.on_object_drag(_event(DRIVER, target=goal, phase="update"))  # not yet
    assert host.submitted == []
    events.on_object_drag(_event(DRIVER, target=goal, phase="end"))
    events.on_object_drag(_event(DRIVER, target=other, phase="end"))
    events.on_object_drag(_event(WATCHER, target=goal, phase="end"))
    host.run_submitted()
    (n1, _, k1), (n2, _, k2), (n3, _, _) = host.scenes.calls
    assert (n1, n2, n3) == ("set_objects", "set_objects", "put_back")
    np.testing.assert_array_equal(k1["goal"], [0.5, 0.2, 0.05])
    np.testing.assert_array_equal(k2["distractor"], [0.5, -0.2, 0.05])


@pytest.mark.parametrize(
    ("choice", "want"),
    [("top", Viewpoint.top()), ("side", Viewpoint.side()), ("custom", Viewpoint(30.0, 40.0))],
)
def test_the_view_choice_sets_the_viewpoint(host: TestHost, choice: str, want: Viewpoint) -> None:
    page = PageStub()
    page.view.value = choice
    _events(host).on_view_change(cast(Any, page))(_event(DRIVER))
    host.run_submitted()
    assert host.scenes.calls == [("set_viewpoint", (want,), {})]
    assert page.azimuth.visible is page.elevation.visible is (choice == "custom")


def test_a_random_view_is_drawn_once_and_a_watchers_choice_is_undone(host: TestHost) -> None:
    page = PageStub()
    page.view.value = RANDOM_CHOICE
    callback = _events(host).on_view_change(cast(Any, page))
    callback(_event(DRIVER))
    host.scenes.random_views = True
    callback(_event(DRIVER))  # random already: only shown again
    callback(_event(WATCHER))  # shown as it is: the watcher's page is set back
    callback(_event(None))  # the panel itself showing its viewpoint: nothing
    host.run_submitted()
    assert [c[0] for c in host.scenes.calls] == [
        "set_random_views",
        "show_viewpoint",
        "show_viewpoint",
    ]


def test_when_the_driver_leaves_the_oldest_tab_drives_and_the_arm_holds(host: TestHost) -> None:
    events = _events(host)
    watcher_page = PageStub(WATCHER)
    assert host.tabs.attach(WATCHER, watcher_page) and not watcher_page.driving
    host.server = SimpleNamespace(get_clients=lambda: {})  # the heir's tab already gone too
    events.on_disconnect(cast(Any, SimpleNamespace(client_id=WATCHER + 10)))  # never drove
    assert host.submitted == [] and host.tabs.driver == DRIVER
    events.on_disconnect(cast(Any, SimpleNamespace(client_id=DRIVER)))
    assert host.tabs.driver == WATCHER and watcher_page.driving
    host.run_submitted()
    assert host.ops == ["driver_lost"]
    assert [c[0] for c in host.display.calls] == ["wake", "wake"]
