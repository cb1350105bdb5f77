"""Robots behind LeRobot's Robot interface: the simulated xArm6 (and, later, the real one)."""
