"""The distractor curriculum: Eq. 1's distractor term ramped up once the arm reaches.

From the start of training, the -1 a step inside the 2D region around the distractor walls
off a goal that lies beyond it for some seeds: they learn to stop in front of the region and
never find the goal behind it (docs/results/2026-12-24-observer-reward.md). With the ramp,
the term is 0 until validation first reaches the success bar, then grows linearly to its
weight over ``--distractor-ramp`` steps: the arm learns to reach every goal first, then to
keep off the distractor on the way.

The replay buffer holds transitions from every weight, so it keeps Eq. 1's distractor term
of each one beside its reward, and re-weights the rewards whenever the weight moves: SAC
always learns from the reward of the moment, as if every transition had been collected at
it. Both live in the buffer object, so a checkpoint's buffer carries them (and the ramp's
start) into a resumed run.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

__all__ = ["DistractorRamp"]

_TERMS = "legible_distractor_terms"
_WEIGHT = "legible_distractor_weight"
_START = "legible_ramp_start"


class DistractorRamp(BaseCallback):
    """Holds the distractor term at 0 until :meth:`begin`, then ramps it to ``target``."""

    def __init__(self, target: float, steps: int, update_every: int = 1000) -> None:
        """``target``: the term's full weight; ``steps``: environment steps of the ramp;
        ``update_every``: environment steps between weight updates during the ramp."""
        super().__init__()
        if steps < 1:
            raise ValueError(f"steps {steps}: a ramp takes at least one step")
        self.target = target
        self.steps = steps
        self.update_every = update_every
        self.start: int | None = None
        """The step the ramp began at (validation first at the bar), once it has."""
        self._next = 0

    def weight(self, step: int) -> float:
        """The distractor term's weight at ``step``."""
        if self.start is None:
            return 0.0
        return self.target * min(1.0, max(0.0, (step - self.start) / self.steps))

    def complete(self, step: int) -> bool:
        """Whether the term is at its full weight at ``step``."""
        return self.start is not None and step >= self.start + self.steps

    def begin(self, step: int) -> None:
        """Start the ramp at ``step`` (once; later calls change nothing)."""
        if self.start is None:
            self.start = step
            self._buffer_state()[_START] = step

    @property
    def _buffer(self) -> Any:
        """The off-policy learner's replay buffer (``BaseAlgorithm`` declares none)."""
        model: Any = self.model
        return model.replay_buffer

    def _buffer_state(self) -> dict[str, Any]:
        return vars(self._buffer)

    def _on_training_start(self) -> None:
        state = self._buffer_state()
        if _TERMS not in state:  # a new run: what is stored was paid at the envs' full weight
            state[_TERMS] = np.zeros_like(self._buffer.rewards)
            state[_WEIGHT] = self.target
            state[_START] = None
        self.start = state[_START]
        self._next = self.num_timesteps
        self._apply(self.weight(self.num_timesteps))

    def _apply(self, weight: float, now: Any = None, terms: Any = None) -> None:
        """Pay the term at ``weight`` from now on: in every environment, in the buffer's
        stored rewards and in ``now`` (this step's rewards, not yet stored) by ``terms``."""
        state = self._buffer_state()
        delta = weight - state[_WEIGHT]
        if delta:
            buf = self._buffer
            filled = slice(None) if buf.full else slice(0, buf.pos)
            buf.rewards[filled] += delta * state[_TERMS][filled]
            if now is not None:
                now += (delta * terms).astype(now.dtype)
            state[_WEIGHT] = weight
        # Through the wrappers, to ShapedReward's attribute (Gymnasium's set_wrapper_attr).
        self.training_env.env_method("set_wrapper_attr", "distractor_weight", weight)
        self.logger.record("train/distractor_weight", weight)

    def _on_step(self) -> bool:
        buf = self._buffer
        infos = self.locals["infos"]
        terms = np.array([float(i["reward_terms"].distractor) for i in infos], dtype=np.float32)
        # This step's transition goes to ``pos`` once the callbacks have run.
        self._buffer_state()[_TERMS][buf.pos] = terms
        if self.start is not None and self.num_timesteps >= self._next:
            self._next = self.num_timesteps + self.update_every
            self._apply(self.weight(self.num_timesteps), self.locals["rewards"], terms)
        return True
