"""Policies: the behaviour-cloning MLP (``legible_mlp``), its training and its rollouts."""
