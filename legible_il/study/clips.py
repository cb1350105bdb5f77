"""Study clips: the observer camera's video of a clip, and where the objects are in it.

A study clip is the raw render of the observer camera (:meth:`Simulation.render`), nothing
drawn on it: the teleop panel's overlay (the "goal" and "distractor" labels, the goal ring,
the distractor's ambiguity circle, the path) is never applied, and the goal and the
distractor are rendered in one colour (:func:`study_scene` refuses a scene where they differ).
The video is H.264 in MP4 (libopenh264, which PyAV's wheel ships), which Debian's Chromium
plays; frame ``i`` shows sample ``i`` of the clip at ``i * dt`` seconds, so the video
element's ``currentTime`` at a press is the clip time ``t_pause`` of Eq. 3.
"""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from legible_il.task.scene import SceneConfig
from legible_il.task.viewpoint import Viewpoint

if TYPE_CHECKING:
    from legible_il.task.sampling import TaskConfig
    from legible_il.task.simulation import Simulation

__all__ = ["CODEC", "object_boxes", "pixel", "render_clip", "study_scene"]

CODEC = "libopenh264"
"""H.264 through OpenH264: in PyAV's wheel, and played by Debian's Chromium."""


def study_scene(scene: SceneConfig | None = None) -> SceneConfig:
    """The scene looks of every study clip: the default ones, checked to show the goal and
    the distractor alike.

    Raises:
        ValueError: when the two objects would differ in colour.
    """
    scene = scene or SceneConfig()
    if tuple(scene.goal_rgba) != tuple(scene.distractor_rgba):
        raise ValueError(
            f"a study clip must show the goal and the distractor alike; goal_rgba "
            f"{scene.goal_rgba} differs from distractor_rgba {scene.distractor_rgba}"
        )
    return scene


def pixel(
    points: ArrayLike, viewpoint: Viewpoint, scene: SceneConfig, width: int, height: int
) -> NDArray[np.float64]:
    """Pixel coordinates (x right, y down, pixel centres at +0.5) of world points (..., 3) in
    the observer camera's render (orthographic, ``scene.camera_extent`` metres high)."""
    scale = height / scene.camera_extent
    d = np.asarray(points, dtype=float) - np.asarray(scene.camera_target)
    x = width / 2 + scale * (d @ viewpoint.right)
    y = height / 2 - scale * (d @ viewpoint.up)
    return np.stack([x, y], axis=-1)


def object_boxes(
    goal: ArrayLike,
    distractor: ArrayLike,
    viewpoint: Viewpoint,
    scene: SceneConfig,
    task: TaskConfig,
    width: int,
    height: int,
) -> dict[str, list[float]]:
    """Pixel boxes [x0, y0, x1, y1] of the goal's and the distractor's cylinders in the video.

    An object's position is its reach point, the centre of its top face; the cylinder
    (``task.object_radius``, ``task.object_height``) hangs below it.
    """
    angles = np.linspace(0.0, 2 * np.pi, 48, endpoint=False)
    ring = np.stack(
        [task.object_radius * np.cos(angles), task.object_radius * np.sin(angles), 0 * angles], -1
    )
    out = {}
    for name, centre in (("goal", goal), ("distractor", distractor)):
        top = np.asarray(centre, dtype=float) + ring
        bottom = top - np.array([0.0, 0.0, task.object_height])
        px = pixel(np.concatenate([top, bottom]), viewpoint, scene, width, height)
        lo, hi = px.min(axis=0), px.max(axis=0)
        out[name] = [round(float(v), 2) for v in (*lo, *hi)]
    return out


def render_clip(
    sim: Simulation,
    qpos: NDArray[np.float64],
    viewpoint: Viewpoint,
    dt: float,
    output: Path,
    width: int,
    height: int,
) -> int:
    """Render the clip's joint positions (frames, 6) from ``viewpoint`` into an MP4 at
    ``1 / dt`` frames a second; return the number of frames written.

    The objects must already be placed in ``sim`` (``sim.set_objects``).
    """
    import av
    import mujoco

    if width % 2 or height % 2:
        raise ValueError(f"H.264 needs an even width and height, got {width}x{height}")
    rate = Fraction(1.0 / dt).limit_denominator(1001)
    n = 0
    with av.open(str(output), "w", format="mp4") as container:
        stream = container.add_stream(CODEC, rate=rate)
        assert isinstance(stream, av.VideoStream)
        stream.width, stream.height, stream.pix_fmt = width, height, "yuv420p"
        # Every frame a key frame would double the size; the page fetches the whole file
        # before it plays, so seeking never matters.
        for q in qpos:
            sim.data.qpos[:6] = q
            mujoco.mj_forward(sim.model, sim.data)
            frame = av.VideoFrame.from_ndarray(sim.render(viewpoint, width, height), format="rgb24")
            for packet in stream.encode(frame):
                container.mux(packet)
            n += 1
        for packet in stream.encode():
            container.mux(packet)
    return n
