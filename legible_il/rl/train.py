"""``legible-il rl train``: SAC on joint torques with the viewpoint-aware legibility reward.

One policy for every viewpoint (the viewpoint encoding is in the observation), a viewpoint
drawn per episode, ``n_envs`` environments stepped in lockstep. Resumes from the newest
checkpoint in the run folder; ends by exporting the actor as a ``legible_sac`` policy.
"""

from __future__ import annotations

import csv
import json
import math
import time
from dataclasses import asdict
from pathlib import Path
from typing import Any

from legible_il.errors import UserError
from legible_il.outputs import check_output_folder
from legible_il.rl.algos import algo_class, check_algo, limit_jax_threads
from legible_il.rl.checkpoints import latest_checkpoint
from legible_il.rl.config import RLTrainConfig, ShapingConfig
from legible_il.rl.curve import plot_learning_curve
from legible_il.rl.export import export_policy
from legible_il.task.viewpoint import ViewpointError
from legible_il.task.views import choice_text

__all__ = [
    "build_model",
    "check_config",
    "make_env",
    "make_vec_env",
    "train",
    "update_schedule",
]


def check_config(cfg: RLTrainConfig) -> None:
    """Raise :class:`UserError` for settings ``train`` would refuse (a sweep checks every
    trial before starting any)."""
    _validate(cfg)


def _validate(cfg: RLTrainConfig) -> None:
    import numpy as np

    for name in ("steps", "n_envs", "batch_size", "buffer_size"):
        if getattr(cfg, name) < 1:
            raise UserError(f"--{name.replace('_', '-')} {getattr(cfg, name)}: it must be >= 1")
    for name in (
        "checkpoint_every",
        "log_every",
        "torch_threads",
        "validate_episodes",
        "validate_region_views",
    ):
        if getattr(cfg, name) < 1:
            raise UserError(f"--{name.replace('_', '-')} {getattr(cfg, name)}: it must be >= 1")
    if cfg.validate_every < 0:
        raise UserError(f"--validate-every {cfg.validate_every}: it must be >= 0 (0: none)")
    if cfg.stop_at is not None:
        if not 0 < cfg.stop_at <= 1:
            raise UserError(f"--stop-at {cfg.stop_at}: give a success rate in (0, 1]")
        if not cfg.validate_every:
            raise UserError(
                f"--stop-at {cfg.stop_at} needs validation (the bar is judged on it): with "
                "--validate-every 0 give --stop-at None too, to train all --steps"
            )
    ramp = cfg.reward_terms().distractor_ramp
    if ramp < 0:
        raise UserError(f"--distractor-ramp {ramp}: it must be >= 0 (0: no ramp)")
    if ramp and not cfg.validate_every:
        raise UserError(
            f"--distractor-ramp {ramp} begins when validation first reaches the bar: give "
            "--validate-every > 0, or --distractor-ramp 0"
        )
    if cfg.learning_starts < 0:
        raise UserError(f"--learning-starts {cfg.learning_starts}: it must be >= 0")
    if not (cfg.updates_per_step > 0 and math.isfinite(cfg.updates_per_step)):
        raise UserError(f"--updates-per-step {cfg.updates_per_step}: it must be > 0")
    if not (cfg.lr > 0 and math.isfinite(cfg.lr)):
        raise UserError(f"--lr {cfg.lr}: it must be a positive number")
    if not 0 < cfg.torque_scale <= 1:
        raise UserError(f"--torque-scale {cfg.torque_scale}: it must be in (0, 1]")
    if not 0 < cfg.gamma <= 1:
        raise UserError(f"--gamma {cfg.gamma}: it must be in (0, 1]")
    if not cfg.hidden or min(cfg.hidden) < 1:
        raise UserError(f"--hidden {cfg.hidden}: give one or more positive layer widths")
    if not cfg.views.viewpoints:
        raise UserError("--viewpoints: give at least one viewpoint")
    sets = [choice_text(v) for v in cfg.views.viewpoints if isinstance(v, tuple)]
    if sets:
        raise UserError(
            f"--viewpoints {sets[0]}: rl train draws one observer an episode; observer sets "
            "are for generate"
        )
    try:
        region = cfg.region()
        if cfg.views.draws_random:
            region.sample(np.random.default_rng(0))  # a region left empty fails here
    except ViewpointError as err:
        raise UserError(f"--view-region / --hold-out-grid: {err}") from None
    check_output_folder(cfg.output, "--output")
    check_algo(cfg.algo)  # an unknown one, or a JAX one without JAX: refused before any work


def make_env(cfg: RLTrainConfig) -> Any:
    """One training environment: LegibleReach in torque mode, reward Eq. 1 plus shaping."""
    # lazy: gymnasium, MuJoCo; check_config (the sweep's driver) keeps this module light
    from legible_il.rl.reward import ScaledTorque, ShapedReward
    from legible_il.task.env import LegibleReachEnv
    from legible_il.task.observation import BlindViewpoint, OffsetObservation

    env = LegibleReachEnv(
        actuation="torque",
        viewpoints=[v for v in cfg.views.viewpoints if not isinstance(v, tuple)],
        view_region=cfg.region(),
        episode_seconds=cfg.episode_seconds,
    )
    if not cfg.viewpoint_input:  # before the offsets, which do not depend on the view
        env = BlindViewpoint(env)
    if cfg.offsets:
        env = OffsetObservation(env)
    if cfg.torque_scale != 1.0:
        env = ScaledTorque(env, cfg.torque_scale)
    # Outermost, so the action cost sees the policy's own action in [-1, 1].
    return ShapedReward(env, cfg.reward_terms(), gamma=cfg.gamma)


def make_vec_env(cfg: RLTrainConfig, seed: int) -> Any:
    """``n_envs`` monitored environments in this process, env i seeded ``seed + i``."""
    from stable_baselines3.common.env_util import make_vec_env as sb3_make_vec_env
    from stable_baselines3.common.vec_env import DummyVecEnv

    return sb3_make_vec_env(
        lambda: make_env(cfg), n_envs=cfg.n_envs, seed=seed, vec_env_cls=DummyVecEnv
    )


def _truncate_csv(path: Path, step: int) -> None:
    """Drop rows logged after ``step``: they came from the run that did not reach a checkpoint."""
    if not path.is_file():
        return
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
        fields = rows[0].keys() if rows else None
    if fields is None:
        return
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, list(fields))
        w.writeheader()
        w.writerows(r for r in rows if int(r["step"]) <= step)


def update_schedule(n_envs: int, updates_per_step: float) -> tuple[int, int]:
    """SB3's (train_freq, gradient_steps), in steps of all ``n_envs`` environments, that give
    ``updates_per_step`` gradient steps per environment step (as near as integers allow)."""
    per_vec_step = n_envs * updates_per_step
    if per_vec_step >= 1:
        return 1, round(per_vec_step)
    return max(1, round(1 / per_vec_step)), 1


def build_model(cfg: RLTrainConfig, env: Any) -> Any:
    limit_jax_threads(cfg.torch_threads)
    train_freq, gradient_steps = update_schedule(cfg.n_envs, cfg.updates_per_step)
    return algo_class(cfg.algo)(
        "MlpPolicy",
        env,
        learning_rate=cfg.lr,
        buffer_size=cfg.buffer_size,
        learning_starts=cfg.learning_starts,
        batch_size=cfg.batch_size,
        gamma=cfg.gamma,
        train_freq=train_freq,
        gradient_steps=gradient_steps,
        policy_kwargs={"net_arch": list(cfg.hidden)},
        seed=cfg.seed,
        device=cfg.device,
        verbose=0,
    )


def train(cfg: RLTrainConfig) -> dict[str, Any]:
    """Train (or resume) in ``cfg.output``; export the actor; return a summary."""
    _validate(cfg)
    import torch
    from stable_baselines3.common.callbacks import CallbackList
    from stable_baselines3.common.logger import configure

    # lazy: torch, SB3; check_config (the sweep's driver) keeps this module light
    from legible_il.rl.callbacks import TrainingLog
    from legible_il.rl.curriculum import DistractorRamp
    from legible_il.rl.validation import Validation

    torch.set_num_threads(cfg.torch_threads)
    out = cfg.output
    out.mkdir(parents=True, exist_ok=True)
    ckpt = latest_checkpoint(out) if cfg.resume else None
    saved = out / "train_config.json"
    if ckpt is None and (out / "checkpoints").is_dir() and any((out / "checkpoints").iterdir()):
        raise UserError(
            f"--output {out} holds checkpoints; resume there (the default) or choose a new folder"
        )
    if ckpt is not None:
        _check_same_run(cfg, saved)
        limit_jax_threads(cfg.torch_threads)
        model = algo_class(cfg.algo).load(ckpt, device=cfg.device)
        start = int(model.num_timesteps)
        # Fresh scenes after a resume: the envs are re-seeded from where training stopped.
        env = make_vec_env(cfg, cfg.seed + start)
        model.set_env(env)
        model.load_replay_buffer(ckpt.with_suffix(".buffer.pkl"))
        for name in ("episodes.csv", "progress.csv", "validation.csv"):
            _truncate_csv(out / name, start)
    else:
        start = 0
        env = make_vec_env(cfg, cfg.seed)
        model = build_model(cfg, env)
    saved.write_text(json.dumps(_saved(cfg), indent=2))
    model.set_logger(configure(str(out / "tensorboard"), ["tensorboard"]))
    log = TrainingLog(out, cfg.steps, cfg.log_every, cfg.checkpoint_every, cfg.progress)

    def export(m: Any, folder: Path) -> Path:
        return export_policy(m, folder, cfg.torque_scale, blind=not cfg.viewpoint_input)

    terms = cfg.reward_terms()
    ramp = None
    if terms.distractor_ramp:
        ramp = DistractorRamp(terms.distractor, terms.distractor_ramp)
    callbacks: list[Any] = [log]
    validation = Validation(cfg, export, make_env, ramp=ramp) if cfg.validate_every else None
    if validation is not None:
        callbacks.append(validation)
    if ramp is not None:  # after validation, which begins it
        callbacks.append(ramp)
    at_bar = validation is not None and validation.at_bar()
    t0 = time.perf_counter()
    if cfg.steps > start and not at_bar:  # a run stopped at the bar is not continued
        model.learn(cfg.steps - start, callback=CallbackList(callbacks), reset_num_timesteps=False)
        log.save_checkpoint()
    wall = time.perf_counter() - t0
    env.close()
    # With validation, policy/ holds the best validated actor; otherwise the last one.
    if validation is None or validation.best is None:
        export(model, out / "policy")
    policy_dir = out / "policy"
    curve = plot_learning_curve(out / "episodes.csv", out / "learning_curve.png")
    return {
        "output": str(out),
        "policy": str(policy_dir),
        "steps": int(model.num_timesteps),
        "resumed_from": start,
        "wall_s": round(wall, 1),
        "steps_per_s": round((model.num_timesteps - start) / wall, 1) if wall > 0 else None,
        **curve,
        **({} if validation is None else _validation_summary(out, validation)),
        **({} if ramp is None else {"distractor_ramp": _ramp_summary(ramp, model)}),
    }


def _ramp_summary(ramp: Any, model: Any) -> dict[str, Any]:
    """Where the distractor curriculum got to: its start and the weight at the end."""
    step = int(model.num_timesteps)
    return {"started_at": ramp.start, "weight": ramp.weight(step), "complete": ramp.complete(step)}


RESUMABLE_CHANGES = (
    "steps",
    "device",
    "progress",
    "resume",
    "log_every",
    "checkpoint_every",
    "validate_every",
    "validate_episodes",
    "validate_region_views",
    "stop_at",
)
"""Settings a resumed run may change; any other would silently mix two experiments."""


def _validation_summary(out: Path, validation: Any) -> dict[str, Any]:
    """The exported policy's validation record, and the step that reached --stop-at."""
    record = out / "policy" / "validation.json"
    chosen = json.loads(record.read_text()) if record.is_file() else None
    return {"validation": {"policy": chosen, "stopped_at_bar": validation.reached}}


def _saved(cfg: RLTrainConfig) -> dict[str, Any]:
    """train_config.json: the settings, with ``shaping`` the terms trained with (the preset
    overridden by the flags set), so the file says what the reward was."""
    out = _jsonable(cfg.settings())
    out["shaping"] = _jsonable(asdict(cfg.reward_terms()))
    return out


def _check_same_run(cfg: RLTrainConfig, saved: Path) -> None:
    if not saved.is_file():
        return
    # A setting added since that run was made is taken at its old default there: before
    # the presets the shaping terms were all flags (zero by default, saved in ``shaping``)
    # and 0.25 updates per step. The preset's name is not compared, its terms are.
    # Before the JAX recipe, runs were SB3's SAC on the raw observation.
    old_defaults = {"updates_per_step": 0.25, "algo": "sac", "offsets": False}
    defaults = _saved(RLTrainConfig(output=cfg.output))
    saved_cfg = json.loads(saved.read_text())
    zero_shaping = _jsonable(asdict(ShapingConfig()))
    before = {
        k: _with_defaults(saved_cfg.get(k, old_defaults.get(k, v)), v)
        for k, v in {**defaults, "shaping": zero_shaping}.items()
    }
    now = _saved(cfg)
    skip = {*RESUMABLE_CHANGES, "reward"}
    changed = [k for k in now if k not in skip and before.get(k) != now[k]]
    if changed:
        k = changed[0]
        # The default preset has changed before (legible, then observer): name the old one.
        hint = ""
        if k == "shaping" and saved_cfg.get("reward") and saved_cfg["reward"] != cfg.reward:
            hint = f" (it was --reward {saved_cfg['reward']})"
        raise UserError(
            f"--output {cfg.output} was trained with {k} = {before.get(k)!r} ({saved}), not "
            f"{now[k]!r}; resume with the same settings{hint} or choose a new folder"
        )


def _with_defaults(saved: Any, default: Any) -> Any:
    if isinstance(saved, dict) and isinstance(default, dict):
        return {**default, **saved}
    return saved


def _jsonable(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_jsonable(v) for v in value]
    if isinstance(value, Path):
        return str(value)
    return value
