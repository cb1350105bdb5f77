"""The I/O of the panel's start: the robot, the recorder's process, the simulation (or the
real arm's digital twin), the IK and the guarded web server, opened in that order and closed
again if any of them fails."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import viser
from lerobot.robots.robot import Robot

from legible_il.datasets.process_recorder import ProcessRecorder, RecorderEvent
from legible_il.datasets.recorder import RecorderConfig
from legible_il.demonstrator.ik import IKConfig, IKFollower
from legible_il.robots.sim import XArm6Sim
from legible_il.task.simulation import Simulation, SimulationConfig
from legible_il.teleop.access import AccessGuard, new_token, serve_panel
from legible_il.teleop.config import RecordConfig
from legible_il.teleop.jog import with_gamepad
from legible_il.teleop.safety_panel import PanelHost, RealArm, make_robot

__all__ = ["Parts", "connect"]


@dataclass(frozen=True)
class Parts:
    """What :func:`connect` opened."""

    robot: Robot
    real: RealArm | None
    """The real arm's additions (``--robot xarm6``), else None."""
    recorder: ProcessRecorder
    sim: Simulation
    """The simulation the robot steps, or the real arm's digital twin."""
    ik: IKFollower
    access: AccessGuard
    server: viser.ViserServer


def connect(
    cfg: RecordConfig,
    host: PanelHost,
    on_event: Callable[[RecorderEvent], None],
    make_api: Callable[[str], Any] | None = None,
    recorder_class: type[ProcessRecorder] = ProcessRecorder,
) -> Parts:
    """Open everything the panel drives and serves; on an error, close what was opened."""
    image_size = (cfg.height, cfg.width) if cfg.video else None
    robot, real = make_robot(cfg, host, make_api)
    # The recorder's process renders the observer video from the recorded states, in the
    # scene the simulation (or the real arm's digital twin) is built from.
    recorder = recorder_class(
        RecorderConfig(root=cfg.dataset, fps=cfg.fps, image_size=image_size, robot_type=robot.name),
        render=SimulationConfig(control_hz=float(cfg.fps)),
        on_event=on_event,
    )
    recorder.open()  # a dataset it cannot record into is refused before the arm moves
    try:
        robot.connect()
        if real is not None:  # draws, renders and places objects in a digital twin
            sim = real.start()
        else:
            assert isinstance(robot, XArm6Sim)
            sim = robot.sim
        # The IK shares the simulation's compiled model (its own data): no second compile.
        ik = IKFollower(IKConfig() if real is None else real.ik_config(), model=sim.model)
        # Every request needs the token of the printed URL, this machine's name as Host
        # and, from a browser, the panel's own page as Origin (legible_il.teleop.access).
        access = AccessGuard(new_token(), cfg.host)
        # The page gets the gamepad's jog (legible_il.teleop.jog).
        server = serve_panel(cfg.host, cfg.port, access, page=with_gamepad)
    except BaseException:
        if robot.is_connected:
            robot.disconnect()
        if real is not None:
            real.close()
        recorder.close()
        raise
    return Parts(robot, real, recorder, sim, ik, access, server)
