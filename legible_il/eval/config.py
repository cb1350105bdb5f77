"""The configs of ``legible-il eval`` and ``legible-il score``: light (the command line parses
them at once; nothing here imports MuJoCo, torch or LeRobot)."""

from __future__ import annotations

import pathlib
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Literal

import tyro

from legible_il.legibility.flags import ObserverFileArg
from legible_il.task.views import (
    ABOVE_THE_TABLE,
    TOP_AND_SIDE,
    ObserverSetsArg,
    RegionArg,
    ViewpointArg,
    ViewpointsArg,
)

__all__ = ["EvalConfig", "Point", "ScoreConfig"]


@dataclass(frozen=True)
class EvalConfig:
    """Evaluate the legibility of a policy, the scripted demonstrator or a dataset."""

    output: Path
    """Folder for eval.json, report.md and the plots."""
    policy: str | None = None
    """A trained policy, any LeRobot policy type (legible_mlp, legible_sac, act, diffusion,
    ...): the run folder of legible-il train or lerobot-train, a policy folder, or a Hub
    repo id (user/name), pulled on demand."""
    dataset: str | None = None
    """A recorded dataset (a folder or a Hub repo id): its episodes are scored as they were
    recorded."""
    demonstrator: bool = False
    """Evaluate the scripted legible demonstrator."""
    baseline: Literal["straight", "straight-fast"] | None = None
    """Evaluate a straight-line control, the baseline that should lose: a minimum-jerk
    straight reach at the demonstrator's pace (straight) or at the arm's top speed
    (straight-fast), driven like the demonstrator."""
    viewpoints: ViewpointsArg = TOP_AND_SIDE
    """Viewpoints to evaluate: each 'top', 'side' or 'AZ,EL'."""
    episodes: int = 20
    """Episodes per query viewpoint (for a dataset: at most this many per viewpoint)."""
    cross_view: bool = False
    """Also score every motion from every other viewpoint (the paper's Mix ablation)."""
    adaptation: bool = True
    """With --cross-view: also roll each scene out told every other viewpoint, and report
    how far apart the paths told different viewpoints are on the same scenes (eval.json
    `adaptation`; 0 for a source that ignores the viewpoint)."""
    video: bool = False
    """Write an mp4 per condition of its first episode, from the observer's camera."""
    seed: int = 2024
    """Seed of the held-out scenes (generate uses seed 0 by default)."""
    scenes: Literal["balanced", "between"] = "balanced"
    """How the held-out scenes are drawn: balanced (a straight reach fools the observer
    whichever object is the goal, which a coin picks) or between (the earlier sampler: the
    distractor on the way to a goal that is always the farther object)."""
    max_seconds: float = 8.0
    """Time limit of a rollout, s."""
    batch: int = 16
    """Policy rollouts run in lockstep with one batched forward pass per step."""
    viewpoint_grid: tuple[float, float] | None = None
    """AZ_STEP EL_STEP: evaluate on a grid of views over --view-region instead of --viewpoints,
    each on its own held-out scenes, and write viewmap.png and one row per grid view in
    eval.json (`grid`), a policy beside the demonstrator on the same scenes."""
    view_region: RegionArg = ABOVE_THE_TABLE
    """The grid's region, AZMIN:AZMAX,ELMIN:ELMAX in degrees (default: every observer above
    the table)."""
    reference: Path | None = None
    """With --viewpoint-grid and --policy: the output folder of an earlier
    `eval --demonstrator --viewpoint-grid` with the same grid, seed and episodes, read instead
    of running the demonstrator on the same scenes again."""
    hold_out_radius: float = 10.0
    """A grid view at least this many degrees from every view the policy was trained on
    counts as held out (the generalisation summary pools those)."""
    observer_sets: ObserverSetsArg = ()
    """Observers watching together, each VIEW+VIEW (for example top+side): on scenes ambiguous
    for every view of a set, the motion made for the set (the demonstrator plans for it; a
    policy conditioned on observer sets is told it) is scored by each observer, beside the
    motion made for each observer alone on the same scenes (eval.json `observer_sets`)."""
    observer: ObserverFileArg = None
    overwrite: bool = False
    """Write into an output folder that already holds files (an earlier evaluation's)."""
    progress: bool = True
    """Show a progress bar."""


def _parse_point(args: list[str]) -> tuple[float, float, float]:
    """``X,Y,Z`` as one command-line word."""
    parts = args[0].split(",")
    if len(parts) != 3:
        raise ValueError(f"{args[0]!r}: give a point as X,Y,Z in metres, e.g. 0.5,0.1,0.05")
    x, y, z = (float(p) for p in parts)
    return (x, y, z)


Point = Annotated[
    tuple[float, float, float],
    tyro.constructors.PrimitiveConstructorSpec(
        nargs=1,
        metavar="X,Y,Z",
        instance_from_str=_parse_point,
        is_instance=lambda v: isinstance(v, tuple) and len(v) == 3,
        str_from_instance=lambda p: [",".join(f"{v:g}" for v in p)],
    ),
]
"""A point in metres, written ``X,Y,Z`` on the command line."""


@dataclass(frozen=True)
class ScoreConfig:
    """Score a recorded reach: how legible it is to observers at the given viewpoints."""

    trajectory: pathlib.Path
    """End-effector path: ``.npy`` of shape (T, 3) in metres, or ``.csv`` with header t,x,y,z."""
    goal: Point
    """Position (x, y, z) of the object the robot reaches for, metres."""
    distractor: Point
    """Position (x, y, z) of the other object, metres."""
    viewpoints: Annotated[
        tuple[ViewpointArg, ...], tyro.conf.arg(name="viewpoint"), tyro.conf.UseAppendAction
    ] = ()
    """Observer viewpoints, each 'top', 'side' or 'AZ,EL' in degrees (for example '-45,30');
    repeat ``--viewpoint`` for several. None given: top and side."""
    fps: float = 30.0
    """Samples per second of a ``.npy`` trajectory (a ``.csv`` gives its own times in column t)."""
    observer: ObserverFileArg = None
