from pathlib import Path

import pytest
import torch

from habi_zoo.common.checkpoint import CheckpointError, write_checkpoint
from habi_zoo.datagen.goal_ant_file import RECORD_KEYS, read_goal_ant_file, write_goal_ant_file

RECORD = {
    "recipe": {"seed": 0},
    "gradient_steps": 30,
    "env_steps": 124,
    "train_seconds": 1.5,
    "evaluations": [{"gradient_steps": 30, "success": 0.5}],
    "bundle_starts": [],
}


def test_a_goal_ant_file_keeps_its_record_and_weights(tmp_path: Path) -> None:
    weights = {"policy.actor.mu.weight": torch.arange(6.0).reshape(2, 3)}
    path = write_goal_ant_file(tmp_path / "goal-ant.zip", {**RECORD, "ignored": 1}, weights)
    record, tensors = read_goal_ant_file(path)
    assert record == RECORD and set(record) == set(RECORD_KEYS)
    torch.testing.assert_close(tensors["policy.actor.mu.weight"], weights["policy.actor.mu.weight"])


def test_other_files_and_incomplete_records_are_refused(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="missing \\['bundle_starts'\\]"):
        write_goal_ant_file(tmp_path / "a.zip", {k: v for k, v in RECORD.items() if k != "bundle_starts"}, {})
    other = write_checkpoint(tmp_path / "dql.zip", {"algorithm": "DQL"}, {"w": torch.zeros(1)})
    with pytest.raises(CheckpointError, match="not a goal-ant file"):
        read_goal_ant_file(other)
    headless = write_checkpoint(tmp_path / "b.zip", {"kind": "goal-ant", "recipe": {}}, {"w": torch.zeros(1)})
    with pytest.raises(CheckpointError, match="lacks"):
        read_goal_ant_file(headless)
