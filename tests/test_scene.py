import mujoco
import numpy as np

from legible_il.arm.xarm6 import Actuation
from legible_il.task.sampling import TaskConfig
from legible_il.task.scene import (
    OBSERVER_CAMERA,
    PHYSICS_TIMESTEP,
    SceneConfig,
    build_scene,
    place_objects,
)


def test_scene_has_table_objects_lights_and_camera():
    m = build_scene()
    assert m.opt.timestep == PHYSICS_TIMESTEP == 0.002
    for body in ("table", "goal", "distractor", "link6"):
        assert m.body(body).id > 0
    assert m.nlight >= 2
    assert (
        m.cam_projection[m.camera(OBSERVER_CAMERA).id] == mujoco.mjtProjection.mjPROJ_ORTHOGRAPHIC
    )
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    assert d.ncon == 0  # the arm at home touches neither table nor itself


def test_objects_are_the_same_shape_and_size_and_colour_by_default():
    m = build_scene()
    g, dis = m.geom("goal"), m.geom("distractor")
    np.testing.assert_array_equal(g.size, dis.size)
    assert g.type == dis.type
    np.testing.assert_array_equal(m.mat_rgba[g.matid], m.mat_rgba[dis.matid])
    other = build_scene(scene=SceneConfig(goal_rgba=(0, 1, 0, 1)))
    assert not np.allclose(
        other.mat_rgba[other.geom("goal").matid], other.mat_rgba[other.geom("distractor").matid]
    )


def test_place_objects_moves_reach_points_and_objects_stand_on_table():
    task = TaskConfig()
    m = build_scene(task)
    d = mujoco.MjData(m)
    place_objects(m, d, [0.5, 0.1, task.object_height], [0.4, -0.1, task.object_height])
    mujoco.mj_forward(m, d)
    np.testing.assert_allclose(d.body("goal").xpos, [0.5, 0.1, task.object_height])
    # The cylinder's bottom is on the table surface z = 0.
    bottom = d.geom("goal").xpos[2] - m.geom("goal").size[1]
    assert abs(bottom) < 1e-9
    # Objects do not collide, so reaching them never pushes them.
    assert m.geom("goal").contype == 0 and m.geom("goal").conaffinity == 0


def test_torque_scene_builds():
    m = build_scene(actuation=Actuation.TORQUE)
    assert m.nu == 6 and all(m.actuator_biastype == mujoco.mjtBias.mjBIAS_AFFINE)
