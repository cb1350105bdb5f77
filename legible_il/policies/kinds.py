"""The kinds of policy legible-il saves and loads, what each one's action is, and where a run
keeps its policy. Light: no torch import, so the Hub and CLI code can check a folder before
loading anything."""

from __future__ import annotations

import json
from pathlib import Path

from legible_il.errors import UserError

__all__ = [
    "POLICY_ACTUATION",
    "POLICY_CLASSES",
    "POLICY_SUBFOLDERS",
    "policy_folder",
    "register_policies",
    "saved_actuation",
]

POLICY_CLASSES = {
    "legible_mlp": ("legible_il.policies.mlp", "LegibleMLPPolicy"),
    "legible_sac": ("legible_il.policies.sac", "LegibleSACPolicy"),
}
"""The saved config's ``type`` -> (module, class): behaviour cloning and the SAC actor."""

POLICY_ACTUATION = {"legible_mlp": "position", "legible_sac": "torque"}
"""What each kind's action is, as its class declares it (``LegibleMLPPolicy.actuation``...):
joint position targets in rad, or joint torques in N m. The class decides, never a field of
the saved config.json, which anyone (or a Hub repo) can edit."""

_WHAT = {"position": "joint position targets (rad)", "torque": "joint torques (N m)"}


def saved_actuation(folder: str | Path) -> str:
    """'position' or 'torque': the action of the policy saved in ``folder``, from its class
    (config.json's ``type``). Raises UserError for an unknown kind, and when config.json's
    own ``actuation`` field says otherwise (a hand-edited or foreign config)."""
    path = Path(folder) / "config.json"
    if not path.is_file():
        raise UserError(f"{path} is missing: give a policy folder saved by legible-il")
    try:
        cfg = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as err:
        raise UserError(f"{path} cannot be read as JSON ({err})") from None
    kind = cfg.get("type") if isinstance(cfg, dict) else None
    if kind not in POLICY_ACTUATION:
        raise UserError(f"{path}: a {kind!r} policy; legible-il runs {sorted(POLICY_ACTUATION)}")
    actuation = POLICY_ACTUATION[kind]
    declared = cfg.get("actuation", actuation)
    if declared != actuation:
        raise UserError(
            f"{path}: its 'actuation' field says {declared!r}, but a {kind} policy outputs "
            f"{_WHAT[actuation]}; refusing to run it (the action's kind comes from the "
            "policy's class: remove or correct the field, or re-export the policy)"
        )
    return actuation


POLICY_SUBFOLDERS = ("policy", "pretrained_model", "checkpoints/last/pretrained_model")
"""Where a run keeps its policy: legible-il train's and rl's ``policy/``; a lerobot-train
checkpoint's ``pretrained_model/``; a lerobot-train output folder's newest checkpoint."""


def policy_folder(path: str | Path) -> Path:
    """The folder holding config.json: a run folder's ``policy/``, else ``path`` itself, else
    the first other of :data:`POLICY_SUBFOLDERS` under it that has one."""
    root = Path(path)
    if (root / "policy" / "config.json").is_file() or (root / "config.json").is_file():
        return root / "policy" if (root / "policy" / "config.json").is_file() else root
    for sub in POLICY_SUBFOLDERS[1:]:
        if (root / sub / "config.json").is_file():
            return root / sub
    return root


def register_policies() -> list[str]:
    """``legible_mlp`` (behaviour cloning) and ``legible_sac`` (the SAC actor)."""
    from lerobot.configs.policies import PreTrainedConfig

    # lazy: torch; this module stays light (Hub and CLI checks)
    from legible_il.policies.mlp import POLICY_TYPE as MLP
    from legible_il.policies.mlp import LegibleMLPConfig
    from legible_il.policies.sac import POLICY_TYPE as SAC
    from legible_il.policies.sac import LegibleSACConfig

    PreTrainedConfig.register_subclass(MLP, LegibleMLPConfig)
    PreTrainedConfig.register_subclass(SAC, LegibleSACConfig)
    return [MLP, SAC]
