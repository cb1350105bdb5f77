"""The panel on the real arm's code path (XArm6Real through UFACTORY's SDK against the xArm
controller emulator): shadow mode, the ghost, faults shown with the SDK's code and meaning,
the emergency stop and a cleared fault in a real browser, and a dataset recorded exactly as
through the simulation."""

from __future__ import annotations

import json
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any, cast

import numpy as np
import pytest
from helpers.emulated_arm import EmulatedArm, wait_for
from playwright.sync_api import Browser, expect
from test_panel import (
    TIMEOUT,
    SentActions,
    button,
    click,
    drive,
    free_port,
    launch,
    open_tab,
    plain_lighting,
)

from legible_il.errors import UserError
from legible_il.robots.safety import FaultKind
from legible_il.task.viewpoint import Viewpoint
from legible_il.teleop.panel import RecordConfig, validate
from legible_il.teleop.panel_app import Panel

__all__ = ["launch"]  # the browser fixture, shared with test_panel


def make_panel(tmp_path: Path, name: str, arm: EmulatedArm | None, **overrides: Any) -> Panel:
    """The panel as ``legible-il record`` builds it: the simulation, or the real arm at the
    emulator's address (``--robot xarm6 --robot-ip``, UFACTORY's XArmAPI)."""
    if arm is not None:
        overrides = {"robot": "xarm6", "robot_ip": arm.ip} | overrides
        # A loaded shared test machine stalls threads for 0.1 s at times, a browser rendering
        # WebGL in software and the emulator beside it for more.
        overrides.setdefault("max_late", 1.5)
    cfg = RecordConfig(
        dataset=tmp_path / name,
        port=free_port(),
        width=64,
        height=48,
        viewpoint=Viewpoint.top(),
        **overrides,
    )
    panel = Panel(cfg)
    panel.start()
    plain_lighting(panel)
    return panel


@pytest.fixture
def real_panel(
    tmp_path: Path, emulator: EmulatedArm, request: pytest.FixtureRequest
) -> Iterator[tuple[Panel, EmulatedArm]]:
    panel = make_panel(tmp_path, "real", emulator, **getattr(request, "param", {}))
    try:
        yield panel, emulator
    finally:
        panel.stop()


def run(panel: Panel, op: Callable[[], object]) -> object:
    return panel.submit(op).result(TIMEOUT)


def test_the_real_arm_needs_an_address_and_sane_limits():
    with pytest.raises(UserError, match="--robot-ip"):
        validate(RecordConfig(robot="xarm6"))
    with pytest.raises(UserError, match="--max-joint-speed"):
        validate(RecordConfig(robot="xarm6", robot_ip="10.0.0.2", max_joint_speed=500))
    with pytest.raises(UserError, match="--robot xarm6"):
        validate(RecordConfig(camera="0"))
    with pytest.raises(UserError, match="--stream-hz"):
        validate(RecordConfig(robot="xarm6", robot_ip="10.0.0.2", stream_hz=1000))


@pytest.mark.parametrize("real_panel", [{"video": False}], indirect=True)
def test_shadow_mode_sends_nothing_and_the_ghost_shows_the_command(real_panel):
    panel, emulator = real_panel
    assert panel.real is not None
    ghost = panel.real.ghost
    wrist = next(f for b, f in ghost.frames.items() if panel.sim.model.body(b).name == "link6")
    before = np.array(wrist.position)
    drive_to = [0.40, 0.15, 0.15]
    run(panel, lambda: panel.set_target(drive_to))
    assert panel.wait_until(lambda: np.linalg.norm(panel.ik.ee_pos - drive_to) < 0.01, TIMEOUT)
    assert panel.wait_until(lambda: np.linalg.norm(np.array(wrist.position) - before) > 0.1)
    assert emulator.status()["servo_commands"] == 0  # not one reached the controller
    np.testing.assert_allclose(panel.sim.qpos, 0.0, atol=1e-6)  # the measured arm: home
    run(panel, panel.start_episode)
    assert not panel.recorder.recording and "Enable motion" in panel.message
    assert "shadow mode" in panel.status_text


@pytest.mark.parametrize("real_panel", [{"video": False}], indirect=True)
def test_error_warning_and_disconnect_stop_the_arm_and_show_in_the_panel(real_panel):
    panel, emulator = real_panel
    assert panel.real is not None
    for inject, kind, text in (
        (
            lambda: emulator.call("error", code=22),
            FaultKind.ERROR,
            "controller error 22: Self-Collision",
        ),
        (lambda: emulator.call("warn", code=12), FaultKind.WARNING, "warning 12: User instruction"),
        (lambda: emulator.call("close"), FaultKind.DISCONNECTED, "connection lost"),
    ):
        run(panel, panel.real.enable_motion)
        run(panel, panel.start_episode)
        drive(panel, [0.35, 0.05, 0.2], ticks=5)
        inject()
        assert panel.wait_until(lambda t=text: t in panel.status_text, TIMEOUT)
        fault = panel.real.robot.fault
        assert fault is not None and fault.kind is kind
        assert not panel.recorder.recording  # the episode in progress was dropped
        assert "discarded" in panel.message or "STOPPED" in panel.message
        sent = emulator.status()["servo_commands"]
        ticks = panel.tick_count
        assert panel.wait_until(lambda t=ticks: panel.tick_count > t + 5, TIMEOUT)
        assert emulator.status()["servo_commands"] == sent
        if kind is not FaultKind.DISCONNECTED:
            assert wait_for(lambda: emulator.status()["state"] == 4)
            run(panel, panel.real.clear_fault)
            assert panel.real.robot.fault is None and not panel.real.robot.motion_enabled
    assert panel.error is None  # the panel itself keeps running


def record_one(panel: Panel, goal, distractor, waypoint, ticks: int) -> SentActions:
    sent = SentActions(panel)
    run(panel, lambda: panel.place_typed(goal, distractor))
    if panel.real is not None:
        run(panel, panel.real.enable_motion)
    run(panel, panel.start_episode)
    assert panel.recorder.recording
    drive(panel, waypoint, ticks=ticks)
    run(panel, panel.save_episode)
    assert panel.wait_until(lambda: not panel.saving, TIMEOUT)
    return sent


def test_the_panel_records_through_the_emulated_arm_exactly_as_through_the_simulation(
    tmp_path, emulator
):
    goal, distractor, waypoint = (0.45, 0.12), (0.45, -0.12), [0.42, 0.08, 0.15]
    recorded = {}
    for name, arm in (("sim", None), ("real", emulator)):
        panel = make_panel(tmp_path, name, arm)
        try:
            sent = record_one(panel, goal, distractor, waypoint, ticks=90)
            recorded[name] = (panel.recorder.root, panel.recorder.repo_id, sent.saved[0])
        finally:
            panel.stop()
        if arm is not None:
            assert arm.status()["servo_commands"] > 100  # the real code path streamed

    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    infos = {
        k: json.loads((root / "meta/info.json").read_text()) for k, (root, _, _) in recorded.items()
    }
    assert infos["sim"]["features"] == infos["real"]["features"]
    assert infos["real"]["robot_type"] == "legible_il_xarm6_real"
    for name, (root, repo_id, actions) in recorded.items():
        ds = LeRobotDataset(repo_id, root=root)
        assert ds.meta.total_episodes == 1
        cols = ds.hf_dataset
        np.testing.assert_allclose(
            np.stack([np.asarray(a) for a in cols["action"]]), actions, atol=1e-6
        )
        goals = np.stack([np.asarray(g) for g in cols["observation.goal"]])
        np.testing.assert_allclose(goals[:, :2], np.tile(goal, (len(goals), 1)), atol=1e-6)
        ee = np.stack([np.asarray(e) for e in cols["observation.ee_pos"]])
        assert np.linalg.norm(ee[-1] - waypoint) < 0.03, name  # the arm got there
        item = cast(dict[str, Any], ds[0])
        assert item["episode.source"].item() == 1  # human
        assert item["observation.images.observer"].shape == (3, 48, 64)


def test_the_real_arm_flow_in_the_browser(launch: Callable[[], Browser], tmp_path, emulator):
    """Connect, shadow mode, enable motion, drive, an emergency stop from a watching tab, then
    a controller fault shown in every tab and cleared from the driving one."""
    panel = make_panel(tmp_path, "flow", emulator, video=False)
    try:
        assert panel.real is not None
        real = panel.real
        page = open_tab(launch(), panel)
        assert panel.wait_until(lambda: panel.driver is not None, TIMEOUT)
        page.get_by_text("SHADOW").first.wait_for(timeout=TIMEOUT * 1000)
        click(page, "Enable motion")
        # On failure, say why: the panel's last message, a standing fault, who drives.
        assert panel.wait_until(lambda: real.robot.motion_enabled, TIMEOUT), (
            panel.message,
            real.robot.fault,
            panel.driver,
            list(panel.server.get_clients()),
        )
        run(panel, lambda: panel.set_target([0.35, 0.1, 0.2]))
        assert wait_for(lambda: emulator.status()["servo_commands"] > 10, TIMEOUT)
        assert wait_for(lambda: emulator.status()["qpos"][0] > 0.05, TIMEOUT)  # the arm moves
        # A watching tab cannot enable motion, but it can stop the arm.
        watcher = open_tab(launch(), panel)
        expect(button(watcher, "Enable motion")).to_be_disabled(timeout=TIMEOUT * 1000)
        click(watcher, "EMERGENCY STOP")
        assert panel.wait_until(lambda: real.robot.fault is not None, TIMEOUT)
        fault = real.robot.fault
        assert fault is not None and fault.kind is FaultKind.EMERGENCY_STOP
        assert wait_for(lambda: emulator.status()["state"] == 4, TIMEOUT)
        for tab in (page, watcher):
            tab.get_by_text("STOPPED").first.wait_for(timeout=TIMEOUT * 1000)
        sent = emulator.status()["servo_commands"]
        ticks = panel.tick_count
        assert panel.wait_until(lambda: panel.tick_count > ticks + 10, TIMEOUT)
        assert emulator.status()["servo_commands"] == sent
        click(page, "Clear fault")
        page.get_by_text("SHADOW").first.wait_for(timeout=TIMEOUT * 1000)
        # A collision the controller reports: every tab shows its SDK code and text.
        click(page, "Enable motion")
        assert panel.wait_until(lambda: real.robot.motion_enabled, TIMEOUT)
        emulator.call("error", code=31)
        shown = "controller error 31: Collision Caused Abnormal Current"
        for tab in (page, watcher):
            tab.get_by_text(shown).first.wait_for(timeout=TIMEOUT * 1000)
        click(page, "Clear fault")
        # Cleared through the SDK on the control thread: wait for it, not for a word on the page
        # (the folder's SHADOW badge may still be on screen from before the fault).
        assert panel.wait_until(lambda: real.robot.fault is None, TIMEOUT)
        assert wait_for(lambda: emulator.status()["error"] == 0, TIMEOUT)
        page.get_by_text("SHADOW").first.wait_for(timeout=TIMEOUT * 1000)
        watcher.close()
        page.close()
    finally:
        panel.stop()


def assert_sends_nothing(panel: Panel, arm: EmulatedArm, ticks: int = 10) -> None:
    """Not one servo command over ``ticks`` control ticks (the stream runs at 100 Hz)."""
    sent, start = arm.status()["servo_commands"], panel.tick_count
    assert panel.wait_until(lambda: panel.tick_count >= start + ticks, TIMEOUT)
    assert arm.status()["servo_commands"] == sent


def test_a_change_of_driver_disables_motion_and_the_new_driver_must_enable_it(
    launch: Callable[[], Browser], tmp_path: Path, emulator: EmulatedArm
):
    panel = make_panel(tmp_path, "handover", emulator, video=False)
    try:
        assert panel.real is not None
        robot = panel.real.robot
        first = open_tab(launch(), panel)
        assert panel.wait_until(lambda: panel.driver is not None, TIMEOUT)
        click(first, "Enable motion")
        # On failure, say why: the panel's last message, a standing fault, who drives.
        assert panel.wait_until(lambda: robot.motion_enabled, TIMEOUT), (
            panel.message,
            robot.fault,
            panel.driver,
            list(panel.server.get_clients()),
        )
        run(panel, lambda: panel.set_target([0.35, 0.1, 0.2]))
        assert panel.wait_until(lambda: emulator.status()["servo_commands"] > 10, TIMEOUT)
        second = open_tab(launch(), panel)
        assert panel.wait_until(lambda: len(panel.server.get_clients()) == 2, TIMEOUT)
        expect(button(second, "Enable motion")).to_be_disabled(timeout=TIMEOUT * 1000)
        driver = panel.driver

        # The driving tab goes away while the arm is live: the next tab drives, in shadow mode.
        first.close()
        assert panel.wait_until(lambda: panel.driver not in (None, driver), TIMEOUT)
        assert not robot.motion_enabled
        assert panel.wait_until(lambda: "must press Enable motion" in panel.message, TIMEOUT)
        assert_sends_nothing(panel, emulator)
        # Its controls come alive, but the arm moves only once it enables motion itself.
        expect(button(second, "Enable motion")).to_be_enabled(timeout=TIMEOUT * 1000)
        second.get_by_text("SHADOW").first.wait_for(timeout=TIMEOUT * 1000)
        run(panel, lambda: panel.set_target([0.4, -0.1, 0.2]))
        assert_sends_nothing(panel, emulator)
        click(second, "Enable motion")
        assert panel.wait_until(lambda: robot.motion_enabled, TIMEOUT), (
            panel.message,
            robot.fault,
            robot.reports_late,
            panel.driver,
        )
        sent = emulator.status()["servo_commands"]
        run(panel, lambda: panel.set_target([0.4, -0.1, 0.2]))
        assert panel.wait_until(lambda: emulator.status()["servo_commands"] > sent + 10, TIMEOUT)
        second.close()
    finally:
        panel.stop()


def test_camera_option_configures_lerobots_opencv_camera_at_the_video_size():
    from lerobot.cameras.opencv import OpenCVCameraConfig

    from legible_il.robots.real import XArm6Real
    from legible_il.teleop.safety_panel import real_arm_config

    base = {"robot": "xarm6", "robot_ip": "192.0.2.1", "width": 64, "height": 48}
    by_index = real_arm_config(RecordConfig(camera="2", **base)).cameras["observer"]
    assert isinstance(by_index, OpenCVCameraConfig) and by_index.index_or_path == 2
    cfg = real_arm_config(RecordConfig(camera="/dev/video4", **base))
    assert cfg.cameras["observer"].index_or_path == Path("/dev/video4")
    assert XArm6Real(cfg).observation_features["observer"] == (48, 64, 3)
    assert "observer" not in XArm6Real(real_arm_config(RecordConfig(**base))).observation_features
