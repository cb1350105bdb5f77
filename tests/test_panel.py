"""The browser teleop panel, driven as a person drives it: a real viser server and a real
headless Chromium (Debian's ``chromium``) through Playwright.

Clicks go through the page (Playwright on viser's buttons, and a hotkey). One test drags the
gizmo with the mouse in the page's 3D view (the gizmo projected to pixels with the tab's own
camera, as viser reports it); the others, which need many precise waypoints, feed the drag to
the panel through the gizmo's callback with the event viser would deliver.
"""

from __future__ import annotations

import os
import re
import socket
import time
import urllib.error
import urllib.request
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any, cast

import numpy as np
import pytest
import viser
import viser.transforms as vtf
from playwright.sync_api import Browser, Locator, Page, expect, sync_playwright

from legible_il.arm.xarm6 import JOINT_NAMES
from legible_il.task.viewpoint import Viewpoint
from legible_il.teleop.panel import RecordConfig
from legible_il.teleop.panel_app import Panel

CHROMIUM = "/usr/bin/chromium"
# The flags of ../shared/platform.md; --disable-software-rasterizer would kill WebGL.
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
TIMEOUT = 20.0
PAGE_TIMEOUT = 60.0  # a page's first load on a loaded two-core machine
HIDE_CANVAS = """
document.addEventListener("DOMContentLoaded", () => {
  const style = document.createElement("style");
  style.textContent = "canvas { display: none !important; }";
  document.head.appendChild(style);
});
"""


def plain_lighting(panel: Panel) -> None:
    """No image-based lighting and no shadows in the panel's 3D view, for every tab that
    connects after. Software WebGL (no GPU here) spent 15 s of CPU on viser's default
    environment map in each new tab, and 3 s more on shadows; lighting is not under test."""
    panel.server.scene.configure_environment_map(None)
    panel.server.scene.configure_default_lights(enabled=True, cast_shadow=False)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def launch() -> Iterator[Callable[[], Browser]]:
    """Starts headless Chromium browsers, closed after the test.

    Each tab gets a browser of its own: a second page in the same browser took 20 s and more
    to connect on a two-core machine (its pages share the work of the first).
    """
    if not os.path.exists(CHROMIUM):
        pytest.skip(f"{CHROMIUM} is missing: scripts/setup.sh installs Debian's chromium")
    with sync_playwright() as pw:
        browsers: list[Browser] = []

        def start() -> Browser:
            # Playwright gives every launch a fresh, temporary user-data-dir.
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=FLAGS, headless=True)
            browsers.append(browser)
            return browser

        yield start
        for browser in browsers:
            browser.close()


@pytest.fixture
def panel(tmp_path: Path, request: pytest.FixtureRequest) -> Iterator[Panel]:
    overrides = getattr(request, "param", {})
    cfg = RecordConfig(
        dataset=tmp_path / "demos",
        port=free_port(),
        width=64,
        height=48,
        viewpoint=Viewpoint.top(),
        **overrides,
    )
    p = Panel(cfg)
    p.start()
    plain_lighting(p)
    try:
        yield p
    finally:
        p.stop()


def open_tab(browser: Browser, panel: Panel) -> Page:
    """A tab on the panel, once its controls are there."""
    page = browser.new_page(viewport={"width": 800, "height": 600})
    # Software WebGL redrawing the 3D view takes both of a small machine's cores from the
    # control loop (and from the page's own scripts); a tab that only clicks need not draw it.
    page.add_init_script(HIDE_CANVAS)
    page.goto(panel.url, wait_until="commit")
    page.get_by_role("button", name="Start", exact=True).wait_for(timeout=PAGE_TIMEOUT * 1000)
    return page


def button(page: Page, label: str) -> Locator:
    return page.get_by_role("button", name=label, exact=True)


def click(page: Page, label: str, timeout: float = TIMEOUT) -> None:
    """Click the button once it is enabled: a click event sent to the element itself, as
    React receives a user's. Not a mouse click at coordinates: for a second or so after a
    tab's controls appear viser's panel settles and moves them (a folder's top went from
    y=393 to y=74 px under load), so a click aimed before the move landed on a neighbour (the
    CI flake of the emergency-stop test); and Playwright's wait for a stable box needs two
    animation frames alike, which a tab drawing WebGL in software on a loaded machine did not
    give within 20 s (the gizmo-drag test's Start)."""
    target = button(page, label)
    expect(target).to_be_enabled(timeout=timeout * 1000)
    target.dispatch_event("click")


def drag_target(panel: Panel, position: Any, client_id: int | None, phase: str = "end") -> None:
    """What viser does when a tab drags the end-effector gizmo: new pose, then the callback.
    Viser applies a tab's pose on its event loop, after the page writes posted there before
    (the panel's own moves of the gizmo, such as the episode start's homing): written from
    here instead, a homing still queued could land after it, and the drag read home."""
    gizmo = panel.target_gizmo
    pose = np.asarray(position, dtype=float)
    panel.ui.run(lambda: setattr(gizmo, "position", pose))
    event = viser.TransformControlsEvent(
        client=None,
        client_id=client_id,
        target=gizmo,
        phase=phase,  # type: ignore[arg-type]
    )
    panel.on_target_drag(event)


def drive(panel: Panel, position: Any, ticks: int = 25) -> None:
    """Drag the target there as the driver, and let the arm move for ``ticks`` periods."""
    drag_target(panel, position, panel.driver)
    start = panel.recorder.frames_in_episode
    assert panel.wait_until(lambda: panel.recorder.frames_in_episode >= start + ticks, TIMEOUT)


class SentActions:
    """The actions the panel sent in each saved episode, in order: wraps the robot's
    ``send_action`` and the recorder's ``start_episode`` and ``save_episode``."""

    def __init__(self, panel: Panel) -> None:
        self.saved: list[np.ndarray] = []
        self._current: list[np.ndarray] = []
        robot, recorder = panel.robot, panel.recorder
        send, start, save = robot.send_action, recorder.start_episode, recorder.save_episode

        def logged_send(action: dict[str, Any]) -> dict[str, Any]:
            if recorder.recording:
                self._current.append(np.array([action[f"{j}.pos"] for j in JOINT_NAMES]))
            return send(action)

        def logged_start(info: Any) -> None:
            self._current = []
            start(info)

        def logged_save(success: bool, wait: bool = True) -> int:
            self.saved.append(np.stack(self._current))
            return save(success, wait=wait)

        robot.send_action = logged_send  # type: ignore[method-assign]
        recorder.start_episode = logged_start  # type: ignore[method-assign]
        recorder.save_episode = logged_save  # type: ignore[method-assign]


def test_record_save_discard_rerecord_from_the_browser(
    launch: Callable[[], Browser], panel: Panel
) -> None:
    # The panel's address carries its access token; without it, no page (see test_access).
    assert re.search(r"/\?token=[0-9a-f]{48}$", panel.url)
    with pytest.raises(urllib.error.HTTPError) as refused:
        urllib.request.urlopen(panel.url.split("?")[0], timeout=TIMEOUT)
    assert refused.value.code == 403
    page = open_tab(launch(), panel)
    assert panel.wait_until(lambda: panel.driver is not None, TIMEOUT)
    sent = SentActions(panel)
    panel.submit(lambda: panel.set_viewpoint(Viewpoint.side())).result(TIMEOUT)
    panel.submit(panel.new_scene).result(TIMEOUT)
    goals = []

    # Episode 0: Start and Save clicked in the page.
    click(page, "Start")
    assert panel.wait_until(lambda: panel.recorder.recording, TIMEOUT)
    goals.append(panel.sim.goal)
    waypoints = [np.array([0.40, 0.10, 0.20]), np.array([0.45, -0.05, 0.12])]
    for w in waypoints:
        drive(panel, w, ticks=30)
    assert np.linalg.norm(panel.sim.ee_pos - waypoints[-1]) < 0.02
    click(page, "Save")
    assert panel.wait_until(lambda: panel.saves_issued == 1 and not panel.saving, TIMEOUT)

    # Episode 1: saved with lerobot-record's right arrow.
    click(page, "Start")
    assert panel.wait_until(lambda: panel.recorder.recording, TIMEOUT)
    goals.append(panel.sim.goal)
    drive(panel, [0.35, -0.15, 0.15], ticks=20)
    page.keyboard.press("ArrowRight")
    assert panel.wait_until(lambda: panel.saves_issued == 2 and not panel.saving, TIMEOUT)

    # A discarded episode leaves nothing on disk.
    click(page, "Start")
    assert panel.wait_until(lambda: panel.recorder.recording, TIMEOUT)
    drive(panel, [0.3, 0.2, 0.2], ticks=10)
    click(page, "Discard")
    assert panel.wait_until(lambda: not panel.recorder.recording, TIMEOUT)
    assert panel.recorder.num_episodes == 2

    # Re-record: the first take is dropped, the second is saved.
    click(page, "Start")
    assert panel.wait_until(lambda: panel.recorder.recording, TIMEOUT)
    drive(panel, [0.3, -0.2, 0.2], ticks=15)
    click(page, "Re-record")
    assert panel.wait_until(lambda: "re-recording" in panel.message, TIMEOUT)
    goals.append(panel.sim.goal)
    drive(panel, [0.5, 0.0, 0.1], ticks=20)
    click(page, "Save")
    assert panel.wait_until(lambda: panel.saves_issued == 3 and not panel.saving, TIMEOUT)
    # The panel shows the counts per viewpoint.
    assert panel.wait_until(lambda: "side: 3" in panel.episode_text, TIMEOUT)
    expect(page.get_by_text("Saved per viewpoint: side: 3")).to_be_visible(timeout=TIMEOUT * 1000)
    page.close()
    root, repo_id = panel.recorder.root, panel.recorder.repo_id
    panel.stop()

    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    ds = LeRobotDataset(repo_id, root=root)
    assert ds.meta.total_episodes == 3
    episodes = np.asarray(ds.hf_dataset["episode_index"])
    frames = np.asarray(ds.hf_dataset["frame_index"])
    actions = np.stack([np.asarray(a) for a in ds.hf_dataset["action"]])
    goal_col = np.stack([np.asarray(g) for g in ds.hf_dataset["observation.goal"]])
    ee_col = np.stack([np.asarray(g) for g in ds.hf_dataset["observation.ee_pos"]])
    for k in range(3):
        mine = episodes == k
        n = int(mine.sum())
        np.testing.assert_array_equal(frames[mine], np.arange(n))
        np.testing.assert_allclose(actions[mine], sent.saved[k], atol=1e-6)
        np.testing.assert_allclose(goal_col[mine], np.tile(goals[k], (n, 1)), atol=1e-6)
    # The motion driven: episode 0 went through its waypoints and ended at the last one.
    ep0 = ee_col[episodes == 0]
    assert np.linalg.norm(ep0[0] - np.array([0.207, 0.0, 0.112])) < 0.01
    assert np.linalg.norm(ep0[-1] - waypoints[-1]) < 0.02
    assert min(np.linalg.norm(ep0 - waypoints[0], axis=1)) < 0.02
    item = cast(dict[str, Any], ds[0])
    assert item["episode.source"].item() == 1  # human
    assert item["observation.images.observer"].shape == (3, 48, 64)


@pytest.mark.parametrize("panel", [{"video": False}], indirect=True)
def test_one_operator_disconnect_discards_and_out_of_reach_is_clamped(
    launch: Callable[[], Browser], panel: Panel
) -> None:
    driver_page = open_tab(launch(), panel)
    assert panel.wait_until(lambda: panel.driver is not None, TIMEOUT)
    driver = panel.driver
    watcher_page = open_tab(launch(), panel)
    assert panel.wait_until(lambda: len(panel.server.get_clients()) == 2, TIMEOUT)
    watcher = next(c for c in panel.server.get_clients() if c != driver)
    assert panel.driver == driver

    # The watching tab's controls are greyed out, the driver's are not; looking is for all.
    for label in ("Start", "Save", "New scene", "Place objects"):
        expect(button(watcher_page, label)).to_be_disabled(timeout=TIMEOUT * 1000)
        expect(button(driver_page, label)).to_be_enabled(timeout=TIMEOUT * 1000)
    expect(button(watcher_page, "Look from the observer")).to_be_enabled()
    # Each tab is told which it is, and the driver what to do.
    expect(driver_page.get_by_text("You drive.")).to_be_visible(timeout=TIMEOUT * 1000)
    expect(driver_page.get_by_text("drag the handle on the flange", exact=False)).to_be_visible()
    expect(watcher_page.get_by_text("You watch")).to_be_visible(timeout=TIMEOUT * 1000)
    # An input from it that arrives anyway (as from a tampered page) is refused.
    watcher_start = panel.page(watcher)
    assert watcher_start is not None
    panel.driven(panel.start_episode)(viser.GuiEvent(None, watcher, watcher_start.start))
    assert panel.wait_until(lambda: panel.ignored_inputs >= 1, TIMEOUT)
    assert not panel.recorder.recording
    # So is its drag of the gizmo (one 3D scene for all tabs): the target does not move.
    before = panel.submit(lambda: panel._desired.copy()).result(TIMEOUT)
    drag_target(panel, [0.5, 0.2, 0.1], watcher)
    assert panel.wait_until(lambda: panel.ignored_inputs >= 2, TIMEOUT)
    np.testing.assert_array_equal(panel.submit(lambda: panel._desired.copy()).result(), before)

    # The driver records; a target out of reach is clamped and reported, not crashed on.
    click(driver_page, "Start")
    assert panel.wait_until(lambda: panel.recorder.recording, TIMEOUT)
    drag_target(panel, [2.0, 0.0, -0.5], driver)
    assert panel.wait_until(lambda: panel.clamp_note is not None, TIMEOUT)
    assert panel.wait_until(lambda: "clamped" in panel.status_text, TIMEOUT)
    assert panel.wait_until(lambda: panel.recorder.frames_in_episode >= 30, TIMEOUT)
    ee = panel.sim.ee_pos
    assert ee[2] >= panel.workspace.z[0] - 0.01
    assert np.linalg.norm(ee - np.array([0.0, 0.0, 0.267])) <= panel.workspace.max_reach + 0.01
    assert panel.error is None

    # The driver goes away mid-episode: discarded, the arm holds, the watcher takes over.
    driver_page.close()
    assert panel.wait_until(lambda: not panel.recorder.recording, TIMEOUT)
    assert panel.wait_until(lambda: "disconnected" in panel.message, TIMEOUT)
    assert panel.driver == watcher
    # It was moving when the tab closed, so it settles onto the pose it had then (the
    # servos take a few ticks, more when the machine is loaded) and then stays there.
    hold = panel.sim.qpos
    assert settled(panel)
    q0 = panel.sim.qpos
    np.testing.assert_allclose(q0, hold, atol=0.05)
    ticks = panel.tick_count
    assert panel.wait_until(lambda: panel.tick_count >= ticks + 30, TIMEOUT)
    np.testing.assert_allclose(panel.sim.qpos, q0, atol=1e-3)
    assert panel.recorder.num_episodes == 0 and panel.saves_issued == 0
    assert not panel.recorder.root.exists()  # nothing was ever saved, nothing was written
    # The tab that took over now drives from its page.
    expect(button(watcher_page, "Start")).to_be_enabled(timeout=TIMEOUT * 1000)
    expect(watcher_page.get_by_text("You drive.")).to_be_visible(timeout=TIMEOUT * 1000)
    click(watcher_page, "Start")
    assert panel.wait_until(lambda: panel.recorder.recording, TIMEOUT)
    watcher_page.close()


def settled(panel: Panel, ticks: int = 10, tol: float = 2e-4) -> bool:
    """Wait until the arm moves less than ``tol`` (rad, per joint) over ``ticks`` ticks."""
    deadline = time.monotonic() + TIMEOUT
    while time.monotonic() < deadline:
        q, start = panel.sim.qpos, panel.tick_count
        if not panel.wait_until(lambda s=start: panel.tick_count >= s + ticks, TIMEOUT):
            return False
        if np.max(np.abs(panel.sim.qpos - q)) < tol:
            return True
    return False


def project(camera: viser.CameraHandle, point: Any) -> np.ndarray:
    """Pixel (x right, y down) of a world point in the tab's 3D view: viser's camera is
    OpenCV-style (x right, y down, z forward), ``fov`` vertical."""
    rot = vtf.SO3(np.asarray(camera.wxyz)).as_matrix()
    p = rot.T @ (np.asarray(point, dtype=float) - np.asarray(camera.position))
    f = (camera.image_height / 2) / np.tan(camera.fov / 2)
    return np.array(
        [camera.image_width / 2 + f * p[0] / p[2], camera.image_height / 2 + f * p[1] / p[2]]
    )


@pytest.mark.parametrize("panel", [{"video": False}], indirect=True)
def test_a_mouse_drag_on_the_gizmo_in_the_page_moves_the_arm_and_is_recorded(
    launch: Callable[[], Browser], panel: Panel
) -> None:
    page = launch().new_page(viewport={"width": 800, "height": 600})
    page.goto(panel.url, wait_until="commit")  # the 3D view drawn: this tab drags in it
    page.get_by_role("button", name="Start", exact=True).wait_for(timeout=PAGE_TIMEOUT * 1000)
    assert panel.wait_until(lambda: panel.driver is not None, TIMEOUT)
    assert panel.driver is not None
    camera = panel.server.get_clients()[panel.driver].camera
    initial = np.asarray(panel.server.initial_camera.position)

    def reported() -> bool:  # the tab has sent its camera (before that, viser's defaults)
        return camera.update_timestamp > 0 and np.allclose(camera.position, initial, atol=1e-3)

    assert panel.wait_until(reported, TIMEOUT)
    box = page.locator("canvas").first.bounding_box()
    assert box is not None
    click(page, "Start")
    assert panel.wait_until(lambda: panel.recorder.frames_in_episode >= 5, TIMEOUT)
    start = panel.submit(lambda: panel._desired.copy()).result(TIMEOUT)

    # Grab the gizmo's x arrow (its pick cylinder runs the arrow's length, the gizmo's
    # scale) near the tip, beyond the plane handles, and pull it 40 px along itself.
    gizmo = panel.target_gizmo
    axis = vtf.SO3(np.asarray(gizmo.wxyz)).as_matrix()[:, 0]
    grip = project(camera, np.asarray(gizmo.position) + 0.9 * 0.18 * axis)
    centre = project(camera, gizmo.position)
    along = (grip - centre) / np.linalg.norm(grip - centre)
    x0, y0 = grip + np.array([box["x"], box["y"]])
    page.mouse.move(x0, y0)
    page.mouse.down()
    page.mouse.move(*(np.array([x0, y0]) + 40 * along), steps=8)
    page.mouse.up()

    def moved() -> bool:
        return panel._desired[0] - start[0] > 0.05

    assert panel.wait_until(moved, TIMEOUT), panel._desired
    target = panel.submit(lambda: panel._desired.copy()).result(TIMEOUT)
    np.testing.assert_allclose(target[1:], start[1:], atol=1e-3)  # along x only
    frames = panel.recorder.frames_in_episode
    assert panel.wait_until(lambda: panel.recorder.frames_in_episode >= frames + 30, TIMEOUT)
    page.keyboard.press("ArrowRight")
    assert panel.wait_until(lambda: panel.saves_issued == 1 and not panel.saving, TIMEOUT)
    root, repo_id = panel.recorder.root, panel.recorder.repo_id
    page.close()
    panel.stop()

    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    ds = LeRobotDataset(repo_id, root=root)
    ee = np.stack([np.asarray(p) for p in ds.hf_dataset["observation.ee_pos"]])
    assert ee[-1, 0] - ee[0, 0] > 0.04  # the arm followed the drag forward
    assert abs(ee[-1, 1] - ee[0, 1]) < 0.01


def test_record_stopped_by_sigterm_finalises_and_exits_cleanly(
    launch: Callable[[], Browser], tmp_path: Path
) -> None:
    """A service manager stops ``legible-il record`` with SIGTERM, to its whole process group
    (the recorder's process too): the episode just saved is kept, the dataset finalised, the
    JSON result printed, exit 0, and no leaked-semaphore warning from multiprocessing (the
    recorder's process was shut down, not abandoned)."""
    import json
    import signal
    import subprocess
    import sys

    dataset = tmp_path / "demos"
    proc = subprocess.Popen(
        [sys.executable, "-m", "legible_il.cli", "record", "--dataset", str(dataset),
         "--port", str(free_port()), "--no-video", "--no-realtime"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        env={**os.environ, "MUJOCO_GL": "egl"}, start_new_session=True,
    )  # fmt: skip
    try:
        assert proc.stdout is not None
        url, before = None, []
        for line in proc.stdout:  # the URL line says the panel is up
            found = re.search(r"open (http://\S+) in a browser", line)
            if found:
                url = found.group(1)
                break
            before.append(line)
        assert url is not None, proc.stderr.read() if proc.stderr else ""
        assert not before  # stdout: this line, then the JSON (viser's box is not printed)
        # The printed URL carries the token; the bare address is refused.
        assert re.fullmatch(r"http://127\.0\.0\.1:\d+/\?token=[0-9a-f]{48}", url)
        with pytest.raises(urllib.error.HTTPError) as refused:
            urllib.request.urlopen(url.split("?")[0], timeout=TIMEOUT)
        assert refused.value.code == 403
        page = launch().new_page(viewport={"width": 800, "height": 600})
        page.add_init_script(HIDE_CANVAS)
        page.goto(url, wait_until="commit")
        click(page, "Start", timeout=PAGE_TIMEOUT)
        page.get_by_text("frames)").first.wait_for(timeout=TIMEOUT * 1000)  # recording
        click(page, "Save")
        page.get_by_text("episode 0 saved").first.wait_for(timeout=TIMEOUT * 1000)
        os.killpg(proc.pid, signal.SIGTERM)  # at once: the episode may still be being written
        out, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 0, err
    assert json.loads(out) == {"dataset": str(dataset)}, out
    assert "Traceback" not in err and "leaked" not in err, err
    assert "SIGTERM" in err  # it says why it stopped
    info = json.loads((dataset / "meta" / "info.json").read_text())
    assert info["total_episodes"] == 1

    import pyarrow.parquet as pq

    (data,) = sorted((dataset / "data").glob("*/*.parquet"))
    assert pq.read_table(data).num_rows >= 2  # finalised: the parquet footer is written
    assert not (tmp_path / ".demos.legible-il").exists()  # the work folder tidied away


def test_page_writes_from_many_threads_under_load_run_on_viser_loop(
    launch: Callable[[], Browser], panel: Panel, monkeypatch: pytest.MonkeyPatch
) -> None:
    """viser sets an asyncio.Event on the thread that queues an update, which is not
    thread-safe; from the display thread it once ended a session ("deque mutated during
    iteration"). Caused here: a watching tab, two CPU hogs, the display at full rate and
    eight threads writing to the pages at once. Every update the panel's threads make must
    be queued on viser's own event loop (viser's callback workers are viser's business),
    and the session lives on."""
    import asyncio
    import subprocess
    import sys
    import threading

    from viser.infra import _async_message_buffer as buffer

    off_loop: list[tuple[str, str]] = []
    real_push = buffer.AsyncMessageBuffer.push

    def push(self: Any, message: Any) -> None:
        try:
            on_loop = asyncio.get_running_loop() is self.event_loop
        except RuntimeError:
            on_loop = False
        name = threading.current_thread().name
        if not on_loop and not name.startswith("ThreadPoolExecutor"):
            off_loop.append((name, type(message).__name__))
        real_push(self, message)

    page = open_tab(launch(), panel)
    monkeypatch.setattr(buffer.AsyncMessageBuffer, "push", push)
    hogs = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(2)]
    failures: list[BaseException] = []

    def hammer(k: int) -> None:
        try:
            for n in range(40):
                panel.say(f"writer {k} at {n}")
                panel.display.wake()
                if n % 10 == 0:
                    panel.submit(panel.new_scene)
                panel.set_target(np.array([0.35 + 0.002 * n, 0.05 * (k % 3), 0.2]))
                time.sleep(0.01)
        except BaseException as err:
            failures.append(err)

    try:
        panel.submit(panel.start_episode).result(TIMEOUT)
        writers = [threading.Thread(target=hammer, args=(k,)) for k in range(8)]
        for w in writers:
            w.start()
        for w in writers:
            w.join(120)
        panel.say("all writers done")
        expect(page.get_by_text("all writers done")).to_be_visible(timeout=TIMEOUT * 1000)
    finally:
        for hog in hogs:
            hog.kill()
    assert not failures, failures
    assert off_loop == [], sorted(set(off_loop))[:10]
    assert panel.error is None and not panel.finished
    assert panel.submit(panel.save_episode).result(TIMEOUT) == 0
    assert panel.wait_until(lambda: panel.message.startswith("episode 0 saved"), 60)


FAKE_GAMEPAD = """
window.__padAxes = [0, 0, 0, 0];
navigator.getGamepads = () => [{
  id: "legible-il test pad", index: 0, connected: true, mapping: "standard",
  axes: window.__padAxes, buttons: [], timestamp: performance.now(),
}];
"""


def still(read: Callable[[], np.ndarray], quiet: float = 1.0) -> np.ndarray:
    """``read()`` once it has not changed for ``quiet`` seconds (within TIMEOUT)."""
    deadline = time.monotonic() + TIMEOUT
    value, since = read().copy(), time.monotonic()
    while time.monotonic() - since < quiet:
        assert time.monotonic() < deadline, f"still changing: {value}"
        time.sleep(0.05)
        now = read().copy()
        if not np.array_equal(now, value):
            value, since = now, time.monotonic()
    return value


def test_the_keyboard_and_a_gamepad_jog_the_flange(
    launch: Callable[[], Browser], panel: Panel
) -> None:
    """Keys W/S, A/D, E/Q move the flange target 1 cm a press; a standard gamepad's left
    stick moves it in the table's plane and its right stick up and down (the Gamepad API
    stood in for by an init script, as no gamepad is plugged in here)."""
    from legible_il.teleop.jog import JOG_STEP_M

    page = cast(Any, launch()).new_page(viewport={"width": 800, "height": 600})
    page.add_init_script(HIDE_CANVAS)
    page.add_init_script(FAKE_GAMEPAD)
    page.goto(panel.url, wait_until="commit")
    button(page, "Start").wait_for(timeout=PAGE_TIMEOUT * 1000)
    assert panel.wait_until(lambda: panel.driver is not None, TIMEOUT)
    start = panel.motion.desired.copy()

    def moved() -> np.ndarray:
        return panel.motion.desired - start

    for _ in range(3):
        page.keyboard.press("w")
    page.keyboard.press("e")
    page.keyboard.press("a")
    page.keyboard.press("d")  # and back
    want = JOG_STEP_M * np.array([3, 0, 1])
    assert panel.wait_until(lambda: np.allclose(moved(), want, atol=1e-9), TIMEOUT), moved()

    # The left stick pushed forward: +x, faster the further; let go: it stops.
    page.evaluate("window.__padAxes[1] = -1")
    assert panel.wait_until(lambda: moved()[0] >= want[0] + 0.05, TIMEOUT), moved()
    page.evaluate("window.__padAxes[1] = 0")
    held = still(moved)  # key presses already on their way may land first
    assert abs(held[1]) < 1e-9 and abs(held[2] - want[2]) < 1e-9  # only x moved
    # The right stick pulled back: down; a stick at rest (inside the dead zone) does nothing.
    page.evaluate("window.__padAxes[3] = 1; window.__padAxes[0] = 0.1")
    assert panel.wait_until(lambda: moved()[2] <= want[2] - 0.03, TIMEOUT), moved()
    page.evaluate("window.__padAxes[3] = 0")
    assert abs(moved()[1]) < 1e-9
