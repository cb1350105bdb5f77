"""Counterbalancing: each participant's order of clips.

Conditions are ordered by a **balanced Latin square** (Williams 1949): participant ``k``
(numbered from 0 in the order they consent) takes row ``k mod R`` of a square over the C
conditions (R = C for an even C, 2C for an odd one, whose rows are the square's rows and
their mirror images). Over every R participants, each condition stands at each position once
and follows each other condition once (twice for an odd C), so no condition is always first
and no carry-over from one condition to the next is always the same. The study's clips per
condition are shown in rounds: round r shows one clip of every condition, in the
participant's row order; which clip of a condition comes in which round is drawn per
participant. The practice clips come first, in the study's order. Pure Python.
"""

from __future__ import annotations

import hashlib
import random
from collections.abc import Sequence

from legible_il.study.folder import Study

__all__ = ["balanced_latin_square", "participant_order"]


def balanced_latin_square(n: int) -> list[list[int]]:
    """Rows of a balanced Latin square over ``n`` conditions (n rows for even n, 2n for odd)."""
    if n < 1:
        raise ValueError(f"a Latin square needs at least 1 condition, got {n}")
    # Williams' first row 0, 1, n-1, 2, n-2, ...; row i adds i to it modulo n.
    first, lo, hi = [0], 1, n - 1
    while len(first) < n:
        first.append(lo)
        lo += 1
        if len(first) < n:
            first.append(hi)
            hi -= 1
    rows = [[(c + i) % n for c in first] for i in range(n)]
    if n % 2:
        rows += [row[::-1] for row in rows]
    return rows


def _rng(study_id: str, participant: str) -> random.Random:
    digest = hashlib.sha256(f"{study_id}/{participant}".encode()).digest()
    return random.Random(int.from_bytes(digest[:8], "big"))


def participant_order(study: Study, number: int, participant: str) -> tuple[list[str], int]:
    """Clip ids in the order participant number ``number`` (0 for the first to consent) sees
    them, practice first; and the Latin-square row they got."""
    keys = [c.key for c in study.conditions]
    by_condition: dict[str, list[str]] = {k: [] for k in keys}
    for clip in study.trials:
        by_condition[clip.condition].append(clip.id)
    present = [i for i, k in enumerate(keys) if by_condition[k]]
    rows = balanced_latin_square(len(present))
    row_index = number % len(rows)
    row: Sequence[int] = [present[i] for i in rows[row_index]]
    rng = _rng(study.id, participant)
    for ids in by_condition.values():
        rng.shuffle(ids)
    rounds = max(len(ids) for ids in by_condition.values())
    order = [c.id for c in study.practice]
    for r in range(rounds):
        order += [by_condition[keys[i]][r] for i in row if r < len(by_condition[keys[i]])]
    return order, row_index
