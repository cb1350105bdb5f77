import numpy as np
import pytest

from legible_il.demonstrator.scripted import ScriptedDemonstrator, ScriptedDemonstratorConfig
from legible_il.robots.sim import XArm6Sim, XArm6SimConfig
from legible_il.task.reward import success
from legible_il.task.sampling import TaskConfig, sample_scene
from legible_il.task.viewpoint import Viewpoint


@pytest.fixture(scope="module")
def rig(tmp_path_factory):
    cal = tmp_path_factory.mktemp("cal")
    robot = XArm6Sim(XArm6SimConfig(calibration_dir=cal))
    teleop = ScriptedDemonstrator(ScriptedDemonstratorConfig(calibration_dir=cal))
    robot.connect()
    teleop.connect()
    yield robot, teleop
    teleop.disconnect()
    robot.disconnect()


def run_episode(robot, teleop, scene):
    robot.reset()
    robot.set_scene(scene.goal, scene.distractor)
    teleop.start(scene, robot.sim.qpos)
    path = []
    for _ in range(400):
        robot.send_action(teleop.get_action())
        path.append(robot.sim.ee_pos)
        if teleop.done:
            break
    return np.array(path)


def test_demonstrator_succeeds_on_ambiguous_scenes(rig):
    robot, teleop = rig
    task = TaskConfig()
    ok, clearances = 0, []
    views = [Viewpoint.top(), Viewpoint.side(), Viewpoint(-45, 30)]
    n = 0
    for view in views:
        for seed in range(17):
            scene = sample_scene(task, view, 1000 + seed)
            path = run_episode(robot, teleop, scene)
            ok += success(path[-1], scene.goal, task.success_radius)
            proj = view.project(path[: int(0.8 * len(path))])
            clearances.append(np.linalg.norm(proj - view.project(scene.distractor), axis=1).min())
            n += 1
    assert ok / n >= 0.98
    # The executed path keeps its distance from the distractor, as the observer sees it.
    assert np.median(clearances) >= 0.06


def test_executed_motion_shows_the_papers_behaviour(rig):
    robot, teleop = rig
    task = TaskConfig(sampler="between")  # the paper's scenes: the distractor on the way
    side = sample_scene(task, Viewpoint.side(), 5)
    top = sample_scene(task, Viewpoint.top(), 5)
    side_path = run_episode(robot, teleop, side)
    top_path = run_episode(robot, teleop, top)
    # From the side it rises over the distractor; from the top it stays low and swerves.
    assert side_path[:, 2].max() > 0.14
    assert top_path[:, 2].max() < 0.125

    def lateral(path, goal):
        start = path[0]
        line = (goal - start)[:2] / np.linalg.norm((goal - start)[:2])
        rel = path[:, :2] - start[:2]
        return np.abs(rel[:, 0] * line[1] - rel[:, 1] * line[0]).max()

    assert lateral(top_path, top.goal) > 0.05
    assert lateral(side_path, side.goal) < 0.02


def test_demonstrator_contract(tmp_path):
    teleop = ScriptedDemonstrator(ScriptedDemonstratorConfig(calibration_dir=tmp_path))
    assert list(teleop.action_features) == [f"joint{i}.pos" for i in range(1, 7)]
    with pytest.raises(ConnectionError):
        teleop.get_action()
    teleop.connect()
    with pytest.raises(RuntimeError, match="start"):
        teleop.get_action()
    teleop.disconnect()


def test_demonstrator_follows_the_scenes_of_an_auto_scene_robot(tmp_path):
    robot = XArm6Sim(XArm6SimConfig(auto_scene=True, calibration_dir=tmp_path))
    teleop = ScriptedDemonstrator(ScriptedDemonstratorConfig(calibration_dir=tmp_path))
    teleop.connect()
    with pytest.raises(RuntimeError, match="auto_scene"):
        teleop.get_action()  # no such robot connected yet
    robot.connect()
    try:
        for k in range(3):
            for _ in range(400):  # LeRobot's record loop: observation, action, send
                robot.get_observation()
                robot.send_action(teleop.get_action())
                if teleop.done:
                    break
            index, scene = robot.scene
            assert index == min(k, 1) and scene is not None and teleop.done
            assert success(robot.sim.ee_pos, scene.goal, TaskConfig().success_radius)
            # Scene 1, then scene 1 again (a re-recorded episode): the arm home, a new plan.
            robot.start_scene(1)
    finally:
        robot.disconnect()
        teleop.disconnect()
