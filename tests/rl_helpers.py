"""A tiny SAC run configuration for tests: seconds on CPU, every output written."""

from dataclasses import replace

from legible_il.rl.config import RLTrainConfig, ShapingFlags


def tiny(output, **kw) -> RLTrainConfig:
    base = RLTrainConfig(
        output=output,
        algo="sac",  # SB3's: no JAX compilation in each tiny run (test_rl_algos covers JAX)
        steps=600,
        n_envs=2,
        hidden=(16, 16),
        batch_size=32,
        learning_starts=200,
        checkpoint_every=300,
        log_every=200,
        device="cpu",
        progress=False,
        reward="paper",
        shaping=ShapingFlags(reach3d=1.0, success_bonus=10.0),
    )
    return replace(base, **kw)
