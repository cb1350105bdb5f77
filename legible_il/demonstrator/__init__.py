"""The scripted legible demonstrator: legible paths (:mod:`~legible_il.demonstrator.planner`),
followed by mink IK (:mod:`~legible_il.demonstrator.ik`), behind LeRobot's ``Teleoperator``
(:mod:`~legible_il.demonstrator.scripted`). ``generate``, ``eval`` and the panel's autopilot
use it; it knows nothing of them.

LeRobot makes a teleoperator from its config by looking up the class (the config's name
without ``Config``) in the config module's parent package: this one. The class loads on
first use, so importing the package stays cheap.
"""

from typing import Any

__all__ = ["ScriptedDemonstrator"]  # pyright: ignore[reportUnsupportedDunderAll] (lazy)


def __getattr__(name: str) -> Any:
    if name == "ScriptedDemonstrator":
        # lazy: torch, LeRobot; importing the package stays cheap
        from legible_il.demonstrator.scripted import ScriptedDemonstrator

        return ScriptedDemonstrator
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
