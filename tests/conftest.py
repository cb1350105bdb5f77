"""Shared test set-up: offscreen rendering through EGL, as the package does by default; the
xArm controller emulator the real-arm tests drive through UFACTORY's SDK."""

import os
import shutil
import signal
from pathlib import Path
from typing import Any

os.environ.setdefault("MUJOCO_GL", "egl")

# A shell starts a background job (`cmd &`, as a CI runner may) with Ctrl-C ignored, and the
# ignoring passes to every process it starts: the tests that press Ctrl-C on a command would
# then press nothing. A terminal's foreground job, which those tests stand for, has it on.
if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)


import pytest
from helpers.once import built_once


@pytest.fixture(scope="session", autouse=True)
def sb3_logs(tmp_path_factory):
    """Stable-Baselines3 models that learn without a logger of their own (the tests' small
    ones) log into SB3_LOGDIR, else into a new folder in /tmp each time: here, the run's."""
    folder = tmp_path_factory.mktemp("sb3")
    before = os.environ.get("SB3_LOGDIR")
    os.environ["SB3_LOGDIR"] = str(folder)
    yield folder
    if before is None:
        os.environ.pop("SB3_LOGDIR", None)
    else:
        os.environ["SB3_LOGDIR"] = before


@pytest.fixture(scope="session")
def demos_60(tmp_path_factory):
    """60 scripted demonstrations over top and side (the paper's dataset size), no video;
    shared by the workers: read it, never write into it."""
    from legible_il.datasets.generate import GenerateConfig, generate

    def build(root: Path) -> None:
        generate(GenerateConfig(dataset=root, episodes=60, video=False, progress=False))

    return built_once(tmp_path_factory, "demos60", build)[0]


@pytest.fixture(scope="session")
def trained_policy(demos_60, tmp_path_factory):
    """The behaviour-cloning MLP trained on demos_60 with the default 1000 steps, and what
    train returned; shared by the workers, like demos_60."""
    from legible_il.bc.train import TrainConfig, train

    def build(out: Path) -> dict[str, Any]:
        return train(TrainConfig(dataset=str(demos_60), output=out, progress=False))

    return built_once(tmp_path_factory, "bc", build)


@pytest.fixture(scope="session")
def demos_with_nan(demos_60, tmp_path_factory):
    """demos_60 with a NaN in one frame's observation.state (episode 5, frame 3)."""
    from helpers.corrupt import put_nan

    root = tmp_path_factory.mktemp("nan") / "demos60nan"
    shutil.copytree(demos_60, root)
    put_nan(root, "observation.state", 5, 3)
    return root


@pytest.fixture(scope="session")
def demos_video(tmp_path_factory):
    """2 scripted demonstrations (top, side) with a small 64x48 observer video."""
    from legible_il.datasets.generate import GenerateConfig, generate

    root = tmp_path_factory.mktemp("demos_video") / "demos2v"
    generate(GenerateConfig(dataset=root, episodes=2, width=64, height=48, progress=False))
    return root


class SmallFilesystem:
    """A real, small file system (tmpfs) that a test fills up and frees again."""

    def __init__(self, path):
        self.path = path
        self._filler = path / "filler"

    def fill(self, leave: int = 0) -> None:
        """Take every byte left but ``leave``: a write past them fails with ENOSPC."""
        import errno

        fd = os.open(self._filler, os.O_WRONLY | os.O_CREAT | os.O_APPEND)
        try:
            for size in (1 << 20, 1 << 16, 1 << 12, 1 << 8, 1):
                try:
                    while True:
                        os.write(fd, b"\0" * size)
                except OSError as err:
                    assert err.errno == errno.ENOSPC, err
            if leave:
                os.ftruncate(fd, os.fstat(fd).st_size - leave)
        finally:
            os.close(fd)

    def free(self) -> None:
        os.unlink(self._filler)


@pytest.fixture
def small_filesystem(tmp_path):
    """An 8 MB tmpfs mounted for the test (mounting needs root, as CI's machines run)."""
    import subprocess

    mnt = tmp_path / "small-fs"
    mnt.mkdir()
    out = subprocess.run(
        ["mount", "-t", "tmpfs", "-o", "size=8m", "tmpfs", str(mnt)],
        capture_output=True,
        text=True,
    )
    if out.returncode != 0:
        pytest.skip(f"cannot mount a small tmpfs ({out.stderr.strip()}): it needs root")
    try:
        yield SmallFilesystem(mnt)
    finally:
        subprocess.run(["umount", "--lazy", str(mnt)], check=False)


@pytest.fixture(scope="session")
def emulator_process(tmp_path_factory):
    """One xArm controller emulator for the session (UFACTORY's SDK talks to it over TCP)."""
    from helpers.emulated_arm import EmulatedArm

    arm = EmulatedArm(tmp_path_factory.mktemp("emulator") / "emulator.log")
    try:
        arm.start()
    except PermissionError as err:  # port 502 needs root or CAP_NET_BIND_SERVICE
        pytest.skip(f"cannot start the xArm emulator: {err}")
    yield arm
    arm.stop()


@pytest.fixture
def emulator(emulator_process):
    """The session's emulator, power-cycled: at home, stopped, motors off, no faults, no
    clients."""
    emulator_process.reset()
    return emulator_process


@pytest.fixture
def xarm_ip(request) -> str:
    """The arm the ``hardware`` tests drive: LEGIBLE_IL_XARM_IP (a physical xArm6), else the
    emulator."""
    ip = os.environ.get("LEGIBLE_IL_XARM_IP")
    if ip:
        return ip
    return request.getfixturevalue("emulator").ip
