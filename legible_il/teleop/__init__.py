"""Teleoperators: the scripted legible demonstrator and the browser panel.

LeRobot makes a teleoperator from its config by looking up the class (the config's name
without ``Config``) in the config module's parent package: this one. The class loads on
first use, so importing the package stays cheap.
"""

from typing import Any

__all__ = ["ScriptedDemonstrator"]  # pyright: ignore[reportUnsupportedDunderAll] (lazy)


def __getattr__(name: str) -> Any:
    if name == "ScriptedDemonstrator":
        from legible_il.teleop.scripted import ScriptedDemonstrator

        return ScriptedDemonstrator
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
