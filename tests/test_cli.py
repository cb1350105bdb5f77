"""The command line as a user runs it: a real subprocess."""

import json
import os
import subprocess
import sys

import pytest

from legible_il.task.views import TOP

CLI = [sys.executable, "-m", "legible_il.cli"]


def run(*args: str, cwd=None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [*CLI, *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=120,
        env={**os.environ, "MUJOCO_GL": "egl"},
    )


def test_help_imports_nothing_heavy():
    code = (
        "import sys; from legible_il.cli import main\n"
        "try: main(['--help'])\nexcept SystemExit: pass\n"
        "heavy = [m for m in ('torch', 'mujoco', 'lerobot', 'matplotlib') if m in sys.modules]\n"
        "print(heavy)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0
    assert out.stdout.strip().endswith("[]")
    assert "render" in out.stdout


def test_eval_help_names_the_straight_line_control_and_the_scenes():
    out = run("eval", "--help")
    assert out.returncode == 0
    for option in ("--baseline", "straight-fast", "--scenes", "between"):
        assert option in out.stdout


@pytest.mark.parametrize("args", [["eval", "--help"], ["dataset", "info", "--help"]])
def test_a_reader_that_leaves_the_pipe_gets_no_traceback(args):
    # `legible-il eval --help | head -5`: the reader's end is closed before the command
    # writes (here, before it starts), so every write meets EPIPE.
    read_end, write_end = os.pipe()
    os.close(read_end)
    try:
        out = subprocess.run(
            [*CLI, *args], stdout=write_end, stderr=subprocess.PIPE, text=True, timeout=120
        )
    finally:
        os.close(write_end)
    assert "Traceback" not in out.stderr, out.stderr
    assert out.returncode == 141


def test_render_command(tmp_path):
    out = run(
        "render",
        "--viewpoint",
        "top",
        "--output",
        str(tmp_path / "s.png"),
        "--seed",
        "2",
        "--width",
        "96",
        "--height",
        "72",
    )
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["viewpoint"] == "top"
    assert (tmp_path / "s.png").stat().st_size > 500


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["render", "--viewpoint", "front"], "unknown viewpoint 'front'"),
        (["render", "--viewpoint", "10,95"], "elevation 95"),
        (["render", "--seed", "x"], "seed"),
        (["eval", "--output", "o", "--demonstrator", "--viewpoints", "top", "front"],
         "--viewpoints: unknown viewpoint 'front'"),
        (["eval", "--output", "o", "--demonstrator", "--view-region", "0:9"],
         "--view-region: view region '0:9': write it as AZMIN:AZMAX"),
        (["eval", "--output", "o", "--demonstrator", "--observer-sets", "top+9"],
         "--observer-sets: unknown viewpoint '9'"),
        (["generate", "--dataset", "d", "--viewpoints", "random", "10,95"],
         "--viewpoints: viewpoint elevation 95.0 is out of range"),
        (["rollout", "--policy", "p", "--robot", "xarm7"], "--robot"),
    ],
)  # fmt: skip
def test_bad_input_exits_non_zero_without_traceback(args, message, tmp_path):
    """A bad value is refused where it enters, the command line, naming the flag; nothing
    is written."""
    out = run(*args, cwd=tmp_path)
    said = " ".join(out.stderr.replace("│", " ").split())  # tyro's box wraps long lines
    assert out.returncode == 2
    assert message in said
    assert "Traceback" not in out.stderr
    assert not list(tmp_path.iterdir())


def test_score_command_with_repeated_viewpoints(tmp_path):
    import numpy as np

    t = np.linspace(0, 1, 40)[:, None]
    path = np.array([0.207, 0, 0.112]) * (1 - t) + np.array([0.5, 0.1, 0.05]) * t
    np.save(tmp_path / "p.npy", path)
    out = run(
        "score",
        "--trajectory",
        str(tmp_path / "p.npy"),
        "--goal",
        "0.5,0.1,0.05",
        "--distractor",
        "0.4,0,0.05",
        "--viewpoint",
        "top",
        "--viewpoint",
        "-45,30",
    )
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert list(result["viewpoints"]) == ["top", "az-45_el30"]
    assert result["viewpoints"]["top"]["guess"] in ("goal", "distractor", None)
    bad = run(
        "score",
        "--trajectory",
        str(tmp_path / "p.npy"),
        "--goal",
        "0.5,0.1",
        "--distractor",
        "0.4,0,0.05",
    )
    assert bad.returncode != 0 and "X,Y,Z" in bad.stderr and "Traceback" not in bad.stderr


def test_eval_prints_pure_json_and_never_overwrites_results_unasked(tmp_path):
    from legible_il.errors import UserError
    from legible_il.eval.evaluate import EvalConfig, evaluate
    from legible_il.policies.mlp import LegibleMLPConfig, LegibleMLPPolicy

    policy = tmp_path / "policy"
    LegibleMLPPolicy(LegibleMLPConfig(hidden=(8,), device="cpu")).save_pretrained(policy)
    args = ["--policy", str(policy), "--viewpoints", "top", "--episodes", "1"]
    out = run("eval", *args, "--max-seconds", "0.3", "--output", str(tmp_path / "ev"),
              "--no-progress")  # fmt: skip
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)  # LeRobot's "Loading weights..." line went to stderr
    assert result["source"]["kind"] == "policy"
    before = (tmp_path / "ev" / "eval.json").read_bytes()
    cfg = EvalConfig(
        output=tmp_path / "ev", policy=str(policy), viewpoints=(TOP,), episodes=1,
        max_seconds=0.3, seed=5, progress=False,
    )  # fmt: skip
    with pytest.raises(UserError, match=r"already holds earlier results \(eval\.json"):
        evaluate(cfg)
    assert (tmp_path / "ev" / "eval.json").read_bytes() == before
    from dataclasses import replace

    evaluate(replace(cfg, overwrite=True))
    assert (tmp_path / "ev" / "eval.json").read_bytes() != before  # seed 5: another table


def test_printed_results_are_json_even_when_a_number_is_not_finite():
    from legible_il.cli import json_safe

    result = {"final_val_loss": float("nan"), "curve": [1.5, float("inf")], "n": 3}
    text = json.dumps(json_safe(result), allow_nan=False)
    assert json.loads(text) == {"final_val_loss": None, "curve": [1.5, None], "n": 3}
