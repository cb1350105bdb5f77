"""An output path through a file, or into a folder nothing may write, is one line and exit 2
from every command that writes a folder, before any work is done."""

from __future__ import annotations

import pytest

from legible_il.cli import main
from legible_il.errors import UserError
from legible_il.outputs import check_output_folder


def test_paths_that_cannot_be_folders_are_refused(tmp_path):
    afile = tmp_path / "FILE"
    afile.write_text("x")
    check_output_folder(tmp_path / "new" / "deeper", "--output")  # can be made: fine
    check_output_folder(tmp_path, "--output")  # an existing folder: fine
    with pytest.raises(UserError, match=r"--output .*FILE: it is a file"):
        check_output_folder(afile, "--output")
    with pytest.raises(UserError, match="FILE is a file, so no folder can be made inside it"):
        check_output_folder(afile / "x" / "y", "--dataset")
    with pytest.raises(UserError, match="/proc cannot be written into"):
        check_output_folder("/proc/legible-il-x", "--output")


def test_every_command_that_writes_a_folder_says_so_in_one_line(tmp_path, capsys):
    afile = tmp_path / "FILE"
    afile.write_text("x")
    bad = str(afile / "x")
    for argv in (
        ["generate", "--dataset", bad, "--episodes", "1", "--no-video"],
        ["train", "--dataset", str(tmp_path), "--output", bad],
        ["rl", "train", "--output", bad],
        ["eval", "--demonstrator", "--episodes", "1", "--output", "/proc/legible-il-x"],
    ):
        assert main(argv) == 2, argv
        err = capsys.readouterr().err
        assert err.startswith("legible-il: error: ") and "Traceback" not in err, argv
        assert "is a file, so no folder" in err or "cannot be written into" in err, err
    assert afile.read_text() == "x"
