"""The teleop panel's pieces that need no browser: the settings, the overlay's projection, and
``legible-il record`` as a user runs it (Ctrl-C finalises). The workspace clamp is in
test_workspace.py."""

from __future__ import annotations

import json
import os
import re
import signal
import socket
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from legible_il.errors import UserError
from legible_il.teleop.panel import RecordConfig, exposure_warning, validate


def test_settings_are_checked_and_exposure_warned() -> None:
    for bad, word in (
        (RecordConfig(robot="xarm"), "--robot"),  # pyright: ignore[reportArgumentType]
        (RecordConfig(episodes=0), "--episodes"),
        (RecordConfig(fps=0), "--fps"),
        (RecordConfig(width=8), "--width"),
    ):
        with pytest.raises(UserError, match=word):
            validate(bad)
    validate(RecordConfig())
    assert exposure_warning("127.0.0.1") is None and exposure_warning("localhost") is None
    warning = exposure_warning("0.0.0.0")
    assert warning is not None and "anyone" in warning


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _serving_record(dataset: Path, host: str) -> subprocess.Popen[str]:
    """``legible-il record`` on a free port, once it has printed its URL (the panel is up)."""
    proc = subprocess.Popen(
        [
            *(sys.executable, "-m", "legible_il.cli", "record", "--dataset", str(dataset)),
            *("--port", str(_free_port()), "--no-video", "--host", host),
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env={**os.environ, "MUJOCO_GL": "egl"},
    )
    assert proc.stdout is not None
    for line in proc.stdout:  # the URL line says the panel is up
        if "open http://" in line:
            return proc
    proc.kill()
    pytest.fail(f"no URL printed; stderr: {proc.stderr.read() if proc.stderr else ''}")


def test_record_command_serves_until_ctrl_c(tmp_path: Path) -> None:
    dataset = tmp_path / "demos"
    # 127.0.0.2: not named local, so warned about; still only on this machine.
    proc = _serving_record(dataset, "127.0.0.2")
    try:
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 130, err
    assert "anyone who can reach this address" in err
    assert "interrupted" in err
    # Finalised and tidied: nothing was saved, so no dataset and no work folder remain.
    assert not dataset.exists()
    assert not (tmp_path / ".demos.legible-il").exists()


def test_bad_record_settings_exit_naming_the_flag_and_its_choices() -> None:
    out = subprocess.run(
        [sys.executable, "-m", "legible_il.cli", "record", "--robot", "xarm"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 2
    said = " ".join(out.stderr.replace("│", " ").split())  # tyro's box wraps long lines
    assert "invalid choice 'xarm' for argument '--robot'" in said
    assert "'sim'" in said and "'xarm6'" in said and "Traceback" not in out.stderr


def test_joint_jog_is_rate_limited_and_the_session_ends_after_its_episodes(
    tmp_path: Path,
) -> None:
    from legible_il.arm.xarm6 import JOINT_LIMITS
    from legible_il.teleop.panel_app import Panel

    panel = Panel(
        RecordConfig(
            dataset=tmp_path / "demos",
            port=_free_port(),
            video=False,
            width=32,
            height=24,
            episodes=1,
        )
    )
    panel.start()
    try:
        # The control loop asked for real-time priority: it has it, or the panel says why not.
        assert panel.realtime == (panel.priority_note is None)
        assert panel.realtime or "real-time priority" in (panel.priority_note or "")
        commands: list[np.ndarray] = []
        send = panel.robot.send_action

        def logged(action: dict) -> dict:
            commands.append(np.array(list(action.values())))
            return send(action)

        panel.robot.send_action = logged  # type: ignore[method-assign]
        panel.submit(lambda: panel.jog(4, -10.0)).result(10)  # far below joint 5's limit
        lo = JOINT_LIMITS[4, 0]
        assert panel.wait_until(lambda: abs(panel.sim.qpos[4] - lo) < 0.01, 20)
        steps = np.abs(np.diff(np.stack(commands)[:, 4]))
        assert steps.max() <= panel.ik.cfg.max_joint_speed / panel.cfg.fps + 1e-9
        assert min(c[4] for c in commands) >= lo
        # The flange target followed the jog: a drag now starts where the arm is.
        gizmo = np.asarray(panel.target_gizmo.position)
        np.testing.assert_allclose(gizmo, panel.ik.ee_pos, atol=1e-6)
        assert panel.error is None

        # --episodes 1: the session finishes once one episode is saved.
        panel.submit(panel.start_episode).result(10)
        assert panel.wait_until(lambda: panel.recorder.frames_in_episode >= 3, 20)
        assert not panel.finished
        assert panel.submit(panel.save_episode).result(10) == 0
        assert panel.wait_finished(timeout=20)
    finally:
        panel.stop()
    # Finalised: the dataset on disk holds the episode.
    info = json.loads((tmp_path / "demos" / "meta" / "info.json").read_text())
    assert info["total_episodes"] == 1


def test_random_view_per_episode_draws_a_view_and_a_scene_for_it(tmp_path: Path) -> None:
    from dataclasses import replace

    from legible_il.task.sampling import ambiguous_for
    from legible_il.task.viewpoint import Viewpoint
    from legible_il.teleop.page import RANDOM_CHOICE
    from legible_il.teleop.panel_app import Panel

    panel = Panel(
        RecordConfig(
            dataset=tmp_path / "demos", port=_free_port(), video=False, width=32, height=24
        )
    )
    panel.start()
    try:
        panel.submit(panel.set_random_views).result(10)
        first = panel.viewpoint
        assert panel.random_views and first != Viewpoint.top()
        task = panel.task
        # A view at the horizon may hold only scenes ambiguous over a shorter share.
        least = replace(task, ambiguous_until=0.1)
        assert ambiguous_for(least, panel.sim.goal, panel.sim.distractor, first)
        for page in panel._each_page():  # every tab shows the entry and the view drawn
            assert page.view.value == RANDOM_CHOICE and page.azimuth.value == first.azimuth
        panel.submit(panel.start_episode).result(10)
        assert panel.wait_until(lambda: panel.recorder.frames_in_episode >= 3, 20)
        panel.submit(panel.save_episode).result(10)
        second = panel.viewpoint  # drawn with the next scene
        assert second != first and panel.random_views
        panel.submit(lambda: panel.set_viewpoint(Viewpoint.side())).result(10)
        assert not panel.random_views and panel.viewpoint == Viewpoint.side()
        # The objects' labels stand apart in the side view's image (they overlapped there).
        side = Viewpoint.side()

        def apart() -> float:
            g, d = (
                np.asarray(lbl.position)
                for lbl in (panel.gizmos.goal_label, panel.gizmos.distractor_label)
            )
            return float(side.up @ g - side.up @ d)

        assert panel.wait_until(lambda: apart() >= 0.09, 10), apart()
    finally:
        panel.stop()
    import pyarrow.parquet as pq

    table = pq.read_table(sorted((tmp_path / "demos" / "data").glob("*/*.parquet")))
    az, el = table["episode.viewpoint"].to_pylist()[0]
    assert Viewpoint.recorded(az, el) == first


def test_the_live_verdict_is_the_online_observers() -> None:
    """The panel shows the pause and guess of the observer eval uses, as they happen."""
    from legible_il.legibility.episode import score_episode
    from legible_il.legibility.observer import ObserverConfig
    from legible_il.task.viewpoint import Viewpoint
    from legible_il.teleop.panel_app import Panel, _View

    goal, distractor = np.array([0.45, 0.1, 0.05]), np.array([0.45, -0.1, 0.05])
    start = np.array([0.2, 0.0, 0.15])
    top = Viewpoint.top()
    panel = Panel(RecordConfig(), observer=ObserverConfig(threshold=0.85))  # stores only

    def verdict(points: np.ndarray) -> tuple[tuple, str]:
        view = _View(points[-1], points[-1], goal, distractor, top, list(points))
        return panel._legibility(view, points)

    # Heading for the distractor: the observer pauses and guesses it, wrongly.
    wrong = np.linspace(start, start + 0.8 * (distractor - start), 40)
    plot, text = verdict(wrong)
    assert "guessed **the distractor** (wrong: this episode scores 0)" in text
    np.testing.assert_array_equal(plot[2], 0.85)  # the panel's observer's threshold
    # Not yet sure at the first few frames.
    _, text = verdict(wrong[:3])
    assert "not yet sure" in text and "score if the clip ended now" in text
    # Arrived and held 0.5 s: the final Eq. 3 score, the number eval gives the same path.
    reach = np.concatenate([np.linspace(start, goal, 45), np.repeat(goal[None], 20, axis=0)])
    _, text = verdict(reach)
    expected = score_episode(reach, goal, distractor, top, panel.dt, panel.observer)
    assert f"pace-fair score **{expected.pace_fair_score:.2f}**" in text
    assert f"observer score {expected.observer_score:.2f}" in text
    assert "guessed **the goal**" in text


def _children(pid: int) -> list[int]:
    kids = []
    for task in Path(f"/proc/{pid}/task").iterdir():
        kids += [int(k) for k in (task / "children").read_text().split()]
    return kids


def _recorder_child(pid: int) -> int:
    """The recorder's process: forked by the fork server among ``pid``'s children (not the
    server itself, nor the resource tracker)."""
    for server in _children(pid):
        if b"forkserver" in Path(f"/proc/{server}/cmdline").read_bytes():
            kids = _children(server)
            if kids:
                return kids[0]
    raise AssertionError(f"no recorder process among the children of {pid}")


def test_the_panel_says_saved_only_once_durable_and_stops_when_the_recorder_dies(
    tmp_path: Path,
) -> None:
    from legible_il.datasets.process_recorder import RecorderProcessError
    from legible_il.teleop.panel_app import Panel

    panel = Panel(
        RecordConfig(
            dataset=tmp_path / "demos", port=_free_port(), video=False, width=32, height=24
        )
    )
    panel.start()
    try:
        panel.submit(panel.start_episode).result(20)
        assert panel.wait_until(lambda: panel.recorder.frames_in_episode >= 3, 20)
        assert panel.submit(panel.save_episode).result(20) == 0
        assert panel.recording.path == []  # the pages stop showing the saved episode
        assert "saved" not in panel.message  # handed over, not yet durable
        assert panel.wait_until(lambda: panel.message.startswith("episode 0 saved"), 60)
        assert not panel.saving

        os.kill(panel.recorder._process.pid, signal.SIGKILL)
        # The reader thread says it on the pages first, then ends the session (so that the
        # command's exit cannot come before the word): wait for both.
        assert panel.wait_until(
            lambda: "Recording stopped" in panel.status_text and panel.finished, 20
        )
        assert "was killed (SIGKILL)" in panel.status_text
        assert "1 episode(s) saved" in panel.status_text
        panel.submit(panel.start_episode).result(20)  # the control loop lives on
        assert not panel.recorder.recording
        assert panel.submit(panel.save_episode).result(20) is None
        assert panel.message.startswith("nothing can be saved")
        assert panel.error is None
        with pytest.raises(RecorderProcessError, match="killed"):
            panel.wait_finished(timeout=5)
    finally:
        panel.stop()
    info = json.loads((tmp_path / "demos" / "meta" / "info.json").read_text())
    assert info["total_episodes"] == 1

    # Resumed in a new session, the panel goes on with the next scene of the sequence, not
    # the first one again.
    again = Panel(
        RecordConfig(
            dataset=tmp_path / "demos", port=_free_port(), video=False, width=32, height=24
        )
    )
    again.start()
    try:
        second = np.random.SeedSequence([again.cfg.seed, 1]).generate_state(1, dtype=np.uint32)
        assert again.scene_seed == int(second[0])
    finally:
        again.stop()


def test_record_exits_non_zero_when_its_recorder_process_dies(tmp_path: Path) -> None:
    proc = _serving_record(tmp_path / "d", "127.0.0.1")
    try:
        os.kill(_recorder_child(proc.pid), signal.SIGKILL)
        _, err = proc.communicate(timeout=60)  # it ends by itself
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 2, err
    assert "legible-il record: the recorder process" in err and "killed (SIGKILL)" in err
    assert "legible-il: error: the recording stopped" in err and "Traceback" not in err


def test_a_display_refresh_that_fails_is_told_and_the_session_goes_on(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """An exception inside a display refresh (caused: the overlay raises) is told on the
    pages and on stderr; the display tries again, and the episode in progress is saved."""
    import threading

    from legible_il.teleop import display
    from legible_il.teleop.panel_app import Panel

    broken = threading.Event()
    real_overlay = display.overlay

    def overlay(*args, **kwargs):
        if broken.is_set():
            raise RuntimeError("boom in the overlay")
        return real_overlay(*args, **kwargs)

    monkeypatch.setattr(display, "overlay", overlay)
    panel = Panel(
        RecordConfig(
            dataset=tmp_path / "demos", port=_free_port(), video=False, width=32, height=24
        )
    )
    panel.start()
    try:
        panel.submit(panel.start_episode).result(20)
        broken.set()
        assert panel.wait_until(lambda: panel.display.failed_refreshes >= 3, 30)
        assert "display refresh failed (RuntimeError: boom in the overlay)" in panel.status_text
        assert not panel.finished and panel.error is None
        broken.clear()
        before = panel.display.failed_refreshes
        assert panel.wait_until(lambda: panel.recorder.frames_in_episode >= 5, 20)
        assert panel.submit(panel.save_episode).result(20) == 0
        assert panel.wait_until(lambda: panel.message.startswith("episode 0 saved"), 60)
        assert panel.display.failed_refreshes <= before + 1  # it recovered
        assert not panel.finished and panel.error is None
    finally:
        panel.stop()
    info = json.loads((tmp_path / "demos" / "meta" / "info.json").read_text())
    assert info["total_episodes"] == 1


def test_a_session_that_ends_itself_exits_non_zero_saying_what_was_lost(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """The control thread dies mid-episode (caused: its tick raises): `record` ends with one
    line naming the unsaved episode it lost, exit 2, no traceback, the dataset finalised."""
    import threading

    from legible_il.cli import main
    from legible_il.teleop.panel_app import Panel

    real_start = Panel.start

    def start(self: Panel) -> None:
        real_start(self)

        def tick() -> None:
            raise RuntimeError("a tick that fails")

        def break_it() -> None:
            try:
                self.submit(self.start_episode).result(60)
                self.wait_until(lambda: self.recorder.frames_in_episode >= 3, 60)
                self.submit(self.save_episode).result(60)
                self.wait_until(lambda: self.message.startswith("episode 0 saved"), 60)
                self.submit(self.start_episode).result(60)
                self.wait_until(lambda: self.recorder.frames_in_episode >= 5, 60)
            finally:  # however far it got, the session ends: the test never hangs
                self._tick = tick  # type: ignore[method-assign]

        threading.Thread(target=break_it, daemon=True).start()

    monkeypatch.setattr(Panel, "start", start)
    argv = ["record", "--dataset", str(tmp_path / "d"), "--port", str(_free_port())]
    code = main([*argv, "--no-video", "--width", "32", "--height", "24"])
    err = capsys.readouterr().err
    assert code == 2, err
    line = next(x for x in err.splitlines() if x.startswith("legible-il: error:"))
    assert "the panel stopped by itself" in line and "a tick that fails" in line
    assert re.search(r"lost: the unsaved episode \(\d+ frames, [\d.]+ s\)", line), line
    assert "Traceback" not in err
    assert f"the saved episodes are in {tmp_path / 'd'}" in line
    info = json.loads((tmp_path / "d" / "meta" / "info.json").read_text())
    assert info["total_episodes"] == 1  # the saved one, finalised
