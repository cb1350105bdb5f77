"""``legible-il generate``: scripted legible demonstrations, recorded through the same recorder
the browser panel uses."""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from legible_il.arm.xarm6 import JOINT_LIMITS
from legible_il.datasets.config import GenerateConfig
from legible_il.datasets.recorder import Recorder, RecorderConfig
from legible_il.datasets.schema import EpisodeInfo, Source, as_point
from legible_il.demonstrator.scripted import ScriptedDemonstrator, ScriptedDemonstratorConfig
from legible_il.errors import UserError
from legible_il.outputs import check_output_folder
from legible_il.robots.sim import SimCameraConfig, XArm6Sim, XArm6SimConfig
from legible_il.task.reward import success as reached
from legible_il.task.sampling import TaskConfig, sample_scene_for_all
from legible_il.task.sampling import episode_plan as plan
from legible_il.task.viewpoint import ViewpointError
from legible_il.task.viewregion import ViewRegion

__all__ = ["GenerateConfig", "episode_plan", "generate"]


def episode_plan(
    seed: int, index: int, viewpoints: list[Any], region: ViewRegion | None = None
) -> tuple[Any, int]:
    """Viewpoint and scene seed of episode ``index`` (round robin over the viewpoints; a
    ``random`` entry drawn from ``region``, resumably): see
    :func:`legible_il.task.sampling.episode_plan`."""
    return plan(seed, index, viewpoints, region)


_MAX_TASKS_SHOWN = 8


def _validate(cfg: GenerateConfig) -> tuple[list[Any], ViewRegion]:
    if cfg.episodes < 1:
        raise UserError(f"--episodes {cfg.episodes}: record at least 1 episode")
    if not cfg.views.viewpoints:
        raise UserError("--viewpoints: give at least one of 'top', 'side' or 'AZ,EL'")
    if not (0.0 <= cfg.action_noise <= 0.2):
        raise UserError(f"--action-noise {cfg.action_noise}: it must lie in [0, 0.2] rad")
    if not 1 <= cfg.fps <= 250:
        raise UserError(f"--fps {cfg.fps}: it must lie in [1, 250]")
    for name, value in (("width", cfg.width), ("height", cfg.height)):
        if not 16 <= value <= 1920:
            raise UserError(f"--{name} {value}: it must lie in [16, 1920] pixels")
    views = list(cfg.views.viewpoints)
    try:
        region = cfg.views.region()
        if cfg.views.hold_out_grid is not None and cfg.views.draws_random:
            region.sample(np.random.default_rng(0))  # a region left empty fails here, not later
    except ViewpointError as err:
        raise UserError(f"--view-region / --hold-out-grid: {err}") from None
    return views, region


def generate(cfg: GenerateConfig) -> dict[str, Any]:
    """Record ``cfg.episodes`` demonstrations; returns a summary (path, counts, timings)."""
    viewpoints, region = _validate(cfg)
    check_output_folder(cfg.dataset, "--dataset")
    from tqdm import tqdm

    image_size = (cfg.height, cfg.width) if cfg.video else None
    with_sets = any(isinstance(v, tuple) for v in viewpoints)
    recorder = Recorder(
        RecorderConfig(root=cfg.dataset, fps=cfg.fps, image_size=image_size, observers=with_sets)
    )
    robot = XArm6Sim(XArm6SimConfig(control_hz=cfg.fps))
    teleop = ScriptedDemonstrator(ScriptedDemonstratorConfig(control_hz=cfg.fps))
    task = TaskConfig()
    camera = SimCameraConfig(width=cfg.width, height=cfg.height)
    max_steps = round(cfg.max_seconds * cfg.fps)
    t0 = time.perf_counter()
    successes, frames = 0, 0
    with recorder:
        robot.connect()
        teleop.connect()
        start = recorder.num_episodes
        bar = tqdm(
            range(start, start + cfg.episodes), desc="generate", unit="ep", disable=not cfg.progress
        )
        try:
            for index in bar:
                planned, scene_seed = episode_plan(cfg.seed, index, viewpoints, region)
                observers = planned if isinstance(planned, tuple) else (planned,)
                viewpoint = observers[0]
                scene = sample_scene_for_all(task, observers, scene_seed)
                noise = np.random.default_rng([scene_seed, 1])
                robot.reset()
                robot.set_scene(scene.goal, scene.distractor)
                obs = robot.get_observation()
                joints = [obs[f"joint{i}.pos"] for i in range(1, 7)]
                teleop.start(scene, joints, observers if len(observers) > 1 else None)
                recorder.start_episode(
                    EpisodeInfo(
                        viewpoint=viewpoint,
                        goal=as_point(scene.goal),
                        distractor=as_point(scene.distractor),
                        source=Source.SCRIPTED,
                        scene_seed=scene_seed,
                        observers=observers if with_sets else (),
                    )
                )
                for _ in range(max_steps):
                    action = teleop.get_action()
                    image = (
                        robot.sim.render(viewpoint, camera.width, camera.height)
                        if cfg.video
                        else None
                    )
                    recorder.add_frame(obs, action, image)
                    if cfg.action_noise > 0:
                        q = np.fromiter(action.values(), float) + noise.normal(
                            0.0, cfg.action_noise, len(action)
                        )
                        q = np.clip(q, JOINT_LIMITS[:, 0], JOINT_LIMITS[:, 1])
                        action = dict(zip(action, q.tolist(), strict=True))
                    robot.send_action(action)
                    obs = robot.get_observation()
                    if teleop.done:
                        break
                ok = reached(robot.sim.ee_pos, scene.goal, task.success_radius)
                frames += recorder.frames_in_episode
                recorder.save_episode(success=ok, wait=False)
                successes += ok
                bar.set_postfix(success=f"{successes / (index - start + 1):.0%}")
        finally:
            bar.close()
            teleop.disconnect()
            robot.disconnect()
        recorder.wait()
        total = recorder.num_episodes
        per_task = recorder.episodes_per_task
        if len(per_task) > _MAX_TASKS_SHOWN:  # random views: a task per episode
            shown = sorted(per_task.items(), key=lambda kv: -kv[1])[:_MAX_TASKS_SHOWN]
            per_task = {**dict(shown), f"... {len(per_task) - len(shown)} more tasks": 0}
    seconds = time.perf_counter() - t0
    return {
        "dataset": str(cfg.dataset),
        "episodes_added": cfg.episodes,
        "episodes_total": total,
        "frames_added": frames,
        "success_rate": successes / cfg.episodes,
        "episodes_per_task": per_task,
        "video": cfg.video,
        "seconds": round(seconds, 2),
        "episodes_per_second": round(cfg.episodes / seconds, 2),
    }
