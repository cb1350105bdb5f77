"""The browser teleop panel (``legible-il record``, viser): drive the simulated or the real
xArm6, pick the observer's viewpoint, watch the observer's belief and record legible
demonstrations into a LeRobot dataset."""
