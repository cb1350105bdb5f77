"""The trained policy in simulation: the quality bar of behaviour cloning."""

import numpy as np

from legible_il.policies.rollout import load_policy, rollout
from legible_il.robots.sim import XArm6Sim, XArm6SimConfig
from legible_il.task.sampling import TaskConfig, sample_scene
from legible_il.task.viewpoint import Viewpoint


def test_policy_reaches_held_out_scenes_and_keeps_the_viewpoint_behaviour(trained_policy, tmp_path):
    out, _ = trained_policy
    policy = load_policy(str(out / "policy"))
    robot = XArm6Sim(XArm6SimConfig(calibration_dir=tmp_path))
    robot.connect()
    try:
        results = {}
        for view in (Viewpoint.top(), Viewpoint.side()):
            # Seeds far from generate's (SeedSequence of (0, k)): scenes it never trained on.
            runs = [
                rollout(policy, robot, sample_scene(TaskConfig(), view, 90_000 + s))
                for s in range(10)
            ]
            results[str(view)] = runs
        successes = sum(r.success for runs in results.values() for r in runs)
        assert successes >= 18, f"{successes}/20 held-out scenes reached"
        top_z = np.median([r.ee_path[:, 2].max() for r in results["top"]])
        side_z = np.median([r.ee_path[:, 2].max() for r in results["side"]])
        assert side_z > 0.14  # rises over the distractor when watched from the side
        assert top_z < 0.125  # stays low (curves in the table plane) when watched from the top
    finally:
        robot.disconnect()
