"""The kinds of policy legible-il saves and loads, and where a run keeps its policy. Light:
no torch import, so the Hub and CLI code can check a folder before loading anything."""

from __future__ import annotations

from pathlib import Path

__all__ = ["POLICY_CLASSES", "POLICY_SUBFOLDERS", "policy_folder"]

POLICY_CLASSES = {
    "legible_mlp": ("legible_il.policies.mlp", "LegibleMLPPolicy"),
    "legible_sac": ("legible_il.rl.policy", "LegibleSACPolicy"),
}
"""The saved config's ``type`` -> (module, class): behaviour cloning and the SAC actor."""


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
