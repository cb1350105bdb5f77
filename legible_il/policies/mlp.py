"""``legible_mlp``: a behaviour-cloning MLP in LeRobot's policy format.

Inputs are the features the recorder writes (robot state, end effector, goal, distractor,
viewpoint encoding), each normalised with the dataset's mean and std, plus the goal and the
distractor relative to the end effector (normalised with the training frames' statistics):
reaching precisely is hard to learn from absolute positions alone. The output is the
action, joint position targets, predicted as the step from the current joint positions
(normalised by the steps' own std): the targets of a smooth demonstration differ from the
joints by millimetres, which an absolute regression would drown in its error. Normalisation
statistics are buffers of the model, so ``save_pretrained`` (safetensors + config.json) holds
everything a rollout needs; its LeRobot processors (:func:`make_legible_mlp_pre_post_processors`)
only batch and move tensors. Trained by ``lerobot-train --policy.type=legible_mlp``, it takes
its statistics from the dataset LeRobot hands it, as ``legible-il train`` does.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np
import torch
from lerobot.configs.policies import PreTrainedConfig
from lerobot.configs.types import FeatureType, PolicyFeature
from lerobot.optim.optimizers import AdamConfig
from lerobot.policies.pretrained import PreTrainedPolicy
from torch import Tensor, nn

from legible_il.arm.xarm6 import Actuation
from legible_il.policies.data import load_demonstrations

__all__ = [
    "INPUT_KEYS",
    "OPTIONAL_INPUT_KEYS",
    "POLICY_TYPE",
    "FramePolicyPresets",
    "LegibleMLPConfig",
    "LegibleMLPPolicy",
    "default_input_features",
    "default_output_features",
    "make_legible_mlp_pre_post_processors",
    "make_plain_pre_post_processors",
]

POLICY_TYPE = "legible_mlp"
INPUT_KEYS = (
    "observation.state",
    "observation.ee_pos",
    "observation.goal",
    "observation.distractor",
    "observation.viewpoint",
)
"""Dataset features the policy reads, in this order."""
OPTIONAL_INPUT_KEYS = ("observation.observers",)
"""Read after :data:`INPUT_KEYS` when the config's input features hold them: the observer-set
encoding of a policy trained on observer sets (legible_il.task.observers)."""
ACTION_KEY = "action"
JOINTS = 6
RELATIVE_SIZE = 6
"""goal - ee and distractor - ee, appended to the inputs."""


def default_input_features() -> dict[str, PolicyFeature]:
    """The recorder's observation features, as every legible-il policy reads them."""
    return {
        "observation.state": PolicyFeature(FeatureType.STATE, (12,)),
        "observation.ee_pos": PolicyFeature(FeatureType.STATE, (3,)),
        "observation.goal": PolicyFeature(FeatureType.ENV, (3,)),
        "observation.distractor": PolicyFeature(FeatureType.ENV, (3,)),
        "observation.viewpoint": PolicyFeature(FeatureType.ENV, (3,)),
    }


def default_output_features() -> dict[str, PolicyFeature]:
    """One action of the six joints (position targets or torques)."""
    return {ACTION_KEY: PolicyFeature(FeatureType.ACTION, (JOINTS,))}


class FramePolicyPresets:
    """What LeRobot asks of the config of a policy that reads one frame at a time and trains
    with plain Adam at ``lr`` (both legible-il policies; mixed in before PreTrainedConfig)."""

    lr: float
    input_features: dict[str, PolicyFeature] | None
    output_features: dict[str, PolicyFeature] | None

    @property
    def observation_delta_indices(self) -> None:
        return None

    @property
    def action_delta_indices(self) -> None:
        return None

    @property
    def reward_delta_indices(self) -> None:
        return None

    def get_optimizer_preset(self) -> AdamConfig:
        return AdamConfig(lr=self.lr)

    def get_scheduler_preset(self) -> None:
        return None

    def validate_features(self) -> None:
        missing = [k for k in INPUT_KEYS if k not in (self.input_features or {})]
        if missing or ACTION_KEY not in (self.output_features or {}):
            name = getattr(self, "type", type(self).__name__)
            raise ValueError(f"{name} needs input features {missing} and '{ACTION_KEY}'")


@PreTrainedConfig.register_subclass(POLICY_TYPE)
@dataclass
class LegibleMLPConfig(FramePolicyPresets, PreTrainedConfig):
    """The behaviour-cloning MLP."""

    hidden: tuple[int, ...] = (256, 256)
    """Widths of the hidden layers."""
    lr: float = 1e-3
    """Adam learning rate."""
    input_features: dict[str, PolicyFeature] | None = field(default_factory=default_input_features)
    output_features: dict[str, PolicyFeature] | None = field(
        default_factory=default_output_features
    )
    push_to_hub: bool = False  # a local training run; the Hub is opt-in

    @property
    def input_keys(self) -> tuple[str, ...]:
        """The features read, in order: :data:`INPUT_KEYS`, then the optional ones it has."""
        feats = self.input_features or {}
        return (*INPUT_KEYS, *(k for k in OPTIONAL_INPUT_KEYS if k in feats))

    @property
    def raw_input_size(self) -> int:
        feats = self.input_features or {}
        return sum(int(feats[k].shape[0]) for k in self.input_keys)

    @property
    def input_size(self) -> int:
        return self.raw_input_size + RELATIVE_SIZE


class LegibleMLPPolicy(PreTrainedPolicy):
    """MLP from normalised inputs to the normalised step of the joint targets."""

    # LeRobot annotates these as None on the base class; every policy overrides them.
    config_class = LegibleMLPConfig  # pyright: ignore[reportAssignmentType]
    name = POLICY_TYPE  # pyright: ignore[reportAssignmentType]
    actuation: ClassVar[Actuation] = Actuation.POSITION
    """Its action: joint position targets, rad (the class decides; see POLICY_ACTUATION)."""
    input_mean: Tensor
    input_std: Tensor
    step_mean: Tensor
    step_std: Tensor

    def __init__(self, config: LegibleMLPConfig, **kwargs: Any) -> None:
        super().__init__(config)
        config.validate_features()
        self.config: LegibleMLPConfig = config
        layers: list[nn.Module] = []
        width = config.input_size
        for h in config.hidden:
            layers += [nn.Linear(width, h), nn.GELU()]
            width = h
        layers.append(nn.Linear(width, JOINTS))
        self.net = nn.Sequential(*layers)
        # Filled from the training data by set_normalization(); saved with the weights.
        self.register_buffer("input_mean", torch.zeros(config.input_size))
        self.register_buffer("input_std", torch.ones(config.input_size))
        self.register_buffer("step_mean", torch.zeros(JOINTS))
        self.register_buffer("step_std", torch.ones(JOINTS))
        meta = kwargs.get("dataset_meta")
        if meta is not None and not config.pretrained_path:
            # lerobot-train makes a fresh policy with the dataset's metadata: the statistics
            # come from its frames, as legible-il train computes them.
            self.fit_normalization(meta.root)

    def fit_normalization(self, dataset: Any, episodes: Any = None) -> None:
        """Statistics from a dataset folder: its own stats for the recorded features, the
        frames of ``episodes`` (all when None) for the relative positions and the steps."""
        keys = self.config.input_keys
        demos = load_demonstrations(dataset, (*keys, ACTION_KEY))
        rows = (
            np.arange(len(demos))
            if episodes is None
            else np.flatnonzero(np.isin(demos.episode_index, list(episodes)))
        )
        tensors = {k: torch.from_numpy(np.array(v[rows])) for k, v in demos.columns.items()}
        derived = self.features(tensors)
        raw = self.config.raw_input_size

        def recorded(stat: str) -> Tensor:
            values = [demos.stats[k][stat].reshape(-1) for k in keys]
            return torch.as_tensor(np.concatenate(values), dtype=torch.float32)

        steps = tensors[ACTION_KEY] - tensors["observation.state"][:, :JOINTS]
        self.set_normalization(
            torch.cat([recorded("mean"), derived[:, raw:].mean(0)]),
            torch.cat([recorded("std"), derived[:, raw:].std(0)]),
            steps.mean(0),
            steps.std(0),
        )

    def set_normalization(
        self, input_mean: Tensor, input_std: Tensor, step_mean: Tensor, step_std: Tensor
    ) -> None:
        """Set the statistics (std floored, so a constant input does not blow up)."""
        for name, value in (
            ("input_mean", input_mean),
            ("input_std", input_std.clamp_min(1e-3)),
            ("step_mean", step_mean),
            ("step_std", step_std.clamp_min(1e-5)),
        ):
            getattr(self, name).copy_(value)

    def get_optim_params(self) -> Any:
        return self.parameters()

    def reset(self) -> None:
        """Nothing to reset: the policy keeps no state between steps."""

    def features(self, batch: dict[str, Tensor]) -> Tensor:
        """The unnormalised input vector: the dataset features, then goal - ee, distractor - ee."""
        ee = batch["observation.ee_pos"].float()
        keys = self.config.input_keys
        missing = [k for k in keys if k not in batch]
        if missing:
            raise KeyError(
                f"{POLICY_TYPE} reads {missing}, which the batch lacks: a policy trained on "
                "observer sets must be told its observers (EpisodeInfo.observers)"
            )
        parts = [batch[k].float().reshape(batch[k].shape[0], -1) for k in keys]
        parts += [
            batch["observation.goal"].float() - ee,
            batch["observation.distractor"].float() - ee,
        ]
        return torch.cat(parts, -1)

    def _inputs(self, batch: dict[str, Tensor]) -> Tensor:
        return (self.features(batch) - self.input_mean) / self.input_std

    @staticmethod
    def _joints(batch: dict[str, Tensor]) -> Tensor:
        return batch["observation.state"].float()[:, :JOINTS]

    def forward(self, batch: dict[str, Tensor]) -> tuple[Tensor, dict | None]:
        """Mean squared error of the normalised step towards the recorded action."""
        target = (batch[ACTION_KEY].float() - self._joints(batch) - self.step_mean) / self.step_std
        loss = nn.functional.mse_loss(self.net(self._inputs(batch)), target)
        return loss, {"loss": float(loss.detach())}

    @torch.no_grad()
    def predict_action_chunk(self, batch: dict[str, Tensor], **kwargs: Any) -> Tensor:
        """(B, 1, 6) joint position targets."""
        step = self.net(self._inputs(batch)) * self.step_std + self.step_mean
        return (self._joints(batch) + step).unsqueeze(1)

    @torch.no_grad()
    def select_action(self, batch: dict[str, Tensor], **kwargs: Any) -> Tensor:
        """(B, 6) joint position targets for the current observation."""
        return self.predict_action_chunk(batch)[:, 0]


def make_plain_pre_post_processors(config: PreTrainedConfig) -> tuple[Any, Any]:
    """LeRobot's processors for a policy that normalises inside its model: rename (none),
    add the batch dimension and move to the policy's device; the action back to the CPU."""
    from lerobot.processor import (
        AddBatchDimensionProcessorStep,
        DeviceProcessorStep,
        RenameObservationsProcessorStep,
    )
    from lerobot.processor.factory import make_policy_processor_pipelines

    return make_policy_processor_pipelines(
        input_steps=[
            RenameObservationsProcessorStep(rename_map={}),
            AddBatchDimensionProcessorStep(),
            DeviceProcessorStep(device=config.device),
        ],
        output_steps=[DeviceProcessorStep(device="cpu")],
    )


def make_legible_mlp_pre_post_processors(
    config: LegibleMLPConfig, dataset_stats: Any = None, **kwargs: Any
) -> tuple[Any, Any]:
    """What LeRobot's policy factory calls for ``legible_mlp`` (by its naming convention);
    the statistics live in the model, so ``dataset_stats`` is not needed."""
    return make_plain_pre_post_processors(config)
