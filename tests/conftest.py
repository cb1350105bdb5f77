"""Shared test set-up: offscreen rendering through EGL, as the package does by default."""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
