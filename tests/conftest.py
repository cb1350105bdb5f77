"""Shared test set-up: offscreen rendering through EGL, as the package does by default."""

import os

os.environ.setdefault("MUJOCO_GL", "egl")


import pytest


@pytest.fixture(scope="session")
def demos_60(tmp_path_factory):
    """60 scripted demonstrations over top and side (the paper's dataset size), no video."""
    from legible_il.datasets.generate import GenerateConfig, generate

    root = tmp_path_factory.mktemp("demos") / "demos60"
    generate(GenerateConfig(dataset=root, episodes=60, video=False, progress=False))
    return root


@pytest.fixture(scope="session")
def trained_policy(demos_60, tmp_path_factory):
    """The behaviour-cloning MLP trained on demos_60 with the default 1000 steps."""
    from legible_il.policies.train import TrainConfig, train

    out = tmp_path_factory.mktemp("run") / "bc"
    result = train(TrainConfig(dataset=str(demos_60), output=out, progress=False))
    return out, result


@pytest.fixture(scope="session")
def demos_video(tmp_path_factory):
    """2 scripted demonstrations (top, side) with a small 64x48 observer video."""
    from legible_il.datasets.generate import GenerateConfig, generate

    root = tmp_path_factory.mktemp("demos_video") / "demos2v"
    generate(GenerateConfig(dataset=root, episodes=2, width=64, height=48, progress=False))
    return root
