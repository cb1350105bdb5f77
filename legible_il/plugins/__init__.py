"""legible-il's parts as LeRobot plugins: explicit registration, one function per kind.

LeRobot's commands find third-party parts by importing installed distributions named
``lerobot_robot_*``, ``lerobot_teleoperator_*``, ``lerobot_policy_*`` and ``lerobot_env_*``
(``register_third_party_plugins()``); this repository's ``packages/`` holds one such
distribution per kind, each calling the function here. Importing ``legible_il`` registers
nothing; legible-il's own code calls these where it needs LeRobot to know a type. Every
function is idempotent and returns the type names it registered.

The config classes are LeRobot ``ChoiceRegistry`` subclasses: LeRobot instantiates a device
from its config by importing the device class from the config module's parent package, so
``legible_il.robots`` and ``legible_il.teleop`` export their devices lazily.
"""

from __future__ import annotations

__all__ = [
    "ENV_TYPE",
    "register_all",
    "register_env",
    "register_policies",
    "register_robots",
    "register_teleoperators",
]

ENV_TYPE = "legible_il_reach"
"""``lerobot-eval --env.type=legible_il_reach``: the legible-reach task, LeRobot-style."""


def register_robots() -> list[str]:
    """``legible_il_xarm6_sim`` and ``legible_il_xarm6_real`` as LeRobot robot types."""
    from lerobot.robots.config import RobotConfig

    # lazy: each kind loads only its own part (LeRobot plugin discovery)
    from legible_il.robots.real import ROBOT_TYPE as REAL
    from legible_il.robots.real import XArm6RealConfig
    from legible_il.robots.sim import ROBOT_TYPE as SIM
    from legible_il.robots.sim import XArm6SimConfig

    RobotConfig.register_subclass(SIM, XArm6SimConfig)
    RobotConfig.register_subclass(REAL, XArm6RealConfig)
    return [SIM, REAL]


def register_teleoperators() -> list[str]:
    """``legible_il_scripted``, the scripted legible demonstrator, as a teleoperator type."""
    from lerobot.teleoperators.config import TeleoperatorConfig

    # lazy: each kind loads only its own part (LeRobot plugin discovery)
    from legible_il.demonstrator.scripted import TELEOP_TYPE, ScriptedDemonstratorConfig

    TeleoperatorConfig.register_subclass(TELEOP_TYPE, ScriptedDemonstratorConfig)
    return [TELEOP_TYPE]


def register_policies() -> list[str]:
    """``legible_mlp`` (behaviour cloning) and ``legible_sac`` (the SAC actor)."""
    # lazy: each kind loads only its own part (LeRobot plugin discovery)
    from legible_il.policies.kinds import register_policies as register

    return register()


def register_env() -> list[str]:
    """``legible_il_reach`` as a LeRobot ``EnvConfig`` (its Gymnasium environment is
    registered when LeRobot makes it)."""
    from lerobot.envs.configs import EnvConfig

    # lazy: each kind loads only its own part (LeRobot plugin discovery)
    from legible_il.plugins.env import LegibleReachEnvConfig

    EnvConfig.register_subclass(ENV_TYPE, LegibleReachEnvConfig)
    return [ENV_TYPE]


def register_all() -> list[str]:
    """Every kind above."""
    return [*register_robots(), *register_teleoperators(), *register_policies(), *register_env()]
