"""Joint-noise augmentation for behaviour cloning: frames a little off the demonstration.

A policy cloned from few demonstrations has only seen states on them; once its own error
puts the arm a few millirad off, it meets inputs it never saw and its error compounds (Ross
and Bagnell's covariate shift). Each training frame is copied with its joint positions
jittered by Gaussian noise; the copy keeps the recorded action (the demonstration's joint
targets), so the step the policy learns from a jittered state leads back onto the
demonstration. The copy's end-effector position is moved by the forward kinematics of the
jitter, so the inputs stay one consistent arm pose; joint velocities are kept.
"""

from __future__ import annotations

import mujoco
import numpy as np
from numpy.typing import NDArray

from legible_il.arm.xarm6 import EE_SITE, JOINT_LIMITS, xarm6_spec

__all__ = ["jitter_joints"]

JOINTS = 6


def jitter_joints(
    columns: dict[str, NDArray[np.float32]],
    sigma: float,
    copies: int,
    seed: int = 0,
) -> dict[str, NDArray[np.float32]]:
    """``copies`` jittered copies of every frame of ``columns`` (feature -> (N, dim)).

    ``observation.state``'s first six columns (joint positions, rad) get N(0, sigma) noise,
    clipped to the joint limits; ``observation.ee_pos`` moves by FK(q + noise) - FK(q);
    every other column (the action included) is copied as it is. Returns (copies * N, dim)
    arrays, copy by copy.
    """
    if sigma < 0 or copies < 0:
        raise ValueError(f"sigma {sigma} and copies {copies} must not be negative")
    state = columns["observation.state"]
    n = len(state)
    q = state[:, :JOINTS].astype(np.float64)
    rng = np.random.default_rng(seed)
    limits = np.asarray(JOINT_LIMITS, dtype=float)
    jittered = np.clip(
        q[None] + rng.normal(0.0, sigma, size=(copies, n, JOINTS)), limits[:, 0], limits[:, 1]
    )
    out = {k: np.tile(v, (copies, 1)) for k, v in columns.items()}
    out["observation.state"][:, :JOINTS] = jittered.reshape(-1, JOINTS)
    if "observation.ee_pos" in columns:
        model = xarm6_spec().compile()
        fk = _Kinematics(model)
        base = fk.ee(q)
        moved = fk.ee(jittered.reshape(-1, JOINTS)).reshape(copies, n, 3) - base[None]
        out["observation.ee_pos"] = (out["observation.ee_pos"] + moved.reshape(-1, 3)).astype(
            np.float32
        )
    return out


class _Kinematics:
    """Flange positions of many joint configurations (the model's own base frame: only
    differences are used, so where the scene puts the arm does not matter)."""

    def __init__(self, model: mujoco.MjModel) -> None:
        self.model = model
        self.data = mujoco.MjData(model)
        self.site = model.site(EE_SITE).id

    def ee(self, q: NDArray[np.float64]) -> NDArray[np.float64]:
        out = np.empty((len(q), 3))
        for i, qi in enumerate(q):
            self.data.qpos[:JOINTS] = qi
            mujoco.mj_kinematics(self.model, self.data)
            out[i] = self.data.site_xpos[self.site]
        return out
