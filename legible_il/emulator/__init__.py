"""An xArm controller emulator: UFACTORY's own SDK (``xarm.wrapper.XArmAPI``) drives the
MuJoCo xArm6 over TCP, so the real-arm code path runs end to end without an arm.

- :mod:`~legible_il.emulator.config`: what an emulator is (:class:`EmulatorConfig`);
- :mod:`~legible_il.emulator.protocol`: the command socket's framing;
- :mod:`~legible_il.emulator.controller`: the state machine, limits and errors over MuJoCo;
- :mod:`~legible_il.emulator.kinematics`: joint ranges, poses and angles as UFACTORY gives them;
- :mod:`~legible_il.emulator.moves`: a position-mode joint move's speed profile;
- :mod:`~legible_il.emulator.registers`: the commands answered (and the ones refused);
- :mod:`~legible_il.emulator.reports`: the report frames on ports 30001 to 30003;
- :mod:`~legible_il.emulator.faults`: stalls, report delays and drops, closed connections;
- :mod:`~legible_il.emulator.server`: the sockets and the control channel (:func:`run`);
- :mod:`~legible_il.emulator.control`: a client of the control channel.

Start one with ``legible-il emulate-xarm`` (docs/emulator.md).
"""

from legible_il.emulator.config import CONTROL_PORT, EmulatorConfig
from legible_il.emulator.control import EmulatorControl

__all__ = ["CONTROL_PORT", "EmulatorConfig", "EmulatorControl"]
