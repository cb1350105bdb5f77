"""The reward SAC learns from: Eq. 1 in the episode's viewpoint projection, plus shaping."""

from dataclasses import replace
from pathlib import Path

import gymnasium as gym
import mujoco
import numpy as np
import pytest

from legible_il.arm.xarm6 import Actuation
from legible_il.rl.config import RLTrainConfig, ShapingConfig, ShapingFlags
from legible_il.rl.reward import ShapedReward
from legible_il.rl.train import build_model, make_env, make_vec_env
from legible_il.task.env import LegibleReachEnv
from legible_il.task.reward import legibility_reward
from legible_il.task.sampling import Scene
from legible_il.task.simulation import Simulation, SimulationConfig
from legible_il.task.viewpoint import Viewpoint
from legible_il.task.views import TOP, ViewsConfig

GOAL = np.array([0.50, 0.12, 0.05])
DISTRACTOR = np.array([0.45, -0.02, 0.05])


def _eq1_from_obs(sim: Simulation, obs: np.ndarray, view: Viewpoint) -> float:
    """Eq. 1 recomputed from a stored observation (flange rotation by forward kinematics of
    the observed joints: the simulation brings its kinematics up to them after each step)."""
    sim.data.qpos[:] = obs[:6]
    mujoco.mj_forward(sim.model, sim.data)
    return legibility_reward(obs[12:15], sim.ee_rot, obs[15:18], obs[18:21], view).reward


def test_replay_buffer_rewards_are_eq1_in_the_episode_viewpoint_projection(tmp_path):
    cfg = RLTrainConfig(
        output=tmp_path,
        algo="sac",
        offsets=False,  # the raw observation, whose layout this test reads
        n_envs=2,
        hidden=(8,),
        learning_starts=10_000,
        reward="paper",
    )
    env = make_vec_env(cfg, 3)
    model = build_model(cfg, env)
    model.learn(600)  # random torques only (before learning_starts), stored as SAC stores them
    buf = model.replay_buffer
    n = buf.pos
    next_obs = buf.next_observations[:n].reshape(-1, 24)
    rewards = buf.rewards[:n].reshape(-1)
    sim = Simulation.build(SimulationConfig(actuation=Actuation.TORQUE))
    views = {"top": Viewpoint.top(), "side": Viewpoint.side()}
    seen, other_differs = set(), 0
    for obs, r in zip(next_obs, rewards, strict=True):
        name = min(views, key=lambda k: np.linalg.norm(views[k].encoding() - obs[21:24]))
        seen.add(name)
        assert r == pytest.approx(_eq1_from_obs(sim, obs, views[name]), abs=1e-4)
        other = views["side" if name == "top" else "top"]
        other_differs += abs(r - _eq1_from_obs(sim, obs, other)) > 1e-3
    sim.close()
    env.close()
    assert seen == {"top", "side"}  # viewpoints drawn per episode, both trained on
    assert other_differs > 0.9 * len(rewards)  # the projection changes the reward


def test_shaping_adds_exactly_its_terms():
    shaping = ShapingConfig(reach3d=2.0, success_bonus=5.0, action_cost=0.5, precision=3.0)
    plain = LegibleReachEnv(actuation="torque")
    shaped = ShapedReward(LegibleReachEnv(actuation="torque"), shaping)
    scene = Scene(GOAL, DISTRACTOR, Viewpoint.side())
    plain.reset(options={"scene": scene})
    shaped.reset(options={"scene": scene})
    action = np.array([0.3, -0.2, 0.1, 0.0, 0.5, -0.4], np.float32)
    for _ in range(5):
        _, r0, *_ = plain.step(action)
        _, r1, _, _, info = shaped.step(action)
        d3 = np.linalg.norm(info["ee_pos"] - GOAL)
        expected = r0 - 2.0 * d3 - 0.5 * float(np.mean(action.astype(float) ** 2))
        expected -= 3.0 * (1 - np.exp(-d3 / 0.02))
        assert r1 == pytest.approx(expected, abs=1e-9)
        assert info["shaping"]["success_bonus"] == 0.0  # not at the goal yet
    plain.close()
    shaped.close()


def test_speed_cost_charges_flange_speed_above_the_limit_only():
    shaping = ShapingConfig(speed_cost=2.0, speed_limit=0.3)
    env = ShapedReward(LegibleReachEnv(actuation="torque"), shaping)
    _, info = env.reset(options={"scene": Scene(GOAL, DISTRACTOR, Viewpoint.top())})
    last = info["ee_pos"]
    charged = 0
    for _ in range(12):  # a hard shove: the flange soon moves faster than 0.3 m/s
        _, _, _, _, info = env.step(np.array([0.0, 0.6, -0.6, 0.0, 0.5, 0.0], np.float32))
        speed = np.linalg.norm(info["ee_pos"] - last) * 30.0
        last = info["ee_pos"]
        assert info["shaping"]["speed_cost"] == pytest.approx(-2.0 * max(0.0, speed - 0.3))
        charged += speed > 0.3
    assert 0 < charged < 12  # slow at first (free), then fast (charged)
    env.close()


def test_potential_shaping_telescopes_to_the_potential_at_the_ends():
    """Ng et al.'s shaping: the discounted sum of the added terms over an episode is
    gamma^T P(s_T) - P(s_0), whatever the path, so it pays for no particular speed."""
    shaping = ShapingConfig(reach3d=2.0, precision=3.0, potential=True)
    env = ShapedReward(LegibleReachEnv(actuation="torque"), shaping, gamma=0.9)
    _, info = env.reset(options={"scene": Scene(GOAL, DISTRACTOR, Viewpoint.top())})

    def potential(ee) -> float:
        d = float(np.linalg.norm(ee - GOAL))
        return -(2.0 * d + 3.0 * (1 - np.exp(-d / 0.02)))

    start, total = potential(info["ee_pos"]), 0.0
    rng = np.random.default_rng(0)
    for t in range(20):
        _, _, _, _, info = env.step(rng.uniform(-0.5, 0.5, 6).astype(np.float32))
        total += 0.9**t * (info["shaping"]["reach3d"] + info["shaping"]["precision"])
    assert total == pytest.approx(0.9**20 * potential(info["ee_pos"]) - start, abs=1e-9)
    env.close()


def test_success_bonus_on_the_step_that_reaches_the_goal():
    env = ShapedReward(LegibleReachEnv(actuation="torque"), ShapingConfig(success_bonus=7.0))
    env.reset(options={"scene": Scene(GOAL, DISTRACTOR, Viewpoint.top())})
    base = env.unwrapped
    assert isinstance(base, LegibleReachEnv)
    # Put the goal where the flange is: the next step succeeds.
    ee = base.sim.ee_pos
    env.reset(options={"scene": Scene(ee, DISTRACTOR, Viewpoint.top())})
    _, r, terminated, _, info = env.step(np.zeros(6, np.float32))
    assert terminated and info["is_success"]
    assert r == pytest.approx(info["reward_terms"].reward + 7.0)


def test_the_paper_preset_passes_eq1_through(tmp_path: Path):
    env = make_env(RLTrainConfig(output=tmp_path, views=ViewsConfig((TOP,)), reward="paper"))
    env.reset(seed=1)
    _, r, _, _, info = env.step(np.full(6, 0.2, np.float32))
    assert r == info["reward_terms"].reward
    assert all(v == 0.0 for v in info["shaping"].values())
    env.close()


def test_torque_scale_commands_that_fraction_of_the_effort_limits(tmp_path: Path):
    from legible_il.rl.reward import ScaledTorque

    scene = Scene(GOAL, DISTRACTOR, Viewpoint.top())
    full = LegibleReachEnv(actuation="torque")
    scaled = make_env(RLTrainConfig(output=tmp_path, torque_scale=0.2))
    assert isinstance(scaled.env, ScaledTorque)
    full.reset(options={"scene": scene})
    scaled.reset(options={"scene": scene})
    a = np.array([0.5, -1.0, 0.25, 0.0, 1.0, -0.5], np.float32)
    for _ in range(3):
        full.step(0.2 * a)
        scaled.step(a)
    np.testing.assert_allclose(scaled.unwrapped.sim.qpos, full.sim.qpos, atol=1e-9)  # type: ignore[attr-defined]
    full.close()
    scaled.close()


def test_the_default_reward_is_the_variant_that_meets_the_bar(tmp_path: Path):
    """The shortest command trains the measured winner; flags override single terms."""
    cfg = RLTrainConfig(output=tmp_path)
    assert cfg.reward_terms() == ShapingConfig(
        reach3d=10.0,
        success_bonus=30.0,
        precision=5.0,
        potential=True,
        sure=30.0,
        distractor_ramp=20_000,
    )
    assert cfg.updates_per_step == 1.0
    assert RLTrainConfig(output=tmp_path, reward="paper").reward_terms() == ShapingConfig()
    assert RLTrainConfig(output=tmp_path, reward="legible").reward_terms() == ShapingConfig(
        reach3d=10.0, success_bonus=30.0, precision=5.0, potential=True
    )
    tuned = RLTrainConfig(output=tmp_path, shaping=ShapingFlags(success_bonus=5.0, potential=False))
    assert tuned.reward_terms() == ShapingConfig(
        reach3d=10.0,
        success_bonus=5.0,
        precision=5.0,
        potential=False,
        sure=30.0,
        distractor_ramp=20_000,
    )
    env = make_env(cfg)
    assert env.shaping == cfg.reward_terms()
    env.close()


def test_rl_train_flags_parse_into_presets_and_overrides(tmp_path: Path):
    import tyro

    from legible_il.cli import command_type

    args = ["rl", "train", "--output", str(tmp_path), "--reward", "paper", "--reach3d", "2"]
    cmd = tyro.cli(command_type(), args=args)
    assert isinstance(cmd, RLTrainConfig)
    assert cmd.reward_terms() == ShapingConfig(reach3d=2.0)


class _PathReplay(gym.Env):
    """Plays a given flange path, one sample a step, with LegibleReach's info keys and no
    reward of its own: the belief term's arithmetic on hand-made paths."""

    observation_space = gym.spaces.Box(-1.0, 1.0, (1,), np.float32)
    action_space = gym.spaces.Box(-1.0, 1.0, (1,), np.float32)

    def __init__(self, path: np.ndarray, view: Viewpoint) -> None:
        self.path, self.scene = path, Scene(GOAL, DISTRACTOR, view)
        self.t = 0

    def _info(self) -> dict:
        ee = self.path[self.t]
        return {
            "ee_pos": ee.copy(),
            "goal": GOAL.copy(),
            "distractor": DISTRACTOR.copy(),
            "is_success": bool(np.linalg.norm(ee - GOAL) <= 0.03),
        }

    def reset(self, *, seed=None, options=None):
        self.t = 0
        return np.zeros(1, np.float32), self._info()

    def step(self, action):
        self.t += 1
        info = self._info()
        return np.zeros(1, np.float32), 0.0, info["is_success"], False, info


START = np.array([0.20, 0.0, 0.30])


def _shaped_total(path: np.ndarray, view: Viewpoint, shaping: ShapingConfig) -> list[float]:
    """The added reward of each step of ``path`` played in ``view``."""
    env = ShapedReward(_PathReplay(path, view), shaping)
    env.reset()
    out = []
    for _ in range(len(path) - 1):
        _, r, terminated, _, _ = env.step(np.zeros(1, np.float32))
        out.append(r)
        if terminated:
            break
    return out


def _belief_total(path: np.ndarray, view: Viewpoint, weight: float = 10.0) -> float:
    return sum(_shaped_total(path, view, ShapingConfig(belief=weight)))


def _sure_total(path: np.ndarray, view: Viewpoint) -> list[float]:
    return _shaped_total(path, view, ShapingConfig(sure=10.0))


def _line(a: np.ndarray, b: np.ndarray, n: int) -> np.ndarray:
    return a + np.linspace(0.0, 1.0, n)[:, None] * (b - a)


def test_belief_pays_at_most_its_weight_and_not_for_pace():
    straight = _line(START, GOAL, 40)
    total = _belief_total(straight, Viewpoint.top())
    assert 0.0 < total < 10.0
    # The same path sampled four times as densely (played four times slower): the same pay.
    slow = _line(START, GOAL, 157)
    assert _belief_total(slow, Viewpoint.top()) == pytest.approx(total, rel=0.02)


def test_belief_pays_for_being_read_early_in_the_told_view():
    view = Viewpoint.top()
    # Away from the distractor in the top image first (y up, the distractor is at -0.02),
    # then to the goal: the top observer is sure of the goal sooner.
    legible = _aside(np.array([0.12, 0.16, 0.0]))
    straight = _line(START, GOAL, 40)
    assert _belief_total(legible, view) > _belief_total(straight, view) + 0.5
    # A lift, which only the side observer sees, is nothing to the top observer.
    lifted = _aside(np.array([0.12, 0.05, 0.12]))
    assert _belief_total(lifted, view) < _belief_total(legible, view)


def test_belief_earns_nothing_for_going_back_and_forth():
    mid = START + 0.5 * (GOAL - START)
    once = np.concatenate([_line(START, mid, 20), _line(mid, GOAL, 21)[1:]])
    dithered = np.concatenate(
        [_line(START, mid, 20), _line(mid, START, 20)[1:], _line(START, mid, 20)[1:], once[20:]]
    )
    view = Viewpoint.side()
    assert _belief_total(dithered, view) == pytest.approx(_belief_total(once, view), abs=1e-9)


def _aside(view_offset: np.ndarray) -> np.ndarray:
    aside = START + view_offset
    return np.concatenate([_line(START, aside, 20), _line(aside, GOAL, 21)[1:]])


def test_sure_pays_once_and_more_the_earlier_along_the_path():
    view = Viewpoint.top()
    straight = _sure_total(_line(START, GOAL, 40), view)
    legible = _sure_total(_aside(np.array([0.12, 0.16, 0.0])), view)
    for paid in (straight, legible):
        assert sum(r > 0 for r in paid) == 1  # once: the observer answers once
    assert sum(legible) > sum(straight) + 1.0
    assert 0.0 < sum(straight) < 10.0 and sum(legible) < 10.0
    # Four times the samples along the same path (played slower): the same pay, to within
    # the coarser path's step (one 39th of the way, 10 / 39 of pay).
    slow = _sure_total(_line(START, GOAL, 157), view)
    assert sum(slow) == pytest.approx(sum(straight), abs=10.0 / 39)


def test_sure_pays_nothing_once_the_observer_is_sure_of_the_distractor():
    view = Viewpoint.top()
    # Straight at the distractor first (the observer is sure of it), then to the goal.
    misleading = np.concatenate([_line(START, DISTRACTOR, 30), _line(DISTRACTOR, GOAL, 20)[1:]])
    assert sum(_sure_total(misleading, view)) == 0.0


def test_the_observer_preset_adds_the_sure_term(tmp_path: Path):
    cfg = RLTrainConfig(output=tmp_path, reward="observer")
    assert cfg.reward_terms().sure > 0.0
    assert cfg.reward_terms().reach3d == RLTrainConfig(output=tmp_path).reward_terms().reach3d


def test_the_default_preset_is_observer_with_the_distractor_term_ramped_in(tmp_path: Path):
    default = RLTrainConfig(output=tmp_path).reward_terms()
    observer = RLTrainConfig(output=tmp_path, reward="observer").reward_terms()
    assert default.distractor_ramp > 0 and observer.distractor_ramp == 0
    assert replace(default, distractor_ramp=0) == observer


def test_the_distractor_weight_scales_eq1s_distractor_term():
    """--distractor W: Eq. 1's -1 a step inside the distractor region counts W times."""
    under_the_flange = np.array([0.207, 0.0, 0.05])  # from the top, the flange starts over it
    scene = Scene(GOAL, under_the_flange, Viewpoint.top())
    env = ShapedReward(LegibleReachEnv(actuation="torque"), ShapingConfig(distractor=0.25))
    env.reset(options={"scene": scene})
    _, r, _, _, info = env.step(np.zeros(6, np.float32))
    eq1 = info["reward_terms"]
    assert eq1.distractor == -1.0  # inside the region
    assert info["shaping"]["distractor"] == pytest.approx(0.75)
    assert r == pytest.approx(eq1.reward - 0.75 * eq1.distractor)
    env.close()
    # The paper's weight adds nothing.
    plain = ShapedReward(LegibleReachEnv(actuation="torque"), ShapingConfig())
    plain.reset(options={"scene": scene})
    _, r, _, _, info = plain.step(np.zeros(6, np.float32))
    assert r == info["reward_terms"].reward and info["shaping"]["distractor"] == 0.0
    plain.close()
