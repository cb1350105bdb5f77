"""The automatic observer: a model of a person who watches a reach and answers, as in Eq. 3.

The paper's participants watched a video of the whole reach from one viewpoint, paused it
"when confident about the robot's intention" and said which object it was reaching for; each
answer scored ``(t_video - t_pause) / t_video * check(guess)`` (Eq. 3). The automatic
observer does the same, online: it watches the clip frame by frame, believing in each object
with the goal posterior of :mod:`legible_il.legibility.metrics`, and

- pauses ``reaction_time`` seconds after the *first* frame at which its posterior for one
  object reaches ``threshold`` (and exceeds every other object's: a tie is no belief), without
  knowing what comes next;
- guesses *that* object, right or wrong: a path that heads for the distractor until the
  observer is sure, then turns to the goal, scores 0;
- scores Eq. 3 for a right guess, 0 for a wrong one, and 0 when it never pauses before the
  clip ends ("not sure"; a pause that would fall after the end is no pause).

``threshold`` must exceed ``1 / K`` for K objects: at or below it the uniform prior the
observer starts from would already count as confident. :class:`ObserverConfig` carries the
parameters together, is printed in every result file (``eval.json``, ``score`` output, dataset
info and the Hub cards), and is read from a JSON file by ``--observer PATH`` (the file
``legible-il study fit`` writes), so every number can be traced to the observer behind it.
Pure NumPy: no torch, MuJoCo or plotting import.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import NDArray

from legible_il.errors import UserError

__all__ = [
    "DEFAULT_OBSERVER",
    "ObserverConfig",
    "ObserverResult",
    "load_observer",
    "watch",
]

TRUE_GOAL = 0
"""Index of the true goal among the objects; every other index is a distractor."""


@dataclass(frozen=True)
class ObserverConfig:
    """The automatic observer's parameters: how it reads motion and when it answers."""

    beta: float = 20.0
    """Rationality, per metre of image-plane path: 5 cm of detour away from an object makes
    it ``e`` times less likely. 20 moves the posterior clearly over a 30-50 cm reach."""
    threshold: float = 0.8
    """Posterior for one object at which the observer is sure and pauses; must exceed 1/K
    for K objects (0.5 for the usual goal and distractor)."""
    reaction_time: float = 0.25
    """Seconds from becoming sure to the pause (a person's press lags their decision). 0.25 s
    is a young adult's simple visual reaction time, about 0.2 to 0.25 s in large samples
    (Woods et al. 2015, "Factors influencing the latency of simple reaction time", Front.
    Hum. Neurosci. 9:131); ``legible-il study fit`` replaces it with the participants' own."""

    def validate(self, n_objects: int = 2) -> ObserverConfig:
        """Check the parameters for a scene of ``n_objects``; return self.

        Raises:
            ValueError: naming the parameter, its value and the allowed range.
        """
        beta, threshold, delay = (
            _number("beta", self.beta),
            _number("threshold", self.threshold),
            _number("reaction_time", self.reaction_time),
        )
        if not beta > 0:
            raise ValueError(f"observer beta is {self.beta!r}; it must be > 0 (per metre)")
        chance = 1.0 / n_objects
        if not chance < threshold <= 1.0:
            raise ValueError(
                f"observer threshold is {self.threshold!r}; with {n_objects} objects it must "
                f"lie in ({chance:g}, 1]: at {chance:g} or below, the uniform belief the "
                "observer starts with would already count as sure"
            )
        if not delay >= 0:
            raise ValueError(
                f"observer reaction_time is {self.reaction_time!r}; it must be >= 0 seconds"
            )
        return self

    def to_dict(self) -> dict[str, float]:
        """The parameters as printed in result files: ``{"beta", "threshold", "reaction_time"}``."""
        return {k: float(v) for k, v in asdict(self).items()}


DEFAULT_OBSERVER = ObserverConfig()
"""The observer every command uses unless given ``--observer PATH``."""


def _number(name: str, value: Any) -> float:
    if isinstance(value, bool):
        raise ValueError(f"observer {name} is {value!r}, not a number")
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"observer {name} is {value!r}, not a number") from None
    if not math.isfinite(out):
        raise ValueError(f"observer {name} is {value!r}; it must be a finite number")
    return out


def load_observer(path: Path | str | None) -> ObserverConfig:
    """The observer in the JSON file at ``path`` (None: the default observer).

    The file holds an object with any of ``beta``, ``threshold`` and ``reaction_time``
    (the others keep their defaults); an ``observer`` key holding that object is also read,
    so a ``study fit`` output or an ``eval.json`` can be given as it is.

    Raises:
        legible_il.errors.UserError: naming the file, the field and the fix.
    """
    if path is None:
        return DEFAULT_OBSERVER
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except FileNotFoundError:
        raise UserError(
            f"--observer {path}: no such file; give a JSON file such as "
            '{"beta": 20, "threshold": 0.8, "reaction_time": 0} (legible-il study fit writes one)'
        ) from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise UserError(f"--observer {path}: cannot read it as JSON ({err})") from None
    if isinstance(data, dict) and isinstance(data.get("observer"), dict):
        data = data["observer"]
    if not isinstance(data, dict):
        raise UserError(
            f"--observer {path}: holds {type(data).__name__}, not a JSON object with beta, "
            "threshold and reaction_time"
        )
    known = {f.name for f in fields(ObserverConfig)}
    extra = sorted(set(data) - known)
    if extra:
        raise UserError(
            f"--observer {path}: unknown field(s) {', '.join(extra)}; an observer has "
            f"{', '.join(sorted(known))}"
        )
    try:
        return ObserverConfig(**data).validate()
    except (TypeError, ValueError) as err:
        raise UserError(f"--observer {path}: {err}") from None


class ObserverResult(NamedTuple):
    """What the automatic observer did, per clip."""

    score: NDArray[np.float64]
    """Eq. 3: ``(t_video - t_pause) / t_video`` when the guess is the true goal, else 0."""
    t_pause: NDArray[np.float64]
    """Seconds from the clip's start to the pause; NaN where it never paused."""
    guess: NDArray[np.int64]
    """Index of the object guessed; -1 where it never paused ("not sure")."""


def watch(posterior: NDArray[np.float64], dt: float, observer: ObserverConfig) -> ObserverResult:
    """The observer's answer from its belief over a clip, for a batch of clips.

    Args:
        posterior: (B, K, T), goal-major: P(object k | the clip up to sample t); its last
            sample is the clip's last frame, so ``t_video = (T - 1) * dt``.
        dt: seconds between samples.
        observer: its parameters (validated for K objects here).

    Returns:
        ``ObserverResult`` of arrays of shape (B,).
    """
    b, k, n = posterior.shape
    observer.validate(k)
    top = posterior.max(axis=1)
    # Sure of one object: at the threshold and strictly above every other (a tie is no belief).
    runner_up = np.partition(posterior, k - 2, axis=1)[:, k - 2, :]
    sure = (top >= observer.threshold) & (top > runner_up)
    ever = sure.any(axis=1)
    first = np.argmax(sure, axis=1)  # the first sure sample; 0 where none, masked below
    t_video = (n - 1) * dt
    t_pause = first * dt + observer.reaction_time
    # A press that would come after the clip has ended is no press; 1e-9 s absorbs rounding.
    paused = ever & (t_pause <= t_video + 1e-9)
    believed = np.argmax(posterior[np.arange(b), :, first], axis=1)
    guess = np.where(paused, believed, -1).astype(np.int64)
    right = paused & (guess == TRUE_GOAL)
    score = np.where(right, np.clip((t_video - t_pause) / t_video, 0.0, 1.0), 0.0)
    return ObserverResult(
        score=score.astype(np.float64),
        t_pause=np.where(paused, t_pause, np.nan),
        guess=guess,
    )
