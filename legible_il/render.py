"""``legible-il render``: a picture of a sampled scene from an observer's viewpoint."""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from legible_il.errors import UserError
from legible_il.task.sampling import TaskConfig, sample_scene
from legible_il.task.views import SIDE, ViewpointArg

__all__ = ["RenderConfig", "render"]


@dataclass(frozen=True)
class RenderConfig:
    """Render a sampled legible-reach scene to a PNG."""

    viewpoint: ViewpointArg = SIDE
    """Observer viewpoint: ``top``, ``side`` or ``AZ,EL`` in degrees (elevation 0 to 90)."""
    output: Path = Path("scene.png")
    """PNG file to write."""
    seed: int = 0
    """Seed of the sampled scene: the same seed gives the same goal and distractor."""
    width: int = 640
    """Image width, pixels."""
    height: int = 480
    """Image height, pixels."""
    ambiguous: bool = True
    """Sample only scenes that are ambiguous for the viewpoint."""


def render(cfg: RenderConfig) -> dict[str, Any]:
    """Write the picture; return what was drawn (viewpoint, goal, distractor, file)."""
    from PIL import Image

    # lazy: MuJoCo; --help imports this module
    from legible_il.task.simulation import Simulation, SimulationConfig

    viewpoint = cfg.viewpoint
    for name, value in (("width", cfg.width), ("height", cfg.height)):
        if not 16 <= value <= 4096:
            raise UserError(f"--{name} {value}: it must lie in [16, 4096] pixels")
    if cfg.output.suffix.lower() != ".png":
        raise UserError(f"--output {cfg.output}: the file must end in .png")
    if cfg.output.parent and not cfg.output.parent.is_dir():
        raise UserError(f"--output {cfg.output}: folder {cfg.output.parent} does not exist")

    task = replace(TaskConfig(), ambiguous_only=cfg.ambiguous)
    scene = sample_scene(task, viewpoint, cfg.seed)
    sim = Simulation.build(SimulationConfig(task=task))
    try:
        sim.set_objects(scene.goal, scene.distractor)
        image = sim.render(viewpoint, cfg.width, cfg.height)
    finally:
        sim.close()
    Image.fromarray(image).save(cfg.output)
    return {
        "output": str(cfg.output),
        "viewpoint": str(viewpoint),
        "seed": cfg.seed,
        "goal": [round(float(v), 4) for v in scene.goal],
        "distractor": [round(float(v), 4) for v in scene.distractor],
    }
