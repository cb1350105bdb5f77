"""Observer sets: parsing and their encoding (order-free, continuous, lossless for two)."""

import numpy as np
import pytest

from legible_il.task.observers import (
    SET_ENCODING_SIZE,
    decode_pair,
    parse_observer_set,
    set_encoding,
    set_label,
)
from legible_il.task.viewpoint import Viewpoint, ViewpointError


def test_parse_and_label():
    views = parse_observer_set("top+-45,30")
    assert views == (Viewpoint.top(), Viewpoint(-45, 30))
    assert set_label(views) == "top+-45,30"
    with pytest.raises(ViewpointError, match="at most 2"):
        parse_observer_set("top+side+0,30")
    with pytest.raises(ViewpointError, match="unknown viewpoint"):
        parse_observer_set("top+front")


def test_encoding_ignores_order_and_a_set_of_one_is_the_pair_of_it():
    a, b = Viewpoint.top(), Viewpoint(30, 20)
    enc = set_encoding([a, b])
    assert enc.shape == (SET_ENCODING_SIZE,) and enc.dtype == np.float32
    np.testing.assert_allclose(enc, set_encoding([b, a]), atol=1e-7)
    np.testing.assert_allclose(set_encoding([a]), set_encoding([a, a]), atol=1e-7)
    np.testing.assert_allclose(set_encoding([a])[:3], a.encoding(), atol=1e-7)


def test_two_observers_are_recovered_from_their_encoding():
    rng = np.random.default_rng(1)
    for _ in range(50):
        views = [Viewpoint(rng.uniform(-180, 180), rng.uniform(0, 90)) for _ in range(2)]
        got = sorted(decode_pair(set_encoding(views)), key=lambda d: tuple(np.round(d, 4)))
        want = sorted((v.direction for v in views), key=lambda d: tuple(np.round(d, 4)))
        np.testing.assert_allclose(got, want, atol=2e-3)


def test_set_encoding_is_continuous_at_the_seams():
    side = Viewpoint.side()
    np.testing.assert_allclose(
        set_encoding([side, Viewpoint(180, 10)]),
        set_encoding([side, Viewpoint(-180, 10)]),
        atol=1e-6,
    )
    near = set_encoding([side, Viewpoint(179.9, 10)]) - set_encoding([side, Viewpoint(-179.9, 10)])
    assert np.linalg.norm(near) < 0.01
    np.testing.assert_allclose(
        set_encoding([side, Viewpoint(0, 90)]), set_encoding([side, Viewpoint(120, 90)]), atol=1e-6
    )
