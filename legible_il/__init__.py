"""legible-il: viewpoint-aware legible motion for robot arms.

Importing the package is cheap (no MuJoCo, torch or LeRobot import); the subpackages carry
the API: :mod:`legible_il.task`, :mod:`legible_il.legibility`, :mod:`legible_il.robots`
(docs/architecture.md has the floors).
"""

import os as _os

# Offscreen rendering works on a CPU-only machine through EGL (Mesa); MuJoCo reads this on
# import, so it must be set first. A user's own choice (glfw, osmesa) wins.
_os.environ.setdefault("MUJOCO_GL", "egl")

__version__ = "0.1.0"
