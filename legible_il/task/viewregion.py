"""Regions of observer viewpoints: seeded draws uniform over a sphere cap, grids, held-out views.

A region is an azimuth range and an elevation range (degrees), written ``AZMIN:AZMAX,ELMIN:ELMAX``
on the command line; the default, ``-180:180,0:90``, is every observer above the table. Draws
are uniform over the region's *area* on the unit sphere, not over the angles: the azimuth is
uniform and the sine of the elevation is uniform (Archimedes' hat-box theorem), so views near
the top are not over-represented. A region may hold out views: draws within ``hold_out_radius``
degrees of any of them are drawn again, so an evaluation on those views measures views no
training episode used. Pure NumPy.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import NDArray

from legible_il.task.viewpoint import Viewpoint, ViewpointError

__all__ = [
    "DEFAULT_REGION",
    "RANDOM",
    "ViewRegion",
    "angles_between",
    "is_random",
    "nearest_angle",
    "parse_viewpoints",
]

RANDOM = "random"
"""The viewpoint name that means: draw one per episode from the view region."""

DEFAULT_REGION = "-180:180,0:90"
"""Every observer above the table."""

_DRAW_DECIMALS = 2
"""Drawn views are rounded to 0.01 degrees: their labels stay short and their float32 copy in
a dataset reads back exactly (:meth:`Viewpoint.recorded`)."""


def is_random(text: str) -> bool:
    """Whether a viewpoint name asks for a random view per episode."""
    return text.strip().lower() == RANDOM


def angles_between(a: Sequence[Viewpoint], b: Sequence[Viewpoint]) -> NDArray[np.float64]:
    """(len(a), len(b)) great-circle angles between the observers' directions, degrees."""
    if not a or not b:
        return np.zeros((len(a), len(b)))
    da = np.stack([v.direction for v in a])
    db = np.stack([v.direction for v in b])
    return np.degrees(np.arccos(np.clip(da @ db.T, -1.0, 1.0)))


def nearest_angle(view: Viewpoint, others: Sequence[Viewpoint]) -> float:
    """Angle from ``view`` to the nearest of ``others``, degrees (inf when there are none)."""
    return float(angles_between([view], others).min()) if others else math.inf


def _range(text: str, what: str) -> tuple[float, float]:
    parts = text.split(":")
    if len(parts) != 2:
        raise ViewpointError(f"{what} {text!r}: write it as MIN:MAX in degrees")
    try:
        lo, hi = (float(p) for p in parts)
    except ValueError:
        raise ViewpointError(f"{what} {text!r}: MIN and MAX must be numbers of degrees") from None
    return lo, hi


@dataclass(frozen=True)
class ViewRegion:
    """An azimuth range and an elevation range of observer viewpoints, degrees."""

    azimuth: tuple[float, float] = (-180.0, 180.0)
    """Azimuth range; at most 360 degrees wide (a full circle when exactly 360)."""
    elevation: tuple[float, float] = (0.0, 90.0)
    """Elevation range, within [0, 90]."""
    hold_out: tuple[Viewpoint, ...] = ()
    """Views kept out of every draw, with the disc of ``hold_out_radius`` around each."""
    hold_out_radius: float = 10.0
    """Least angle between a drawn view and every held-out view, degrees."""

    def __post_init__(self) -> None:
        (a0, a1), (e0, e1) = self.azimuth, self.elevation
        if not all(math.isfinite(v) for v in (a0, a1, e0, e1, self.hold_out_radius)):
            raise ViewpointError(f"view region {self}: every bound must be a finite number")
        if not (a0 < a1 and a1 - a0 <= 360.0):
            raise ViewpointError(
                f"view region azimuth {a0:g}:{a1:g}: MIN must be below MAX and the range at "
                "most 360 degrees wide (the default -180:180 is the full circle)"
            )
        if not (0.0 <= e0 <= e1 <= 90.0):
            raise ViewpointError(
                f"view region elevation {e0:g}:{e1:g}: it must satisfy 0 <= MIN <= MAX <= 90 "
                "(0 looks horizontally, 90 straight down)"
            )
        if self.hold_out_radius < 0:
            raise ViewpointError(f"hold-out radius {self.hold_out_radius:g}: it must be >= 0")

    @classmethod
    def parse(cls, text: str) -> ViewRegion:
        """``AZMIN:AZMAX,ELMIN:ELMAX`` in degrees, for example ``-180:180,0:90``."""
        parts = text.strip().split(",")
        if len(parts) != 2:
            raise ViewpointError(
                f"view region {text!r}: write it as AZMIN:AZMAX,ELMIN:ELMAX in degrees, "
                f"for example {DEFAULT_REGION!r}"
            )
        return cls(azimuth=_range(parts[0], "azimuth"), elevation=_range(parts[1], "elevation"))

    def __str__(self) -> str:
        (a0, a1), (e0, e1) = self.azimuth, self.elevation
        return f"{a0:g}:{a1:g},{e0:g}:{e1:g}"

    @property
    def full_circle(self) -> bool:
        return self.azimuth[1] - self.azimuth[0] >= 360.0

    @property
    def solid_angle(self) -> float:
        """Area of the region on the unit sphere, steradians (hold-outs not subtracted)."""
        (a0, a1), (e0, e1) = self.azimuth, self.elevation
        return math.radians(a1 - a0) * (math.sin(math.radians(e1)) - math.sin(math.radians(e0)))

    def holding_out(self, views: Sequence[Viewpoint], radius: float = 10.0) -> ViewRegion:
        """This region with ``views`` (and the disc of ``radius`` degrees around each) held out."""
        return ViewRegion(self.azimuth, self.elevation, tuple(views), radius)

    def contains(self, view: Viewpoint, tolerance: float = 1e-6) -> bool:
        """Whether ``view`` lies in the region's ranges (hold-outs ignored)."""
        e0, e1 = self.elevation
        if not e0 - tolerance <= view.elevation <= e1 + tolerance:
            return False
        if self.full_circle or view.elevation >= 90.0 - tolerance:
            return True
        a0, a1 = self.azimuth
        offset = (view.azimuth - a0) % 360.0
        return offset <= (a1 - a0) + tolerance or offset >= 360.0 - tolerance

    @cached_property
    def _held_directions(self) -> NDArray[np.float64]:
        return np.stack([v.direction for v in self.hold_out]) if self.hold_out else np.zeros((0, 3))

    def _near_held_out(self, direction: NDArray[np.float64]) -> bool:
        if not self.hold_out:
            return False
        cos = float((self._held_directions @ direction).max())
        return cos > math.cos(math.radians(self.hold_out_radius))

    def held_out(self, view: Viewpoint) -> bool:
        """Whether ``view`` lies within ``hold_out_radius`` of a held-out view."""
        return self._near_held_out(view.direction)

    def _wrap(self, az: float) -> float:
        """An azimuth in [-180, 180), the convention of every drawn and grid view."""
        return (az + 180.0) % 360.0 - 180.0

    def _view(self, az: float, z: float) -> Viewpoint:
        """The view at azimuth ``az`` and height ``z`` (the sine of its elevation) on the
        sphere, as every drawn view is rounded."""
        el = math.degrees(math.asin(min(1.0, z)))
        return Viewpoint(round(self._wrap(az), _DRAW_DECIMALS), round(el, _DRAW_DECIMALS))

    def sample(self, rng: np.random.Generator, max_tries: int = 10_000) -> Viewpoint:
        """One view, uniform over the region's area and outside its held-out discs."""
        (a0, a1), (e0, e1) = self.azimuth, self.elevation
        z0, z1 = math.sin(math.radians(e0)), math.sin(math.radians(e1))
        for _ in range(max_tries):
            view = self._view(float(rng.uniform(a0, a1)), float(rng.uniform(z0, z1)))
            if not self._near_held_out(view.direction):
                return view
        raise ViewpointError(
            f"view region {self}: every draw fell within {self.hold_out_radius:g} degrees of a "
            f"held-out view ({len(self.hold_out)} of them); hold out fewer or a smaller radius"
        )

    def grid(self, az_step: float, el_step: float) -> list[Viewpoint]:
        """Views every ``az_step`` of azimuth and ``el_step`` of elevation over the region.

        Elevations run from the region's lowest to its highest (the highest included when the
        steps land on it); azimuths likewise, but a full circle leaves out its end, the same
        direction as its start. Elevation 90 is one view (looking straight down, azimuth only
        rotates the image): the ``top`` view.
        """
        if not (math.isfinite(az_step) and az_step > 0 and math.isfinite(el_step) and el_step > 0):
            raise ViewpointError(
                f"viewpoint grid {az_step:g} {el_step:g}: both steps must be positive degrees"
            )
        (a0, a1), (e0, e1) = self.azimuth, self.elevation
        n_az = math.floor((a1 - a0) / az_step + 1e-9) + 1
        azimuths = [a0 + i * az_step for i in range(n_az)]
        if self.full_circle and len(azimuths) > 1 and azimuths[-1] - a0 >= 360.0 - 1e-9:
            azimuths.pop()
        n_el = math.floor((e1 - e0) / el_step + 1e-9) + 1
        views: list[Viewpoint] = []
        for i in range(n_el):
            el = round(e0 + i * el_step, 6)
            if el >= 90.0 - 1e-9:
                views.append(Viewpoint.top())
                continue
            views += [Viewpoint(round(self._wrap(az), 6), el) for az in azimuths]
        return views

    def spread(self, n: int) -> list[Viewpoint]:
        """``n`` views spread evenly over the region's area, outside its held-out discs.

        A Fibonacci lattice on the cap: equal steps in the sine of the elevation (equal areas)
        and golden-ratio steps in azimuth, so any patch of the region holds about its share of
        views, which ``n`` independent draws do not promise (20 draws leave whole quarters of
        the hemisphere empty). Deterministic. The lattice grows until ``n`` of its points lie
        outside the held-out discs; those are the views, in lattice order.
        """
        if n < 1:
            raise ViewpointError(f"spread of {n} views: ask for at least 1")
        (a0, a1), (e0, e1) = self.azimuth, self.elevation
        z0, z1 = math.sin(math.radians(e0)), math.sin(math.radians(e1))
        golden = (math.sqrt(5.0) - 1.0) / 2.0
        for m in range(n, 100 * n + 1):
            views = []
            for k in range(m):
                az = a0 + ((k * golden) % 1.0) * (a1 - a0)
                view = self._view(az, z0 + (k + 0.5) / m * (z1 - z0))
                if not self._near_held_out(view.direction):
                    views.append(view)
            if len(views) >= n:
                return views[:n]
        raise ViewpointError(
            f"view region {self}: fewer than {n} views lie outside its held-out discs; hold "
            "out fewer views or a smaller radius"
        )

    def dense(self, n: int = 4000, seed: int = 0) -> list[Viewpoint]:
        """``n`` seeded draws: the region as a point set (for distances to it)."""
        rng = np.random.default_rng(seed)
        return [self.sample(rng) for _ in range(n)]


def parse_viewpoints(texts: Sequence[str], what: str = "--viewpoints") -> list[Viewpoint | str]:
    """Named views, ``AZ,EL`` views and ``random``: each a Viewpoint or :data:`RANDOM`."""
    out: list[Viewpoint | str] = []
    for text in texts:
        out.append(RANDOM if is_random(text) else Viewpoint.parse(text))
    return out
