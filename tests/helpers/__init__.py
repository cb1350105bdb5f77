"""Helpers the tests share: the fakes at the boundaries nobody reaches here (``fake_arms``: the
xArm SDK; ``fake_hub``: the Hugging Face Hub), an emulated controller (``emulated_arm``), a
throw-away PostgreSQL (``pg``), dataset corruptions (``corrupt``) and tiny RL runs (``rl``).
Tests import them as ``helpers.NAME``; nothing in ``legible_il`` does."""
