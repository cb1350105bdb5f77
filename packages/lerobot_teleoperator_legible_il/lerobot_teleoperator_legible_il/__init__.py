"""LeRobot plugin: the scripted legible demonstrator (teleoperator type legible_il_scripted).

LeRobot's commands (`lerobot-record`, `lerobot-train`, `lerobot-eval`, ...) import every installed
distribution whose name starts with `lerobot_teleoperator_` (`register_third_party_plugins()`);
importing this one registers legible-il's teleoperator types with LeRobot. legible-il itself
registers nothing on import: its own commands call the same function explicitly.
"""

from legible_il.plugins import register_teleoperators

REGISTERED = register_teleoperators()
"""The type names this plugin registered."""
