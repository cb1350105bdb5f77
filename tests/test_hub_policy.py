"""Policies to and from the Hub: the real huggingface_hub client against FakeHub."""

import json
import os
import shutil
from pathlib import Path

import pytest
from helpers.fake_arms import Fakes
from helpers.fake_hub import FakeHub, point_client_at
from helpers.rl import tiny

from legible_il.errors import UserError
from legible_il.hub.policy import (
    PolicyPullConfig,
    PolicyPushConfig,
    find_policy_files,
    pull_policy,
    push_policy,
)
from legible_il.task.viewpoint import Viewpoint
from legible_il.task.views import TOP

# huggingface_hub's LFS upload hands httpx a file object (its way, not ours to change).
pytestmark = pytest.mark.filterwarnings("ignore:Use 'content=<...>':DeprecationWarning")


@pytest.fixture
def hub(monkeypatch, tmp_path):
    fake = FakeHub({"tok-alice": "alice"}).start()
    point_client_at(fake, monkeypatch, "tok-alice", tmp_path / "lerobot-home")
    yield fake
    fake.stop()
    # Shown only when the test failed (pytest keeps a passing test's output to itself).
    print("FakeHub's connections, last 200 events:", *fake.connection_log[-200:], sep="\n")


@pytest.fixture
def run(trained_policy, tmp_path):
    """A copy of the trained run with a small evaluation beside it (eval/eval.json)."""
    from legible_il.eval.evaluate import EvalConfig, evaluate

    out = tmp_path / "bc"
    shutil.copytree(trained_policy[0], out)
    evaluate(
        EvalConfig(
            policy=str(out), output=out / "eval", viewpoints=(TOP,), episodes=2, progress=False
        )
    )
    return out


def test_push_then_pull_and_evaluate_by_repo_id(hub, run, tmp_path):
    from legible_il.eval.evaluate import EvalConfig, evaluate

    sent = push_policy(PolicyPushConfig(run=run, repo_id="alice/bc", progress=False))
    assert sent["eval"] == str(run / "eval" / "eval.json")
    stored = hub.files_at("model", "alice/bc")
    for name in ("config.json", "model.safetensors"):
        assert stored[name] == (run / "policy" / name).read_bytes()
    assert stored["eval.json"] == (run / "eval" / "eval.json").read_bytes()
    assert stored["train_summary.json"] == (run / "train_summary.json").read_bytes()

    card = stored["README.md"].decode()
    summary = json.loads((run / "train_summary.json").read_text())
    assert f"**Steps:** {summary['steps']}" in card
    assert f"**Dataset:** {summary['dataset']}" in card
    assert "| top | top | 2 |" in card  # the evaluation summary
    assert "library_name: lerobot" in card and "- legible-il" in card

    got = pull_policy(PolicyPullConfig(repo_id="alice/bc", output=tmp_path / "p", progress=False))
    assert got["commit"] == sent["commit"]
    for name in ("config.json", "model.safetensors"):
        assert (tmp_path / "p" / name).read_bytes() == (run / "policy" / name).read_bytes()

    # eval --policy with a repo id pulls it into LeRobot's home and rolls it out.
    result = evaluate(
        EvalConfig(
            policy="alice/bc",
            output=tmp_path / "ev",
            viewpoints=(TOP,),
            episodes=2,
            progress=False,
        )
    )
    assert result["source"] == {"kind": "policy", "path": "alice/bc", "type": "legible_mlp"}
    assert result["conditions"][0]["success_rate"] == 1.0
    cached = Path(os.environ["HF_LEROBOT_HOME"]) / "policies" / "alice" / "bc"
    assert (cached / "model.safetensors").read_bytes() == stored["model.safetensors"]

    # So does rollout --policy (here on the simulated arm).
    from legible_il.deploy.rollout import RolloutConfig, run_rollout

    out = run_rollout(RolloutConfig(policy=Path("alice/bc"), max_seconds=0.2))
    assert len(out["runs"]) == 1 and out["robot"] == "sim"


def test_resolve_policy_paths(run):
    from legible_il.hub.resolve import resolve_policy

    assert resolve_policy(run) == run / "policy"
    assert resolve_policy(run / "policy") == run / "policy"
    assert resolve_policy("/no/such/policy") == Path("/no/such/policy")


def test_find_policy_files_picks_the_latest_policy_eval(run):
    import time

    newer = run / "eval2"
    newer.mkdir()
    time.sleep(0.01)
    (newer / "eval.json").write_text(json.dumps({"source": {"kind": "policy"}}))
    (run / "eval3").mkdir()
    (run / "eval3" / "eval.json").write_text(json.dumps({"source": {"kind": "demonstrator"}}))
    assert find_policy_files(run) == (run, run / "policy", newer / "eval.json")
    assert find_policy_files(run / "policy")[0] == run


def test_pull_refuses_a_repo_that_holds_no_legible_il_policy(hub, tmp_path):
    from huggingface_hub import HfApi

    api = HfApi()
    api.create_repo("alice/act", repo_type="model")
    api.upload_file(
        path_or_fileobj=json.dumps({"type": "act"}).encode(),
        path_in_repo="config.json",
        repo_id="alice/act",
    )
    with pytest.raises(UserError, match="holds no legible-il policy"):
        pull_policy(PolicyPullConfig(repo_id="alice/act", output=tmp_path / "a", progress=False))
    assert not (tmp_path / "a").exists()
    with pytest.raises(UserError, match="alice/none: not found"):
        pull_policy(PolicyPullConfig(repo_id="alice/none", output=tmp_path / "b", progress=False))


def test_push_refuses_a_folder_without_a_policy(hub, tmp_path):
    with pytest.raises(UserError, match=r"no config.json and model.safetensors"):
        push_policy(PolicyPushConfig(run=tmp_path, repo_id="alice/empty", progress=False))
    assert hub.repo("model", "alice/empty") is None


def test_a_sac_run_pushes_with_its_own_card_and_pulls_into_eval(hub, tmp_path):
    """``legible_sac`` (``legible-il rl train``) goes to the Hub like a BC policy: its run's
    small files beside it (never the pickled checkpoints), a card that says SAC, the reward
    and the torque actuation, and ``eval --policy REPO_ID`` drives it in torque mode."""
    from legible_il.eval.evaluate import EvalConfig, evaluate
    from legible_il.rl.train import train

    run = tmp_path / "sac"
    train(tiny(run, steps=400, checkpoint_every=400))
    sent = push_policy(PolicyPushConfig(run=run / "policy", repo_id="alice/sac", progress=False))
    stored = hub.files_at("model", "alice/sac")
    assert set(sent["files"]) <= set(stored) and not any(".zip" in n or ".pkl" in n for n in stored)
    assert sent["files"] == [
        "README.md",
        "config.json",
        "learning_curve.png",
        "model.safetensors",
        "progress.csv",
        "train_config.json",
    ]
    card = stored["README.md"].decode()
    assert "# legible_sac:" in card and "- legible_sac" in card
    assert "shaping terms added: reach3d 1, success_bonus 10" in card
    assert "**Steps:** 400 (2 environments" in card and "joint torques in N m" in card

    got = pull_policy(PolicyPullConfig(repo_id="alice/sac", output=tmp_path / "p", progress=False))
    assert got["commit"] == sent["commit"]
    assert (tmp_path / "p" / "model.safetensors").read_bytes() == (
        run / "policy" / "model.safetensors"
    ).read_bytes()
    result = evaluate(
        EvalConfig(
            policy="alice/sac",
            output=tmp_path / "ev",
            viewpoints=(Viewpoint.side(),),
            episodes=1,
            max_seconds=0.5,
            progress=False,
        )
    )
    assert result["source"] == {"kind": "policy", "path": "alice/sac", "type": "legible_sac"}
    assert result["conditions"][0]["n"] == 1


def tiny_policy(folder: Path) -> Path:
    from legible_il.policies.mlp import LegibleMLPConfig, LegibleMLPPolicy

    LegibleMLPPolicy(LegibleMLPConfig(hidden=(8,), device="cpu")).save_pretrained(folder)
    return folder


def test_a_typo_in_a_local_path_is_never_a_hub_pull(hub, tmp_path, monkeypatch, capsys):
    """``outputs/bc`` mistyped as ``outputs/bcx`` reads as a repo id; a stranger (user
    ``outputs``) holds one of that name. It must fail as a missing folder, not run theirs."""
    from huggingface_hub import HfApi

    from legible_il.deploy.rollout import RolloutConfig, run_rollout
    from legible_il.hub.resolve import resolve_dataset, resolve_policy

    hub.tokens["tok-stranger"] = "outputs"
    stranger = HfApi(token="tok-stranger")
    stranger.create_repo("outputs/bcx", repo_type="model")
    stranger.upload_folder(folder_path=tiny_policy(tmp_path / "theirs"), repo_id="outputs/bcx")
    monkeypatch.chdir(tmp_path)
    tiny_policy(tmp_path / "outputs" / "bc" / "policy")
    for resolve in (resolve_policy, resolve_dataset):
        with pytest.raises(UserError, match=r"no such folder: outputs/bcx \(outputs/ exists"):
            resolve("outputs/bcx")
    with pytest.raises(UserError, match="no such folder: outputs/bcx"):
        run_rollout(RolloutConfig(policy=Path("outputs/bcx"), max_seconds=0.2))
    assert not (tmp_path / "lerobot-home" / "policies" / "outputs").exists()  # nothing pulled
    assert resolve_policy("outputs/bc") == Path("outputs/bc/policy")  # the real one still works
    # Without a local outputs/ folder the same id is a repo id, and what is pulled is named.
    monkeypatch.chdir(tmp_path / "outputs")
    capsys.readouterr()
    got = resolve_policy("outputs/bcx")
    assert got == tmp_path / "lerobot-home" / "policies" / "outputs" / "bcx"
    err = capsys.readouterr()
    assert err.out == ""  # stdout stays the command's JSON
    assert "the Hub repo outputs/bcx at revision main (commit " in err.err


def test_the_real_arm_confirmation_names_the_hub_repo_revision_and_commit(hub, tmp_path):
    from huggingface_hub import HfApi

    from legible_il.deploy.rollout import RolloutConfig, run_rollout

    HfApi().create_repo("alice/bc", repo_type="model")
    sent = HfApi().upload_folder(folder_path=tiny_policy(tmp_path / "bc"), repo_id="alice/bc")
    asked: list[str] = []
    fakes = Fakes()
    cfg = RolloutConfig(
        policy=Path("alice/bc"),
        robot="xarm6",
        robot_ip="192.0.2.1",
        goal=(0.45, 0.1, 0.05),
        distractor=(0.45, -0.1, 0.05),
    )
    with pytest.raises(UserError, match="not confirmed"):
        run_rollout(cfg, make_api=fakes, ask=lambda q: asked.append(q) or "no",
                    interactive=lambda: True)  # fmt: skip
    commit = sent.oid[:12]
    assert f"the Hub policy alice/bc at revision main (commit {commit})" in asked[0]
    assert fakes.made == []  # nothing connected before the operator said yes


def test_a_repo_file_name_the_client_refuses_is_one_line_and_exit_2(hub, tmp_path, capsys):
    """A hostile repo lists a file named with '..': huggingface_hub refuses it with a
    ValueError, which the command reports in one line (no traceback), exit 2."""
    from helpers.fake_hub import _File
    from huggingface_hub import HfApi

    from legible_il.cli import main

    HfApi().create_repo("alice/bc", repo_type="model")
    HfApi().upload_folder(folder_path=tiny_policy(tmp_path / "bc"), repo_id="alice/bc")
    repo = hub.repo("model", "alice/bc")
    assert repo is not None
    commit = repo.resolve("main")
    assert commit is not None
    commit.files["notes/../../escape.txt"] = _File(content=b"x")
    assert main(["policy", "pull", "alice/bc", str(tmp_path / "out"), "--no-progress"]) == 2
    err = capsys.readouterr().err
    last = err.strip().splitlines()[-1]  # after the download progress bars
    assert last.startswith("legible-il: error: policy pull alice/bc: Invalid filename")
    assert "Traceback" not in err
    assert not (tmp_path / "escape.txt").exists() and not (tmp_path / "out").exists()
