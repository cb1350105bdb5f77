"""Where an RL run keeps its checkpoints (legible_il.rl.checkpoints), and which one a resume
or an export takes: the newest whose replay buffer was saved too."""

from __future__ import annotations

from pathlib import Path

from legible_il.rl.checkpoints import checkpoint_path, latest_checkpoint


def _save(folder: Path, step: int, buffer: bool = True) -> Path:
    """A checkpoint at ``step`` as train leaves it: the zip, and its buffer beside it."""
    zip_path = checkpoint_path(folder, step)
    zip_path.parent.mkdir(parents=True, exist_ok=True)
    zip_path.write_bytes(b"zip")
    if buffer:
        zip_path.with_suffix(".buffer.pkl").write_bytes(b"buffer")
    return zip_path


def test_checkpoint_names_are_zero_padded_so_they_sort_by_step(tmp_path: Path) -> None:
    assert checkpoint_path(tmp_path, 600) == tmp_path / "sac_000000600.zip"
    assert checkpoint_path(tmp_path, 1_000_000) == tmp_path / "sac_001000000.zip"
    names = [checkpoint_path(tmp_path, s).name for s in (9, 10, 200, 1000)]
    assert sorted(names) == names


def test_no_checkpoints_folder_or_an_empty_one_has_no_latest(tmp_path: Path) -> None:
    assert latest_checkpoint(tmp_path) is None
    (tmp_path / "checkpoints").mkdir()
    assert latest_checkpoint(tmp_path) is None


def test_the_latest_is_the_highest_step_not_the_last_written(tmp_path: Path) -> None:
    folder = tmp_path / "checkpoints"
    for step in (1000, 300, 9000, 600):  # 9000 sorts before 600 only without the padding
        _save(folder, step)
    assert latest_checkpoint(tmp_path) == folder / "sac_000009000.zip"


def test_a_checkpoint_without_its_replay_buffer_is_passed_over(tmp_path: Path) -> None:
    """A save killed between the zip and the buffer leaves the previous one the latest."""
    folder = tmp_path / "checkpoints"
    _save(folder, 300)
    _save(folder, 600, buffer=False)
    assert latest_checkpoint(tmp_path) == folder / "sac_000000300.zip"
    _save(folder, 900, buffer=False)
    (folder / "sac_000000900.buffer.pkl").mkdir()  # not a file either
    assert latest_checkpoint(tmp_path) == folder / "sac_000000300.zip"
    _save(folder, 600)  # its buffer lands
    assert latest_checkpoint(tmp_path) == folder / "sac_000000600.zip"


def test_other_files_in_the_folder_are_not_checkpoints(tmp_path: Path) -> None:
    folder = tmp_path / "checkpoints"
    _save(folder, 300)
    for name in ("ppo_000000900.zip", "sac_000000900.zip.tmp", "notes.zip"):
        (folder / name).write_bytes(b"")
        (folder / name).with_suffix(".buffer.pkl").write_bytes(b"")
    assert latest_checkpoint(tmp_path) == folder / "sac_000000300.zip"
