"""Datasets to and from the Hub: the real huggingface_hub client and LeRobot's push_to_hub
against FakeHub on 127.0.0.1 (the real Hub is unreachable here)."""

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from helpers.fake_hub import FakeHub, point_client_at

from legible_il.errors import UserError
from legible_il.hub.dataset import (
    DatasetPullConfig,
    DatasetPushConfig,
    pull_dataset,
    push_dataset,
)

# huggingface_hub's LFS upload hands httpx a file object (its way, not ours to change).
pytestmark = pytest.mark.filterwarnings("ignore:Use 'content=<...>':DeprecationWarning")

ALICE, BOB = "tok-alice", "tok-bob"


@pytest.fixture
def hub(monkeypatch, tmp_path):
    fake = FakeHub({ALICE: "alice", BOB: "bob"}).start()
    point_client_at(fake, monkeypatch, ALICE, tmp_path / "lerobot-home")
    yield fake
    fake.stop()
    # Shown only when the test failed (pytest keeps a passing test's output to itself).
    print("FakeHub's connections, last 200 events:", *fake.connection_log[-200:], sep="\n")


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    """3 scripted episodes, no video: a dataset cheap to push and to grow."""
    from legible_il.datasets.generate import GenerateConfig, generate

    root = tmp_path_factory.mktemp("small") / "small"
    generate(GenerateConfig(dataset=root, episodes=3, video=False, progress=False))
    return root


def _files(root: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(root)): p.read_bytes()
        for p in sorted(root.rglob("*"))
        if p.is_file() and p.relative_to(root).parts[0] in ("data", "meta", "videos")
    }


def push(root, repo_id, **kw):
    return push_dataset(DatasetPushConfig(dataset=root, repo_id=repo_id, progress=False, **kw))


def pull(repo_id, path=None, **kw):
    return pull_dataset(DatasetPullConfig(repo_id=repo_id, path=path, progress=False, **kw))


def test_push_then_pull_gives_the_same_files_and_a_dataset_that_trains(hub, demos_60, tmp_path):
    from legible_il.bc.train import TrainConfig, train

    sent = push(demos_60, "alice/demos", tags=("reaching",))
    repo = hub.repo("dataset", "alice/demos")
    assert repo is not None and not repo.private
    assert repo.tags["v3.0"] == repo.branches["main"] == sent["commit"]
    assert sent["episodes"] == 60
    # Uploaded through the LFS path (batch, PUT, verify), not Xet.
    paths = [p for _, p in hub.requests]
    assert any(p.endswith(".git/info/lfs/objects/batch") for p in paths)
    assert any(p.startswith("/lfs-upload/") for p in paths)

    card = hub.files_at("dataset", "alice/demos", "v3.0")["README.md"].decode()
    assert "| top | -90, 90 | 30 |" in card and "| side | -90, 0 | 30 |" in card
    assert "| scripted | 60 |" in card
    assert "**fps:** 30" in card and "`observation.viewpoint`" in card
    assert "legible-il generate" in card  # how it was recorded
    assert "- reaching" in card and "- legible-il" in card  # card tags

    got = pull("alice/demos", tmp_path / "pulled")
    assert got["revision"] == "v3.0" and got["commit"] == sent["commit"] and got["downloaded"]
    assert _files(tmp_path / "pulled") == _files(demos_60)
    again = pull("alice/demos", tmp_path / "pulled")
    assert not again["downloaded"]  # already the commit the Hub serves

    # train pulls a repo id on demand into LeRobot's home and trains on it.
    out = train(
        TrainConfig(dataset="alice/demos", output=tmp_path / "bc", steps=30, progress=False)
    )
    assert out["train_frames"] > 1000
    summary = json.loads((tmp_path / "bc" / "train_summary.json").read_text())
    assert summary["dataset"] == "alice/demos"
    home = Path(os.environ["HF_LEROBOT_HOME"])
    assert summary["dataset_path"] == str(home / "alice" / "demos")
    assert _files(home / "alice" / "demos") == _files(demos_60)


def test_video_dataset_round_trip_loads_in_stock_lerobot(hub, demos_video, tmp_path):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    push(demos_video, "alice/video")
    stored = hub.files_at("dataset", "alice/video", "v3.0")
    assert sum(p.endswith(".mp4") for p in stored) == 2
    pull("alice/video", tmp_path / "v")
    assert _files(tmp_path / "v") == _files(demos_video)
    ds = LeRobotDataset("alice/video", root=tmp_path / "v")
    assert ds.meta.total_episodes == 2 and "observation.images.observer" in ds.meta.video_keys


def test_tags_branches_and_revisions(hub, small, tmp_path):
    from legible_il.datasets.generate import GenerateConfig, generate

    grown = tmp_path / "grown"
    shutil.copytree(small, grown)
    first = push(grown, "alice/reach")
    generate(GenerateConfig(dataset=grown, episodes=2, video=False, progress=False))
    second = push(grown, "alice/reach", branch="more")
    repo = hub.repo("dataset", "alice/reach")
    assert repo is not None
    # LeRobot moves the v3.0 tag to the branch it pushed last; main keeps the first push.
    assert repo.tags["v3.0"] == repo.branches["more"] == second["commit"]
    assert repo.branches["main"] == first["commit"] != second["commit"]

    def episodes(path):
        return json.loads((path / "meta" / "info.json").read_text())["total_episodes"]

    assert episodes(Path(pull("alice/reach", tmp_path / "default")["path"])) == 5
    assert episodes(Path(pull("alice/reach", tmp_path / "main", revision="main")["path"])) == 3
    by_sha = pull("alice/reach", tmp_path / "sha", revision=first["commit"])
    assert episodes(Path(by_sha["path"])) == 3 and by_sha["commit"] == first["commit"]
    with pytest.raises(UserError, match="revision 'nope' does not exist"):
        pull("alice/reach", tmp_path / "nope", revision="nope")
    assert not (tmp_path / "nope").exists()


def test_a_smaller_version_replaces_the_files_of_the_larger(hub, small, tmp_path):
    from legible_il.datasets.generate import GenerateConfig, generate
    from legible_il.datasets.validate import find_faults

    grown = tmp_path / "grown"
    shutil.copytree(small, grown)
    generate(GenerateConfig(dataset=grown, episodes=1, video=False, progress=False))
    push(grown, "alice/redo")
    push(small, "alice/redo")  # re-recorded with fewer episodes
    assert "data/chunk-000/file-003.parquet" not in hub.files_at("dataset", "alice/redo", "v3.0")
    got = Path(pull("alice/redo", tmp_path / "p")["path"])
    assert _files(got) == _files(small) and not find_faults(got)


def test_repo_without_a_version_tag_is_refused_unless_a_branch_is_named(hub, small, tmp_path):
    from huggingface_hub import HfApi

    push(small, "alice/untagged")
    HfApi().delete_tag("alice/untagged", tag="v3.0", repo_type="dataset")
    with pytest.raises(UserError, match="no LeRobot version tag"):
        pull("alice/untagged", tmp_path / "a")
    assert pull("alice/untagged", tmp_path / "b", revision="main")["revision"] == "main"


def test_private_repo_is_refused_without_a_token(hub, small, tmp_path, monkeypatch):
    push(small, "alice/secret", private=True)
    repo = hub.repo("dataset", "alice/secret")
    assert repo is not None and repo.private
    monkeypatch.delenv("HF_TOKEN")
    with pytest.raises(UserError, match=r"private.*no token is set: set HF_TOKEN"):
        pull("alice/secret", tmp_path / "anon")
    monkeypatch.setenv("HF_TOKEN", BOB)
    with pytest.raises(UserError, match=r"not found.*may not have access"):
        pull("alice/secret", tmp_path / "bob")
    assert not (tmp_path / "anon").exists() and not (tmp_path / "bob").exists()
    monkeypatch.setenv("HF_TOKEN", ALICE)
    assert pull("alice/secret", tmp_path / "alice")["downloaded"]


def test_push_needs_write_access(hub, small, monkeypatch):
    with pytest.raises(UserError, match=r"forbids this \(403\)"):
        push(small, "bob/not-yours")
    monkeypatch.setenv("HF_TOKEN", "tok-wrong")
    with pytest.raises(UserError, match=r"refused the credentials \(401\)"):
        push(small, "alice/again")
    assert hub.repo("dataset", "bob/not-yours") is None


def test_missing_repo_and_unreachable_hub(hub, tmp_path, monkeypatch):
    from legible_il.hub.resolve import resolve_dataset

    with pytest.raises(UserError, match="alice/nothing: not found"):
        pull("alice/nothing", tmp_path / "x")
    with pytest.raises(UserError, match="alice/nothing is no local folder, and as a Hub"):
        resolve_dataset("alice/nothing", progress=False)
    with socket.socket() as s:  # a port nothing listens on
        s.bind(("127.0.0.1", 0))
        closed = f"http://127.0.0.1:{s.getsockname()[1]}"
    point_client_at(closed, monkeypatch, ALICE, tmp_path / "home")
    with pytest.raises(UserError, match=r"cannot reach|network error"):
        pull("alice/nothing", tmp_path / "y")
    assert not (tmp_path / "x").exists() and not (tmp_path / "y").exists()


def test_a_dropped_connection_leaves_the_good_copy(hub, small, tmp_path):
    from legible_il.datasets.generate import GenerateConfig, generate
    from legible_il.datasets.validate import find_faults

    grown = tmp_path / "grown"
    shutil.copytree(small, grown)
    push(grown, "alice/flaky")
    target = tmp_path / "copy"
    pull("alice/flaky", target)
    before = _files(target)
    generate(GenerateConfig(dataset=grown, episodes=1, video=False, progress=False))
    push(grown, "alice/flaky")
    # Every download of the new episode's data file is cut half-way: the pull fails...
    hub.drop_downloads["data/chunk-000/file-003.parquet"] = -1
    with pytest.raises(UserError, match="network error"):
        pull("alice/flaky", target)
    # ... and leaves the previous good copy, whole, and no staging folder.
    assert _files(target) == before and not find_faults(target)
    assert sorted(p.name for p in tmp_path.iterdir() if p.name.startswith(".copy")) == [
        ".copy.lock"
    ]
    # A connection cut once is resumed (HTTP Range) and the pull completes.
    hub.drop_downloads["data/chunk-000/file-003.parquet"] = 1
    assert pull("alice/flaky", target)["downloaded"]
    assert _files(target) == _files(grown)


def test_offline_mode(hub, small, monkeypatch):
    from huggingface_hub import constants

    from legible_il.hub.resolve import resolve_dataset

    push(small, "alice/off")
    cached = resolve_dataset("alice/off", progress=False)
    monkeypatch.setattr(constants, "HF_HUB_OFFLINE", True)
    served = len(hub.requests)
    assert resolve_dataset("alice/off", progress=False) == cached  # no request made
    assert len(hub.requests) == served
    with pytest.raises(UserError, match="HF_HUB_OFFLINE is set and it was never pulled"):
        resolve_dataset("alice/other", progress=False)
    with pytest.raises(UserError, match="HF_HUB_OFFLINE is set"):
        pull("alice/off", cached.parent / "elsewhere")


def test_pull_refuses_a_folder_holding_something_else(hub, small, tmp_path):
    push(small, "alice/mine")
    (tmp_path / "busy").mkdir()
    (tmp_path / "busy" / "notes.txt").write_text("mine")
    with pytest.raises(UserError, match="already holds something other"):
        pull("alice/mine", tmp_path / "busy")
    assert (tmp_path / "busy" / "notes.txt").read_text() == "mine"


def test_pull_refuses_a_dataset_that_is_not_legible_il(hub, small, tmp_path):
    from huggingface_hub import HfApi

    push(small, "alice/foreign")
    info = json.loads((small / "meta" / "info.json").read_text())
    del info["features"]["episode.viewpoint"]
    HfApi().upload_file(
        path_or_fileobj=json.dumps(info).encode(),
        path_in_repo="meta/info.json",
        repo_id="alice/foreign",
        repo_type="dataset",
    )
    with pytest.raises(UserError, match=r"not a sound legible-il dataset.*episode.viewpoint"):
        pull("alice/foreign", tmp_path / "f", revision="main")
    assert not (tmp_path / "f").exists()


def _cli(*args):
    return subprocess.run(
        [sys.executable, "-m", "legible_il.cli", *args],
        capture_output=True,
        text=True,
        timeout=180,
    )


def test_cli_push_pull_and_failures(hub, small, tmp_path, monkeypatch, capsys):
    from legible_il.cli import main

    out = _cli("dataset", "push", str(small), "alice/cli", "--private", "--no-progress")
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["tag"] == "v3.0"
    # The card was validated at HF_ENDPOINT, not at huggingface.co.
    assert ("POST", "/api/validate-yaml") in hub.requests
    # The failures through the command's entry point in this process (each a program of its
    # own would only import the same modules again to print the same line).
    for args, token, message in [
        (["dataset", "pull", "alice/cli", str(tmp_path / "a")], "", "private"),
        (["dataset", "pull", "not a repo"], ALICE, "namespace/name"),
    ]:
        monkeypatch.setenv("HF_TOKEN", token)
        assert main(args) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and message in err[0], err
    assert not (tmp_path / "a").exists()
    good = _cli("dataset", "pull", "alice/cli", str(tmp_path / "c"), "--no-progress")
    assert good.returncode == 0, good.stderr
    assert _files(tmp_path / "c") == _files(small)


def test_a_failed_upload_leaves_the_remote_as_it_was(hub, small, tmp_path):
    """The new version is one commit with the deletions: if the Hub fails the upload,
    neither the branch nor the tag lost anything (files were deleted first, before)."""
    from legible_il.datasets.generate import GenerateConfig, generate
    from legible_il.datasets.validate import find_faults

    grown = tmp_path / "grown"
    shutil.copytree(small, grown)
    generate(GenerateConfig(dataset=grown, episodes=1, video=False, progress=False))
    first = push(grown, "alice/safe")
    files = hub.files_at("dataset", "alice/safe", "main")
    hub.refuse_uploads = -1
    with pytest.raises(UserError, match="the Hub answered 500"):
        push(small, "alice/safe")  # fewer episodes: it would delete the 4th one's files
    repo = hub.repo("dataset", "alice/safe")
    assert repo is not None
    assert repo.branches["main"] == repo.tags["v3.0"] == first["commit"]
    assert hub.files_at("dataset", "alice/safe", "main") == files
    hub.refuse_uploads = 0
    got = Path(pull("alice/safe", tmp_path / "p", revision="main")["path"])
    assert _files(got) == _files(grown) and not find_faults(got)
    second = push(small, "alice/safe")  # and once the Hub works, the smaller version lands
    assert "data/chunk-000/file-003.parquet" not in hub.files_at("dataset", "alice/safe", "v3.0")
    assert second["commit"] != first["commit"]


def test_a_pull_is_fsynced_before_it_is_swapped_in_and_the_parent_after(
    hub, small, tmp_path, monkeypatch
):
    from legible_il.datasets.generate import GenerateConfig, generate

    grown = tmp_path / "grown"
    shutil.copytree(small, grown)
    push(grown, "alice/durable")
    target = tmp_path / "copy"
    pull("alice/durable", target)
    generate(GenerateConfig(dataset=grown, episodes=1, video=False, progress=False))
    push(grown, "alice/durable")
    events: list[tuple[tuple[int, int], int]] = []
    fsync = os.fsync

    def episodes_at_target() -> int:
        try:
            return json.loads((target / "meta" / "info.json").read_text())["total_episodes"]
        except FileNotFoundError:
            return 0

    def logged(fd: int) -> None:
        fsync(fd)
        st = os.fstat(fd)
        events.append(((st.st_dev, st.st_ino), episodes_at_target()))

    monkeypatch.setattr(os, "fsync", logged)
    assert pull("alice/durable", target)["downloaded"]
    monkeypatch.undo()
    assert episodes_at_target() == 4
    before = {ino for ino, held in events if held == 3}
    missing = [
        str(p.relative_to(target))
        for p in [target, *target.rglob("*")]
        if (os.stat(p).st_dev, os.stat(p).st_ino) not in before
    ]
    assert not missing, f"not fsynced before the swap: {missing}"
    parent = os.stat(tmp_path)
    assert ((parent.st_dev, parent.st_ino), 4) in events  # the parent, after the swap


_PULL_AND_DIE = """
import os, signal, sys
from pathlib import Path
from legible_il.hub import transfer
from legible_il.hub.dataset import DatasetPullConfig, pull_dataset

target = Path({target!r})


def no_exchange(a, b):
    raise OSError(22, "RENAME_EXCHANGE is not supported here")


try:
    from legible_il import durable
    durable.exchange = no_exchange
except ImportError:
    pass
if hasattr(transfer, "_exchange"):
    transfer._exchange = no_exchange
os_rename = os.rename


def die_after(src):
    if Path(src) == target:  # the old copy moved aside, the new one not yet in
        os.kill(os.getpid(), signal.SIGKILL)


def rename(a, b):
    os_rename(a, b)
    die_after(a)


def path_rename(self, b):
    out = path_rename_real(self, b)
    die_after(self)
    return out


path_rename_real = Path.rename
os.rename = rename
Path.rename = path_rename
pull_dataset(DatasetPullConfig(repo_id="alice/crash", path=target, progress=False))
"""


def test_without_rename_exchange_a_pull_killed_mid_swap_is_recovered(hub, small, tmp_path):
    """The fallback swap (no RENAME_EXCHANGE) forced in a pull killed between its two
    renames: the next pull puts the old copy back, then replaces it, leaving nothing aside."""
    from legible_il.datasets.generate import GenerateConfig, generate
    from legible_il.datasets.validate import find_faults

    grown = tmp_path / "grown"
    shutil.copytree(small, grown)
    push(grown, "alice/crash")
    target = tmp_path / "copy"
    aside = tmp_path / ".copy.old"
    pull("alice/crash", target)
    generate(GenerateConfig(dataset=grown, episodes=1, video=False, progress=False))
    push(grown, "alice/crash")
    before = _files(target)
    script = tmp_path / "pull_and_die.py"
    script.write_text(textwrap.dedent(_PULL_AND_DIE.format(target=str(target))))
    proc = subprocess.run([sys.executable, str(script)], capture_output=True, timeout=300)
    assert proc.returncode == -signal.SIGKILL, proc.stderr.decode()[-2000:]
    assert not target.exists() and aside.is_dir()  # killed between the two renames
    # The next pull puts the old copy back, finds it out of date, and replaces it.
    assert pull("alice/crash", target)["downloaded"]
    assert not aside.exists()
    assert _files(target) == _files(grown) != before and not find_faults(target)
