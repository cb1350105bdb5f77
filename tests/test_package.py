"""Importing ``legible_il`` itself: the environment it sets before anything heavy loads."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

CODE = (
    "import sys, legible_il, mink\n"
    "from diffusers.utils import is_flax_available\n"
    "print('jax' in sys.modules, is_flax_available(), sys.modules['mink'] is not None)"
)


@pytest.mark.parametrize(
    ("setting", "expected"), [(None, "False False True"), ("1", "False True True")]
)
def test_the_ik_solver_and_diffusers_load_no_jax_unless_the_user_asks(setting, expected):
    """JAX serves sbx only; mink's QP solvers and LeRobot's diffusers would load it for
    nothing (2 to 3 s a process). A user's own USE_FLAX still wins."""
    env = {k: v for k, v in os.environ.items() if k != "USE_FLAX"}
    if setting is not None:
        env["USE_FLAX"] = setting
    out = subprocess.run(
        [sys.executable, "-c", CODE], capture_output=True, text=True, timeout=120, env=env
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.split("\n")[-2] == expected
