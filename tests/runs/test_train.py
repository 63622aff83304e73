"""Training into run folders: what ``--resume`` may change about a run."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from habi_zoo import DQL, HI
from habi_zoo.runs.folders import latest_checkpoint, load_resumable
from habi_zoo.runs.train import TrainRequest, train
from tests.algos.hi.test_visits import VISITING
from tests.test_analysis import TINY_DQL


def test_resume_with_more_visit_rounds_records_them_and_plays_them(umaze_small: str, tmp_path: Path) -> None:
    teacher = tmp_path / "teacher.zip"
    DQL("MlpPolicy", "maze2d-umaze", seed=0, **TINY_DQL).learn(10, log_interval=0).save(teacher)
    first = TrainRequest(
        "hi",
        "maze2d-umaze",
        log_folder=tmp_path / "logs",
        n_timesteps=6,
        hyperparameters={**VISITING, "visit_rounds": 1},
        save_freq=2,
        teacher=str(teacher),
        progress=False,
    )
    train(first)
    run_dir = tmp_path / "logs" / "hi" / "maze2d-umaze_1"

    with pytest.raises(ValueError, match="cannot change latent_dim"):
        train(
            TrainRequest(
                "hi", "maze2d-umaze", log_folder=first.log_folder, resume=True, hyperparameters={"latent_dim": 8}
            )
        )
    more = TrainRequest(
        "hi",
        "maze2d-umaze",
        log_folder=first.log_folder,
        n_timesteps=10,
        hyperparameters={"visit_rounds": 2},
        resume=True,
        progress=False,
        command="habi-zoo train --algo hi --env maze2d-umaze --resume -n 10 --hp visit_rounds=2",
    )
    final = HI.load(train(more))
    assert final.num_timesteps == 10 and final.config.visit_rounds == 2
    config = yaml.safe_load((run_dir / "config.yaml").read_text())
    assert config["n_timesteps"] == 10 and config["hyperparameters"]["visit_rounds"] == 2
    assert config["hyperparameters"]["latent_dim"] == VISITING["latent_dim"]
    assert more.command in (run_dir / "command.txt").read_text()
    last = latest_checkpoint(run_dir)
    assert last is not None and last.name == "step_10.zip"
    resumed = load_resumable(HI, last, "maze2d-umaze", "cpu")
    assert isinstance(resumed, HI) and resumed.visits is not None and resumed.visits.rounds == 2  # at steps 4 and 8
