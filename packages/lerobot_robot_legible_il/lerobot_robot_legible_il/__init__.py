"""LeRobot plugin: the simulated and the real xArm6 (robot types legible_il_xarm6_sim,
legible_il_xarm6_real).

LeRobot's commands (`lerobot-record`, `lerobot-train`, `lerobot-eval`, ...) import every installed
distribution whose name starts with `lerobot_robot_` (`register_third_party_plugins()`); importing
this one registers legible-il's robot types with LeRobot. legible-il itself registers nothing
on import: its own commands call the same function explicitly.
"""

from legible_il.plugins import register_robots

REGISTERED = register_robots()
"""The type names this plugin registered."""
