from pathlib import Path

import minari
import pytest

from habi_zoo.data.dataset import load_dataset
from habi_zoo.datagen.sample import collect_sample_dataset, sample_dataset_id
from habi_zoo.evaluation import normalized_score


@pytest.mark.parametrize(
    ("task_name", "obs_dim", "act_dim"),
    [("kitchen-partial", 59, 9), ("antmaze-medium-diverse", 29, 8), ("walker2d-medium-expert", 17, 6)],
)
def test_sample_has_the_real_observation_structure(
    empty_root: Path, task_name: str, obs_dim: int, act_dim: int
) -> None:
    dataset_id = collect_sample_dataset(task_name, steps=120, seed=1)
    assert dataset_id == sample_dataset_id(task_name) and dataset_id.startswith("habi-zoo-sample/")
    raw = minari.load_dataset(dataset_id)
    assert raw.total_steps == 120
    data = load_dataset(dataset_id)
    assert data.task is not None and data.task.name == task_name
    assert (data.obs_dim, data.act_dim) == (obs_dim, act_dim)
    assert normalized_score(data, data.ref_scores[1]) == pytest.approx(100.0)  # type: ignore[index]


def test_kitchen_sample_keeps_nested_goal_dicts(empty_root: Path) -> None:
    dataset_id = collect_sample_dataset("kitchen-mixed", steps=20)
    episode = next(iter(minari.load_dataset(dataset_id).iterate_episodes()))
    assert set(episode.observations["desired_goal"]) == {
        "microwave",
        "kettle",
        "bottom burner",
        "light switch",
    }
    assert episode.observations["observation"].shape == (21, 59)


def test_sample_refuses_official_and_regenerated_ids(empty_root: Path) -> None:
    for reserved in ("D4RL/kitchen/partial-v2", "habi-zoo/pointmaze/umaze-v2", "mujoco/hopper/medium-v0"):
        with pytest.raises(ValueError, match="refusing to store a sample dataset"):
            collect_sample_dataset("kitchen-partial", steps=5, dataset_id=reserved)
    assert not any(empty_root.iterdir())


def test_episodes_stop_at_the_task_horizon(empty_root: Path) -> None:
    data = load_dataset(collect_sample_dataset("hopper-medium", steps=50))
    assert data.episode_lengths.max() <= 1000
    assert data.n_transitions == 50
