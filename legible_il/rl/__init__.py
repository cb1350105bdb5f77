"""Reinforcement learning of legible reaching: SAC (sbx or Stable-Baselines3) on joint torques
with the paper's viewpoint-aware reward, exported as a ``legible_sac`` LeRobot policy."""
