"""The emulated controller: the xArm's state machine, limits and error conditions over the
MuJoCo xArm6 (position servos), stepped in real time at the controller's servo rate.

Behaviour (xarm-python-sdk 1.18.4's source and UFACTORY's protocol and servo-mode guides):

- **states** 1 moving, 2 ready (sleeping), 3 paused, 4 stopped; the arm moves only when its
  motors are enabled, no error stands and the state is 1 or 2 (``set_state(0)``);
- **modes** 0 (position: queued joint moves) and 1 (servo: only the latest
  ``set_servo_angle_j`` target counts). ``set_mode`` takes effect at the next
  ``set_state(0)``; ``set_mode``, ``motion_enable`` and ``clean_error`` stop the arm (state
  4), as UFACTORY's protocol says they do. Other modes are refused (invalid-result flag);
- **limits**: servo targets are followed at the xArm's 180 deg/s per joint at most; a target
  beyond the SDK's joint range (narrowed for the 1305 revision, by serial number) raises
  error 23 (*Joints Angle Exceed Limit*) and stops the arm; a non-finite target is ignored
  and raises warning 12 (*User instruction parameter error*);
- **collisions**: while the controller drives the arm (a servo target or a move not yet
  reached), a contact force above ``collision_force`` between a link and the table raises
  error 31 (*Collision Caused Abnormal Current*; off at collision sensitivity 0), between
  two links (the base included) error 22 (*Self-Collision Error*); either stops the arm. An
  arm held still against something raises nothing (the real one compares motor currents
  with its model as it moves), nor does one cleared where it stopped, until it is driven
  again;
- **emergency stop button** (through the control channel): error 1, motors off, not
  clearable while pressed. ``emergency_stop()`` in the SDK is ``set_state(4)``: state 4, no
  error;
- an error stops the arm and stays until ``clean_error``, which also turns the motors off
  (UFACTORY: enable them and ``set_state(0)`` again); a warning does not stop the arm;
- **a servo stream that stops** raises nothing: the controller holds the last target, as the
  real one does; detecting it is the client's job.
"""

from __future__ import annotations

import contextlib
import logging
import math
import threading
import time
from collections import deque
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from legible_il.arm.limits import XARM6_LIMITS
from legible_il.emulator.config import EmulatorConfig
from legible_il.emulator.kinematics import joint_limits, rotation_vector, tcp_pose
from legible_il.emulator.moves import JointMove
from legible_il.emulator.protocol import Flag
from legible_il.realtime import CONTROL_PRIORITY, promote_current_thread
from legible_il.task.simulation import Simulation, SimulationConfig

__all__ = ["Controller", "Snapshot"]

log = logging.getLogger("legible_il.emulator")

SPEED_CAP = min(XARM6_LIMITS.joint_speed)
"""The xArm's joint speed in servo mode (UFACTORY's servo-mode guide: 180 deg/s), rad/s: the
one definition, :data:`legible_il.arm.limits.XARM6_LIMITS`."""
LIMIT_SLACK = math.radians(0.1)
"""The SDK's own tolerance on its joint range check; the controller clamps within it."""
ARM_BODIES = ("link_base", "link1", "link2", "link3", "link4", "link5", "link6")
ALL_JOINTS = 0x3F
CONTROLLER_PRIORITY = CONTROL_PRIORITY + 2
"""SCHED_FIFO priority of the emulated controller's threads: above a client's control loop
and stream (10 and 11), as a controller of its own would never wait for them."""
IDLE_WAIT = 0.05
"""Longest rest of the cycle while the arm is at rest and nothing commands it, s."""


@dataclass(frozen=True)
class Snapshot:
    """The controller as one cycle left it (reports and queries read this)."""

    state: int = 4
    mode: int = 0
    cmdnum: int = 0
    q: tuple[float, ...] = (0.0,) * 6
    dq: tuple[float, ...] = (0.0,) * 6
    torque: tuple[float, ...] = (0.0,) * 6
    tcp: tuple[float, ...] = (207.0, 0.0, 112.0, math.pi, 0.0, 0.0)
    """Flange pose: x, y, z in mm, roll, pitch, yaw in rad."""
    tcp_aa: tuple[float, ...] = (math.pi, 0.0, 0.0)
    """Flange orientation as an axis-angle vector, rad."""
    error: int = 0
    warn: int = 0
    enabled: int = 0
    """Motor-enable bits, joint 1 in bit 0."""
    collision_sens: int = 3
    teach_sens: int = 3
    cycles: int = 0


class Controller:
    """The simulated controller; :meth:`start` builds the arm and starts the servo cycle.

    Every method is thread-safe (the command and report connections call them)."""

    def __init__(self, cfg: EmulatorConfig) -> None:
        self.cfg = cfg
        self.lock = threading.RLock()
        self.sim: Simulation | None = None
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self._wake = threading.Event()
        self.snapshot = Snapshot()
        self.servo_log: deque[tuple[float, tuple[float, ...]]] = deque(maxlen=200_000)
        """(``time.perf_counter()``, the six joint targets) of each ``set_servo_angle_j`` as it
        arrives (perf_counter is CLOCK_MONOTONIC on Linux: comparable with a client's clock
        on the same machine)."""
        self.servo_count = 0
        self.late_cycles = 0
        """Cycles that ran more than one period late (the host stalled the emulator)."""
        self.crashed: str | None = None
        """Why the cycle stopped, if it failed (the emulator then exits)."""
        self.priority_note: str | None = None
        """Why the cycle runs at normal priority, if real-time was asked for and refused."""
        self._configure(cfg.sn, cfg.arm_type)
        self._reset_state()

    def _configure(self, sn: str, arm_type: int) -> None:
        self.sn = sn
        self.arm_type = arm_type
        self.limits = joint_limits(sn, arm_type)

    def _reset_state(self) -> None:
        self._state = 4
        self._mode = 0
        self._pending_mode = 0
        self._enabled = 0
        self._error = 0
        self._warn = 0
        self._estop = False
        self._collision_sens = 3
        self._teach_sens = 3
        self._queue: deque[JointMove] = deque()
        self._noted: set[str] = set()
        self._commanding = False
        self._cycles = 0
        self._driven_at = -(10**9)

    # -- life cycle ----------------------------------------------------------------------

    def start(self) -> None:

        self.sim = Simulation.build(SimulationConfig(control_hz=self.cfg.servo_hz))
        model = self.sim.model
        self._table = model.geom("table_top").id
        self._arm = {model.body(b).id for b in ARM_BODIES}
        self._q_cmd = self.sim.qpos
        self._target = self._q_cmd.copy()
        self._model_lo = model.jnt_range[:6, 0].copy()
        self._model_hi = model.jnt_range[:6, 1].copy()
        import mujoco

        self._fk = mujoco.MjData(model)
        self._stepped = np.full(6, np.nan)
        self._force = np.zeros(6)
        self._publish()
        self._stop.clear()
        self._thread = threading.Thread(target=self._run, name="xarm-emulator-cycle", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        self._wake.set()
        if self._thread is not None:
            self._thread.join()
            self._thread = None
        if self.sim is not None:
            self.sim.close()

    def reset(
        self, qpos: list[float] | None = None, sn: str | None = None, arm_type: int | None = None
    ) -> None:
        """Power-cycle: at ``qpos`` (home by default), stopped, motors off, no faults; the
        identity is the configured one unless ``sn`` or ``arm_type`` say otherwise."""
        assert self.sim is not None
        q = np.zeros(6) if qpos is None else np.asarray(qpos, dtype=float)
        if q.shape != (6,) or not np.isfinite(q).all():
            raise ValueError(f"qpos {qpos!r}: give 6 finite joint angles in rad")
        sn = sn or self.cfg.sn
        if len(sn) < 6 or not sn[2:6].isdigit():
            raise ValueError(f"sn {sn!r}: its characters 3 to 6 are the hardware revision")
        with self.lock:
            self._configure(sn, self.cfg.arm_type if arm_type is None else arm_type)
            self._reset_state()
            self.sim.reset(np.clip(q, self._model_lo, self._model_hi))
            self._q_cmd = self.sim.qpos
            self._target = self._q_cmd.copy()
            self._stepped = np.full(6, np.nan)
            self.servo_log.clear()
            self.servo_count = 0
            self._publish()
            self._wake.set()

    # -- the cycle -----------------------------------------------------------------------

    def _run(self) -> None:
        if self.cfg.realtime:
            self.priority_note = promote_current_thread(CONTROLLER_PRIORITY)
        period = 1.0 / self.cfg.servo_hz
        next_t = time.perf_counter()
        while not self._stop.is_set():
            try:
                with self.lock:
                    settled = self._cycle(period)
            except Exception as err:  # a dead cycle must not look like a still arm
                log.exception("the controller cycle failed; the emulator stops")
                self.crashed = f"{type(err).__name__}: {err}"
                return
            if settled:
                next_t = self._rest(period)
                continue
            next_t += period
            pause = next_t - time.perf_counter()
            if pause > 0:
                time.sleep(pause)
                continue
            time.sleep(0.0002)  # never spin: at real-time priority it would starve its core
            if pause < -period:
                self.late_cycles += 1
                next_t = time.perf_counter()  # held up: go on from now, do not race

    def _rest(self, period: float) -> float:
        """Wait, with the arm at rest, until a command or a reset changes something (or
        IDLE_WAIT passes); count the cycles that passed meanwhile; return the next cycle's
        time. A cycle at rest changes nothing, and 250 wake-ups a second cost an idle
        emulator about 5% of a core here."""
        start = time.perf_counter()
        self._wake.wait(IDLE_WAIT)
        self._wake.clear()
        now = time.perf_counter()
        with self.lock:
            self._cycles += int((now - start) / period)
        return now

    def _cycle(self, dt: float) -> bool:
        """One servo cycle; True if the arm is at rest on its servos, so nothing was stepped."""
        assert self.sim is not None
        busy = False
        before = self._q_cmd
        if self._may_move():
            if self._mode == 1:
                cap = SPEED_CAP * dt
                self._q_cmd = self._q_cmd + np.clip(self._target - self._q_cmd, -cap, cap)
                busy = np.abs(self._target - self._q_cmd).max() > 1e-6
            else:
                busy = bool(self._queue)
                if self._queue:
                    self._q_cmd, done = self._queue[0].advance(dt)
                    if done:
                        self._queue.popleft()
            self._state = 1 if busy or np.abs(self.sim.qvel).max() > 0.01 else 2
        self._cycles += 1
        if busy or np.abs(self._q_cmd - before).max() > 1e-9:
            self._driven_at = self._cycles
        # Driving: the command moved in the last 0.1 s (a 100 Hz stream reaches each target
        # within a cycle, so "not there yet" alone would miss most of a stream).
        self._commanding = (self._cycles - self._driven_at) * dt < 0.1
        command = np.clip(self._q_cmd, self._model_lo, self._model_hi)
        settled = (
            np.array_equal(command, self._stepped)
            and np.abs(self.sim.qvel).max() < 1e-5
            and self.sim.data.ncon == 0
        )
        if settled:  # at rest on its servos: stepping would change nothing, spare the CPU (the
            return True  # commands publish what they change themselves)
        self.sim.step(command)
        self._stepped = command
        self._check_contacts()
        self._publish()
        return False

    def _check_contacts(self) -> None:
        import mujoco

        assert self.sim is not None
        model, data = self.sim.model, self.sim.data
        table = links = 0.0
        for i in range(data.ncon):
            contact = data.contact[i]
            b1 = int(model.geom_bodyid[contact.geom1])
            b2 = int(model.geom_bodyid[contact.geom2])
            on_table = self._table in (contact.geom1, contact.geom2)
            if on_table and (b1 in self._arm or b2 in self._arm):
                mujoco.mj_contactForce(model, data, i, self._force)
                table += abs(self._force[0])
            elif b1 in self._arm and b2 in self._arm and b1 != b2:
                mujoco.mj_contactForce(model, data, i, self._force)
                links += abs(self._force[0])
        # Like the real one (motor currents against its model), it sees a collision while it
        # drives the arm: an arm stopped against the table and held there is not one.
        if not self._commanding or not self._may_move():
            return
        limit = self.cfg.collision_force
        if self._collision_sens > 0 and table > limit:
            self._raise(31, f"the arm hit the table ({table:.0f} N)")
        elif links > limit:
            self._raise(22, f"two links of the arm collide ({links:.0f} N)")

    def _publish(self) -> None:
        assert self.sim is not None
        sim = self.sim
        self.snapshot = Snapshot(
            state=self._state,
            mode=self._mode,
            cmdnum=len(self._queue),
            q=tuple(float(v) for v in sim.qpos),
            dq=tuple(float(v) for v in sim.qvel),
            torque=tuple(float(v) for v in sim.data.actuator_force[:6]),
            tcp=tuple(tcp_pose(sim.ee_pos, sim.ee_rot)),
            tcp_aa=tuple(rotation_vector(sim.ee_rot)),
            error=self._error,
            warn=self._warn,
            enabled=self._enabled,
            collision_sens=self._collision_sens,
            teach_sens=self._teach_sens,
            cycles=self.snapshot.cycles + 1,
        )

    # -- state ---------------------------------------------------------------------------

    @contextlib.contextmanager
    def _change(self) -> Iterator[None]:
        """Hold the lock for a command, then publish what it changed (a query that follows
        at once must see it, not the previous cycle's snapshot)."""
        with self.lock:
            try:
                yield
            finally:
                self._publish()
                self._wake.set()

    def _may_move(self) -> bool:
        return self._enabled == ALL_JOINTS and self._error == 0 and self._state in (1, 2)

    def flags(self) -> Flag:
        """The state byte of a reply sent now."""
        with self.lock:
            flags = Flag.NONE
            if self._error:
                flags |= Flag.ERROR
            if self._warn:
                flags |= Flag.WARNING
            if self._enabled != ALL_JOINTS or self._error or self._state in (4, 5):
                flags |= Flag.NOT_READY
            return flags

    def _halt(self) -> None:
        """Stop where the arm is: the servo target and the queue are dropped."""
        assert self.sim is not None
        self._q_cmd = self.sim.qpos
        self._target = self._q_cmd.copy()
        self._queue.clear()
        self._state = 4
        # A stop ends the driving: an arm held where it stopped (pressed on the table, say)
        # raises no new collision until it is driven again.
        self._driven_at = -(10**9)
        self._commanding = False

    def _raise(self, code: int, why: str) -> None:
        if self._error == 0:
            log.warning("controller error %d: %s; the arm stops", code, why)
        self._error = code
        self._halt()

    def _note(self, key: str, message: str, *args: object) -> None:
        """Log a refused or ignored command once per kind (a stream would flood the log)."""
        if key not in self._noted:
            self._noted.add(key)
            log.warning(message, *args)

    # -- commands (the register handlers call these) -------------------------------------

    def motion_enable(self, axis: int, enable: bool) -> Flag:
        with self._change():
            if axis == 8:
                bits = ALL_JOINTS
            elif 1 <= axis <= 6:
                bits = 1 << (axis - 1)
            else:
                return Flag.INVALID
            if enable and self._estop:
                return Flag.NONE  # the button holds the motors off; error 1 stands
            self._halt()
            self._enabled = (self._enabled | bits) if enable else (self._enabled & ~bits)
            return Flag.NONE

    def set_state(self, state: int) -> Flag:
        with self._change():
            if state == 0:
                if self._enabled == ALL_JOINTS and self._error == 0:
                    if self._state in (4, 5):
                        self._halt()  # a new start holds where the arm is
                    self._mode = self._pending_mode
                    self._state = 2
                return Flag.NONE
            if state == 3:
                if self._state in (1, 2):
                    self._state = 3
                return Flag.NONE
            if state == 4:
                self._halt()
                return Flag.NONE
            self._note(f"state{state}", "set_state(%d) is not emulated; replied invalid", state)
            return Flag.INVALID

    def set_mode(self, mode: int) -> Flag:
        with self._change():
            if mode not in (0, 1):
                self._note(
                    f"mode{mode}",
                    "set_mode(%d) is not emulated (only 0 and 1); replied invalid",
                    mode,
                )
                return Flag.INVALID
            self._pending_mode = mode
            self._halt()
            return Flag.NONE

    def clean_error(self) -> None:
        with self._change():
            if self._estop:
                return  # error 1 stays until the button is released
            self._error = 0
            self._halt()
            self._enabled = 0

    def clean_warn(self) -> None:
        with self._change():
            self._warn = 0

    def set_collision_sensitivity(self, value: int) -> Flag:
        with self._change():
            if not 0 <= value <= 5:
                return Flag.INVALID
            self._collision_sens = value
            return Flag.NONE

    def set_teach_sensitivity(self, value: int) -> Flag:
        with self._change():
            if not 1 <= value <= 5:
                return Flag.INVALID
            self._teach_sens = value
            return Flag.NONE

    def _check_target(self, q: NDArray[np.float64], what: str) -> bool:
        """False (and an error or warning raised) if ``q`` may not be a target."""
        if not np.isfinite(q).all():
            if self._warn == 0:
                log.warning("warning 12: %s target %s is not finite; ignored", what, q.round(4))
            self._warn = 12
            return False
        lo, hi = self.limits[:, 0] - LIMIT_SLACK, self.limits[:, 1] + LIMIT_SLACK
        bad = (q < lo) | (q > hi)
        if bad.any():
            j = int(np.argmax(bad))
            self._raise(
                23,
                f"{what} target of joint {j + 1} {math.degrees(q[j]):.2f} deg is outside "
                f"[{math.degrees(self.limits[j, 0]):.2f}, {math.degrees(self.limits[j, 1]):.2f}]",
            )
            return False
        return True

    def servo_j(self, values: list[float]) -> Flag:
        now = time.perf_counter()
        with self._change():
            self.servo_log.append((now, tuple(float(v) for v in values[:6])))
            self.servo_count += 1
            if self._error:
                return Flag.NONE
            q = np.asarray(values[:6], dtype=float)
            if not self._check_target(q, "servo"):
                return Flag.NONE
            if self._enabled != ALL_JOINTS or self._state in (4, 5):
                return Flag.NONE  # the flags say not ready
            if self._mode != 1:
                self._note("servo-mode", "set_servo_angle_j in mode %d is ignored", self._mode)
                return Flag.NONE
            self._target = np.clip(q, self.limits[:, 0], self.limits[:, 1])
            return Flag.NONE

    def move_joint(self, values: list[float], speed: float, acc: float) -> tuple[Flag, int]:
        with self._change():
            if self._error or self._enabled != ALL_JOINTS or self._state in (4, 5):
                return Flag.NONE, len(self._queue)
            if self._mode != 0:
                self._note("move-mode", "a joint move in mode %d is refused", self._mode)
                return Flag.INVALID, len(self._queue)
            q = np.asarray(values[:6], dtype=float)
            if not self._check_target(q, "joint move"):
                return Flag.NONE, len(self._queue)
            start = self._queue[-1].goal if self._queue else self._q_cmd
            speed = min(max(float(speed), 1e-4), SPEED_CAP)
            acc = min(max(float(acc), 0.01), 20.0)
            goal = np.clip(q, self.limits[:, 0], self.limits[:, 1])
            self._queue.append(JointMove(start.copy(), goal, speed, acc))
            if self._state == 2:
                self._state = 1
            return Flag.NONE, len(self._queue)

    def forward_kinematics(self, q: list[float]) -> list[float]:
        import mujoco

        assert self.sim is not None
        with self.lock:
            model = self.sim.model
            self._fk.qpos[:6] = np.asarray(q[:6], dtype=float)
            mujoco.mj_kinematics(model, self._fk)
            site = model.site("ee").id
            pos = self._fk.site_xpos[site].copy()
            rot = self._fk.site_xmat[site].reshape(3, 3).copy()
        return tcp_pose(pos, rot)

    # -- faults (the control channel) ----------------------------------------------------

    def inject_error(self, code: int) -> None:
        with self._change():
            self._raise(int(code), "injected")

    def inject_warning(self, code: int) -> None:
        with self._change():
            log.warning("controller warning %d: injected", code)
            self._warn = int(code)

    def set_emergency_stop(self, pressed: bool) -> None:
        """The emergency stop button on the control box: pressed is error 1, motors off."""
        with self._change():
            self._estop = bool(pressed)
            if pressed:
                self._raise(1, "the emergency stop button is pressed")
                self._enabled = 0

    def status(self) -> dict[str, object]:
        s = self.snapshot
        return {
            "state": s.state,
            "mode": s.mode,
            "error": s.error,
            "warn": s.warn,
            "enabled": s.enabled == ALL_JOINTS,
            "qpos": list(s.q),
            "tcp": list(s.tcp),
            "cmdnum": s.cmdnum,
            "servo_commands": self.servo_count,
            "emergency_stop_pressed": self._estop,
            "late_cycles": self.late_cycles,
            "crashed": self.crashed,
            "priority_note": self.priority_note,
            "sn": self.sn,
            "arm_type": self.arm_type,
        }
