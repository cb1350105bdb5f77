"""LeRobot plugin: the legible-reach environment (env type legible_il_reach).

LeRobot's commands (`lerobot-record`, `lerobot-train`, `lerobot-eval`, ...) import every installed
distribution whose name starts with `lerobot_env_` (`register_third_party_plugins()`); importing
this one registers legible-il's env types with LeRobot. legible-il itself registers nothing
on import: its own commands call the same function explicitly.
"""

from legible_il.plugins import register_env

REGISTERED = register_env()
"""The type names this plugin registered."""
