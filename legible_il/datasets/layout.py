"""The dataset layouts legible-il reads, told apart by their features, and the path templates
of ``meta/info.json`` that every layout must keep inside the dataset.

- ``legible-il``: the current schema (:mod:`legible_il.datasets.schema`);
- ``legible-il, older``: without ``observation.environment_state``; LeRobot's stock policies
  cannot see the task in it, and ``legible-il dataset migrate`` writes a current copy;
- ``lerobot-record``: recorded by LeRobot's own ``lerobot-record`` with the simulated xArm6
  and ``--robot.auto_scene=true``, everything the robot observes in ``observation.state``;
  sound, and ``migrate`` makes a copy legible-il's tools and stock policies train on.
"""

from __future__ import annotations

from typing import Any

from legible_il.arm.xarm6 import JOINT_NAMES
from legible_il.datasets.schema import ENVIRONMENT_STATE, ENVIRONMENT_STATE_PARTS, OBSERVER_IMAGE

__all__ = [
    "LAYOUT_CURRENT",
    "LAYOUT_LEROBOT_RECORD",
    "LAYOUT_OLDER",
    "LEROBOT_COLUMNS",
    "dataset_layout",
    "lerobot_record_state_names",
    "template_faults",
]

LEROBOT_COLUMNS = ("timestamp", "frame_index", "episode_index", "index", "task_index")
"""The columns LeRobot adds to every dataset's own features."""
LAYOUT_CURRENT = "legible-il"
LAYOUT_OLDER = "legible-il, older"
LAYOUT_LEROBOT_RECORD = "lerobot-record"


def lerobot_record_state_names() -> list[str]:
    """``observation.state`` of a lerobot-record dataset of the simulated xArm6 with
    ``auto_scene``: its observation features, in order."""
    return [
        *(f"{j}.pos" for j in JOINT_NAMES),
        *(f"{j}.vel" for j in JOINT_NAMES),
        "ee.x",
        "ee.y",
        "ee.z",
        *(f"goal.{a}" for a in "xyz"),
        *(f"distractor.{a}" for a in "xyz"),
        *(f"to_observer.{a}" for a in "xyz"),
        "viewpoint.azimuth_deg",
        "viewpoint.elevation_deg",
    ]


def dataset_layout(features: dict[str, Any]) -> str | None:
    """Which layout a dataset's features (info.json) are in; None for none of them."""
    if ENVIRONMENT_STATE in features:
        return LAYOUT_CURRENT
    if all(k in features for k in ENVIRONMENT_STATE_PARTS):
        return LAYOUT_OLDER
    state = features.get("observation.state", {})
    extra = set(features) - {"observation.state", "action", OBSERVER_IMAGE, *LEROBOT_COLUMNS}
    if list(state.get("names") or []) == lerobot_record_state_names() and not extra:
        return LAYOUT_LEROBOT_RECORD
    return None


def template_faults(info: dict[str, Any]) -> list[str]:
    """What is wrong with ``info.json``'s path templates: each must name a file inside the
    dataset (relative, without ``..``), for every chunk, file and video key."""
    from pathlib import PurePosixPath, PureWindowsPath

    video_keys = [k for k, f in info.get("features", {}).items() if f.get("dtype") == "video"]
    problems = []
    for key, required in (("data_path", True), ("video_path", bool(video_keys))):
        template = info.get(key)
        if template is None and not required:
            continue
        if not isinstance(template, str) or not template:
            problems.append(f"{key} is {template!r}, not a path template")
            continue
        try:
            paths = [
                template.format(chunk_index=0, file_index=0, video_key=v)
                for v in (video_keys or ["observation.images.x"])
            ]
        except (KeyError, IndexError, ValueError) as err:
            problems.append(f"{key} {template!r} is not a LeRobot path template ({err!r})")
            continue
        for path in paths:
            posix = PurePosixPath(path)
            if posix.is_absolute() or PureWindowsPath(path).drive or path.startswith("\\"):
                problems.append(f"{key} {template!r} is an absolute path: it must stay inside")
                break
            if ".." in posix.parts or ".." in PureWindowsPath(path).parts:
                problems.append(f"{key} {template!r} climbs out of the dataset with '..'")
                break
    return problems
