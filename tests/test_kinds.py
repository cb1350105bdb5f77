"""The kinds of policy legible-il saves and loads (legible_il.policies.kinds): what each one's
action is, read from a saved folder without loading it, and where a run keeps its policy.
(That the table agrees with each policy class, which imports torch: test_deploy.py.)"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from legible_il.errors import UserError
from legible_il.policies.kinds import (
    POLICY_ACTUATION,
    POLICY_CLASSES,
    POLICY_SUBFOLDERS,
    policy_folder,
    saved_actuation,
)


def _saved(folder: Path, config: Any) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    text = config if isinstance(config, str) else json.dumps(config)
    (folder / "config.json").write_text(text)
    return folder


def test_every_kind_has_a_class_and_an_action() -> None:
    assert set(POLICY_CLASSES) == set(POLICY_ACTUATION) == {"legible_mlp", "legible_sac"}
    assert set(POLICY_ACTUATION.values()) == {"position", "torque"}


@pytest.mark.parametrize(("kind", "actuation"), sorted(POLICY_ACTUATION.items()))
def test_the_action_comes_from_the_kind(tmp_path: Path, kind: str, actuation: str) -> None:
    assert saved_actuation(_saved(tmp_path, {"type": kind})) == actuation
    # A field that agrees is fine; the path may be a str.
    assert saved_actuation(str(_saved(tmp_path, {"type": kind, "actuation": actuation}))) == (
        actuation
    )


def test_a_config_claiming_another_action_is_refused(tmp_path: Path) -> None:
    with pytest.raises(UserError, match=r"says 'position', but a legible_sac policy outputs "):
        saved_actuation(_saved(tmp_path / "sac", {"type": "legible_sac", "actuation": "position"}))
    with pytest.raises(UserError, match=r"says 'torque'.*joint position targets \(rad\)"):
        saved_actuation(_saved(tmp_path / "bc", {"type": "legible_mlp", "actuation": "torque"}))
    with pytest.raises(UserError, match="says None"):
        saved_actuation(_saved(tmp_path / "null", {"type": "legible_mlp", "actuation": None}))


@pytest.mark.parametrize(
    ("config", "message"),
    [
        ({"type": "act"}, r"a 'act' policy; legible-il runs \['legible_mlp', 'legible_sac'\]"),
        ({"actuation": "torque"}, "a None policy"),
        ([1, 2], "a None policy"),
        ("{not json", "cannot be read as JSON"),
    ],
)
def test_what_is_no_legible_il_policy_is_refused(tmp_path: Path, config: Any, message: str) -> None:
    folder = _saved(tmp_path, config)
    with pytest.raises(UserError, match=message) as err:
        saved_actuation(folder)
    assert str(folder / "config.json") in str(err.value)


def test_a_folder_without_config_json_is_refused(tmp_path: Path) -> None:
    with pytest.raises(UserError, match=r"config.json is missing: give a policy folder"):
        saved_actuation(tmp_path)


def test_policy_folder_finds_config_json_where_each_tool_puts_it(tmp_path: Path) -> None:
    assert POLICY_SUBFOLDERS[0] == "policy"
    for sub in POLICY_SUBFOLDERS:
        run = tmp_path / sub.replace("/", "_")
        _saved(run / sub, {"type": "legible_mlp"})
        assert policy_folder(run) == run / sub
        assert policy_folder(str(run)) == run / sub
    bare = _saved(tmp_path / "bare", {"type": "legible_mlp"})
    assert policy_folder(bare) == bare  # the folder itself
    assert policy_folder(tmp_path / "nothing") == tmp_path / "nothing"  # nothing: itself


def test_a_run_folders_policy_comes_before_its_own_config_and_that_before_checkpoints(
    tmp_path: Path,
) -> None:
    run = _saved(tmp_path / "run", {"type": "legible_mlp"})
    _saved(run / "pretrained_model", {"type": "legible_mlp"})
    assert policy_folder(run) == run  # its own config.json before a subfolder's
    _saved(run / "policy", {"type": "legible_sac"})
    assert policy_folder(run) == run / "policy"
    out = tmp_path / "lerobot_out"
    _saved(out / "pretrained_model", {"type": "legible_mlp"})
    _saved(out / "checkpoints" / "last" / "pretrained_model", {"type": "legible_mlp"})
    assert policy_folder(out) == out / "pretrained_model"  # in POLICY_SUBFOLDERS' order
