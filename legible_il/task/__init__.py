"""The legible-reach task: viewpoints, scene sampling, reward, the MuJoCo scene and its
simulation, the observation layout and the Gymnasium environment."""
