"""Evaluation split over Ray workers: contiguous blocks of episodes, merged in episode order.

Episode i is still reset, and its noise stream seeded, with ``seed + i``, so the merged episodes
equal a single-process ``habi_zoo.evaluation.evaluate`` of the same episodes, with any ``n_envs``.
"""

from __future__ import annotations

from typing import Any

import torch

from habi_zoo.algos import load_model
from habi_zoo.common.ray_runtime import connect
from habi_zoo.evaluation import EvalResult, episode_blocks, evaluate


def _evaluate_block(
    name: str, overrides: dict[str, Any], task: str, first: int, count: int, n_envs: int, seed: int, deterministic: bool
) -> dict[str, Any]:
    """Runs in a worker: load the model by path or registry name, play episodes first..first+count-1."""

    torch.set_num_threads(1)
    model = load_model(name, **overrides)
    return evaluate(model, task, count, n_envs, seed + first, deterministic, name=name).to_json()


def distributed_evaluate(
    name: str,
    task: str,
    episodes: int,
    seed: int = 0,
    deterministic: bool = True,
    n_envs: int = 1,
    n_shards: int | None = None,
    sampler: dict[str, Any] | None = None,
    address: str | None = None,
) -> EvalResult:
    """Evaluate the checkpoint ``name`` (a path every worker can read, or a registry name) over Ray.

    ``n_shards`` defaults to the cluster's CPU count; ``sampler`` holds inference overrides
    (``{"n_candidates": 5}``). ``decision_seconds`` sums the workers' time
    inside ``predict``, so decisions/s stays a per-process speed.
    """
    ray = connect(address)
    if n_shards is None:
        n_shards = max(1, int(ray.cluster_resources().get("CPU", 1)))
    remote = ray.remote(num_cpus=1, max_retries=3)(_evaluate_block)
    overrides = dict(sampler or {})
    blocks = episode_blocks(episodes, n_shards)
    parts = ray.get(
        [remote.remote(name, overrides, task, first, count, n_envs, seed, deterministic) for first, count in blocks]
    )
    return EvalResult.concatenate(name, [EvalResult.from_json(part) for part in parts])
