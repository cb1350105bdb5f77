"""LeRobot plugin: the legible_mlp and legible_sac policies.

LeRobot's commands (`lerobot-record`, `lerobot-train`, `lerobot-eval`, ...) import every installed
distribution whose name starts with `lerobot_policy_` (`register_third_party_plugins()`); importing
this one registers legible-il's policy types with LeRobot. legible-il itself registers nothing
on import: its own commands call the same function explicitly.
"""

from legible_il.plugins import register_policies

REGISTERED = register_policies()
"""The type names this plugin registered."""
