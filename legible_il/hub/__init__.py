"""Share datasets and policies through the Hugging Face Hub.

``dataset`` pushes through LeRobot's own ``LeRobotDataset.push_to_hub`` and pulls the version
LeRobot's resolution picks; ``policy`` pushes a trained policy with a model card and pulls it;
``resolve`` turns a path or a repo id into a local folder (pulling on demand) for train, eval
and rollout. Importing this package imports nothing heavy.
"""
