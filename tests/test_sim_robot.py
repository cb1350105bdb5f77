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


def test_auto_scene_starts_scene_k_when_lerobot_announces_episode_k(tmp_path, caplog):
    import logging

    from lerobot.utils.utils import log_say

    from legible_il.robots.sim import SCENE_FEATURES
    from legible_il.task.sampling import TaskConfig, episode_plan, sample_scene

    caplog.set_level(logging.INFO)  # lerobot-record's init_logging lets INFO through
    cams = {"observer": SimCameraConfig(viewpoint="scene", width=32, height=24)}
    robot = XArm6Sim(XArm6SimConfig(auto_scene=True, cameras=cams, calibration_dir=tmp_path))
    assert list(robot.observation_features)[15 : 15 + len(SCENE_FEATURES)] == SCENE_FEATURES
    robot.connect()
    try:
        views = [Viewpoint.top(), Viewpoint.side()]
        target = {f"joint{i}.pos": 0.0 for i in range(1, 7)} | {"joint1.pos": 0.3}
        for k in range(2):
            # What lerobot-record does before each episode; no pause after the last action:
            # without a camera, LeRobot saves an episode in 0.05 s.
            log_say(f"Recording episode {k}", play_sounds=False)
            obs = robot.get_observation()
            # Scene k of seed 0, as legible-il generate draws it; the arm at home.
            expected = sample_scene(TaskConfig(), *episode_plan(0, k, views))
            index, scene = robot.scene
            assert index == k and scene is not None and robot.scene_starts == k + 1
            np.testing.assert_allclose(robot.sim.goal, expected.goal)
            assert [obs["goal.x"], obs["goal.y"]] == pytest.approx(expected.goal[:2])
            assert obs["viewpoint.elevation_deg"] == (90.0 if k == 0 else 0.0)
            assert all(obs[f"joint{i}.pos"] == 0.0 for i in range(1, 7))
            assert obs["observer"].shape == (24, 32, 3)
            for _ in range(10):  # the control loop, then LeRobot's other words: one scene
                robot.send_action(target)
                robot.get_observation()
            log_say("Reset the environment", play_sounds=False)
            logging.getLogger("elsewhere").info("Recording episode 7")  # not LeRobot's loop
            robot.get_observation()
            assert robot.scene == (k, scene) and robot.sim.qpos[0] > 0.05
        # A re-recorded episode starts its scene again, under the same index.
        log_say("Recording episode 1", play_sounds=False)
        robot.get_observation()
        assert robot.scene[0] == 1 and robot.scene_starts == 3 and robot.sim.qpos[0] == 0.0
        # A resumed recording goes on from the dataset's episode count.
        log_say("Recording episode 5", play_sounds=False)
        robot.get_observation()
        expected = sample_scene(TaskConfig(), *episode_plan(0, 5, views))
        np.testing.assert_allclose(robot.sim.goal, expected.goal)
        # A loop of one's own starts the next scene itself.
        assert robot.start_scene() is robot.scene[1] and robot.scene[0] == 6
    finally:
        robot.disconnect()
    # Disconnected, it no longer listens.
    assert not any(isinstance(h, type(robot._listener)) for h in logging.getLogger().handlers)


def test_a_robot_without_auto_scene_starts_no_scene(tmp_path):
    robot = XArm6Sim(XArm6SimConfig(calibration_dir=tmp_path))
    robot.connect()
    try:
        with pytest.raises(RuntimeError, match="auto_scene=True"):
            robot.start_scene()
    finally:
        robot.disconnect()


def test_a_camera_following_the_scene_needs_auto_scene(tmp_path):
    cams = {"observer": SimCameraConfig(viewpoint="scene")}
    with pytest.raises(ValueError, match="auto_scene"):
        XArm6Sim(XArm6SimConfig(cameras=cams, calibration_dir=tmp_path))
