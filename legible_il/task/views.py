"""Observer viewpoints as command-line values, parsed once where they enter.

A command's config holds typed values: a :class:`Viewpoint`, a :class:`ViewRegion`, or the
views episodes are drawn from (:class:`ViewsConfig`, shared by ``generate`` and ``rl train``).
The annotated types below tell tyro how to read each from its command-line words (``top``,
``side``, ``AZ,EL``, ``random``, ``VIEW+VIEW``, ``AZMIN:AZMAX,ELMIN:ELMAX``), so a bad word
is refused at the command line, naming the flag, and nothing downstream parses text again.
Light: NumPy and tyro only.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Annotated, Any

import tyro

from legible_il.task.observers import parse_observer_set
from legible_il.task.viewpoint import Viewpoint
from legible_il.task.viewregion import RANDOM, ViewRegion, is_random

__all__ = [
    "ABOVE_THE_TABLE",
    "SIDE",
    "TOP",
    "TOP_AND_SIDE",
    "ObserverSet",
    "ObserverSetsArg",
    "RegionArg",
    "ViewChoice",
    "ViewChoicesArg",
    "ViewpointArg",
    "ViewpointsArg",
    "ViewsConfig",
    "choice_text",
    "parse_choice",
    "parse_choices",
]

TOP = Viewpoint.top()
"""Looking straight down: the default where a command takes one viewpoint."""
SIDE = Viewpoint.side()
"""Looking horizontally, from -y."""
TOP_AND_SIDE: tuple[Viewpoint, ...] = (TOP, SIDE)
"""The paper's two observers, the default where a command takes several."""
ABOVE_THE_TABLE = ViewRegion()
"""Every observer above the table (``-180:180,0:90``), the default view region."""

ObserverSet = tuple[Viewpoint, ...]
"""Observers watching together (``top+side``): the motion is made for all of them."""
ViewChoice = Viewpoint | str | ObserverSet
"""One entry of a list of views episodes are drawn from: a viewpoint, :data:`RANDOM` (a fresh
view per episode from the region) or an observer set."""


def parse_choice(text: str) -> ViewChoice:
    """``top``, ``side``, ``AZ,EL``, ``random`` or ``VIEW+VIEW``, as a :data:`ViewChoice`."""
    if "+" in text:
        return parse_observer_set(text)
    return RANDOM if is_random(text) else Viewpoint.parse(text)


def parse_choices(texts: Sequence[str | ViewChoice]) -> tuple[ViewChoice, ...]:
    """Each of ``texts`` parsed (values already parsed are kept)."""
    return tuple(parse_choice(t) if isinstance(t, str) else t for t in texts)


def choice_text(choice: ViewChoice) -> str:
    """How ``choice`` is written on the command line (and in saved settings)."""
    if isinstance(choice, tuple):
        return "+".join(str(v) for v in choice)
    return str(choice)


def _word(parse: Callable[[str], Any], kind: type, metavar: str) -> Any:
    """How tyro reads a value from one command-line word, and shows it (``str``)."""
    return tyro.constructors.PrimitiveConstructorSpec(
        nargs=1,
        metavar=metavar,
        instance_from_str=lambda args: parse(args[0]),
        is_instance=lambda v: isinstance(v, kind),
        str_from_instance=lambda v: [str(v)],
    )


def _words(parse: Callable[[str], Any], show: Callable[[Any], str], metavar: str) -> Any:
    """How tyro reads a tuple of values, each from one command-line word, and shows one."""
    return tyro.constructors.PrimitiveConstructorSpec(
        nargs="*",
        metavar=metavar,
        instance_from_str=lambda args: tuple(parse(a) for a in args),
        is_instance=lambda v: isinstance(v, tuple),
        str_from_instance=lambda values: [show(v) for v in values],
    )


ViewpointArg = Annotated[Viewpoint, _word(Viewpoint.parse, Viewpoint, "VIEW")]
"""A viewpoint, written ``top``, ``side`` or ``AZ,EL`` in degrees."""

ViewpointsArg = Annotated[tuple[Viewpoint, ...], _words(Viewpoint.parse, str, "VIEW [VIEW ...]")]
"""Viewpoints, each written ``top``, ``side`` or ``AZ,EL`` in degrees."""

ViewChoicesArg = Annotated[
    tuple[ViewChoice, ...], _words(parse_choice, choice_text, "VIEW [VIEW ...]")
]
"""Views to draw episodes from, each ``top``, ``side``, ``AZ,EL``, ``random`` or ``VIEW+VIEW``."""

ObserverSetsArg = Annotated[
    tuple[ObserverSet, ...],
    _words(parse_observer_set, choice_text, "VIEW+VIEW [VIEW+VIEW ...]"),
]
"""Observer sets, each written ``VIEW+VIEW`` (for example ``top+side``)."""

RegionArg = Annotated[ViewRegion, _word(ViewRegion.parse, ViewRegion, "AZMIN:AZMAX,ELMIN:ELMAX")]
"""A view region, written ``AZMIN:AZMAX,ELMIN:ELMAX`` in degrees."""


@dataclass(frozen=True)
class ViewsConfig:
    """The observer viewpoints episodes are drawn from, in turn, and where random ones come
    from (shared by ``generate`` and ``rl train``)."""

    viewpoints: ViewChoicesArg = TOP_AND_SIDE
    """Observer viewpoints, taken in turn: each 'top', 'side', 'AZ,EL' in degrees, 'random'
    (a fresh view per episode from --view-region, uniform over its area on the sphere), or
    (generate only) a set of two observers watching together, VIEW+VIEW (e.g. top+side: the
    demonstrator plans for both; the dataset then records the observer-set features for
    every episode)."""
    view_region: RegionArg = ABOVE_THE_TABLE
    """Where 'random' views come from: AZMIN:AZMAX,ELMIN:ELMAX in degrees (default: every
    observer above the table)."""
    hold_out_grid: tuple[float, float] | None = None
    """AZ_STEP EL_STEP: keep 'random' views at least --hold-out-radius from every view of this
    grid over --view-region, so that `eval --viewpoint-grid AZ_STEP EL_STEP` measures views no
    episode used. Named and AZ,EL views are used as given."""
    hold_out_radius: float = 10.0
    """Least angle between a random view and every held-out grid view, degrees."""

    @classmethod
    def parse(
        cls,
        viewpoints: Sequence[str | ViewChoice] = ("top", "side"),
        view_region: str | ViewRegion = ABOVE_THE_TABLE,
        hold_out_grid: Sequence[float] | None = None,
        hold_out_radius: float = 10.0,
    ) -> ViewsConfig:
        """The views written as on the command line (for callers in Python)."""
        region = ViewRegion.parse(view_region) if isinstance(view_region, str) else view_region
        grid = (float(hold_out_grid[0]), float(hold_out_grid[1])) if hold_out_grid else None
        return cls(parse_choices(viewpoints), region, grid, float(hold_out_radius))

    @property
    def draws_random(self) -> bool:
        """Whether any entry is ``random``."""
        return any(isinstance(c, str) for c in self.viewpoints)

    def region(self) -> ViewRegion:
        """The region 'random' views come from, with the held-out grid views taken out."""
        region = self.view_region
        if self.hold_out_grid is not None:
            region = region.holding_out(region.grid(*self.hold_out_grid), self.hold_out_radius)
        return region

    def flat(self) -> dict[str, Any]:
        """The views as command-line text, one key per flag (the layout saved settings have
        always had)."""
        return {
            "viewpoints": [choice_text(c) for c in self.viewpoints],
            "view_region": str(self.view_region),
            "hold_out_grid": list(self.hold_out_grid) if self.hold_out_grid else None,
            "hold_out_radius": self.hold_out_radius,
        }
