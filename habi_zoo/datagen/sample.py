"""Small datasets of the true observation structure, collected in a task's real env.

For tasks whose data cannot be had here (kitchen, antmaze) and for quick tests, this collects
a few thousand steps with ``minari.DataCollector`` in the task's own env, so every code path
runs on the real (nested) observation structure. Such datasets live in the ``habi-zoo-sample``
namespace and are never stored under an official or regenerated id.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import gymnasium as gym
import minari

from habi_zoo.data.tasks import TASK_METADATA_KEY, TASKS, get_task
from habi_zoo.datagen.staging import StagedDataset
from habi_zoo.envs.make_env import make_env

SAMPLE_NAMESPACE = "habi-zoo-sample"
_RESERVED_PREFIXES = ("D4RL/", "mujoco/", "habi-zoo/")


def sample_dataset_id(task_name: str) -> str:
    """Default id of a task's sample dataset, e.g. ``habi-zoo-sample/kitchen/kitchen-partial-v0``."""
    task = get_task(task_name)
    return f"{SAMPLE_NAMESPACE}/{task.family}/{task.name}-v0"


def _check_id(dataset_id: str) -> None:
    reserved = {i for t in TASKS.values() for i in (t.official_id, t.regenerated_id) if i}
    if dataset_id in reserved or dataset_id.startswith(_RESERVED_PREFIXES):
        raise ValueError(
            f"refusing to store a sample dataset under {dataset_id!r}: ids under "
            f"{', '.join(_RESERVED_PREFIXES)} are official or regenerated datasets; "
            f"use {SAMPLE_NAMESPACE}/..."
        )


def collect_sample_dataset(
    task_name: str,
    steps: int,
    seed: int = 0,
    dataset_id: str | None = None,
    policy: Callable[[Any], Any] | None = None,
    overwrite: bool = False,
) -> str:
    """Collect ``steps`` steps of ``policy`` (default: uniform random actions) in the task's env.

    Episodes last at most the task's evaluation horizon. The eval env spec and the task's
    published reference scores are stored, so the sample loads, normalizes and evaluates like
    the real dataset. Returns the dataset id.
    """
    if steps < 1:
        raise ValueError(f"steps must be a positive integer, got {steps}")
    task = get_task(task_name)
    dataset_id = dataset_id or sample_dataset_id(task_name)
    _check_id(dataset_id)
    with StagedDataset(dataset_id, overwrite=overwrite) as staged:
        kwargs = {**(task.data_env_kwargs or task.eval_env_kwargs), "max_episode_steps": task.horizon}
        env = gym.make(task.eval_env_id, **kwargs)
        env.action_space.seed(seed)
        act = policy or (lambda _obs: env.action_space.sample())
        collector = minari.DataCollector(env, record_infos=False)
        eval_env = make_env(task.name)
        try:
            obs, _ = collector.reset(seed=seed)
            for step in range(steps):
                obs, _, terminated, truncated, _ = collector.step(act(obs))
                if (terminated or truncated) and step + 1 < steps:
                    obs, _ = collector.reset()
            refs = task.reference_scores
            dataset = collector.create_dataset(
                dataset_id=dataset_id,
                eval_env=eval_env,
                ref_min_score=refs.published_min,
                ref_max_score=refs.published_max,
                algorithm_name="uniform random actions" if policy is None else "user policy",
                author="habi-zoo",
                code_permalink="habi_zoo/datagen/sample.py in the habi-zoo repository",
                description=f"Small sample collected by habi-zoo in the real {task.eval_env_id} env for task "
                f"{task.name}; a test fixture with the true observation structure, not a benchmark dataset.",
            )
            dataset.storage.update_metadata({TASK_METADATA_KEY: task.name, "habi_zoo_sample_seed": seed})
        finally:
            collector.close()
            eval_env.close()
        staged.commit()
    return dataset_id
