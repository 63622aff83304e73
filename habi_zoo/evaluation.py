"""Scores: D4RL-style normalized scores with each dataset's own reference scores."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from habi_zoo.data.dataset import OfflineDataset


def reference_scores(task_or_dataset: str | OfflineDataset | Any) -> tuple[float, float]:
    """(ref_min, ref_max) of a dataset: an OfflineDataset, a MinariDataset, a task name or an id."""
    if isinstance(task_or_dataset, OfflineDataset):
        refs = task_or_dataset.ref_scores
        name = task_or_dataset.dataset_id
    else:
        if isinstance(task_or_dataset, str):
            from habi_zoo.data.minari_io import open_minari

            task_or_dataset = open_minari(task_or_dataset)
        meta = task_or_dataset.storage.metadata
        name = task_or_dataset.spec.dataset_id
        lo, hi = meta.get("ref_min_score"), meta.get("ref_max_score")
        refs = (float(lo), float(hi)) if lo is not None and hi is not None else None
    if refs is None:
        raise ValueError(f"dataset {name!r} has no ref_min_score/ref_max_score in its metadata")
    if refs[1] == refs[0]:
        raise ValueError(f"dataset {name!r} has equal reference scores {refs}")
    return refs


def normalized_score(task_or_dataset: str | OfflineDataset | Any, returns: Any) -> np.ndarray:
    """100 * (return - ref_min) / (ref_max - ref_min): Minari's normalized score, D4RL-scaled.

    ``returns`` is a scalar or an array of episode returns; the result has the same shape.
    """
    lo, hi = reference_scores(task_or_dataset)
    return 100.0 * (np.asarray(returns, dtype=np.float64) - lo) / (hi - lo)


@dataclass
class EvalResult:
    """Episode statistics of one model on one task (fixed seeds: episode i starts with seed + i)."""

    name: str
    task: str
    dataset_id: str
    episodes: int
    returns: list[float]
    successes: list[bool] | None
    decisions: int
    decision_seconds: float
    action_digests: list[str] | None = None
    """Per episode, a sha256 of every action taken: equal digests mean the very same episode."""

    @property
    def mean_return(self) -> float:
        return float(np.mean(self.returns))

    @property
    def return_se(self) -> float:
        return float(np.std(self.returns) / np.sqrt(len(self.returns)))

    def summary(self, scores: np.ndarray | None) -> dict[str, Any]:
        out: dict[str, Any] = {
            "name": self.name,
            "task": self.task,
            "dataset_id": self.dataset_id,
            "episodes": self.episodes,
            "mean_return": self.mean_return,
            "return_se": self.return_se,
            "success_rate": float(np.mean(self.successes)) if self.successes is not None else None,
            "decisions_per_second": self.decisions / max(self.decision_seconds, 1e-12),
        }
        if scores is not None:
            out["normalized_score"] = float(scores.mean())
            out["normalized_score_se"] = float(scores.std() / np.sqrt(len(scores)))
        return out


def evaluate(
    model: Any,
    task: str,
    episodes: int = 10,
    n_envs: int = 1,
    seed: int = 0,
    deterministic: bool = True,
    name: str = "model",
    progress: bool = False,
) -> EvalResult:
    """Run ``episodes`` episodes of ``model.predict`` in ``n_envs`` copies of the task's eval env.

    Episode i is reset with ``seed + i``, whatever env runs it. Observations of the active envs
    are batched into one ``predict`` call per step. With one env the model's sampler is also
    reseeded with ``seed + i`` at each episode start, so every episode's numbers depend on its seed
    alone: a split of the episodes over processes (habi_zoo.distributed) gives the same returns.
    With several envs the sampler's noise is shared by the batch, so returns also depend on n_envs.
    """
    import hashlib
    import time

    from tqdm.auto import tqdm

    from habi_zoo.envs import make_env

    if episodes < 1 or n_envs < 1:
        raise ValueError(f"episodes and n_envs must be >= 1, got {episodes} and {n_envs}")
    envs = [make_env(task) for _ in range(min(n_envs, episodes))]
    returns: list[float] = [0.0] * episodes
    successes: list[bool] = [False] * episodes
    digests = [hashlib.sha256() for _ in range(episodes)]
    saw_success = False
    running: dict[int, tuple[int, Any]] = {}  # env index -> (episode, last observation)
    next_episode, decisions, seconds = 0, 0, 0.0
    bar = tqdm(total=episodes, desc=f"evaluating {name}", unit="episode", disable=not progress)

    def start(env_index: int) -> None:
        nonlocal next_episode
        if len(envs) == 1 and hasattr(model, "set_random_seed"):
            model.set_random_seed(seed + next_episode)
        obs, _ = envs[env_index].reset(seed=seed + next_episode)
        running[env_index] = (next_episode, obs)
        next_episode += 1

    if hasattr(model, "warm_up"):
        model.warm_up(len(envs))  # e.g. HI's ONNX exports: seconds that are not decisions
    try:
        for i in range(len(envs)):
            start(i)
        while running:
            order = sorted(running)
            observations = [running[i][1] for i in order]
            batch = _stack(observations)
            tic = time.perf_counter()
            actions, _ = model.predict(batch, deterministic=deterministic)
            seconds += time.perf_counter() - tic
            decisions += len(order)
            for row, i in enumerate(order):
                episode, _ = running[i]
                digests[episode].update(np.ascontiguousarray(actions[row], dtype=np.float32).tobytes())
                obs, reward, terminated, truncated, info = envs[i].step(actions[row])
                returns[episode] += float(reward)
                if "success" in info:
                    saw_success = True
                    successes[episode] = successes[episode] or bool(info["success"])
                if terminated or truncated:
                    del running[i]
                    bar.update(1)
                    if next_episode < episodes:
                        start(i)
                else:
                    running[i] = (episode, obs)
    finally:
        bar.close()
        for env in envs:
            env.close()
    dataset_id = getattr(model, "dataset_id", "")
    return EvalResult(
        name,
        task,
        dataset_id,
        episodes,
        returns,
        successes if saw_success else None,
        decisions,
        seconds,
        [d.hexdigest()[:16] for d in digests],
    )


def _stack(observations: list[Any]) -> Any:
    """A list of observations (arrays or dicts of arrays) -> one batch."""
    first = observations[0]
    if isinstance(first, dict):
        return {key: _stack([o[key] for o in observations]) for key in first}
    return np.stack([np.asarray(o) for o in observations])
