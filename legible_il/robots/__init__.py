"""Robots behind LeRobot's Robot interface: the simulated xArm6 and the real one.

LeRobot makes a device from its config by looking up the class (the config's name without
``Config``) in the config module's parent package: this one. The classes load on first use,
so importing the package stays cheap.
"""

from typing import Any

__all__ = ["XArm6Real", "XArm6Sim"]  # pyright: ignore[reportUnsupportedDunderAll] (lazy)

_LAZY = {"XArm6Sim": "legible_il.robots.sim", "XArm6Real": "legible_il.robots.real"}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
