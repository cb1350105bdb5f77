"""What an emulated xArm controller is: its address, identity and rates (light: the command
line parses it without importing MuJoCo)."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["CONTROL_PORT", "EmulatorConfig"]

CONTROL_PORT = 30910
"""Default port of the emulator's fault-injection control channel (no xArm service uses it)."""


@dataclass(frozen=True)
class EmulatorConfig:
    """Emulate an xArm6 controller for UFACTORY's SDK, backed by the MuJoCo arm (port 502
    needs root or CAP_NET_BIND_SERVICE).

    Commands on port 502, reports on 30001 to 30003, faults through a control channel; runs
    until Ctrl-C or SIGTERM."""

    host: str = "127.0.0.1"
    """Address to listen on (any of 127.0.0.0/8 works, so several emulators can run side by
    side; the SDK's ports are fixed). Another address exposes the emulator to that network."""
    viewer: bool = False
    """Open MuJoCo's viewer on the emulated arm (needs a display)."""
    control_port: int = CONTROL_PORT
    """Port of the fault-injection control channel (JSON lines; see docs/emulator.md)."""
    sn: str = "XI130012345678"
    """The arm's serial number; digits 3 to 6 are its hardware revision (1305 and later have
    tighter joints 2 and 3, as on the real arm)."""
    arm_type: int = 6
    """Device type in the version string (6: xArm6 X4; 8: the XARM6_X8 variant, whose joint 3
    runs the other way)."""
    firmware: str = "2.5.0"
    """Firmware version the controller reports (major.minor.revision)."""
    servo_hz: float = 250.0
    """Controller cycle: servo targets are taken and the physics stepped this often, Hz."""
    realtime: bool = True
    """Run the controller's cycle and its command and report connections at real-time
    priority (SCHED_FIFO 12) where the OS allows it, as the real controller runs on a
    real-time Linux box of its own; on a shared machine the clients then see its timing, not
    the machine's load."""
    collision_force: float = 20.0
    """Contact force between the arm and the table (error 31) or between two links (error 22)
    above which the controller stops the arm, N."""

    def validate(self) -> None:
        parts = self.firmware.split(".")
        if len(parts) != 3 or not all(p.isdigit() for p in parts):
            raise ValueError(f"--firmware {self.firmware!r}: write it as MAJOR.MINOR.REVISION")
        if len(self.sn) < 6 or not self.sn[2:6].isdigit():
            raise ValueError(
                f"--sn {self.sn!r}: an xArm serial number has its hardware revision in "
                "characters 3 to 6 (for example XI130012345678); the SDK parses them as digits"
            )
        if not 1.0 <= self.servo_hz <= 500.0:
            raise ValueError(f"--servo-hz {self.servo_hz}: it must lie in [1, 500] Hz")
        if not 0 < self.control_port < 65536 or self.control_port in (
            502,
            503,
            *range(30000, 30004),
        ):
            raise ValueError(
                f"--control-port {self.control_port}: choose a free port other than the SDK's "
                "(502, 503, 30000 to 30003)"
            )
