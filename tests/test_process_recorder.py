"""The recorder in a child process: same files as the in-process recorder, errors carried
back, saves in flight while the next episode records, a parent killed with -9, and the
child's own death (killed, or an EGL failure on its first frame) noticed and told."""

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest
from lerobot.datasets.lerobot_dataset import LeRobotDataset

from legible_il.datasets.process_recorder import (
    ProcessRecorder,
    RecorderEvent,
)
from legible_il.datasets.recorder import RecorderConfig
from legible_il.datasets.schema import EpisodeInfo, Source
from legible_il.errors import UserError
from legible_il.task.viewpoint import Viewpoint


def _obs(k: int) -> dict:
    q = {f"joint{i}.pos": 0.001 * i * k for i in range(1, 7)}
    v = {f"joint{i}.vel": 0.0 for i in range(1, 7)}
    return q | v | {"ee.x": 0.2 + 0.001 * k, "ee.y": 0.0, "ee.z": 0.1}


def _frames(rec: ProcessRecorder, view: Viewpoint, n: int, offset: int = 0) -> None:
    rec.start_episode(EpisodeInfo(view, (0.5, 0.1, 0.05), (0.4, 0.0, 0.05), Source.HUMAN))
    for k in range(offset, offset + n):
        obs = _obs(k)
        action = {f"joint{i}.pos": obs[f"joint{i}.pos"] + 0.5 for i in range(1, 7)}
        image = None
        if "observation.images.observer" in rec.features:
            image = np.full((48, 64, 3), (5 * k) % 255, dtype=np.uint8)
        rec.add_frame(obs, action, image)


def test_saves_in_flight_discards_and_counts_reach_a_stock_dataset(tmp_path):
    root = tmp_path / "demos"
    with ProcessRecorder(RecorderConfig(root=root, image_size=(48, 64))) as rec:
        _frames(rec, Viewpoint.top(), 30)
        assert rec.save_episode(success=True, wait=False) == 0
        # The child is still writing episode 0 while these frames are handed over.
        _frames(rec, Viewpoint.side(), 20, offset=100)
        rec.discard_episode()
        _frames(rec, Viewpoint.side(), 25, offset=200)
        assert rec.save_episode(success=False, wait=False) == 1
        assert rec.wait(timeout=120)
        assert rec.num_episodes == 2 and rec.pending == 0
        assert sorted(rec.episodes_per_task.values()) == [1, 1]
    assert not (tmp_path / ".demos.legible-il").exists()
    ds = LeRobotDataset("local/demos", root=root)
    assert (ds.num_episodes, ds.num_frames) == (2, 55)
    table = ds.hf_dataset.with_format("numpy")
    state = np.stack(table["observation.state"])
    expected = [0.001 * k for k in [*range(30), *range(200, 225)]]  # joint1, discard skipped
    np.testing.assert_allclose(state[:, 0], expected, atol=1e-6)
    np.testing.assert_allclose(np.stack(table["action"])[:, 0], state[:, 0] + 0.5, atol=1e-6)
    assert list(np.asarray(table["episode_index"])) == [0] * 30 + [1] * 25
    assert ds.meta.total_episodes == 2 and "observation.images.observer" in ds.meta.video_keys


def test_resume_counts_what_is_on_disk(tmp_path):
    root = tmp_path / "demos"
    with ProcessRecorder(RecorderConfig(root=root)) as rec:
        _frames(rec, Viewpoint.top(), 10)
        rec.save_episode(success=True)
    with ProcessRecorder(RecorderConfig(root=root)) as rec:
        assert rec.num_episodes == 1
        _frames(rec, Viewpoint.top(), 10)
        assert rec.save_episode(success=True) == 1
    assert LeRobotDataset("local/demos", root=root).num_episodes == 2


def test_the_childs_user_error_reaches_the_caller_and_nothing_is_written(tmp_path):
    root = tmp_path / "notes"
    root.mkdir()
    (root / "todo.txt").write_text("not a dataset")
    with pytest.raises(UserError, match="not a LeRobot dataset"):
        ProcessRecorder(RecorderConfig(root=root)).open()
    assert sorted(p.name for p in root.iterdir()) == ["todo.txt"]


def test_bad_frames_are_refused_in_the_caller(tmp_path):
    with ProcessRecorder(RecorderConfig(root=tmp_path / "d", image_size=(48, 64))) as rec:
        rec.start_episode(
            EpisodeInfo(Viewpoint.top(), (0.5, 0.1, 0.05), (0.4, 0.0, 0.05), Source.HUMAN)
        )
        with pytest.raises(ValueError, match="pass the image"):
            rec.add_frame(_obs(0), {f"joint{i}.pos": 0.0 for i in range(1, 7)})
        with pytest.raises(KeyError):
            rec.add_frame({"ee.x": 0.0}, {}, np.zeros((48, 64, 3), np.uint8))
        with pytest.raises(ValueError, match="at least 2 frames"):
            rec.save_episode(success=True)
        assert not rec.recording


_VICTIM = """
import os, sys, time
import numpy as np
from pathlib import Path
sys.path.insert(0, {tests!r})
from test_process_recorder import _frames
from legible_il.datasets.process_recorder import ProcessRecorder
from legible_il.datasets.recorder import RecorderConfig
from legible_il.task.viewpoint import Viewpoint

if __name__ == "__main__":
    rec = ProcessRecorder(RecorderConfig(root=Path({root!r})))
    rec.open()
    _frames(rec, Viewpoint.top(), 12)
    rec.save_episode(success=True, wait=True)
    _frames(rec, Viewpoint.side(), 40)  # never saved
    print(rec._process.pid, flush=True)
    if sys.argv[1:] == ["raise"]:
        raise RuntimeError("the script fails without closing its recorder")
    time.sleep(600)
"""


def _alive(pid: int) -> bool:
    """Running (a zombie nobody reaped counts as gone)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False


@pytest.mark.parametrize("end", ["sigkill", "raise"])
def test_a_parent_that_ends_without_closing_leaves_every_saved_episode(tmp_path, end):
    """Killed, or raising and exiting without close(): caused, the interpreter's exit
    waited forever (multiprocessing joined the child, which waited for its parent's end)."""
    root = tmp_path / "demos"
    script = tmp_path / "victim.py"
    tests = os.path.dirname(__file__)
    script.write_text(textwrap.dedent(_VICTIM.format(tests=tests, root=str(root))))
    victim = subprocess.Popen(
        [sys.executable, str(script), end], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
        text=True,
    )  # fmt: skip
    assert victim.stdout is not None
    child = int(victim.stdout.readline())
    if end == "sigkill":
        victim.send_signal(signal.SIGKILL)
        victim.wait()
    else:
        try:
            _, err = victim.communicate(timeout=60)
        except subprocess.TimeoutExpired:
            victim.kill()
            os.kill(child, signal.SIGKILL)
            pytest.fail("the script that raised did not exit in a minute")
        assert victim.returncode == 1 and "the script fails" in err, err[-2000:]
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:  # the orphan notices, finalises and exits
        if not _alive(child):
            break
        time.sleep(0.2)
    else:
        os.kill(child, signal.SIGKILL)
        pytest.fail("the recorder process outlived its parent by a minute")
    ds = LeRobotDataset("local/demos", root=root)
    assert (ds.num_episodes, ds.num_frames) == (1, 12)
    assert not (tmp_path / ".demos.legible-il").exists()


def test_the_child_renders_the_observer_video_from_the_recorded_state(tmp_path):
    from legible_il.arm.xarm6 import JOINT_NAMES
    from legible_il.robots.sim import XArm6Sim, XArm6SimConfig

    robot = XArm6Sim(XArm6SimConfig())
    robot.connect()
    sim = robot.sim
    goal, distractor = (0.45, 0.12, 0.05), (0.4, -0.1, 0.05)
    robot.set_scene(goal, distractor)
    view = Viewpoint.side()
    expected = []
    root = tmp_path / "demos"
    with ProcessRecorder(RecorderConfig(root=root, image_size=(96, 128)), sim.cfg) as rec:
        rec.start_episode(EpisodeInfo(view, goal, distractor, Source.HUMAN))
        for k in range(12):
            q = np.zeros(6)
            q[1], q[2] = 0.06 * k, -0.05 * k  # shoulder and elbow sweep the arm forward
            robot.send_action({f"{j}.pos": float(v) for j, v in zip(JOINT_NAMES, q, strict=True)})
            obs = robot.get_observation()
            expected.append(sim.render(view, 128, 96))
            rec.add_frame(obs, {f"{j}.pos": float(v) for j, v in zip(JOINT_NAMES, q, strict=True)})
        rec.save_episode(success=False)
    robot.disconnect()
    ds = LeRobotDataset("local/demos", root=root)
    got = []
    for i in (0, 11):
        item = ds[i]
        assert isinstance(item, dict)
        image = np.asarray(item["observation.images.observer"]).transpose(1, 2, 0)
        got.append((255 * image).astype(float))
    same = [np.abs(g - expected[i]).mean() for g, i in zip(got, (0, 11), strict=True)]
    crossed = np.abs(got[0] - expected[11]).mean()
    assert max(same) < 6.0 and crossed > 2 * max(same), (same, crossed)


def _wait_for(predicate, timeout: float) -> float:
    """Seconds until ``predicate()`` held (polled every 20 ms); fails after ``timeout``."""
    t0 = time.monotonic()
    while not predicate():
        if time.monotonic() - t0 > timeout:
            pytest.fail(f"not within {timeout} s")
        time.sleep(0.02)
    return time.monotonic() - t0


def test_a_full_disk_fails_one_save_and_an_egl_failure_ends_the_child_each_told(
    small_filesystem, monkeypatch
):
    """On a real 8 MB tmpfs: a full disk fails one save (told with its reason, the next one
    works once space is back); then an EGL device the child cannot open (a real EGL error,
    at its first render of the observer video) ends the child, told with the error."""
    from legible_il.task.simulation import SimulationConfig

    root = small_filesystem.path / "demos"
    events: list[RecorderEvent] = []
    monkeypatch.setenv("MUJOCO_EGL_DEVICE_ID", "99")  # the child is spawned with it
    rec = ProcessRecorder(
        RecorderConfig(root=root, image_size=(48, 64)), SimulationConfig(), events.append
    )
    rec.open()
    monkeypatch.delenv("MUJOCO_EGL_DEVICE_ID")
    try:
        _frames(rec, Viewpoint.top(), 20)  # images given: nothing to render yet
        rec.save_episode(success=True, wait=False)
        assert rec.wait(timeout=120)
        small_filesystem.fill()
        _frames(rec, Viewpoint.side(), 20)
        rec.save_episode(success=True, wait=False)
        assert rec.wait(timeout=120)  # answered: told to on_event, not raised
        assert events[-1].kind == "failed" and events[-1].index == 1
        assert "No space left on device" in events[-1].message
        assert rec.num_episodes == 1 and rec.failure is None
        small_filesystem.free()
        _frames(rec, Viewpoint.side(), 15)
        assert rec.save_episode(success=True, wait=False) == 1
        assert rec.wait(timeout=120)
        assert [(e.kind, e.index) for e in events] == [("saved", 0), ("failed", 1), ("saved", 1)]

        rec.start_episode(
            EpisodeInfo(Viewpoint.top(), (0.5, 0.1, 0.05), (0.4, 0.0, 0.05), Source.HUMAN)
        )
        rec.add_frame(_obs(0), {f"joint{i}.pos": 0.0 for i in range(1, 7)})  # child renders
        _wait_for(lambda: rec.failure is not None, timeout=60.0)
        assert rec.failure is not None
        assert "stopped on an error" in rec.failure and "MUJOCO_EGL_DEVICE_ID" in rec.failure
        assert "2 episode(s) saved" in rec.failure
        assert events[-1].kind == "died"
    finally:
        rec.close()
    ds = LeRobotDataset("local/demos", root=root)
    assert (ds.num_episodes, ds.num_frames) == (2, 35)


_DEAD_CHILD = """
import json, os, signal, sys, time
import numpy as np
from pathlib import Path
sys.path.insert(0, {tests!r})
from test_process_recorder import _frames, _obs
from legible_il.datasets.process_recorder import ProcessRecorder, RecorderProcessError
from legible_il.datasets.recorder import RecorderConfig
from legible_il.task.viewpoint import Viewpoint

if __name__ == "__main__":
    events = []
    rec = ProcessRecorder(
        RecorderConfig(root=Path({root!r}), image_size=(48, 64)), on_event=events.append
    )
    rec.open()
    _frames(rec, Viewpoint.top(), 12)
    rec.save_episode(success=True, wait=True)
    _frames(rec, Viewpoint.side(), 3, offset=50)  # in progress when the child dies
    killed = time.monotonic()
    os.kill(rec._process.pid, signal.SIGKILL)
    image = np.zeros((48, 64, 3), np.uint8)
    sent = 0
    try:  # far more than the pipe to the dead child holds, sent before the parent knows
        for k in range(2000):
            rec.add_frame(_obs(k), {{f"joint{{i}}.pos": 0.0 for i in range(1, 7)}}, image)
            sent += 1
    except RecorderProcessError:
        pass
    while rec.failure is None and time.monotonic() - killed < 30:
        time.sleep(0.01)
    noticed = time.monotonic() - killed
    refused = []
    for call in (lambda: rec.save_episode(success=True), lambda: _frames(rec, Viewpoint.top(), 2)):
        try:
            call()
        except RecorderProcessError as err:
            refused.append(str(err))
    report = dict(
        sent=sent,
        noticed=noticed,
        failure=rec.failure,
        recording=rec.recording,
        events=[e.kind for e in events],
        refused=refused,
    )
    print(json.dumps(report), flush=True)
    # No close(): the interpreter's exit must not wait for the dead child to read them.
"""


def test_a_sigterm_to_the_process_group_leaves_the_recorder_to_its_caller(tmp_path):
    """A service manager's SIGTERM reaches every process of the group: the recorder's and the
    fork server it came from. Both stay (the caller shuts the recorder down itself), so the
    caller neither hears of a death nor loses the episode it saves next."""
    root = tmp_path / "demos"
    events: list[RecorderEvent] = []
    with ProcessRecorder(RecorderConfig(root=root), on_event=events.append) as rec:
        child = rec._process.pid
        stat = Path(f"/proc/{child}/stat").read_text()
        server = int(stat.rsplit(")", 1)[1].split()[1])  # the child's parent
        assert server != os.getpid()  # forked by the fork server, not by this process
        for pid in (server, child):
            os.kill(pid, signal.SIGTERM)
        time.sleep(1.0)  # the watch polls every 0.2 s
        assert rec.failure is None, rec.failure
        _frames(rec, Viewpoint.top(), 10)
        assert rec.save_episode(success=True) == 0
    assert [e.kind for e in events] == ["saved"]
    assert LeRobotDataset("local/demos", root=root).num_episodes == 1


def test_a_killed_child_is_noticed_at_once_and_cannot_hang_the_exit(tmp_path):
    """kill -9 on the recorder process: the parent notices within a second or so, says what
    was kept, refuses every call; 2000 frames queued to the dead child meanwhile, and an
    exit without close() must not wait for it to read them."""
    script = tmp_path / "dead_child.py"
    tests = os.path.dirname(__file__)
    root = tmp_path / "demos"
    script.write_text(textwrap.dedent(_DEAD_CHILD.format(tests=tests, root=str(root))))
    proc = subprocess.Popen(
        [sys.executable, str(script)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    try:
        out, err = proc.communicate(timeout=180)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        pytest.fail("the process hung at exit, its queue's feeder blocked on the dead child")
    assert proc.returncode == 0, err[-2000:]
    report = json.loads(out.strip().splitlines()[-1])
    assert report["sent"] > 10  # frames were queued while the child was already dead
    # The watch polls every 0.2 s; the bound leaves room for a loaded machine (0.2 to
    # 0.8 s measured at a load average of 13 on two cores).
    assert report["noticed"] < 3.0, report
    assert "was killed (SIGKILL)" in report["failure"]
    assert "1 episode(s) saved" in report["failure"]
    assert report["events"] == ["saved", "died"] and not report["recording"]
    assert len(report["refused"]) == 2 and all("killed" in r for r in report["refused"])
    ds = LeRobotDataset("local/demos", root=root)  # the saved episode, intact
    assert (ds.num_episodes, ds.num_frames) == (1, 12)
