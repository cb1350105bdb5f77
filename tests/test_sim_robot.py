import numpy as np
import pytest
from lerobot.robots.config import RobotConfig
from lerobot.utils.errors import DeviceNotConnectedError

from legible_il.robots.check import check_robot
from legible_il.robots.sim import ROBOT_TYPE, SimCameraConfig, XArm6Sim, XArm6SimConfig
from legible_il.task.viewpoint import Viewpoint


def test_config_is_registered_with_lerobot():
    assert RobotConfig.get_choice_class(ROBOT_TYPE) is XArm6SimConfig
    assert XArm6SimConfig().type == ROBOT_TYPE


@pytest.mark.parametrize("actuation", ["position", "torque"])
def test_sim_passes_the_robot_contract(actuation, tmp_path):
    check_robot(XArm6Sim(XArm6SimConfig(actuation=actuation, calibration_dir=tmp_path)))


def test_sim_with_camera_passes_the_contract(tmp_path):
    cams = {"observer": SimCameraConfig(viewpoint="top", width=64, height=48)}
    check_robot(XArm6Sim(XArm6SimConfig(cameras=cams, calibration_dir=tmp_path)))


def test_features_need_no_connection(tmp_path):
    robot = XArm6Sim(XArm6SimConfig(calibration_dir=tmp_path))
    assert "joint1.pos" in robot.observation_features
    assert list(robot.action_features) == [f"joint{i}.pos" for i in range(1, 7)]
    with pytest.raises(DeviceNotConnectedError):
        robot.get_observation()


def test_send_action_moves_the_arm_at_the_control_rate(tmp_path):
    robot = XArm6Sim(XArm6SimConfig(control_hz=30, calibration_dir=tmp_path))
    robot.connect()
    try:
        target = {f"joint{i}.pos": 0.0 for i in range(1, 7)} | {"joint2.pos": 0.4}
        for _ in range(45):
            robot.send_action(target)
        obs = robot.get_observation()
        assert obs["joint2.pos"] == pytest.approx(0.4, abs=0.01)
        assert robot.sim.time == pytest.approx(1.5, abs=1e-9)
        # The flange moved with the shoulder, from its home position (0.207, 0, 0.112).
        assert abs(obs["ee.x"] - 0.207) + abs(obs["ee.z"] - 0.112) > 0.05
    finally:
        robot.disconnect()


def test_scene_sampling_is_seeded(tmp_path):
    scenes = []
    for _ in range(2):
        robot = XArm6Sim(XArm6SimConfig(seed=5, calibration_dir=tmp_path))
        robot.connect()
        scene = robot.sample_scene(Viewpoint.side())
        robot.set_scene(scene.goal, scene.distractor)
        np.testing.assert_allclose(robot.sim.goal, scene.goal)
        scenes.append(scene.objects)
        robot.disconnect()
    np.testing.assert_array_equal(*scenes)


def test_auto_scene_starts_a_scene_after_each_pause_and_reports_it(tmp_path):
    import time

    from legible_il.robots.sim import SCENE_FEATURES
    from legible_il.task.sampling import TaskConfig, episode_plan, sample_scene

    cams = {"observer": SimCameraConfig(viewpoint="scene", width=32, height=24)}
    cfg = XArm6SimConfig(
        auto_scene=True, new_scene_after_s=0.2, cameras=cams, calibration_dir=tmp_path
    )
    robot = XArm6Sim(cfg)
    assert list(robot.observation_features)[15 : 15 + len(SCENE_FEATURES)] == SCENE_FEATURES
    robot.connect()
    try:
        views = [Viewpoint.top(), Viewpoint.side()]
        for k in range(2):
            obs = robot.get_observation()
            # Scene k of seed 0, as legible-il generate draws it; the arm at home.
            expected = sample_scene(TaskConfig(), *episode_plan(0, k, views))
            index, scene = robot.scene
            assert index == k and scene is not None
            np.testing.assert_allclose(robot.sim.goal, expected.goal)
            assert [obs["goal.x"], obs["goal.y"]] == pytest.approx(expected.goal[:2])
            assert obs["viewpoint.elevation_deg"] == (90.0 if k == 0 else 0.0)
            assert all(obs[f"joint{i}.pos"] == 0.0 for i in range(1, 7))
            assert obs["observer"].shape == (24, 32, 3)
            target = {f"joint{i}.pos": 0.0 for i in range(1, 7)} | {"joint1.pos": 0.3}
            for _ in range(10):  # the control loop: no pause, the same scene
                robot.send_action(target)
                robot.get_observation()
            assert robot.scene[0] == k and robot.sim.qpos[0] > 0.05
            robot.send_action(target)
            time.sleep(0.25)  # LeRobot saving the episode
    finally:
        robot.disconnect()


def test_a_camera_following_the_scene_needs_auto_scene(tmp_path):
    cams = {"observer": SimCameraConfig(viewpoint="scene")}
    with pytest.raises(ValueError, match="auto_scene"):
        XArm6Sim(XArm6SimConfig(cameras=cams, calibration_dir=tmp_path))
