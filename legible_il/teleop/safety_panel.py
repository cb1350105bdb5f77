"""The panel's robot backends, and what the real arm adds to the panel.

:func:`make_robot` builds the robot ``--robot`` names. For the real xArm6, :class:`RealArm`
keeps a *digital twin* (the legible-reach scene in MuJoCo, never stepped: its arm is set to the
measured joints each tick) that the panel draws, renders for the observer and places the
operator's goal and distractor in, exactly as it does with the simulation; and it adds:

- a **ghost**: the commanded arm drawn translucent over the measured one;
- **shadow mode**: the panel drives the ghost, nothing is sent until "Enable motion";
- an **emergency stop** any tab may press (it acts at once, on viser's thread, without
  waiting for the control loop), and faults shown with the SDK's code and meaning: a fault
  stops the arm, drops the episode being recorded, and tells every tab.

Everything but the emergency stop runs on the panel's control thread (see
:mod:`legible_il.teleop.panel_app`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

import mujoco
import numpy as np
import viser
from lerobot.robots.robot import Robot
from numpy.typing import NDArray
from PIL import Image

from legible_il.arm.xarm6 import JOINT_NAMES
from legible_il.demonstrator.ik import IKConfig
from legible_il.robots.sim import XArm6Sim, XArm6SimConfig
from legible_il.task.simulation import Simulation, SimulationConfig
from legible_il.teleop.config import RecordConfig
from legible_il.teleop.mirror import SceneMirror
from legible_il.teleop.motion import Motion
from legible_il.teleop.page import ArmControls, Page
from legible_il.teleop.ui import UiLoop

if TYPE_CHECKING:
    from legible_il.robots.real import XArm6Real
    from legible_il.robots.safety import Fault

__all__ = ["PanelHost", "RealArm", "make_robot", "real_arm_config"]

_GHOST_RGB = (255, 140, 30)
_ARM_BODIES = ("link1", "link2", "link3", "link4", "link5", "link6")
OBSERVER_CAMERA = "observer"


class PanelHost(Protocol):
    """What the real arm's additions need of the panel (:class:`~legible_il.teleop.panel_app.
    Panel`), so that this module, below the panel, never imports it."""

    @property
    def cfg(self) -> RecordConfig: ...
    @property
    def server(self) -> viser.ViserServer: ...
    @property
    def robot(self) -> Robot: ...
    @property
    def motion(self) -> Motion: ...
    @property
    def ui(self) -> UiLoop: ...

    def driven(self, op: Callable[[], Any]) -> Callable[[Any], None]: ...
    def say(self, text: str) -> None: ...
    def discard_episode(self, why: str = ...) -> bool: ...
    def pages(self) -> list[Page]: ...


def real_arm_config(cfg: RecordConfig, *, pace_actions: bool = False) -> Any:
    """The XArm6RealConfig the panel's options describe."""
    from lerobot.cameras.opencv import OpenCVCameraConfig

    # lazy: the xArm SDK (prints on import); only the real arm needs it
    from legible_il.robots.real import XArm6RealConfig
    from legible_il.robots.safety import SafetyConfig

    cameras = {}
    if cfg.camera is not None:
        source: int | Path = int(cfg.camera) if cfg.camera.isdigit() else Path(cfg.camera)
        # LeRobot sets the camera to the video's size and rate (and fails if it cannot).
        cameras[OBSERVER_CAMERA] = OpenCVCameraConfig(
            index_or_path=source, fps=cfg.fps, width=cfg.width, height=cfg.height
        )
    return XArm6RealConfig(
        ip=cfg.robot_ip or "",
        control_hz=float(cfg.fps),
        stream_hz=cfg.stream_hz,
        pace_actions=pace_actions,  # the panel keeps its own clock
        shadow=cfg.shadow,
        clear_errors=cfg.clear_errors,
        max_late=cfg.max_late,
        realtime=cfg.realtime,
        safety=SafetyConfig(max_joint_speed=math.radians(cfg.max_joint_speed)),
        cameras=cameras,
    )


def make_robot(
    cfg: RecordConfig, panel: PanelHost, make_api: Callable[[str], Any] | None = None
) -> tuple[Robot, RealArm | None]:
    """The robot ``cfg.robot`` names (not connected), and the real-arm additions if it is
    the real arm. ``make_api`` replaces UFACTORY's ``XArmAPI`` (tests and benchmarks)."""
    if cfg.robot == "sim":
        return XArm6Sim(XArm6SimConfig(control_hz=cfg.fps, seed=cfg.seed)), None
    # lazy: the xArm SDK (prints on import); only the real arm needs it
    from legible_il.robots.real import XArm6Real

    robot = XArm6Real(real_arm_config(cfg), make_api=make_api)
    return robot, RealArm(panel, robot)


class RealArm:
    """What the panel does differently with the real arm; the constructor only stores."""

    def __init__(self, panel: PanelHost, robot: XArm6Real) -> None:
        self.panel = panel
        self.robot = robot
        self.twin: Simulation | None = None
        self.reported: Fault | None = None
        """The fault already told to the operator."""
        self.commands_refused = 0
        """Ticks whose command was not sent because the arm was stopped."""

    # -- life cycle (control thread, or before it starts) ---------------------------------

    def start(self) -> Simulation:
        """Build the digital twin (after the robot connected); returns it as the panel's sim."""
        self.twin = Simulation.build(SimulationConfig(control_hz=float(self.panel.cfg.fps)))
        self._ghost_data = mujoco.MjData(self.twin.model)
        self.measured_q()
        return self.twin

    def ik_config(self) -> IKConfig:
        """The panel's IK, no faster than the arm may be commanded: the recorded actions
        (the IK's targets) then stay ones the arm can follow."""
        limit = self.robot.config.safety.max_joint_speed
        return replace(IKConfig(), max_joint_speed=min(IKConfig().max_joint_speed, limit))

    def close(self) -> None:
        if self.twin is not None:
            self.twin.close()
            self.twin = None

    def build_ghost(self) -> None:
        """The ghost arm in the 3D view (shared by every tab): the command, not the arm."""
        assert self.twin is not None
        self.ghost = SceneMirror(
            self.panel.server,
            self.twin.model,
            colors=dict.fromkeys(_ARM_BODIES, _GHOST_RGB),
            root="/ghost",
            bodies=_ARM_BODIES,
            opacity=0.35,
            post=self.panel.ui.post,
        )

    def controls(self, gui: viser.GuiApi) -> ArmControls:
        """The real arm's folder of one tab's page, on top."""
        panel = self.panel
        with gui.add_folder("Real arm", order=-1):
            controls = ArmControls(
                stop=gui.add_button(
                    "EMERGENCY STOP", color="red", hint="Any tab; stops the arm at once"
                ),
                enable=gui.add_button(
                    "Enable motion", color="orange", hint="Leave shadow mode: the arm follows"
                ),
                shadow=gui.add_button("Shadow mode", hint="Stop sending; ghost only"),
                clear=gui.add_button("Clear fault", hint="Back to shadow mode"),
                state=gui.add_markdown(self.state_text()),
            )
        # No queue and no check of who pressed it: the stop must not wait for anything.
        controls.stop.on_click(lambda _: self.robot.emergency_stop())
        controls.enable.on_click(panel.driven(self.enable_motion))
        controls.shadow.on_click(panel.driven(self.shadow))
        controls.clear.on_click(panel.driven(self.clear_fault))
        return controls

    # -- the operator's commands (control thread) -----------------------------------------

    def enable_motion(self) -> None:
        self.robot.enable_motion()
        self.follow_measured()
        self.panel.say(
            "motion enabled: the arm follows the target (at most "
            f"{self.panel.cfg.max_joint_speed:g} deg/s per joint)"
        )

    def shadow(self) -> None:
        self.robot.disable_motion()
        self.panel.say("shadow mode: the ghost follows the target, the arm holds still")

    def driver_changed(self) -> None:
        """The driving tab left: shadow mode (the panel already stopped the stream, on viser's
        thread); whoever drives next must press Enable motion."""
        self.robot.disable_motion()
        self.panel.say(
            "the driving tab disconnected: shadow mode, nothing is sent and the unsaved "
            "episode was discarded; the tab that drives now must press Enable motion"
        )

    def clear_fault(self) -> None:
        self.robot.clear_fault()
        self.reported = None
        self.follow_measured()
        self.panel.say("fault cleared: shadow mode (press Enable motion to move)")

    def follow_measured(self) -> None:
        """Restart the IK and the target at the measured pose: nothing jumps."""
        self.panel.motion.restart(self.measured_q())

    def may_record(self) -> bool:
        """Whether an episode may start (the arm must move for a demonstration)."""
        if self.robot.fault is not None:
            self.panel.say(f"the arm is stopped ({self.robot.fault}): clear the fault first")
            return False
        if not self.robot.motion_enabled:
            self.panel.say("shadow mode: press Enable motion before recording")
            return False
        return True

    # -- each tick (control thread) -------------------------------------------------------

    def sync(self, obs: dict[str, Any]) -> None:
        """Put the twin's arm at the measured joints of ``obs``."""
        assert self.twin is not None
        q = [obs[f"{j}.pos"] for j in JOINT_NAMES]
        self.twin.data.qpos[:6] = q
        self.twin.data.qvel[:6] = 0.0
        mujoco.mj_forward(self.twin.model, self.twin.data)

    def measured_q(self) -> NDArray[np.float64]:
        obs = self.observe()
        if obs is None:
            assert self.twin is not None
            return self.twin.qpos
        return np.array([obs[f"{j}.pos"] for j in JOINT_NAMES])

    def observe(self) -> dict[str, Any] | None:
        """The robot's observation (the twin follows it), or None when the arm cannot be read."""
        # lazy: the xArm SDK (prints on import); only the real arm needs it
        from legible_il.robots.real import ArmStoppedError

        try:
            obs = self.robot.get_observation()
        except ArmStoppedError:
            self._check_fault()
            return None
        self.sync(obs)
        return obs

    def observer_image(self, obs: dict[str, Any]) -> NDArray[np.uint8] | None:
        """The observer camera's frame, or None without a camera (the recorder's process
        then renders the twin's view of the recorded state)."""
        cfg = self.panel.cfg
        frame = obs.get(OBSERVER_CAMERA)
        if frame is None:
            return None
        image = np.asarray(frame, dtype=np.uint8)
        if image.shape[:2] != (cfg.height, cfg.width):
            image = np.asarray(Image.fromarray(image).resize((cfg.width, cfg.height)))
        return image

    def command(self, action: dict[str, float], observed: bool) -> None:
        """Send this tick's target (kept, not sent, in shadow mode), follow the measured arm,
        draw the ghost, and report a new fault."""
        # lazy: the xArm SDK (prints on import); only the real arm needs it
        from legible_il.robots.real import ArmStoppedError

        if self._check_fault():
            self.commands_refused += 1
        else:
            try:
                self.panel.robot.send_action(action)
            except ArmStoppedError:
                self.commands_refused += 1
                self._check_fault()
        if not observed:
            self.observe()
        assert self.twin is not None
        data = self._ghost_data
        data.qpos[:6] = [action[f"{j}.pos"] for j in JOINT_NAMES]
        mujoco.mj_kinematics(self.twin.model, data)
        self.ghost.update(data)
        self._show_state()

    def _check_fault(self) -> bool:
        """Report a fault not yet reported; True while the arm is stopped."""
        fault = self.robot.fault
        if fault is None:
            return False
        if fault is not self.reported:
            self.reported = fault
            panel = self.panel
            panel.discard_episode(
                f"**ARM STOPPED**: {fault}. The unsaved episode was discarded; "
                "press Clear fault once the cause is fixed"
            )
            panel.say("**ARM STOPPED**; fix the cause, then press Clear fault")
            clients = list(panel.server.get_clients().values())

            def notify() -> None:
                for client in clients:
                    client.add_notification(
                        "Arm stopped", str(fault), color="red", with_close_button=True
                    )

            panel.ui.post(notify)
        return True

    def state_text(self) -> str:
        """What the real arm's folder says: stopped, live or in shadow mode."""
        robot = self.robot
        if robot.fault is not None:
            return f"**STOPPED**: {robot.fault}"
        if robot.motion_enabled:
            text = "**LIVE**: the arm follows the target"
            if robot.safety_note:
                text += f"  \nSafety: {robot.safety_note}"
            return text
        return "**SHADOW**: the ghost shows the command; nothing is sent"

    def _show_state(self) -> None:
        text, pages = self.state_text(), self.panel.pages()

        def write() -> None:
            for page in pages:
                if page.arm is not None and page.arm.state.content != text:
                    page.arm.state.content = text

        self.panel.ui.post(write)

    def status(self) -> str:
        """The line the panel's status shows first."""
        robot = self.robot
        if robot.fault is not None:
            return f"**Real arm STOPPED**: {robot.fault}"
        if robot.motion_enabled:
            return f"Real arm at {self.robot.config.ip}: **live**"
        return f"Real arm at {self.robot.config.ip}: **shadow mode** (nothing is sent)"
