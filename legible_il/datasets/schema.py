"""The legible-il dataset schema (LeRobotDataset v3.0), shared by every producer of
demonstrations: the scripted demonstrator, the browser panel and the real arm.

Per frame: the robot state, the goal and distractor, the viewpoint encoding, the same task
facts again as ``observation.environment_state`` (see :data:`ENVIRONMENT_STATE_NAMES`: the one
task feature LeRobot's stock policies, ACT and Diffusion, read besides ``observation.state``
and images), the action (joint position targets) and, optionally, the observer's video. Per
episode (constant over its frames, so stock LeRobot tools can read them): the viewpoint's
azimuth and elevation, the scene seed, success and the source. The task string names the
viewpoint, so LeRobot's task conditioning sees it too. Pure Python: no LeRobot import.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from legible_il.arm.xarm6 import JOINT_NAMES
from legible_il.task.observers import set_encoding
from legible_il.task.viewpoint import Viewpoint

__all__ = [
    "DEFAULT_FPS",
    "ENVIRONMENT_STATE",
    "ENVIRONMENT_STATE_NAMES",
    "EPISODE_OBSERVERS",
    "OBSERVERS",
    "OBSERVER_IMAGE",
    "EpisodeInfo",
    "Source",
    "dataset_features",
    "environment_state",
    "episode_columns",
    "features_mismatch",
    "frame_values",
    "observation_values",
    "task_string",
]

DEFAULT_FPS = 30
OBSERVER_IMAGE = "observation.images.observer"
ENVIRONMENT_STATE = "observation.environment_state"
ENVIRONMENT_STATE_NAMES = [
    *(f"goal.{a}" for a in "xyz"),
    *(f"distractor.{a}" for a in "xyz"),
    *(f"to_observer.{a}" for a in "xyz"),
]
"""The order of ``observation.environment_state`` (9): the goal's reach point (3, m), the
distractor's (3, m), the viewpoint encoding (3, the unit direction to the observer): the
values of ``observation.goal``, ``observation.distractor`` and ``observation.viewpoint``,
concatenated."""
ENVIRONMENT_STATE_PARTS = ("observation.goal", "observation.distractor", "observation.viewpoint")
"""The features ``observation.environment_state`` concatenates, in order."""


class Source(IntEnum):
    """Who produced an episode (stored as ``episode.source``)."""

    SCRIPTED = 0
    HUMAN = 1
    POLICY = 2


_XYZ = ["x", "y", "z"]


OBSERVERS = "observation.observers"
"""The optional per-frame feature of a dataset recorded for observer sets: the set encoding
(:func:`legible_il.task.observers.set_encoding`, 9 numbers)."""
EPISODE_OBSERVERS = "episode.observers"
"""Its per-episode companion: azimuth, elevation of each of the two observers, degrees (the
second repeats the first for an episode recorded for one observer)."""


def dataset_features(
    image_size: tuple[int, int] | None = None, observers: bool = False
) -> dict[str, dict[str, Any]]:
    """LeRobot feature specs; ``image_size`` = (height, width) adds the observer video;
    ``observers`` adds the observer-set features (:data:`OBSERVERS`, :data:`EPISODE_OBSERVERS`)
    of a dataset recorded for several observers watching together."""
    feats: dict[str, dict[str, Any]] = {
        "observation.state": {
            "dtype": "float32",
            "shape": (12,),
            "names": [f"{j}.pos" for j in JOINT_NAMES] + [f"{j}.vel" for j in JOINT_NAMES],
        },
        "observation.ee_pos": {"dtype": "float32", "shape": (3,), "names": _XYZ},
        "observation.goal": {"dtype": "float32", "shape": (3,), "names": _XYZ},
        "observation.distractor": {"dtype": "float32", "shape": (3,), "names": _XYZ},
        "observation.viewpoint": {
            "dtype": "float32",
            "shape": (3,),
            "names": ["to_observer.x", "to_observer.y", "to_observer.z"],
        },
        ENVIRONMENT_STATE: {
            "dtype": "float32",
            "shape": (len(ENVIRONMENT_STATE_NAMES),),
            "names": list(ENVIRONMENT_STATE_NAMES),
        },
        "action": {"dtype": "float32", "shape": (6,), "names": [f"{j}.pos" for j in JOINT_NAMES]},
        "episode.viewpoint": {
            "dtype": "float32",
            "shape": (2,),
            "names": ["azimuth_deg", "elevation_deg"],
        },
        "episode.scene_seed": {"dtype": "int64", "shape": (1,), "names": None},
        "episode.success": {"dtype": "bool", "shape": (1,), "names": None},
        "episode.source": {
            "dtype": "int64",
            "shape": (1,),
            "names": [",".join(f"{s.value}={s.name.lower()}" for s in Source)],
        },
    }
    if observers:
        feats[OBSERVERS] = {
            "dtype": "float32",
            "shape": (9,),
            "names": [
                "mean.x",
                "mean.y",
                "mean.z",
                "second.xx",
                "second.xy",
                "second.xz",
                "second.yy",
                "second.yz",
                "second.zz",
            ],
        }
        feats[EPISODE_OBSERVERS] = {
            "dtype": "float32",
            "shape": (4,),
            "names": ["azimuth_1_deg", "elevation_1_deg", "azimuth_2_deg", "elevation_2_deg"],
        }
    if image_size is not None:
        h, w = image_size
        feats[OBSERVER_IMAGE] = {
            "dtype": "video",
            "shape": (h, w, 3),
            "names": ["height", "width", "channels"],
        }
    return feats


def features_mismatch(existing: dict[str, Any], expected: dict[str, Any]) -> list[str]:
    """What differs between a dataset's features (from its info.json) and ``expected``.

    LeRobot adds its own bookkeeping columns (timestamp, frame_index, ...); those are ignored.
    """
    problems = []
    for key, spec in expected.items():
        if key not in existing:
            older = key == ENVIRONMENT_STATE and all(k in existing for k in ENVIRONMENT_STATE_PARTS)
            hint = (
                " (a dataset of an older legible-il: `legible-il dataset migrate SRC DST` "
                "writes a copy that has it)"
                if older
                else ""
            )
            problems.append(f"lacks feature {key!r}{hint}")
            continue
        have = existing[key]
        if have.get("dtype") != spec["dtype"]:
            problems.append(f"{key!r} has dtype {have.get('dtype')!r}, expected {spec['dtype']!r}")
        if tuple(have.get("shape", ())) != tuple(spec["shape"]):
            problems.append(
                f"{key!r} has shape {tuple(have.get('shape', ()))}, expected {tuple(spec['shape'])}"
            )
    lerobot_own = {"timestamp", "frame_index", "episode_index", "index", "task_index"}
    for key in existing:
        if key not in expected and key not in lerobot_own:
            problems.append(f"has feature {key!r}, which legible-il does not record")
    return problems


def task_string(viewpoint: Viewpoint, observers: tuple[Viewpoint, ...] = ()) -> str:
    """The LeRobot task of an episode: it names the viewpoint (or the observers watching)."""
    if len(observers) > 1:
        named = " and ".join(
            f"{v} (azimuth {v.azimuth:g} deg, elevation {v.elevation:g} deg)" for v in observers
        )
        return f"Reach the goal legibly for observers watching together from {named}"
    return (
        f"Reach the goal legibly for an observer at the {viewpoint} view "
        f"(azimuth {viewpoint.azimuth:g} deg, elevation {viewpoint.elevation:g} deg)"
    )


@dataclass(frozen=True)
class EpisodeInfo:
    """Facts of one episode, stored in its frames."""

    viewpoint: Viewpoint
    goal: tuple[float, float, float]
    distractor: tuple[float, float, float]
    source: Source
    scene_seed: int = -1
    """Seed the scene was sampled from; -1 for a scene placed by hand."""
    observers: tuple[Viewpoint, ...] = ()
    """The observers watching together (``viewpoint`` first), for a dataset or policy that
    records or reads :data:`OBSERVERS`; empty otherwise."""


def observation_values(obs: dict[str, Any], info: EpisodeInfo) -> dict[str, np.ndarray]:
    """The observation features of one frame, from a robot observation and the scene: what
    the recorder writes and what a policy reads (:data:`OBSERVERS` too when ``info`` names
    its observers)."""
    q = [obs[f"{j}.pos"] for j in JOINT_NAMES]
    dq = [obs.get(f"{j}.vel", 0.0) for j in JOINT_NAMES]
    values = {
        "observation.state": np.asarray(q + dq, dtype=np.float32),
        "observation.ee_pos": np.asarray([obs["ee.x"], obs["ee.y"], obs["ee.z"]], np.float32),
        "observation.goal": np.asarray(info.goal, dtype=np.float32),
        "observation.distractor": np.asarray(info.distractor, dtype=np.float32),
        "observation.viewpoint": np.asarray(info.viewpoint.encoding(), dtype=np.float32),
    }
    values[ENVIRONMENT_STATE] = environment_state(values)
    if info.observers:
        values[OBSERVERS] = set_encoding(info.observers)
    return values


def environment_state(values: dict[str, Any]) -> np.ndarray:
    """``observation.environment_state`` from the goal, distractor and viewpoint features
    (arrays of shape (..., 3)): concatenated in :data:`ENVIRONMENT_STATE_PARTS` order."""
    parts = [np.asarray(values[k], dtype=np.float32) for k in ENVIRONMENT_STATE_PARTS]
    return np.concatenate(parts, axis=-1)


def frame_values(
    obs: dict[str, Any], action: dict[str, Any], info: EpisodeInfo
) -> dict[str, np.ndarray]:
    """One frame's per-step features from a robot observation and the action sent."""
    values = observation_values(obs, info)
    values["action"] = np.asarray([action[f"{j}.pos"] for j in JOINT_NAMES], dtype=np.float32)
    return values


def episode_columns(info: EpisodeInfo, success: bool) -> dict[str, np.ndarray]:
    """The per-episode features, repeated on every frame."""
    vp = info.viewpoint
    columns = {
        "episode.viewpoint": np.asarray([vp.azimuth, vp.elevation], dtype=np.float32),
        "episode.scene_seed": np.asarray([info.scene_seed], dtype=np.int64),
        "episode.success": np.asarray([success], dtype=bool),
        "episode.source": np.asarray([int(info.source)], dtype=np.int64),
    }
    if info.observers:
        pair = (*info.observers, info.observers[0])[:2]
        columns[EPISODE_OBSERVERS] = np.asarray(
            [a for v in pair for a in (v.azimuth, v.elevation)], dtype=np.float32
        )
    return columns


def as_point(values: ArrayLike) -> tuple[float, float, float]:
    x, y, z = (float(v) for v in np.asarray(values, dtype=float).reshape(3))
    return (x, y, z)
