"""Counterbalancing: the balanced Latin square and each participant's order."""

from __future__ import annotations

from collections import Counter

import pytest

from legible_il.study.order import balanced_latin_square, participant_order


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 6, 8])
def test_balanced_latin_square(n):
    rows = balanced_latin_square(n)
    assert len(rows) == (n if n % 2 == 0 else 2 * n)
    for row in rows:
        assert sorted(row) == list(range(n))
    # Every condition stands at every position equally often ...
    for pos in range(n):
        counts = Counter(row[pos] for row in rows)
        assert set(counts) == set(range(n)) and len(set(counts.values())) == 1
    # ... and follows every other condition equally often (once for even n, twice for odd).
    pairs = Counter((row[i], row[i + 1]) for row in rows for i in range(n - 1))
    if n > 1:
        assert len(pairs) == n * (n - 1)
        assert set(pairs.values()) == {1 if n % 2 == 0 else 2}


def test_participant_orders_are_counterbalanced(study):
    keys = [c.key for c in study.conditions]
    n = len(keys)
    orders = [participant_order(study, k, f"p{k}")[0] for k in range(n)]
    practice = [c.id for c in study.practice]
    first_conditions = []
    for order in orders:
        assert order[: len(practice)] == practice
        trials = order[len(practice) :]
        assert sorted(trials) == sorted(c.id for c in study.trials)  # every clip once
        conds = [study.clip(i).condition for i in trials]  # type: ignore[union-attr]
        # Round by round: each round shows every condition once, in the row's order.
        assert sorted(conds[:n]) == sorted(keys) and conds[:n] == conds[n:]
        first_conditions.append(conds[0])
    assert sorted(first_conditions) == sorted(keys)  # over n participants, each goes first once
    # Which clip of a condition comes first is drawn per participant.
    firsts = {tuple(participant_order(study, 0, f"x{k}")[0]) for k in range(12)}
    assert len(firsts) > 1
    # The same participant always gets the same order.
    assert participant_order(study, 2, "p2") == participant_order(study, 2, "p2")
