"""One tab's page (legible_il.teleop.page) on a real viser server's GUI: every control that
drives is greyed out for a watcher, and only the observer's camera button and the emergency
stop stay live. The panel's browser tests (test_panel, test_safety_panel) check the same in
Chromium."""

from __future__ import annotations

import dataclasses
import socket
from collections.abc import Callable, Iterator
from types import SimpleNamespace
from typing import Any, cast

import pytest
import viser

from legible_il.task.viewpoint import Viewpoint
from legible_il.teleop.page import ArmControls, Page, build_page, view_choice


class Actions:
    """A PageActions that records which operation each control was wired to."""

    def __init__(self) -> None:
        self.wired: list[str] = []

    def driven(self, op: Callable[[], Any]) -> Callable[[Any], None]:
        self.wired.append(getattr(op, "__name__", "?"))
        return lambda event: None

    def on_view_change(self, page: Page) -> Callable[[Any], None]:
        return lambda event: None

    on_look = on_view_change
    on_place = on_view_change

    def on_jog(self, page: Page, joint: int) -> Callable[[Any], None]:
        return lambda event: None

    def hotkeys(self) -> tuple[tuple[str, str, Callable[[], Any]], ...]:
        return (("Save episode", "arrowright", self.save_episode),)

    def start_episode(self) -> None: ...
    def save_episode(self) -> None: ...
    def discard_episode(self) -> None: ...
    def rerecord(self) -> None: ...
    def new_scene(self) -> None: ...
    def home(self) -> None: ...


@pytest.fixture
def server() -> Iterator[viser.ViserServer]:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    srv = viser.ViserServer(host="127.0.0.1", port=port, verbose=False)
    yield srv
    srv.stop()


def arm(gui: viser.GuiApi) -> ArmControls:
    return ArmControls(
        stop=gui.add_button("EMERGENCY STOP"),
        enable=gui.add_button("Enable motion"),
        shadow=gui.add_button("Shadow mode"),
        clear=gui.add_button("Clear fault"),
        state=gui.add_markdown(""),
    )


def handles(page: Page) -> list[Any]:
    """Every GUI handle the page holds (its fields, the tuples and the arm's folder)."""
    out: list[Any] = []
    for f in dataclasses.fields(page):
        value = getattr(page, f.name)
        if isinstance(value, tuple):
            out += list(value)
        elif isinstance(value, ArmControls):
            out += [getattr(value, g.name) for g in dataclasses.fields(value)]
        elif f.name != "client_id":
            out.append(value)
    return out


def test_a_watching_page_greys_out_every_control_but_looking_and_the_stop(server):
    # The server's own GUI stands in for a tab's: the same GuiApi class client.gui is.
    client = cast(viser.ClientHandle, SimpleNamespace(gui=server.gui, client_id=7))
    actions = Actions()
    page = build_page(
        client,
        actions,
        viewpoint=Viewpoint(30.0, 45.0),
        image_shape=(48, 64),
        real_arm=arm,
        drives=False,
    )
    assert page.client_id == 7 and not page.driving
    assert page.arm is not None
    live = {id(page.look), id(page.arm.stop)}
    displays = (viser.GuiMarkdownHandle, viser.GuiImageHandle, viser.GuiUplotHandle)
    for handle in handles(page):
        if isinstance(handle, displays):
            continue
        assert handle.disabled is (id(handle) not in live), handle
    page.set_driving(True)
    assert page.driving and all(not h.disabled for h in page.controls())
    # Each button is wired to its operation, the hotkey too.
    assert set(actions.wired) >= {
        "start_episode",
        "save_episode",
        "discard_episode",
        "rerecord",
        "new_scene",
        "home",
    }
    # A custom viewpoint shows its sliders; a named one hides them.
    assert page.view.value == "custom" and page.azimuth.visible
    page.show_viewpoint(Viewpoint.top())
    assert page.view.value == "top" and not page.azimuth.visible


def test_view_choice_names_the_dropdown_entry():
    assert view_choice(Viewpoint.top()) == "top"
    assert view_choice(Viewpoint.side()) == "side"
    assert view_choice(Viewpoint(10.0, 20.0)) == "custom"
