"""Kitchen datasets from the scripted demonstrator: compositions, Minari structure, atomic resumable writes."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import gymnasium as gym
import minari
import numpy as np
import pytest

from habi_zoo.data.minari_io import is_local
from habi_zoo.data.tasks import get_task
from habi_zoo.datagen.kitchen import (
    KitchenRecipe,
    demonstrate_episode,
    generate_kitchen,
    sample_plan,
    work_folder,
)

TARGETS = {
    "complete": ["microwave", "kettle", "light switch", "slide cabinet"],
    "mixed": ["microwave", "kettle", "bottom burner", "light switch"],
}


@pytest.fixture
def private_root(tmp_path: Path) -> Iterator[Path]:
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("MINARI_DATASETS_PATH", str(tmp_path))
        yield tmp_path


def test_plans_follow_d4rl_compositions() -> None:
    rng = np.random.default_rng(0)
    complete = [sample_plan(KitchenRecipe("complete"), rng) for _ in range(20)]
    assert all(plan == TARGETS["complete"] for plan in complete)
    mixed = [sample_plan(KitchenRecipe("mixed"), rng) for _ in range(300)]
    assert not any(set(TARGETS["mixed"]) <= set(plan) for plan in mixed)
    assert all(2 <= len(plan) <= 4 and len(set(plan)) == len(plan) for plan in mixed)
    assert len({tuple(plan) for plan in mixed}) > 100  # many orders and subsets, not a few paths
    partial = [sample_plan(KitchenRecipe("partial"), rng) for _ in range(300)]
    full = sum(plan == TARGETS["complete"] for plan in partial)
    assert 100 < full < 200  # about half do the four targets (full_plan_share 0.5), the rest do not
    assert all(plan == TARGETS["complete"] or not set(TARGETS["complete"]) <= set(plan) for plan in partial)


def test_bad_settings_are_refused() -> None:
    with pytest.raises(ValueError, match="expected one of complete, partial, mixed"):
        KitchenRecipe("hard").validate()
    with pytest.raises(ValueError, match="full_plan_share must lie in"):
        KitchenRecipe("partial", full_plan_share=1.5).validate()


def test_generation_is_atomic_resumable_and_reproducible(private_root: Path) -> None:
    recipe = KitchenRecipe("mixed", episodes=4, shard_size=2, seed=3)
    dataset_id = "habi-zoo/kitchen/mixed-scripted-v0"

    def interrupt(index: int) -> None:
        if index == 2:  # the first episode of the second shard
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        generate_kitchen("mixed", recipe, progress=False, on_episode=interrupt)
    assert not is_local(dataset_id)
    shards = sorted(p.name for p in work_folder(recipe).glob("shard-*.npz"))
    assert shards == ["shard-00000.npz"]  # the finished shard survives; the unfinished one left nothing

    assert generate_kitchen("mixed", recipe, progress=False) == dataset_id
    dataset = minari.load_dataset(dataset_id)
    assert dataset.total_episodes == 4
    meta = dataset.storage.metadata
    assert (meta["ref_min_score"], meta["ref_max_score"]) == (0.0, 4.0)
    assert meta["habi_zoo_task"] == "kitchen-mixed-scripted"
    assert "Not D4RL's kitchen-mixed data" in meta["description"]
    recipe_meta = meta["habi_zoo_recipe"]
    assert recipe_meta["seed"] == 3 and recipe_meta["demonstrator"]["noise_std"] == 0.1
    assert recipe_meta["diversity"]["episodes_with_all_four_targets"] == 0

    eval_env = dataset.recover_environment(eval_env=True)
    assert eval_env.spec is not None and eval_env.spec.max_episode_steps == 450
    assert eval_env.spec.kwargs["tasks_to_complete"] == TARGETS["mixed"]
    episodes = list(dataset.iterate_episodes())
    first = episodes[0]
    # Minari's kitchen structure: the 59-d state plus per-task achieved and desired goals.
    assert first.observations["observation"].shape == (len(first.actions) + 1, 59)
    assert set(first.observations["desired_goal"]) == set(TARGETS["mixed"])
    assert all(np.all(np.abs(e.actions) <= 1.0) for e in episodes)
    eval_env.close()

    # Episode 0, demonstrated again on its own, is the same episode: each has its own stream.
    env = gym.make("FrankaKitchen-v1", **get_task("kitchen-mixed-scripted").data_env_kwargs)
    again = demonstrate_episode(env, recipe, 0)
    env.close()
    np.testing.assert_array_equal(again.actions, first.actions)
    np.testing.assert_array_equal(again.observations["observation"], first.observations["observation"])


def test_complete_keeps_only_episodes_that_did_all_four(private_root: Path) -> None:
    dataset = minari.load_dataset(generate_kitchen("complete", KitchenRecipe("complete", episodes=2), progress=False))
    for episode in dataset.iterate_episodes():
        assert episode.rewards[-1] == 4.0  # the four targets are done when the episode ends
    assert dataset.storage.metadata["habi_zoo_recipe"]["diversity"]["episodes_with_all_four_targets"] == 2
