"""A tiny SAC run configuration for tests: seconds on CPU, every output written."""

from dataclasses import replace

import numpy as np

from legible_il.rl.config import RLTrainConfig, ShapingFlags
from legible_il.task.env import LegibleReachEnv
from legible_il.task.sampling import Scene
from legible_il.task.viewpoint import Viewpoint
from legible_il.task.views import ViewsConfig

_VIEWS = ("viewpoints", "view_region", "hold_out_grid", "hold_out_radius")


def tiny(output, **kw) -> RLTrainConfig:
    """A run of a few hundred steps; the views may be given as their flags are written."""
    views = {k: kw.pop(k) for k in _VIEWS if k in kw}
    if views:
        kw["views"] = ViewsConfig.parse(**views)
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


def home_scene(view: str) -> Scene:
    """A scene whose goal is where the flange starts: reached on the first step."""
    env = LegibleReachEnv()
    _, info = env.reset(seed=0)
    env.close()
    return Scene(
        goal=np.array(info["ee_pos"]),
        distractor=np.array([0.3, -0.2, 0.05]),
        viewpoint=Viewpoint.parse(view),
    )
