"""What an observer watches of an episode: the one clip definition every command uses.

The paper's participants watched a video of the whole reach. legible-il's rule, used alike
by ``score``, ``eval`` (rollouts and datasets), ``dataset info``, the panel, the Hub cards and
the study clips:

- **the clip** runs from the first recorded sample to the arm's *arrival* (the first sample
  whose flange is within :data:`ARRIVAL_RADIUS` of the goal's reach point, in 3D) plus
  :data:`HOLD_AFTER_ARRIVAL` seconds, so a viewer sees the arm get there and stop. What a
  recording holds beyond that (a long hold at the goal, an operator slow to press Save) is
  not watched, so it cannot lengthen ``t_video`` and raise the score. A recording that ends
  sooner after arrival is held at its last sample (the arm stands where it arrived);
- a reach that **never arrives** is watched in full: ``t_video`` is its whole duration;
- **the time step** is the recording's own: ``1 / fps`` of the dataset, the ``.csv`` times,
  the simulation's control period; never an assumed 30 fps;
- ``t_video`` is the time from the first to the last sample of the clip.

Pure NumPy.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["ARRIVAL_RADIUS", "HOLD_AFTER_ARRIVAL", "Clip", "clip_of"]

ARRIVAL_RADIUS = 0.03
"""Flange distance to the goal's reach point at which a reach has arrived, m (3 cm: the
success radius of the task)."""
HOLD_AFTER_ARRIVAL = 0.5
"""Seconds a clip goes on after arrival."""


@dataclass(frozen=True)
class Clip:
    """The part of a recording an observer watches (see the module docstring)."""

    n_samples: int
    """Samples in the clip, the held ones included."""
    n_recorded: int
    """Samples of the clip taken from the recording (the rest hold its last sample)."""
    dt: float
    """Seconds between samples."""
    arrival: int | None
    """Index of the first sample within :data:`ARRIVAL_RADIUS` of the goal; None if never."""

    @property
    def arrived(self) -> bool:
        return self.arrival is not None

    @property
    def t_video(self) -> float:
        """The clip's duration, s: first to last sample."""
        return (self.n_samples - 1) * self.dt

    @property
    def time_to_goal(self) -> float | None:
        """Seconds from the start to arrival; None if the arm never arrived."""
        return None if self.arrival is None else self.arrival * self.dt

    def take[S: np.generic](self, samples: NDArray[S]) -> NDArray[S]:
        """The clip's part of per-sample values (positions, joints: first axis is time)."""
        part = samples[: self.n_recorded]
        missing = self.n_samples - self.n_recorded
        if missing:
            part = np.concatenate([part, np.repeat(part[-1:], missing, axis=0)])
        return part

    def to_dict(self) -> dict[str, float | int | bool | None]:
        return {
            "t_video": round(self.t_video, 6),
            "arrived": self.arrived,
            "time_to_goal": self.time_to_goal,
            "samples": self.n_samples,
        }


def clip_of(
    path: ArrayLike,
    goal: ArrayLike,
    dt: float,
    *,
    radius: float = ARRIVAL_RADIUS,
    hold: float = HOLD_AFTER_ARRIVAL,
) -> Clip:
    """The clip of a recorded flange path (T, 3) reaching for ``goal`` (3,), ``dt`` s apart.

    Raises:
        ValueError: for a path of fewer than 2 samples or a non-positive ``dt``.
    """
    p = np.asarray(path, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 3 or len(p) < 2:
        raise ValueError(f"a clip needs a (T, 3) path with T >= 2, got shape {p.shape}")
    if not dt > 0:
        raise ValueError(f"a clip needs a time step dt > 0, got {dt!r}")
    near = np.flatnonzero(np.linalg.norm(p - np.asarray(goal, dtype=np.float64), axis=1) <= radius)
    if not len(near):
        return Clip(n_samples=len(p), n_recorded=len(p), dt=dt, arrival=None)
    arrival = int(near[0])
    # round(): 0.5 s at 30 fps is 15 samples exactly, at 15 fps 7.5 -> 8 (within half a frame).
    n = max(2, arrival + 1 + round(hold / dt))
    return Clip(n_samples=n, n_recorded=min(n, len(p)), dt=dt, arrival=arrival)
