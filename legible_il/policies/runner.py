"""Any LeRobot policy, as LeRobot's own commands run it: the ``PreTrainedPolicy`` of the class
its config's ``type`` names, between the pre- and post-processors saved beside it
(normalisation, batching, device), with its own ``reset()`` and action queue (ACT's and
Diffusion's action chunks). legible-il's evaluator and rollouts step policies through this.
"""

from __future__ import annotations

import contextlib
import json
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from legible_il.errors import LegibleILError
from legible_il.policies.kinds import register_policies

__all__ = ["PolicyRunner", "UnknownPolicyType", "load_runner", "policy_config_type"]

PREPROCESSOR_FILE = "policy_preprocessor.json"


class UnknownPolicyType(LegibleILError, ValueError):
    """A policy folder names a type no installed plugin provides."""


def policy_config_type(folder: Path) -> str | None:
    """The ``type`` in a policy folder's config.json (None when it names none)."""
    return json.loads((folder / "config.json").read_text()).get("type")


@dataclass
class PolicyRunner:
    """A policy between its processors: ``select_action`` takes a batch of observation
    features (tensors with a leading batch dimension) and returns (B, action) on the CPU."""

    policy: Any
    """The ``PreTrainedPolicy``."""
    preprocessor: Any
    postprocessor: Any
    folder: Path

    @property
    def config(self) -> Any:
        return self.policy.config

    @property
    def type(self) -> str:
        return str(self.policy.config.type)

    def parameters(self) -> Any:
        return self.policy.parameters()

    def reset(self) -> None:
        """Start new episodes: clears the policy's action and observation queues."""
        self.policy.reset()
        self.preprocessor.reset()
        self.postprocessor.reset()

    def select_action(self, batch: dict[str, Any]) -> Any:
        import torch

        with torch.inference_mode():
            action = self.policy.select_action(self.preprocessor(batch))
            return self.postprocessor(action)


def load_runner(folder: Path, device: str = "cpu") -> PolicyRunner:
    """Load the policy in ``folder`` (config.json, model.safetensors and, as ``lerobot-train``
    and ``legible-il train`` save them, the processor files).

    LeRobot's built-in policies and legible-il's are known; other plugin policies are found
    once LeRobot's plugins are imported (``register_third_party_plugins``), as LeRobot's own
    commands do. Raises UnknownPolicyType for a type nobody registered and FileNotFoundError
    for a foreign policy saved without its processors.
    """
    from lerobot.configs.policies import PreTrainedConfig
    from lerobot.policies.factory import get_policy_class, make_pre_post_processors
    from lerobot.utils.import_utils import register_third_party_plugins

    register_policies()
    kind = policy_config_type(folder)
    if kind not in PreTrainedConfig.get_known_choices():
        register_third_party_plugins()
    if kind not in PreTrainedConfig.get_known_choices():
        known = ", ".join(sorted(PreTrainedConfig.get_known_choices()))
        raise UnknownPolicyType(
            f"a {kind!r} policy: no installed LeRobot plugin provides it ({known})"
        )
    config = PreTrainedConfig.from_pretrained(folder)
    config.device = device
    cls: Any = get_policy_class(str(kind))
    # strict: a checkpoint missing a weight must fail, not run with a fresh initialisation.
    # LeRobot prints "Loading weights from local directory" on stdout, where the commands
    # print their JSON result: send it to stderr.
    with contextlib.redirect_stdout(sys.stderr):
        policy = cls.from_pretrained(folder, config=config, strict=True)
    policy.to(device).eval()
    overrides = {"device_processor": {"device": device}}
    if (folder / PREPROCESSOR_FILE).is_file():
        pre, post = make_pre_post_processors(
            config, pretrained_path=str(folder), preprocessor_overrides=overrides
        )
    elif kind in ("legible_mlp", "legible_sac"):
        # Saved before legible-il wrote processors: theirs hold no statistics (the model
        # normalises itself), so fresh ones are the same.
        pre, post = make_pre_post_processors(config)
    else:
        raise FileNotFoundError(
            f"{folder} has no {PREPROCESSOR_FILE}: a {kind!r} policy needs the processors "
            "lerobot-train saves beside it (its normalisation statistics)"
        )
    return PolicyRunner(policy=policy, preprocessor=pre, postprocessor=post, folder=folder)
