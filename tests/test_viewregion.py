"""View regions: draws uniform over the sphere cap, grids, held-out views, parsing."""

import math

import numpy as np
import pytest

from legible_il.task.viewpoint import Viewpoint, ViewpointError
from legible_il.task.viewregion import ViewRegion, angles_between, nearest_angle

# Chi-square critical value for 9 degrees of freedom at p = 0.001: a uniform sampler fails
# this once in a thousand seeds, and the seed is fixed.
CHI2_9_999 = 27.88


def _chi2(values: np.ndarray, lo: float, hi: float, bins: int = 10) -> float:
    counts, _ = np.histogram(values, bins=bins, range=(lo, hi))
    expected = len(values) / bins
    return float(((counts - expected) ** 2 / expected).sum())


def _directions(views: list[Viewpoint]) -> np.ndarray:
    return np.stack([v.direction for v in views])


def test_draws_are_uniform_over_the_area_of_the_cap_not_over_the_angles() -> None:
    rng = np.random.default_rng(2121)
    views = [ViewRegion().sample(rng) for _ in range(12_000)]
    d = _directions(views)
    # Archimedes: on the unit sphere, area is uniform in z and in azimuth.
    assert _chi2(d[:, 2], 0.0, 1.0) < CHI2_9_999
    assert _chi2(np.array([v.azimuth for v in views]), -180.0, 180.0) < CHI2_9_999
    # Equal-area check: the cap above elevation 30 is half the hemisphere's area.
    above = np.mean([v.elevation > 30.0 for v in views])
    assert above == pytest.approx(0.5, abs=0.015)
    # The test has power: elevations drawn uniformly in degrees fail it by far.
    naive = np.sin(np.radians(rng.uniform(0.0, 90.0, 12_000)))
    assert _chi2(naive, 0.0, 1.0) > 10 * CHI2_9_999


def test_a_sub_region_is_kept_and_uniform_inside() -> None:
    region = ViewRegion.parse("-120:-30,20:60")
    rng = np.random.default_rng(7)
    views = [region.sample(rng) for _ in range(8000)]
    az = np.array([v.azimuth for v in views])
    el = np.array([v.elevation for v in views])
    assert az.min() >= -120 and az.max() <= -30 and el.min() >= 20 and el.max() <= 60
    z = np.sin(np.radians(el))
    assert _chi2(z, math.sin(math.radians(20)), math.sin(math.radians(60))) < CHI2_9_999
    assert all(region.contains(v) for v in views)
    assert not region.contains(Viewpoint(0, 40)) and not region.contains(Viewpoint(-60, 70))
    # A range across the back wraps into [-180, 180).
    back = ViewRegion.parse("150:210,0:30")
    drawn = [back.sample(rng) for _ in range(500)]
    assert all(-180 <= v.azimuth < 180 and back.contains(v) for v in drawn)
    assert min(abs(v.azimuth) for v in drawn) >= 150 - 1e-9


def test_draws_are_seeded_and_rounded_so_they_read_back_from_float32() -> None:
    a = [ViewRegion().sample(np.random.default_rng(3)) for _ in range(3)]
    assert a[0] == a[1] == a[2]
    v = ViewRegion().sample(np.random.default_rng(5))
    stored = np.array([v.azimuth, v.elevation], dtype=np.float32)  # as a dataset keeps it
    back = Viewpoint.recorded(float(stored[0]), float(stored[1]))
    assert (back.azimuth, back.elevation) == (v.azimuth, v.elevation)


def test_grid_has_one_view_per_step_and_one_top_view() -> None:
    views = ViewRegion().grid(45, 30)
    # 8 azimuths (180 is -180 again) at elevations 0, 30, 60; elevation 90 once.
    assert len(views) == 3 * 8 + 1
    assert sum(v.name == "top" for v in views) == 1
    assert Viewpoint.side() in views and Viewpoint(-180, 0) in views
    assert all(-180 <= v.azimuth < 180 for v in views)
    assert len({(v.azimuth, v.elevation) for v in views}) == len(views)
    part = ViewRegion.parse("-90:0,0:45").grid(45, 45)
    assert [(v.azimuth, v.elevation) for v in part] == [
        (-90, 0),
        (-45, 0),
        (0, 0),
        (-90, 45),
        (-45, 45),
        (0, 45),
    ]


def test_held_out_views_are_never_drawn() -> None:
    region = ViewRegion()
    grid = region.grid(45, 30)
    held = region.holding_out(grid, 10.0)
    rng = np.random.default_rng(11)
    views = [held.sample(rng) for _ in range(3000)]
    assert angles_between(views, grid).min() >= 10.0
    assert all(held.held_out(g) for g in grid)
    # The discs cost about a third of the hemisphere, not all of it.
    free = np.mean([not held.held_out(region.sample(rng)) for _ in range(3000)])
    assert 0.55 < free < 0.8
    with pytest.raises(ViewpointError, match="held-out"):
        ViewRegion.parse("-10:10,0:10").holding_out([Viewpoint(0, 5)], 40).sample(rng)


def _cells(views: list[Viewpoint]) -> np.ndarray:
    """Counts in 8 cells of equal area: 4 azimuth quarters by elevation below/above 30."""
    counts = np.zeros(8, int)
    for v in views:
        counts[int((v.azimuth + 180.0) // 90.0) % 4 + 4 * (v.elevation > 30.0)] += 1
    return counts


def test_a_spread_covers_the_region_evenly_and_keeps_out_of_held_out_views() -> None:
    region = ViewRegion()
    views = region.spread(100)
    assert len({str(v) for v in views}) == 100 and all(region.contains(v) for v in views)
    assert views == region.spread(100)  # deterministic
    # Every equal-area cell holds its share (12.5) to within 2; 100 draws do not promise it,
    # and 20 draws (the old validation) leave cells nearly empty.
    assert np.abs(_cells(views) - 12.5).max() <= 2
    rng = np.random.default_rng(0)
    assert np.abs(_cells([region.sample(rng) for _ in range(100)]) - 12.5).max() > 2
    # Held-out discs are skipped and the count kept.
    grid = region.grid(45, 30)
    held = region.holding_out(grid, 10.0)
    kept = held.spread(100)
    assert len(kept) == 100 and not any(held.held_out(v) for v in kept)
    assert float(angles_between(kept, grid).min()) >= 10.0
    sub = ViewRegion.parse("10:40,20:50").spread(9)
    assert all(10 <= v.azimuth <= 40 and 20 <= v.elevation <= 50 for v in sub)
    with pytest.raises(ViewpointError, match="held-out"):
        ViewRegion.parse("-10:10,0:10").holding_out([Viewpoint(0, 5)], 40).spread(3)


def test_angles_are_great_circle_degrees() -> None:
    assert nearest_angle(Viewpoint.top(), [Viewpoint.side()]) == pytest.approx(90)
    assert nearest_angle(Viewpoint(179, 0), [Viewpoint(-179, 0)]) == pytest.approx(2)
    assert nearest_angle(Viewpoint(10, 90), [Viewpoint(-120, 90)]) == pytest.approx(0, abs=1e-5)
    assert nearest_angle(Viewpoint.top(), []) == math.inf


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("-180:180", "AZMIN:AZMAX,ELMIN:ELMAX"),
        ("10:-10,0:90", "MIN must be below MAX"),
        ("-180:200,0:90", "at most 360"),
        ("-180:180,30:95", "0 <= MIN <= MAX <= 90"),
        ("a:b,0:90", "numbers"),
        ("-180:180,0", "MIN:MAX"),
    ],
)
def test_bad_regions_are_refused(text: str, message: str) -> None:
    with pytest.raises(ViewpointError, match=message):
        ViewRegion.parse(text)
