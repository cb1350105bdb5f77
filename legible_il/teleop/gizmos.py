"""The panel's 3D handles (one scene, shared by every tab) and the observer's camera.

The flange target's gizmo moves in 3D; the goal's and the distractor's slide on the table.
A watcher's drag is undone by the panel (it puts the handle back), since the scene is one.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable

import mujoco
import numpy as np
import viser
from numpy.typing import NDArray

from legible_il.task.scene import SceneConfig
from legible_il.task.viewpoint import Viewpoint
from legible_il.teleop.mirror import SceneMirror

__all__ = ["Gizmos", "build_scene", "look_from"]

_GOAL_RGB = (60, 170, 90)
_DISTRACTOR_RGB = (150, 150, 160)

DragCallback = Callable[[viser.TransformControlsEvent], None]


def build_scene(
    server: viser.ViserServer,
    model: mujoco.MjModel,
    post: Callable[[Callable[[], None]], None] | None = None,
) -> SceneMirror:
    """Set up the 3D view (z up, the first camera) and mirror ``model``'s scene into it
    (its updates written through ``post``)."""
    # A tab that closes while the display thread writes to its page: viser closes the
    # connection before it tells the panel, and warns of the (harmless) lost update.
    warnings.filterwarnings(
        "ignore", message=r"Queued a \w+ on a closed connection", category=UserWarning
    )
    server.scene.set_up_direction("+z")
    server.initial_camera.position = (1.3, -1.1, 0.9)
    server.initial_camera.look_at = (0.35, 0.0, 0.1)
    colors = {"goal": _GOAL_RGB, "distractor": _DISTRACTOR_RGB}
    return SceneMirror(server, model, colors=colors, post=post)


LABEL_OFFSET = 0.05
"""m from an object to its label, up (the goal) or down (the distractor) in the observer's
image."""


class Gizmos:
    """The flange target's and the objects' handles, built in ``server``'s scene."""

    def __init__(
        self, server: viser.ViserServer, on_target: DragCallback, on_object: DragCallback
    ) -> None:
        self.target = server.scene.add_transform_controls(
            "/target", scale=0.18, disable_rotations=True, depth_test=False
        )
        self.target.on_update(on_target)
        handles = []
        for name in ("goal", "distractor"):
            handle = server.scene.add_transform_controls(
                f"/{name}_handle",
                scale=0.1,
                active_axes=(True, True, False),
                disable_rotations=True,
                depth_test=False,
            )
            handle.on_update(on_object)
            handles.append(handle)
        self.goal, self.distractor = handles
        self.goal_label = server.scene.add_label(
            "/goal_handle/label", "goal", position=(0, 0, LABEL_OFFSET)
        )
        self.distractor_label = server.scene.add_label(
            "/distractor_handle/label", "distractor", position=(0, 0, -LABEL_OFFSET)
        )

    def place(self, goal: NDArray[np.float64], distractor: NDArray[np.float64]) -> None:
        """Put the objects' handles on the objects."""
        self.goal.position = goal
        self.distractor.position = distractor

    def face(self, up: NDArray[np.float64]) -> None:
        """Set the objects' labels apart in the image whose upward direction is ``up``: the
        goal's above it, the distractor's below. From the side the two objects often stand
        one behind the other, and labels at the same height covered each other."""
        offset = LABEL_OFFSET * np.asarray(up, dtype=float)
        self.goal_label.position = offset
        self.distractor_label.position = -offset


def look_from(client: viser.ClientHandle, vp: Viewpoint, scene: SceneConfig) -> None:
    """Move ``client``'s camera to the observer's view ``vp`` of ``scene``."""
    target = np.array(scene.camera_target)
    # Far and narrow: the browser's perspective camera then looks almost orthographic.
    # The field of view frames about what the observer's view frames (set by looking at
    # screenshots in Chromium: half this angle framed only half of it).
    distance = 4.0
    with client.atomic():
        client.camera.fov = 2 * math.atan(scene.camera_extent / distance)
        client.camera.look_at = target
        client.camera.up_direction = vp.up
        client.camera.position = target + distance * vp.direction
