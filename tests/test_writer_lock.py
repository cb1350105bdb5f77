"""One writer per dataset (legible_il.datasets.writer_lock): a second writer is refused,
told who holds the lock, and the kernel lets go of a holder that dies, however it dies. The
second writer is real: another process holding the lock, or a flock held on the file."""

from __future__ import annotations

import fcntl
import multiprocessing
import os
import signal
from collections.abc import Iterator
from multiprocessing.connection import Connection
from pathlib import Path

import pytest

from legible_il.datasets.writer_lock import (
    DatasetBusyError,
    WriterLock,
    holder_description,
    lock_path,
)
from legible_il.errors import UserError

_FORK = multiprocessing.get_context("fork")  # the child needs no imports: it starts at once


def _hold(root: Path, conn: Connection) -> None:
    """In the child: take the lock, say so, and hold it until told to let go (or killed)."""
    lock = WriterLock(root)
    lock.acquire()
    conn.send("held")
    conn.recv()
    lock.release()
    conn.send("released")


class Holder:
    """Another process holding the writer lock of ``root``."""

    def __init__(self, root: Path) -> None:
        self.conn, child = _FORK.Pipe()
        self.process = _FORK.Process(target=_hold, args=(root, child), daemon=True)
        self.process.start()
        assert self.conn.poll(10) and self.conn.recv() == "held"

    @property
    def pid(self) -> int:
        assert self.process.pid is not None
        return self.process.pid

    def release(self) -> None:
        self.conn.send("go")
        assert self.conn.poll(10) and self.conn.recv() == "released"
        self.process.join(10)

    def kill(self) -> None:
        os.kill(self.pid, signal.SIGKILL)
        self.process.join(10)


@pytest.fixture
def holder(tmp_path: Path) -> Iterator[Holder]:
    h = Holder(tmp_path / "demos")
    yield h
    if h.process.is_alive():
        h.kill()


def test_the_lock_file_is_a_hidden_sibling_of_the_dataset(tmp_path: Path) -> None:
    assert lock_path(tmp_path / "demos") == tmp_path / ".demos.legible-il.lock"
    assert WriterLock(tmp_path / "demos").path == lock_path(tmp_path / "demos")


def test_the_holder_names_itself_in_the_lock_file_and_removes_it_as_it_lets_go(
    tmp_path: Path,
) -> None:
    root = tmp_path / "new" / "demos"  # its parent is made
    lock = WriterLock(root)
    assert not lock.held
    lock.acquire()
    assert lock.held
    assert lock.path.read_text() == holder_description() + "\n"
    assert not root.exists()  # the lock makes no dataset folder
    lock.acquire()  # taken already: nothing changes
    lock.release()
    assert not lock.held and not lock.path.exists()
    lock.release()  # let go already: nothing happens
    lock.acquire()  # and it can be taken again
    lock.release()


def test_this_process_describes_itself_by_pid_and_command_line() -> None:
    text = holder_description()
    assert text.startswith(f"pid {os.getpid()}: ")
    assert "python" in text or "pytest" in text
    assert "recorder process" not in text  # no parent: it is the recording's own process


def test_a_second_writer_in_another_process_is_refused_naming_the_holder(
    tmp_path: Path, holder: Holder
) -> None:
    root = tmp_path / "demos"
    with pytest.raises(DatasetBusyError) as err:
        WriterLock(root).acquire()
    message = str(err.value)
    # The child is a recorder process of this one (the recorder's own layout): it names both.
    assert f"{root} is being recorded by another writer (pid {os.getpid()}: " in message
    assert f"(through its recorder process, pid {holder.pid})" in message
    assert str(lock_path(root)) in message and "nothing was written" in message
    assert isinstance(err.value, UserError)
    # The refused writer left the holder's file as it was.
    assert f"pid {holder.pid})" in lock_path(root).read_text()
    holder.release()
    lock = WriterLock(root)
    lock.acquire()  # free once the holder let go
    lock.release()


def test_a_holder_killed_with_sigkill_blocks_nobody(tmp_path: Path, holder: Holder) -> None:
    root = tmp_path / "demos"
    holder.kill()
    assert lock_path(root).exists()  # the dead holder's file stays ...
    lock = WriterLock(root)
    lock.acquire()  # ... and is no obstacle: the kernel dropped the lock with the process
    assert lock.path.read_text() == holder_description() + "\n"
    lock.release()


def test_two_writers_in_one_process_are_refused_too(tmp_path: Path) -> None:
    """flock locks belong to the open file: a second WriterLock is a second writer."""
    first, second = WriterLock(tmp_path / "demos"), WriterLock(tmp_path / "demos")
    first.acquire()
    with pytest.raises(DatasetBusyError, match=f"pid {os.getpid()}: "):
        second.acquire()
    assert not second.held and first.held
    first.release()
    second.acquire()
    second.release()


def test_a_lock_taken_before_its_holder_wrote_its_name_is_still_refused(tmp_path: Path) -> None:
    root = tmp_path / "demos"
    with open(lock_path(root), "w") as f:  # a raw flock, as a holder starts
        fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        with pytest.raises(DatasetBusyError, match="a process that has not written its name"):
            WriterLock(root).acquire()
    # Closed: the lock went with the file; a stale empty file blocks nobody.
    lock = WriterLock(root)
    lock.acquire()
    lock.release()


def test_other_datasets_in_the_same_folder_have_their_own_locks(tmp_path: Path) -> None:
    a, b = WriterLock(tmp_path / "a"), WriterLock(tmp_path / "b")
    a.acquire()
    b.acquire()
    assert a.path != b.path
    a.release()
    b.release()
