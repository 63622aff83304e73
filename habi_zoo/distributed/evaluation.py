"""Evaluation split over Ray workers: contiguous blocks of episodes, merged in episode order.

Episode i is still reset, and its noise stream seeded, with ``seed + i``, so the merged episodes
equal a single-process ``habi_zoo.evaluation.evaluate`` of the same episodes, with any ``n_envs``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch

from habi_zoo.algos import load_model
from habi_zoo.common.ray_runtime import connect
from habi_zoo.evaluation import EvalResult, evaluate


def episode_blocks(episodes: int, n_shards: int) -> list[tuple[int, int]]:
    """(first episode, count) of ``n_shards`` near-equal contiguous blocks; empty blocks dropped."""
    if episodes < 1 or n_shards < 1:
        raise ValueError(f"episodes and n_shards must be >= 1, got {episodes} and {n_shards}")
    base, extra = divmod(episodes, n_shards)
    blocks, start = [], 0
    for shard in range(n_shards):
        count = base + (1 if shard < extra else 0)
        if count:
            blocks.append((start, count))
        start += count
    return blocks


def _evaluate_block(
    name: str, overrides: dict[str, Any], task: str, first: int, count: int, n_envs: int, seed: int, deterministic: bool
) -> dict[str, Any]:
    """Runs in a worker: load the model by path or registry name, play episodes first..first+count-1."""

    torch.set_num_threads(1)
    model = load_model(name, **overrides)
    result = evaluate(model, task, count, n_envs, seed + first, deterministic, name=name)
    return {
        "returns": result.returns,
        "successes": result.successes,
        "decisions": result.decisions,
        "seconds": result.decision_seconds,
        "digests": result.action_digests,
        "rewards": [r.tolist() for r in result.rewards or []],
        "dataset_id": result.dataset_id,
    }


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
    returns = [r for part in parts for r in part["returns"]]
    has_success = all(part["successes"] is not None for part in parts)
    successes = [bool(s) for part in parts for s in part["successes"]] if has_success else None
    return EvalResult(
        name,
        task,
        parts[0]["dataset_id"],
        episodes,
        returns,
        successes,
        sum(part["decisions"] for part in parts),
        sum(part["seconds"] for part in parts),
        [d for part in parts for d in part["digests"]],
        [np.asarray(r, dtype=np.float32) for part in parts for r in part["rewards"]],
    )
