"""legible_il.policies.runner: any LeRobot policy between its processors, and the actuation
the evaluator drives the simulated arm with for it."""

import pytest
from lerobot.configs import FeatureType, PolicyFeature

from legible_il.arm.xarm6 import Actuation
from legible_il.policies.rollout import policy_actuation
from legible_il.policies.runner import PolicyRunner


def _tiny_act():
    from lerobot.policies.act.configuration_act import ACTConfig
    from lerobot.policies.act.modeling_act import ACTPolicy

    config = ACTConfig(
        input_features={
            "observation.state": PolicyFeature(type=FeatureType.STATE, shape=(12,)),
            "observation.environment_state": PolicyFeature(type=FeatureType.ENV, shape=(9,)),
        },
        output_features={"action": PolicyFeature(type=FeatureType.ACTION, shape=(6,))},
        device="cpu",
        dim_model=16,
        n_heads=2,
        dim_feedforward=32,
        n_encoder_layers=1,
        use_vae=False,
        chunk_size=2,
        n_action_steps=2,
        push_to_hub=False,
    )
    return ACTPolicy(config)


def test_a_runner_answers_for_its_policy_and_a_stock_policy_drives_joint_positions():
    # Merged with "the class decides the actuation", eval --policy once refused every policy:
    # it asked the runner (a wrapper, no actuation) instead of the policy it runs.
    from legible_il.policies.mlp import LegibleMLPConfig, LegibleMLPPolicy
    from legible_il.policies.sac import LegibleSACConfig, LegibleSACPolicy

    act = _tiny_act()
    runner = PolicyRunner(policy=act, preprocessor=None, postprocessor=None, folder=None)  # type: ignore[arg-type]
    assert policy_actuation(runner) is Actuation.POSITION
    assert policy_actuation(act) is Actuation.POSITION
    ours = (
        (LegibleMLPPolicy(LegibleMLPConfig(hidden=(8,), device="cpu")), Actuation.POSITION),
        (LegibleSACPolicy(LegibleSACConfig(hidden=(8,), device="cpu")), Actuation.TORQUE),
    )
    for policy, expected in ours:
        wrapped = PolicyRunner(policy=policy, preprocessor=None, postprocessor=None, folder=None)  # type: ignore[arg-type]
        assert policy_actuation(wrapped) is expected
    # A stock policy whose config claims torques is refused: its class outputs positions.
    act.config.actuation = "torque"  # type: ignore[attr-defined]
    with pytest.raises(ValueError, match="config says actuation 'torque'"):
        policy_actuation(runner)
