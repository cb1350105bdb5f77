"""The real arm's settings checked where they enter: no MuJoCo, SDK or LeRobot import, so the
panel's and ``rollout``'s command lines refuse a bad value at once."""

from __future__ import annotations

from legible_il.errors import UserError

__all__ = ["validate_real_arm"]


def validate_real_arm(ip: str | None, max_joint_speed: float, stream_hz: float) -> None:
    """Raise UserError for settings the real arm must not run with."""
    if not ip:
        raise UserError("--robot xarm6 needs --robot-ip, the controller's address")
    if not 0 < max_joint_speed <= 180:
        raise UserError(
            f"--max-joint-speed {max_joint_speed}: it must lie in (0, 180] deg/s "
            "(the xArm's cap; the default 30 is a safe start)"
        )
    if not 0 < stream_hz <= 250:
        raise UserError(
            f"--stream-hz {stream_hz}: it must lie in (0, 250] Hz (the servo mode's limit)"
        )
