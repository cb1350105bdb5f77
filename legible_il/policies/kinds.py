"""The kinds of policy legible-il saves and loads, and where a run keeps its policy. Light:
no torch import, so the Hub and CLI code can check a folder before loading anything."""

from __future__ import annotations

from pathlib import Path

__all__ = ["POLICY_CLASSES", "policy_folder"]

POLICY_CLASSES = {
    "legible_mlp": ("legible_il.policies.mlp", "LegibleMLPPolicy"),
    "legible_sac": ("legible_il.rl.policy", "LegibleSACPolicy"),
}
"""The saved config's ``type`` -> (module, class): behaviour cloning and the SAC actor."""


def policy_folder(path: str | Path) -> Path:
    """The folder holding config.json: a run folder's ``policy/``, else ``path`` itself."""
    root = Path(path)
    return root / "policy" if (root / "policy" / "config.json").is_file() else root
