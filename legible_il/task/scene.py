"""The legible-reach scene in MuJoCo: the xArm6 on a table, a goal and a distractor, lights and
an observer camera, built in code with ``mujoco.MjSpec``.

World frame: origin at the arm's base on the table surface, x forward into the workspace,
z up, metres. The goal and the distractor are mocap bodies of the same shape and size (told
apart only by position), so a scene change needs no recompilation; their geoms do not
collide, so a reach that touches an object does not push it away.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import ArrayLike

from legible_il.arm.xarm6 import Actuation, ServoGains, xarm6_spec
from legible_il.task.sampling import TaskConfig
from legible_il.task.viewpoint import Viewpoint

__all__ = [
    "OBSERVER_CAMERA",
    "PHYSICS_TIMESTEP",
    "SceneConfig",
    "build_scene",
    "build_scene_spec",
    "place_objects",
    "point_observer_camera",
]

PHYSICS_TIMESTEP = 0.002
"""Physics at 500 Hz."""
OBSERVER_CAMERA = "observer"
"""Name of the camera that renders what the observer sees."""
GOAL_BODY, DISTRACTOR_BODY = "goal", "distractor"

RGBA = tuple[float, float, float, float]


@dataclass(frozen=True)
class SceneConfig:
    """Looks of the scene; geometry of the objects comes from :class:`TaskConfig`."""

    goal_rgba: RGBA = (0.95, 0.55, 0.10, 1.0)
    """Colour of the goal object. The same as the distractor's by default, so that an observer
    must read the motion, not the colour."""
    distractor_rgba: RGBA = (0.95, 0.55, 0.10, 1.0)
    """Colour of the distractor object."""
    table_rgba: RGBA = (0.55, 0.42, 0.30, 1.0)
    """Colour of the table top."""
    table_size: tuple[float, float] = (1.2, 1.2)
    """Table top extent in x and y, m; the base stands 0.3 m from its back edge."""
    camera_target: tuple[float, float, float] = (0.36, 0.0, 0.2)
    """Point the observer camera looks at: the middle of the working area, m."""
    camera_distance: float = 2.0
    """Distance of the observer camera from its target, m (orthographic: it sets no scale)."""
    camera_extent: float = 1.0
    """Height of the orthographic observer view, m."""
    fast_rendering: bool = True
    """No shadows, reflections or offscreen multisampling: about 10 ms a frame on a CPU."""


def build_scene_spec(
    task: TaskConfig | None = None,
    scene: SceneConfig | None = None,
    actuation: Actuation = Actuation.POSITION,
    gains: ServoGains | None = None,
    gravity_compensation: bool = True,
) -> mujoco.MjSpec:
    """The whole scene as a spec (for callers that add to it before compiling)."""
    task = task or TaskConfig()
    scene = scene or SceneConfig()
    spec = xarm6_spec(actuation, gains, gravity_compensation)
    spec.modelname = "legible_reach"
    spec.option.timestep = PHYSICS_TIMESTEP
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 960
    spec.visual.map.znear = 0.01
    spec.stat.center = np.array(scene.camera_target)
    spec.stat.extent = 1.0
    if scene.fast_rendering:
        spec.visual.quality.offsamples = 0
        spec.visual.quality.shadowsize = 0

    world = spec.worldbody
    tex = spec.add_texture(
        name="floor",
        type=mujoco.mjtTexture.mjTEXTURE_2D,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
        rgb1=(0.82, 0.84, 0.86),
        rgb2=(0.74, 0.76, 0.78),
        width=256,
        height=256,
    )
    spec.add_material(name="floor", texrepeat=(8, 8), reflectance=0.0).textures[
        mujoco.mjtTextureRole.mjTEXROLE_RGB
    ] = tex.name
    spec.add_texture(
        name="sky",
        type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT,
        rgb1=(0.93, 0.95, 0.98),
        rgb2=(0.78, 0.82, 0.88),
        width=64,
        height=64,
    )
    # Matte surfaces: a top-down view otherwise washes out in the headlight's highlight.
    for name, rgba in (
        ("table", scene.table_rgba),
        ("goal", scene.goal_rgba),
        ("distractor", scene.distractor_rgba),
    ):
        spec.add_material(name=name, rgba=rgba, specular=0.05, shininess=0.1)
    table_h = 0.75
    sx, sy = scene.table_size
    world.add_geom(
        name="floor",
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=(3, 3, 0.05),
        pos=(0, 0, -table_h),
        material="floor",
        contype=0,
        conaffinity=0,
    )
    table = world.add_body(name="table", pos=(sx / 2 - 0.3, 0, 0))
    table.add_geom(
        name="table_top",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=(sx / 2, sy / 2, 0.02),
        pos=(0, 0, -0.02),
        material="table",
    )
    for i, (lx, ly) in enumerate([(1, 1), (1, -1), (-1, 1), (-1, -1)]):
        table.add_geom(
            name=f"table_leg{i}",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=(0.03, 0.03, table_h / 2),
            pos=(lx * (sx / 2 - 0.05), ly * (sy / 2 - 0.05), -table_h / 2 - 0.02),
            rgba=(0.35, 0.27, 0.2, 1),
            contype=0,
            conaffinity=0,
        )
    spec.add_exclude(bodyname1="table", bodyname2="link_base")

    r, h = task.object_radius, task.object_height
    for name in (GOAL_BODY, DISTRACTOR_BODY):
        body = world.add_body(name=name, mocap=True, pos=(0.45, 0, h))
        # The body frame is the reach point (top-face centre); the cylinder hangs below it.
        body.add_geom(
            name=name,
            type=mujoco.mjtGeom.mjGEOM_CYLINDER,
            size=(r, h / 2, 0),
            pos=(0, 0, -h / 2),
            material=name,
            contype=0,
            conaffinity=0,
        )

    world.add_light(
        name="key",
        pos=(0.6, -0.8, 2.0),
        dir=(-0.3, 0.4, -1.0),
        castshadow=False,
        diffuse=(0.7, 0.7, 0.7),
        specular=(0.2, 0.2, 0.2),
    )
    world.add_light(
        name="fill",
        pos=(-0.5, 0.8, 1.5),
        dir=(0.5, -0.5, -1.0),
        castshadow=False,
        diffuse=(0.4, 0.4, 0.4),
        specular=(0.0, 0.0, 0.0),
    )
    spec.visual.headlight.ambient = np.full(3, 0.3, dtype=np.float32)
    spec.visual.headlight.diffuse = np.full(3, 0.25, dtype=np.float32)
    spec.visual.headlight.specular = np.zeros(3, dtype=np.float32)

    cam = world.add_camera(name=OBSERVER_CAMERA)
    cam.proj = mujoco.mjtProjection.mjPROJ_ORTHOGRAPHIC
    cam.fovy = scene.camera_extent  # for orthographic cameras, the view height in metres
    _set_camera(cam, Viewpoint.side(), scene)
    return spec


def _set_camera(cam: mujoco.MjsCamera, viewpoint: Viewpoint, scene: SceneConfig) -> None:
    pos, xyaxes = viewpoint.camera_pose(scene.camera_target, scene.camera_distance)
    cam.pos = pos
    cam.quat = _xyaxes_to_quat(xyaxes)


def _xyaxes_to_quat(xyaxes: np.ndarray) -> np.ndarray:
    x, y = xyaxes[:3], xyaxes[3:]
    mat = np.column_stack([x, y, np.cross(x, y)])
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, mat.reshape(-1))
    return quat


def build_scene(
    task: TaskConfig | None = None,
    scene: SceneConfig | None = None,
    actuation: Actuation = Actuation.POSITION,
    gains: ServoGains | None = None,
    gravity_compensation: bool = True,
) -> mujoco.MjModel:
    """The compiled scene."""
    return build_scene_spec(task, scene, actuation, gains, gravity_compensation).compile()


def place_objects(
    model: mujoco.MjModel, data: mujoco.MjData, goal: ArrayLike, distractor: ArrayLike
) -> None:
    """Move the goal and the distractor (their reach points) without recompiling."""
    for name, pos in ((GOAL_BODY, goal), (DISTRACTOR_BODY, distractor)):
        data.mocap_pos[model.body(name).mocapid[0]] = np.asarray(pos, dtype=float)


def point_observer_camera(
    model: mujoco.MjModel, viewpoint: Viewpoint, scene: SceneConfig | None = None
) -> None:
    """Place the observer camera for ``viewpoint`` on a compiled model."""
    scene = scene or SceneConfig()
    pos, xyaxes = viewpoint.camera_pose(scene.camera_target, scene.camera_distance)
    cam = model.camera(OBSERVER_CAMERA)
    cam.pos[:] = pos
    cam.quat[:] = _xyaxes_to_quat(xyaxes)
