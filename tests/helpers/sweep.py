"""A tiny sweep spec: a few seconds of training per trial."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

# A few seconds of training per trial: 1 s episodes, so a 240-step run logs episodes.
TINY_BASE = {
    "algo": "sac",
    "steps": 240,
    "n_envs": 1,
    "hidden": [16, 16],
    "batch_size": 16,
    "learning_starts": 100,
    "checkpoint_every": 120,
    "log_every": 120,
    "episode_seconds": 1.0,
    "device": "cpu",
    "reward": "paper",
    "reach3d": 1.0,
}
TINY_EVAL = {"episodes": 2, "cross_view": True, "max_seconds": 1.0}


def write_spec(path: Path, **over: Any) -> Path:
    """Two variants (success bonus 10 and 30), seed 0, the tiny eval; ``over`` replaces keys."""
    spec = {
        "base": TINY_BASE,
        "variants": [
            {"name": "bonus10", "success_bonus": 10},
            {"name": "bonus30", "success_bonus": 30},
        ],
        "seeds": [0],
        "eval": TINY_EVAL,
        **over,
    }
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path
