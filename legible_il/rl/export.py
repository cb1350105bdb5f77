"""Export a trained actor (SB3's SAC, or sbx's SAC or CrossQ) as a ``legible_sac`` policy
folder (config.json + model.safetensors, and LeRobot's processor files): what ``legible-il
eval --policy`` and ``lerobot-eval --policy.path`` load, no pickles involved. Reading the
checkpoint is a pickle load (SB3 and sbx zips hold cloudpickle): only one inside the run
folder, unless the user vouches for it (``--trust-checkpoint``)."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

from legible_il.errors import UserError
from legible_il.rl.algos import actor_layers, algo_class, limit_jax_threads
from legible_il.rl.checkpoints import latest_checkpoint
from legible_il.rl.config import RLExportConfig

__all__ = ["export_policy", "export_run"]


def export_policy(
    model: Any, folder: Path, torque_scale: float = 1.0, *, blind: bool = False
) -> Path:
    """Copy ``model``'s deterministic actor into a :class:`LegibleSACPolicy`; save it.

    ``torque_scale``: the run's (action 1.0 = that fraction of the effort limits). Whether
    the actor read the offsets (``--offsets``) is told by the size of what it read.
    ``blind``: the run saw zeros for the viewpoint (``--no-viewpoint-input``); the weights on
    those inputs are zeroed, which changes nothing it did and keeps it blind on any input.
    """
    import torch

    # lazy: torch, LeRobot, MuJoCo; rl.train imports this module and stays light
    from legible_il.arm.xarm6 import EFFORT_LIMITS
    from legible_il.policies.sac import (
        LegibleSACConfig,
        LegibleSACPolicy,
        make_legible_sac_pre_post_processors,
    )
    from legible_il.task.env import OBS_SIZE
    from legible_il.task.observation import OFFSETS_SIZE, VIEWPOINT

    layers, (mu_w, mu_b) = actor_layers(model)
    seen = int(layers[0][0].shape[1]) if layers else int(mu_w.shape[1])
    if seen not in (OBS_SIZE, OBS_SIZE + OFFSETS_SIZE):
        raise UserError(f"the actor reads {seen} values, not a LegibleReach observation")
    config = LegibleSACConfig(
        hidden=tuple(int(w.shape[0]) for w, _ in layers),
        action_scale=tuple(float(v) * torque_scale for v in EFFORT_LIMITS),
        offsets=seen == OBS_SIZE + OFFSETS_SIZE,
        lr=float(model.learning_rate) if isinstance(model.learning_rate, float) else 3e-4,
        device="cpu",
    )
    if blind and layers:
        w = np.array(layers[0][0])
        w[:, VIEWPOINT] = 0.0
        layers[0] = (w, layers[0][1])
    elif blind:
        mu_w = np.array(mu_w)
        mu_w[:, VIEWPOINT] = 0.0
    policy = LegibleSACPolicy(config)
    linears = [m for m in policy.latent_pi if isinstance(m, torch.nn.Linear)]
    with torch.no_grad():
        for m, (w, b) in zip(linears, layers, strict=True):
            m.weight.copy_(torch.from_numpy(w))
            m.bias.copy_(torch.from_numpy(b))
        policy.mu.weight.copy_(torch.from_numpy(mu_w))
        policy.mu.bias.copy_(torch.from_numpy(mu_b))
    policy.save_pretrained(folder)
    # A validation record beside it would describe the actor this one replaces.
    (folder / "validation.json").unlink(missing_ok=True)
    for pipeline in make_legible_sac_pre_post_processors(config):  # LeRobot's policy folder
        pipeline.save_pretrained(folder)
    return folder


def _check_checkpoint(cfg: RLExportConfig, ckpt: Path) -> None:
    """Refuse a checkpoint outside the run folder unless trusted (it is a pickle)."""
    inside = ckpt.resolve().is_relative_to(cfg.run.resolve())  # symlinks followed
    if not inside and not cfg.trust_checkpoint:
        raise UserError(
            f"--checkpoint {ckpt} lies outside the run folder {cfg.run}: SB3 checkpoints are "
            "pickles, and loading one executes code from the file; refusing it. Pass "
            "--trust-checkpoint only for a checkpoint you made yourself"
        )
    if cfg.checkpoint is not None:
        print(
            f"legible-il: loading {ckpt}: an SB3 checkpoint is a pickle, loading it executes "
            "code from the file",
            file=sys.stderr,
            flush=True,
        )


def _check_output(cfg: RLExportConfig, out: Path) -> None:
    if out.exists() and not out.is_dir():
        raise UserError(f"--output {out} is a file; give a folder for the policy")
    if out.is_dir() and any(out.iterdir()) and not cfg.overwrite:
        held = ", ".join(sorted(p.name for p in out.iterdir())[:4])
        raise UserError(
            f"--output {out} already holds a policy or other files ({held}); choose a new "
            "folder with --output or pass --overwrite"
        )


def export_run(cfg: RLExportConfig) -> Path:
    """``legible-il rl export``: the actor of a checkpoint into a policy folder."""
    ckpt = cfg.checkpoint or latest_checkpoint(cfg.run)
    if ckpt is None or not ckpt.is_file():
        raise UserError(
            f"--run {cfg.run}: no checkpoint there (checkpoints/sac_*.zip); train first "
            "or give --checkpoint"
        )
    _check_checkpoint(cfg, ckpt)
    out = cfg.output or cfg.run / "policy"
    _check_output(cfg, out)

    saved = cfg.run / "train_config.json"
    settings = json.loads(saved.read_text()) if saved.is_file() else {}
    algo = settings.get("algo", "sac")  # runs from before --algo were SB3's SAC
    limit_jax_threads(1)
    try:
        model = algo_class(algo).load(ckpt, device="cpu")
    except UserError:
        raise
    except Exception as err:  # not a checkpoint of that algorithm
        raise UserError(f"--checkpoint {ckpt}: not a {algo.upper()} checkpoint ({err})") from None
    return export_policy(
        model,
        out,
        float(settings.get("torque_scale", 1.0)),
        blind=not settings.get("viewpoint_input", True),
    )
