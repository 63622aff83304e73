from pathlib import Path

import pytest

from habi_zoo.algos.dql import DQLConfig
from habi_zoo.algos.hyperparams import load_hyperparams, split_zoo_keys, tasks_missing
from habi_zoo.data.tasks import UnknownTaskError


def test_every_task_has_dql_hyperparameters() -> None:
    assert tasks_missing("dql", DQLConfig) == []


def test_profiles_merge_default_task_and_cpu_blocks() -> None:
    paper = load_hyperparams("dql", "antmaze-medium-play", DQLConfig, profile="paper")
    assert paper["learning_rate"] == 1e-3 and paper["max_q_backup"] is True and paper["n_timesteps"] == 1_000_000
    cpu = load_hyperparams("dql", "antmaze-medium-play", DQLConfig, profile="cpu")
    assert cpu["n_timesteps"] < paper["n_timesteps"] and cpu["eta"] == paper["eta"]
    maze = load_hyperparams("dql", "maze2d-large", DQLConfig, profile="cpu")
    assert maze["hidden_sizes"] == [128, 128, 128]
    algo, zoo = split_zoo_keys(maze)
    assert "n_timesteps" not in algo and zoo["n_timesteps"] == maze["n_timesteps"]
    DQLConfig.from_kwargs(algo)  # every resolved key is a real hyperparameter


def test_unknown_keys_and_tasks_are_errors(tmp_path: Path) -> None:
    (tmp_path / "dql.yml").write_text("default:\n  learning_rat: 1.0e-3\n")
    with pytest.raises(ValueError, match=r"unknown hyperparameter 'learning_rat'. Did you mean: learning_rate"):
        load_hyperparams("dql", "hopper-medium", DQLConfig, directory=tmp_path)
    (tmp_path / "dql.yml").write_text("default: {}\nhoper-medium: {eta: 1.0}\n")
    with pytest.raises(UnknownTaskError, match="hopper-medium"):
        load_hyperparams("dql", "hopper-medium", DQLConfig, directory=tmp_path)
    (tmp_path / "dql.yml").write_text("default:\n  cpu: {etaa: 2}\n")
    with pytest.raises(ValueError, match=r"\[default.cpu\]: unknown hyperparameter 'etaa'"):
        load_hyperparams("dql", "hopper-medium", DQLConfig, directory=tmp_path)
    with pytest.raises(ValueError, match="profile must be one of"):
        load_hyperparams("dql", "hopper-medium", DQLConfig, profile="gpu")


def test_algorithm_reads_its_zoo_hyperparameters() -> None:
    from habi_zoo import DQL

    kwargs, n_timesteps = DQL.zoo_hyperparams("kitchen-partial", profile="paper")
    assert kwargs["eta"] == 0.005 and n_timesteps == 1_000_000
    DQL.config_class.from_kwargs(kwargs)
