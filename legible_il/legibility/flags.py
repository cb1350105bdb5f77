"""The automatic observer's command-line flag, written once for every command that takes it
(eval, score, record and dataset info): light, for the configs' modules."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import tyro

__all__ = ["ObserverFileArg"]

ObserverFileArg = Annotated[
    Path | None,
    tyro.conf.arg(
        help="JSON file of the automatic observer's parameters (beta, threshold, "
        "reaction_time), as `legible-il study fit` writes; default: the built-in observer."
    ),
]
"""``--observer PATH``: the file :func:`legible_il.legibility.observer.load_observer` reads,
or None for :data:`~legible_il.legibility.observer.DEFAULT_OBSERVER`."""
