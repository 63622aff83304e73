"""The goal-ant's bundled file: a run's weights and record in habi-zoo's checkpoint format.

A goal-ant run takes hours and its folder (model, replay buffer) stays on the machine that ran
it. The bundled file keeps what a new machine needs to go on and to drive the antmaze
generators: the SAC actor and critics, the entropy coefficient, the recipe and the run's record
(steps, training seconds, evaluations). Optimizer state, target critics and the replay buffer are
left out; a run started from the file rebuilds them (:func:`habi_zoo.datagen.goal_ant.train_goal_ant`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import torch

from habi_zoo.common.checkpoint import CheckpointError, read_checkpoint, write_checkpoint
from habi_zoo.resources import resource_path

GOAL_ANT_KIND = "goal-ant"
BUNDLED_DIR = "datagen"
"""Under the repository's ``zoo/``: data-generation policies, not registry checkpoints."""
RECORD_KEYS = ("recipe", "gradient_steps", "env_steps", "train_seconds", "evaluations", "bundle_starts")


def bundled_goal_ant_path(seed: int) -> Path:
    """Where a source checkout keeps the bundled goal-ant of ``seed`` (the file may not exist)."""
    try:
        zoo = resource_path("zoo")
    except FileNotFoundError:  # an installed wheel carries no zoo/
        zoo = Path("zoo")
    return zoo / BUNDLED_DIR / f"goal-ant-seed{seed}.zip"


def write_goal_ant_file(path: Path, record: dict[str, Any], tensors: dict[str, torch.Tensor]) -> Path:
    """Write ``tensors`` with ``record`` (the keys of :data:`RECORD_KEYS`, JSON) atomically."""
    missing = [key for key in RECORD_KEYS if key not in record]
    if missing:
        raise ValueError(f"a goal-ant record needs {list(RECORD_KEYS)}; missing {missing}")
    return write_checkpoint(path, {"kind": GOAL_ANT_KIND, **{key: record[key] for key in RECORD_KEYS}}, tensors)


def read_goal_ant_file(path: Path) -> tuple[dict[str, Any], dict[str, torch.Tensor]]:
    """(record, tensors) of a file :func:`write_goal_ant_file` wrote; anything else is refused."""
    config, tensors = read_checkpoint(path)
    if config.get("kind") != GOAL_ANT_KIND:
        raise CheckpointError(
            f"{path} is not a goal-ant file (config.json kind {config.get('kind')!r}, expected {GOAL_ANT_KIND!r}); "
            "`habi-zoo datasets bundle-ant` writes one from a train-ant run"
        )
    missing = [key for key in RECORD_KEYS if key not in config]
    if missing:
        raise CheckpointError(f"the goal-ant file {path} lacks {missing} in its config.json")
    return {key: config[key] for key in RECORD_KEYS}, tensors
