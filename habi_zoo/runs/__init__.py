"""The experiment layer (rl-zoo3's exp_manager): run folders, resumable checkpoints, and training a
model from a YAML profile into a run that survives interruption."""

from habi_zoo.runs.folders import latest_checkpoint, new_run_dir, newest_finished_model, run_dirs
from habi_zoo.runs.train import TrainRequest, train

__all__ = ["TrainRequest", "latest_checkpoint", "new_run_dir", "newest_finished_model", "run_dirs", "train"]
