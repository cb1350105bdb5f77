"""Datasets: the legible-il LeRobotDataset schema, the durable recorder, generate."""
