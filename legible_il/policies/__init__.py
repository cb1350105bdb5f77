"""Policies in LeRobot's format: the behaviour-cloning MLP (``legible_mlp``), its training and
rollouts, and the exported SAC actor (``legible_sac``, :mod:`~legible_il.policies.sac`)."""
