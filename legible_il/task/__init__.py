"""The legible-reach task: viewpoints, scene sampling, reward, MuJoCo scene and environment."""
