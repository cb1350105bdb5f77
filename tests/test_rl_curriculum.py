"""The distractor curriculum: Eq. 1's distractor term held at 0 until validation reaches the
bar, then ramped to its weight, with the replay buffer's rewards re-weighted as it grows."""

import itertools
import json

import numpy as np
import pytest
from helpers.rl import home_scene, tiny
from stable_baselines3.common.callbacks import BaseCallback, CallbackList

from legible_il.errors import UserError
from legible_il.rl.config import ShapingFlags
from legible_il.rl.curriculum import DistractorRamp
from legible_il.rl.export import export_policy
from legible_il.rl.train import build_model, make_env, make_vec_env, train
from legible_il.rl.validation import Validation


class _Collected(BaseCallback):
    """Each step's rewards less the distractor term at the weight they were paid at (before
    the ramp's callback re-weights them), and begins ``ramp`` at ``begin_at``."""

    def __init__(self, ramp: DistractorRamp, begin_at: int) -> None:
        super().__init__()
        self.ramp, self.begin_at = ramp, begin_at
        self.base: list[np.ndarray] = []
        self.weights: list[float] = []

    def _on_step(self) -> bool:
        w = self.training_env.get_attr("distractor_weight")[0]
        terms = np.array([i["reward_terms"].distractor for i in self.locals["infos"]])
        self.base.append(self.locals["rewards"] - w * terms)
        self.weights.append(w)
        if self.num_timesteps >= self.begin_at:
            self.ramp.begin(self.begin_at)
        return True


def test_the_weight_is_zero_until_begun_then_grows_linearly():
    ramp = DistractorRamp(target=0.8, steps=100)
    assert ramp.weight(10_000) == 0.0 and not ramp.complete(10_000)
    ramp.start = 500
    assert ramp.weight(500) == 0.0 and ramp.weight(550) == pytest.approx(0.4)
    assert ramp.weight(600) == ramp.weight(10_000) == pytest.approx(0.8)
    assert not ramp.complete(599) and ramp.complete(600)
    with pytest.raises(ValueError, match="at least one step"):
        DistractorRamp(1.0, 0)


def test_every_stored_reward_is_valued_at_the_weight_of_the_moment(tmp_path):
    # Random actions only (no learning: the buffer is what is tested), some into the region.
    cfg = tiny(tmp_path / "run", n_envs=4, steps=2400, learning_starts=100_000)
    env = make_vec_env(cfg, 0)
    model = build_model(cfg, env)
    ramp = DistractorRamp(target=1.0, steps=800, update_every=100)
    collected = _Collected(ramp, begin_at=800)
    model.learn(2400, callback=CallbackList([collected, ramp]))
    buf = model.replay_buffer
    terms = vars(buf)["legible_distractor_terms"][: buf.pos]
    # The random arm enters the distractor's region now and then: the term is not all zero.
    assert (terms != 0).sum() > 10
    # Paid at 0 before the ramp, then more and more, then the full weight...
    weights = collected.weights
    assert weights[0] == 0.0 and weights[-1] == 1.0 and 0.0 < weights[len(weights) // 2] < 1.0
    assert all(a <= b for a, b in itertools.pairwise(weights))
    # ...while every transition in the buffer is now valued at the full weight.
    base = np.array(collected.base)[: buf.pos]
    np.testing.assert_allclose(buf.rewards[: buf.pos], base + 1.0 * terms, atol=1e-5)
    assert not np.allclose(buf.rewards[: buf.pos], base)
    # The state travels in the buffer's pickle: a resumed run goes on from it.
    model.save_replay_buffer(tmp_path / "buffer.pkl")
    again = build_model(cfg, env)
    again.load_replay_buffer(tmp_path / "buffer.pkl")
    again.num_timesteps = model.num_timesteps
    resumed = DistractorRamp(target=1.0, steps=800)
    again.learn(8, callback=resumed, reset_num_timesteps=False)
    assert resumed.start == 800
    assert env.get_attr("distractor_weight") == [1.0] * cfg.n_envs
    env.close()


def test_the_run_stops_at_the_bar_only_at_full_weight(tmp_path):
    cfg = tiny(
        tmp_path / "run",
        validate_every=100,
        stop_at=1.0,
        validate_episodes=2,
        shaping=ShapingFlags(reach3d=1.0, success_bonus=10.0, distractor_ramp=200),
    )
    env = make_vec_env(cfg, 0)
    model = build_model(cfg, env)
    scenes = {v: [home_scene(v)] * 2 for v in ("top", "side")}  # reached at once
    ramp = DistractorRamp(target=1.0, steps=200)
    validation = Validation(
        cfg, lambda m, f: export_policy(m, f), make_env, scenes=scenes, ramp=ramp
    )
    cfg.output.mkdir(parents=True)
    model.learn(600, callback=CallbackList([validation, ramp]))
    env.close()
    # At the bar at step 100: the ramp begins there, and the run stops once it is complete.
    assert ramp.start == 100 and validation.reached == 300 and model.num_timesteps == 300
    record = json.loads((cfg.output / "policy" / "validation.json").read_text())
    assert record["step"] == 300 and record["distractor_weight"] == 1.0
    assert validation.at_bar()


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"shaping": ShapingFlags(distractor_ramp=-5)}, "--distractor-ramp -5: it must be >= 0"),
        (
            {"shaping": ShapingFlags(distractor_ramp=1000), "validate_every": 0, "stop_at": None},
            "--distractor-ramp 1000 begins when validation.*--validate-every > 0",
        ),
    ],
)
def test_a_ramp_without_validation_is_refused_before_any_work(tmp_path, change, message):
    cfg = tiny(tmp_path / "run", **change)
    with pytest.raises(UserError, match=message):
        train(cfg)
    assert not cfg.output.exists()
