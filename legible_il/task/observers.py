"""Several observers watching one motion together: parsing a set, and its policy encoding.

A set is written ``VIEW+VIEW`` (``top+side``, ``top+-45,30``), each view as ``Viewpoint.parse``
reads it. Its policy encoding is fixed-size, the same for any order of the views, continuous
in every view, and defined for up to :data:`MAX_OBSERVERS` of them:

    encoding = [ m (3), M_xx, M_xy, M_xz, M_yy, M_yz, M_zz ]   (9 numbers)

with ``d_i`` the unit direction to observer ``i`` (:meth:`Viewpoint.encoding`),
``m = mean_i d_i`` and ``M = mean_i d_i d_i^T`` (its upper triangle). These are the first two
moments of the set of directions. For two observers they determine the set: writing
``d_1 = m + w`` and ``d_2 = m - w``, ``M = m m^T + w w^T``, so ``w`` is the principal
direction of ``M - m m^T`` (up to the swap of the two observers, which the set does not
order). A single observer ``d`` encodes as ``[d, d d^T]``: a set of one is the set {d, d}.
Pure NumPy.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from legible_il.task.viewpoint import Viewpoint, ViewpointError

__all__ = [
    "MAX_OBSERVERS",
    "SET_ENCODING_SIZE",
    "decode_pair",
    "parse_observer_set",
    "set_encoding",
    "set_label",
]

MAX_OBSERVERS = 2
"""The most observers :func:`set_encoding` tells apart (K)."""
SET_ENCODING_SIZE = 9
"""Length of :func:`set_encoding`: the mean direction (3) and the second moment's upper
triangle (6)."""
_UPPER = ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))


def parse_observer_set(text: str) -> tuple[Viewpoint, ...]:
    """``VIEW+VIEW`` (for example ``top+side`` or ``top+-45,30``) into its viewpoints."""
    parts = [p for p in text.split("+") if p.strip()]
    if not parts:
        raise ViewpointError(f"observer set {text!r}: name its views joined by '+', e.g. top+side")
    if len(parts) > MAX_OBSERVERS:
        raise ViewpointError(
            f"observer set {text!r}: {len(parts)} observers; the encoding holds at most "
            f"{MAX_OBSERVERS}"
        )
    return tuple(Viewpoint.parse(p) for p in parts)


def set_label(views: Sequence[Viewpoint]) -> str:
    """``top+side``: the set as the command line writes it."""
    return "+".join(str(v) for v in views)


def set_encoding(views: Sequence[Viewpoint]) -> NDArray[np.float32]:
    """The 9-number encoding of a set of 1 to :data:`MAX_OBSERVERS` observers (module doc)."""
    if not 1 <= len(views) <= MAX_OBSERVERS:
        raise ValueError(f"set_encoding takes 1 to {MAX_OBSERVERS} viewpoints, got {len(views)}")
    d = np.stack([v.direction for v in views])
    mean = d.mean(axis=0)
    second = np.einsum("ki,kj->ij", d, d) / len(d)
    return np.concatenate([mean, [second[i, j] for i, j in _UPPER]]).astype(np.float32)


def decode_pair(encoding: NDArray) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The two unit directions a set encoding stands for (equal for a set of one): the
    inverse that shows the encoding loses nothing for two observers."""
    e = np.asarray(encoding, dtype=float).reshape(SET_ENCODING_SIZE)
    m = e[:3]
    second = np.zeros((3, 3))
    for value, (i, j) in zip(e[3:], _UPPER, strict=True):
        second[i, j] = second[j, i] = value
    vals, vecs = np.linalg.eigh(second - np.outer(m, m))
    w = vecs[:, -1] * np.sqrt(max(float(vals[-1]), 0.0))
    return m + w, m - w
