"""legible-il: viewpoint-aware legible motion for robot arms.

Importing the package is cheap (no MuJoCo, torch or LeRobot import); the subpackages carry
the API: :mod:`legible_il.task`, :mod:`legible_il.legibility`, :mod:`legible_il.robots`
(docs/architecture.md has the floors).
"""

import importlib.util as _util
import os as _os
import sys as _sys

# Offscreen rendering works on a CPU-only machine through EGL (Mesa); MuJoCo reads this on
# import, so it must be set first. A user's own choice (glfw, osmesa) wins.
_os.environ.setdefault("MUJOCO_GL", "egl")

# JAX is installed for sbx's RL algorithms only, yet two imports on every command's path load
# it (2 to 3 s a process, measured in benchmarks/bench_imports.py) for code that never runs here:
# - diffusers, imported by LeRobot for its schedulers, loads flax and JAX for its deprecated
#   Flax models unless USE_FLAX says no (a user's own setting wins);
# - qpsolvers, imported by mink, probes its jaxopt solver by importing JAX before jaxopt, which
#   is not installed, so the probe can only fail; a None entry makes it fail at once.
_os.environ.setdefault("USE_FLAX", "0")
if _util.find_spec("jaxopt") is None:
    _sys.modules.setdefault("qpsolvers.solvers.jaxopt_osqp_", None)  # pyright: ignore[reportArgumentType]

__version__ = "0.1.0"
