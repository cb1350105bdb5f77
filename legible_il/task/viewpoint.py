"""Observer viewpoints: viewing directions, orthographic projections and policy encodings.

Convention (shared by every tool in legible-il): an observer sits at the unit direction

    d = (cos el cos az, cos el sin az, sin el)

from the workspace and looks back at it. Azimuth and elevation are in degrees. ``top`` is
elevation 90 (image plane x-y) and ``side`` is azimuth -90, elevation 0 (the observer stands
at -y looking along +y; image plane x-z).

The image plane's axes are the derivatives of ``d``: ``right = d(d)/d(az)`` normalised,
``up = d(d)/d(el)``. They are smooth in azimuth and elevation, so a view sliding from ``side``
to ``top`` at azimuth -90 projects continuously, and ``right x up = d`` (a right-handed image
seen from the observer). Pure NumPy: no MuJoCo or torch import.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import ClassVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from legible_il.errors import LegibleILError

__all__ = ["ENCODING_SIZE", "NAMED_VIEWPOINTS", "Viewpoint", "ViewpointError"]

ENCODING_SIZE = 3
"""Length of :meth:`Viewpoint.encoding`: the unit direction towards the observer."""


def _frozen(values: ArrayLike) -> NDArray[np.float64]:
    """A read-only array: the geometry is cached and shared by every caller."""
    arr = np.array(values, dtype=float)
    arr.flags.writeable = False
    return arr


class ViewpointError(LegibleILError, ValueError):
    """A viewpoint that names no valid viewing direction."""


@dataclass(frozen=True)
class Viewpoint:
    """An observer's viewing direction, in degrees."""

    azimuth: float
    """Azimuth of the observer around the world z axis, degrees; 0 is +x, -90 is -y."""
    elevation: float
    """Elevation above the table plane, degrees, in [0, 90]; 90 looks straight down."""
    name: str | None = field(default=None, compare=False)
    """``top`` or ``side`` when the direction is one of the named views, else None."""

    MIN_ELEVATION: ClassVar[float] = 0.0
    MAX_ELEVATION: ClassVar[float] = 90.0

    def __post_init__(self) -> None:
        if not (math.isfinite(self.azimuth) and math.isfinite(self.elevation)):
            raise ViewpointError(
                f"viewpoint azimuth={self.azimuth}, elevation={self.elevation}: "
                "both must be finite numbers"
            )
        if not self.MIN_ELEVATION <= self.elevation <= self.MAX_ELEVATION:
            raise ViewpointError(
                f"viewpoint elevation {self.elevation} is out of range: it must lie in "
                f"[{self.MIN_ELEVATION:g}, {self.MAX_ELEVATION:g}] degrees (0 looks horizontally, "
                "90 looks straight down; an observer below the table sees nothing)"
            )
        if self.name is None:
            named = {(-90.0, 90.0): "top", (-90.0, 0.0): "side"}
            object.__setattr__(self, "name", named.get((self.azimuth, self.elevation)))

    # -- construction ------------------------------------------------------------------

    @classmethod
    def top(cls) -> Viewpoint:
        """Looking straight down; image axes x (right) and y (up)."""
        return cls(azimuth=-90.0, elevation=90.0, name="top")

    @classmethod
    def side(cls) -> Viewpoint:
        """Standing at -y, looking along +y; image axes x (right) and z (up)."""
        return cls(azimuth=-90.0, elevation=0.0, name="side")

    @classmethod
    def parse(cls, text: str) -> Viewpoint:
        """Parse ``top``, ``side`` or ``AZ,EL`` (degrees), as written on the command line; the
        azimuth is brought into [-180, 180) here, once, so that ``400,45`` is ``40,45`` (the
        same observer, the same task) and not a view of its own."""
        key = text.strip().lower()
        if key in NAMED_VIEWPOINTS:
            return NAMED_VIEWPOINTS[key]()
        parts = key.split(",")
        if len(parts) != 2:
            raise ViewpointError(
                f"unknown viewpoint {text!r}: use 'top', 'side' or 'AZ,EL' in degrees "
                "(for example '-45,30'), elevation in [0, 90]"
            )
        try:
            az, el = (float(p) for p in parts)
        except ValueError:
            raise ViewpointError(
                f"viewpoint {text!r}: 'AZ,EL' must be two numbers in degrees, for example '-45,30'"
            ) from None
        if math.isfinite(az):
            az = (az + 180.0) % 360.0 - 180.0
            az = 0.0 if az == 0 else az  # -0.0 would print as "-0"
        return cls(azimuth=az, elevation=el)

    @classmethod
    def recorded(cls, azimuth: float, elevation: float) -> Viewpoint:
        """The viewpoint stored as ``episode.viewpoint`` (float32 degrees), as it was typed.

        float32 keeps about 7 digits (``32.7`` reads back as ``32.70000076``): rounding to
        1e-4 degrees gives back any view written with up to four decimals, so its label and
        matching are the ones the recording was made for.
        """
        return cls(azimuth=round(float(azimuth), 4), elevation=round(float(elevation), 4))

    @classmethod
    def from_direction(cls, direction: ArrayLike) -> Viewpoint:
        """The viewpoint whose observer sits along ``direction`` (need not be unit length)."""
        d = np.asarray(direction, dtype=float).reshape(-1)
        norm = float(np.linalg.norm(d)) if d.shape == (3,) else 0.0
        if d.shape != (3,) or not math.isfinite(norm) or norm < 1e-9:
            raise ViewpointError(
                f"viewpoint direction {d.tolist()}: it must be a finite, non-zero 3-vector"
            )
        d = d / norm
        el = math.degrees(math.asin(float(np.clip(d[2], -1.0, 1.0))))
        # Straight down has no azimuth of its own: use the top view's.
        az = -90.0 if math.hypot(d[0], d[1]) < 1e-9 else math.degrees(math.atan2(d[1], d[0]))
        return cls(azimuth=az, elevation=el)

    def matches(self, other: Viewpoint, tolerance: float = 1e-3) -> bool:
        """Whether ``other`` is the same observer, within ``tolerance`` degrees.

        Never compare viewpoints read from a file with ``==``: their degrees went through
        float32. Azimuths are compared modulo 360; looking straight down, azimuth only
        rotates the image, which changes no distance the observer sees, so any azimuth matches.
        """
        if abs(self.elevation - other.elevation) > tolerance:
            return False
        if min(self.elevation, other.elevation) >= self.MAX_ELEVATION - tolerance:
            return True
        return abs((self.azimuth - other.azimuth + 180.0) % 360.0 - 180.0) <= tolerance

    # -- geometry ----------------------------------------------------------------------

    @property
    def label(self) -> str:
        """``top``, ``side`` or ``az<AZ>_el<EL>``: a name usable in files and task strings."""
        return self.name or f"az{self.azimuth:g}_el{self.elevation:g}"

    def __str__(self) -> str:
        return self.name or f"{self.azimuth:g},{self.elevation:g}"

    @cached_property
    def direction(self) -> NDArray[np.float64]:
        """Unit vector from the workspace towards the observer."""
        az, el = math.radians(self.azimuth), math.radians(self.elevation)
        return _frozen([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])

    @cached_property
    def right(self) -> NDArray[np.float64]:
        """World direction of the image's u axis (rightwards for the observer)."""
        az = math.radians(self.azimuth)
        return _frozen([-math.sin(az), math.cos(az), 0.0])

    @cached_property
    def up(self) -> NDArray[np.float64]:
        """World direction of the image's v axis (upwards for the observer)."""
        az, el = math.radians(self.azimuth), math.radians(self.elevation)
        return _frozen([-math.sin(el) * math.cos(az), -math.sin(el) * math.sin(az), math.cos(el)])

    @cached_property
    def projection_matrix(self) -> NDArray[np.float64]:
        """(2, 3) orthographic projection from world coordinates to the image plane (u, v)."""
        return _frozen(np.stack([self.right, self.up]))

    def project(self, points: ArrayLike) -> NDArray[np.float64]:
        """Project world points of shape (..., 3) to image-plane points of shape (..., 2)."""
        p = np.asarray(points, dtype=float)
        if p.shape[-1:] != (3,):
            raise ValueError(f"points must have shape (..., 3), got {p.shape}")
        return p @ self.projection_matrix.T

    def encoding(self) -> NDArray[np.float32]:
        """Fixed-size policy input: the unit direction towards the observer (covers any view)."""
        return self.direction.astype(np.float32)  # a fresh copy

    def camera_pose(
        self, target: ArrayLike, distance: float
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Position and MuJoCo ``xyaxes`` (right, up) of a camera looking at ``target``."""
        pos = np.asarray(target, dtype=float) + distance * self.direction
        return pos, np.concatenate([self.right, self.up])


NAMED_VIEWPOINTS = {"top": Viewpoint.top, "side": Viewpoint.side}
"""The named viewpoints, by their command-line names."""
