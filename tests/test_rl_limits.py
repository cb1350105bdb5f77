"""A short RL run, exported, rolled out by eval: within the arm's limits, and its motion
depends on the viewpoint only if the policy is told it (the viewpoint-blind control)."""

import math

import pytest
from helpers.rl import tiny

from legible_il.arm.limits import SAMPLED_TOLERANCE, XARM6_LIMITS


@pytest.mark.parametrize("told", [False, True], ids=["blind", "told the view"])
def test_a_short_rl_run_exports_a_policy_that_keeps_the_limits(tmp_path, told):
    from legible_il.eval.evaluate import EvalConfig, evaluate
    from legible_il.rl.train import train

    run = tmp_path / "run"
    train(tiny(run, steps=400, viewpoint_input=told, validate_every=0, stop_at=None))
    result = evaluate(
        EvalConfig(
            output=tmp_path / "eval", policy=str(run / "policy"), episodes=2, cross_view=True,
            progress=False,
        )
    )  # fmt: skip
    for c in result["conditions"]:
        assert c["over_limit"] == 0
        # Sampled peaks, with the tolerance the over-limit flag allows for sampling.
        tool, joint = XARM6_LIMITS.tool_speed, math.degrees(max(XARM6_LIMITS.joint_speed))
        assert 0 < c["peak_tool_speed_m_s"]["max"] <= tool * SAMPLED_TOLERANCE
        assert c["peak_joint_speed_deg_s"]["max"] <= joint * SAMPLED_TOLERANCE
    (told_both,) = result["adaptation"]
    distance = told_both["path_distance_m"]["mean"]
    if told:  # random weights read the view: the paths part
        assert distance > 1e-4
    else:  # the same action for either view, step by step: the same path
        assert distance == 0.0
