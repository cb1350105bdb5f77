import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from legible_il.arm.xarm6 import EFFORT_LIMITS
from legible_il.task.env import ENV_ID, OBS_SIZE, LegibleReachEnv, register_envs
from legible_il.task.reward import legibility_reward
from legible_il.task.sampling import Scene
from legible_il.task.viewpoint import Viewpoint


@pytest.mark.filterwarnings("ignore::UserWarning")
@pytest.mark.parametrize("actuation", ["torque", "position"])
def test_passes_gymnasium_check_env(actuation):
    env = LegibleReachEnv(actuation=actuation, render_mode="rgb_array", width=64, height=48)
    check_env(env)
    env.close()


def test_registered_explicitly():
    register_envs()
    register_envs()  # idempotent
    env = gym.make(ENV_ID, actuation="torque", viewpoints=["side"])
    obs, info = env.reset(seed=0)
    assert obs.shape == (OBS_SIZE,) and info["viewpoint"] == "side"
    env.close()


def test_observation_layout_and_viewpoint_sampling():
    env = LegibleReachEnv(viewpoints=["top", "side"])
    seen = set()
    for seed in range(12):
        obs, info = env.reset(seed=seed)
        np.testing.assert_allclose(obs[12:15], env.sim.ee_pos, atol=1e-6)
        np.testing.assert_allclose(obs[15:18], info["goal"], atol=1e-6)
        np.testing.assert_allclose(obs[18:21], info["distractor"], atol=1e-6)
        np.testing.assert_allclose(obs[21:24], Viewpoint.parse(info["viewpoint"]).encoding())
        seen.add(info["viewpoint"])
    assert seen == {"top", "side"}


def test_random_views_come_from_the_view_region_and_follow_the_seed():
    env = LegibleReachEnv(viewpoints=["random"], view_region="-120:-60,20:70")
    views = []
    for seed in range(6):
        obs, info = env.reset(seed=seed)
        vp = Viewpoint.parse(info["viewpoint"])
        assert -120 <= vp.azimuth <= -60 and 20 <= vp.elevation <= 70
        np.testing.assert_allclose(obs[21:24], vp.encoding(), atol=1e-6)
        views.append(info["viewpoint"])
    assert len(set(views)) == 6
    assert env.reset(seed=2)[1]["viewpoint"] == views[2]
    env.close()


def test_reward_is_eq_1_in_the_episode_projection():
    env = LegibleReachEnv(actuation="torque", viewpoints=["-30,40"])
    env.reset(seed=3)
    assert env.scene is not None
    for _ in range(5):
        _, reward, _, _, info = env.step(env.action_space.sample())
        expected = legibility_reward(
            env.sim.ee_pos,
            env.sim.ee_rot,
            env.scene.goal,
            env.scene.distractor,
            Viewpoint(-30, 40),
            env.reward_cfg,
        )
        assert reward == pytest.approx(expected.reward)
        assert info["reward_terms"].d_goal == pytest.approx(expected.d_goal)


def test_torque_action_is_scaled_by_effort_limits():
    env = LegibleReachEnv(actuation="torque")
    env.reset(seed=0)
    env.step(np.array([0.5, -1.0, 0.0, 0.0, 0.0, 1.0], dtype=np.float32))
    np.testing.assert_allclose(env.sim.data.ctrl, [25.0, -50.0, 0, 0, 0, 20.0])
    assert EFFORT_LIMITS[0] == 50.0


def test_terminates_on_success_and_truncates_at_the_time_limit():
    env = LegibleReachEnv(actuation="position", viewpoints=["top"], episode_seconds=1.0)
    env.reset(seed=0)
    home = env.sim.qpos
    steps, truncated = 0, False
    while not truncated:
        _, _, terminated, truncated, info = env.step(home.astype(np.float32))
        steps += 1
        assert not terminated and not info["is_success"]
    assert steps == 30
    # A goal placed at the flange is reached at once.
    scene = Scene(
        goal=env.sim.ee_pos, distractor=np.array([0.5, 0.2, 0.05]), viewpoint=Viewpoint.top()
    )
    env.reset(seed=0, options={"scene": scene})
    _, _, terminated, _, info = env.step(home.astype(np.float32))
    assert terminated and info["is_success"]


def test_deterministic_under_a_seed():
    def run():
        env = LegibleReachEnv(actuation="torque")
        obs, _ = env.reset(seed=11)
        env.action_space.seed(11)
        out = [obs]
        for _ in range(10):
            out.append(env.step(env.action_space.sample())[0])
        return np.stack(out)

    np.testing.assert_array_equal(run(), run())


def test_renders_from_the_observer():
    env = LegibleReachEnv(render_mode="rgb_array", viewpoints=["top"], width=80, height=60)
    env.reset(seed=0)
    frame = env.render()
    assert frame is not None and frame.shape == (60, 80, 3) and frame.std() > 10
