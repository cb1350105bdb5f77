"""The RL algorithms ``rl train --algo`` offers, and each one's deterministic actor as plain
layers (what ``export`` copies into a ``legible_sac`` policy).

- ``sac-jax`` (the default): SAC in sbx (SB3's API on JAX), its updates jit-compiled: per
  update it is several times cheaper for these small networks, whose cost is per-operation
  overhead (docs/benchmarks.md).
- ``sac``: Stable-Baselines3's SAC in torch (the reference).
- ``crossq``: sbx's CrossQ (Bhatt et al., ICLR 2024): no target networks, batch
  renormalisation in actor and critics; meant to match SAC's sample efficiency.

sbx-rl (and JAX) is one of legible-il's dependencies. No module here imports torch, JAX or
SB3 at import time.
"""

from __future__ import annotations

import importlib.util
import os
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from legible_il.errors import UserError

__all__ = ["ALGOS", "Algo", "actor_layers", "algo_class", "check_algo", "limit_jax_threads"]

Algo = Literal["sac", "sac-jax", "crossq"]
ALGOS: tuple[Algo, ...] = ("sac", "sac-jax", "crossq")

BATCH_RENORM_EPS = 1e-3
"""sbx's BatchRenorm epsilon, which its CrossQ actor keeps."""

Layer = tuple[NDArray[np.float32], NDArray[np.float32]]
"""(weight (out, in), bias (out,)): torch's Linear layout."""


def limit_jax_threads(threads: int) -> None:
    """Keep XLA's CPU client to ``threads`` threads, as torch is kept (small networks gain
    nothing from more, and a second run beside it loses). Only takes effect before JAX is
    imported; a user's own XLA_FLAGS win."""
    if "XLA_FLAGS" not in os.environ:
        os.environ["XLA_FLAGS"] = (
            f"--xla_cpu_multi_thread_eigen={'true' if threads > 1 else 'false'} "
            f"intra_op_parallelism_threads={threads}"
        )


def check_algo(algo: str) -> None:
    """Refuse an unknown ``algo``, or a JAX one without sbx installed, without importing it
    (so a check before training neither pays for JAX's import nor runs it before
    :func:`limit_jax_threads`)."""
    if algo not in ALGOS:
        raise UserError(f"--algo {algo}: choose one of {', '.join(ALGOS)}")
    if algo == "sac":
        return
    try:
        found = importlib.util.find_spec("sbx") is not None
    except ValueError:  # in sys.modules as None: taken out on purpose
        found = False
    if not found:
        raise UserError(
            f"--algo {algo} runs on JAX (sbx-rl, one of legible-il's dependencies), which is "
            "not installed here: reinstall with `uv sync --locked` (or bash scripts/setup.sh)"
        )


def algo_class(algo: str) -> Any:
    """The SB3-style class of ``algo`` (``.load``, ``.learn``, ``.save`` as SB3's)."""
    check_algo(algo)
    if algo == "sac":
        from stable_baselines3 import SAC

        return SAC
    import sbx

    return sbx.SAC if algo == "sac-jax" else sbx.CrossQ


def actor_layers(model: Any) -> tuple[list[Layer], Layer]:
    """The hidden layers (ReLU after each) and the mean head of ``model``'s deterministic
    actor, whose action is ``tanh(mean)``, in torch's layout; CrossQ's batch
    renormalisations (affine at inference, with their running statistics) are folded into
    the layers that follow them."""
    if hasattr(model.policy, "actor_state"):
        return _jax_actor(model)
    actor = model.actor
    linears = [m for m in actor.latent_pi if hasattr(m, "out_features")]

    def of(m: Any) -> Layer:
        return (
            m.weight.detach().cpu().numpy().astype(np.float32),
            m.bias.detach().cpu().numpy().astype(np.float32),
        )

    return [of(m) for m in linears], of(actor.mu)


def _jax_actor(model: Any) -> tuple[list[Layer], Layer]:
    state = model.policy.actor_state
    tree = state.params.get("params", state.params)  # sbx's SAC nests them, CrossQ does not
    params = {
        k: {n: np.asarray(v, dtype=np.float64) for n, v in p.items()} for k, p in tree.items()
    }
    stats = getattr(state, "batch_stats", None)
    dense = sorted((k for k in params if k.startswith("Dense_")), key=lambda k: int(k[6:]))
    # Flax names layers in call order: the hidden ones, then the mean, then the log std.
    *hidden, mean, _log_std = dense
    norms = sorted((k for k in params if k.startswith("BatchRenorm_")), key=lambda k: int(k[12:]))
    use_norm = bool(getattr(model.policy.actor, "use_batch_norm", False)) and norms

    def affine(i: int) -> tuple[NDArray[np.float64], NDArray[np.float64]] | None:
        """Batch renorm i at inference as x * a + c; None when the actor has none."""
        if not use_norm:
            return None
        assert stats is not None
        name = norms[i]
        mu = np.asarray(stats[name]["mean"], dtype=np.float64)
        var = np.asarray(stats[name]["var"], dtype=np.float64)
        a = params[name]["scale"] / np.sqrt(var + BATCH_RENORM_EPS)
        return a, params[name]["bias"] - mu * a

    def fold(name: str, before: tuple[NDArray[np.float64], NDArray[np.float64]] | None) -> Layer:
        kernel, bias = params[name]["kernel"], params[name]["bias"]  # (in, out), (out,)
        if before is not None:
            a, c = before
            bias = c @ kernel + bias
            kernel = a[:, None] * kernel
        return kernel.T.astype(np.float32), bias.astype(np.float32)

    layers = [fold(name, affine(i)) for i, name in enumerate(hidden)]
    return layers, fold(mean, affine(len(hidden)))
