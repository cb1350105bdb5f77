"""``legible_sac``: the SAC actor in LeRobot's policy format, read like a BC policy.

It reads the same observation features as ``legible_mlp`` (concatenated in the order of the
Gymnasium observation: joints, velocities, end effector, goal, distractor, viewpoint) and
outputs joint torques in N m: the deterministic SAC action, ``tanh(mu)``, scaled by the
xArm6's effort limits, as the environment scales it. The robot must be driven in torque mode.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, ClassVar

import torch
from lerobot.configs.policies import PreTrainedConfig
from lerobot.configs.types import PolicyFeature
from lerobot.policies.pretrained import PreTrainedPolicy
from torch import Tensor, nn

from legible_il.arm.xarm6 import Actuation
from legible_il.policies.mlp import (
    INPUT_KEYS,
    FramePolicyPresets,
    default_input_features,
    default_output_features,
    make_plain_pre_post_processors,
)
from legible_il.task.observation import OFFSETS_SIZE, offsets

__all__ = [
    "POLICY_TYPE",
    "LegibleSACConfig",
    "LegibleSACPolicy",
    "make_legible_sac_pre_post_processors",
]

POLICY_TYPE = "legible_sac"
ACTION_KEY = "action"
JOINTS = 6
EFFORT_LIMITS = (50.0, 50.0, 32.0, 32.0, 32.0, 20.0)
"""legible_il.arm.xarm6.EFFORT_LIMITS, N m (kept as plain numbers for the config)."""


@PreTrainedConfig.register_subclass(POLICY_TYPE)
@dataclass
class LegibleSACConfig(FramePolicyPresets, PreTrainedConfig):
    """The SAC actor: an MLP from the observation to the mean action, squashed by tanh."""

    hidden: tuple[int, ...] = (128, 128)
    """Widths of the actor's hidden layers (ReLU, as SB3 builds them)."""
    action_scale: tuple[float, ...] = EFFORT_LIMITS
    """Torque of action 1.0 per joint, N m."""
    actuation: str = "torque"
    """How the robot must be driven for this policy's action: always torque (kept so that
    saved configs load; any other value is refused, the class decides)."""
    offsets: bool = False
    """Whether the actor also reads the goal's and the distractor's offsets from the end
    effector, in decimetres (``legible_il.task.observation``), after the observation."""
    lr: float = 3e-4
    """Adam learning rate, for fine-tuning through forward()."""
    input_features: dict[str, PolicyFeature] | None = field(default_factory=default_input_features)
    output_features: dict[str, PolicyFeature] | None = field(
        default_factory=default_output_features
    )
    push_to_hub: bool = False  # a local training run; the Hub is opt-in

    def validate_features(self) -> None:
        super().validate_features()
        if self.actuation != "torque":
            raise ValueError(
                f"actuation = {self.actuation!r}: a {POLICY_TYPE} policy outputs joint torques "
                "(N m); only 'torque' is accepted"
            )
        if len(self.action_scale) != JOINTS:
            raise ValueError(f"action_scale must have {JOINTS} values, got {self.action_scale}")

    @property
    def input_size(self) -> int:
        feats = self.input_features or {}
        return sum(int(feats[k].shape[0]) for k in INPUT_KEYS) + (
            OFFSETS_SIZE if self.offsets else 0
        )


class LegibleSACPolicy(PreTrainedPolicy):
    """Deterministic SAC actor: ``tanh(mu(latent(obs))) * action_scale``, torques in N m."""

    config_class = LegibleSACConfig  # pyright: ignore[reportAssignmentType]
    name = POLICY_TYPE  # pyright: ignore[reportAssignmentType]
    actuation: ClassVar[Actuation] = Actuation.TORQUE
    """Its action: joint torques, N m (the class decides; see POLICY_ACTUATION)."""
    action_scale: Tensor

    def __init__(self, config: LegibleSACConfig, **kwargs: Any) -> None:
        super().__init__(config)
        config.validate_features()
        self.config: LegibleSACConfig = config
        layers: list[nn.Module] = []
        width = config.input_size
        for h in config.hidden:
            layers += [nn.Linear(width, h), nn.ReLU()]
            width = h
        # Same layout as SB3's actor (latent_pi, mu), so export copies state dicts.
        self.latent_pi = nn.Sequential(*layers)
        self.mu = nn.Linear(width, JOINTS)
        self.register_buffer("action_scale", torch.tensor(config.action_scale, dtype=torch.float32))

    def get_optim_params(self) -> Any:
        return self.parameters()

    def reset(self) -> None:
        """Nothing to reset: the policy keeps no state between steps."""

    def observation(self, batch: dict[str, Tensor]) -> Tensor:
        """(B, 24) the Gymnasium observation, from the dataset features, and (B, 6) the
        offsets after it if the policy reads them: what the actor saw in training."""
        obs = torch.cat([batch[k].float().reshape(batch[k].shape[0], -1) for k in INPUT_KEYS], -1)
        return torch.cat([obs, *offsets(obs)], -1) if self.config.offsets else obs

    def normalized_action(self, obs: Tensor) -> Tensor:
        """(B, 6) the action in [-1, 1], as SAC's environment takes it."""
        return torch.tanh(self.mu(self.latent_pi(obs)))

    def forward(self, batch: dict[str, Tensor]) -> tuple[Tensor, dict | None]:
        """Mean squared error of the normalised torque against ``batch['action']`` (N m)."""
        target = batch[ACTION_KEY].float() / self.action_scale
        loss = nn.functional.mse_loss(self.normalized_action(self.observation(batch)), target)
        return loss, {"loss": float(loss.detach())}

    @torch.no_grad()
    def predict_action_chunk(self, batch: dict[str, Tensor], **kwargs: Any) -> Tensor:
        """(B, 1, 6) joint torques, N m."""
        return (self.normalized_action(self.observation(batch)) * self.action_scale).unsqueeze(1)

    @torch.no_grad()
    def select_action(self, batch: dict[str, Tensor], **kwargs: Any) -> Tensor:
        """(B, 6) joint torques for the current observation, N m."""
        return self.predict_action_chunk(batch)[:, 0]


def make_legible_sac_pre_post_processors(
    config: LegibleSACConfig, dataset_stats: Any = None, **kwargs: Any
) -> tuple[Any, Any]:
    """What LeRobot's policy factory calls for ``legible_sac``: the actor reads raw features
    and outputs N m, so the processors only batch and move tensors."""
    return make_plain_pre_post_processors(config)
