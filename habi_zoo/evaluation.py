"""Scores: D4RL-style normalized scores with each dataset's own reference scores."""

from __future__ import annotations

import hashlib
import json
import os
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

import numpy as np
from tqdm.auto import tqdm

from habi_zoo.algos.base import OfflineAlgorithm
from habi_zoo.common.noise import NoiseStreams
from habi_zoo.data.dataset import OfflineDataset
from habi_zoo.data.minari_io import open_minari
from habi_zoo.data.tasks import PaperScoring, get_task
from habi_zoo.envs import make_env
from habi_zoo.registry import sha256_file


def reference_scores(task_or_dataset: str | OfflineDataset | Any) -> tuple[float, float]:
    """(ref_min, ref_max) of a dataset: an OfflineDataset, a MinariDataset, a task name or an id."""
    if isinstance(task_or_dataset, OfflineDataset):
        refs = task_or_dataset.ref_scores
        name = task_or_dataset.dataset_id
    else:
        if isinstance(task_or_dataset, str):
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


def scaled_score(values: Any, ref_min: float, ref_max: float) -> np.ndarray:
    """100 * (value - ref_min) / (ref_max - ref_min), D4RL's normalization; same shape as ``values``."""
    return 100.0 * (np.asarray(values, dtype=np.float64) - ref_min) / (ref_max - ref_min)


def normalized_score(task_or_dataset: str | OfflineDataset | Any, returns: Any) -> np.ndarray:
    """Minari's normalized score, D4RL-scaled, on the dataset's own references.

    ``returns`` is a scalar or an array of episode returns; the result has the same shape.
    """
    return scaled_score(returns, *reference_scores(task_or_dataset))


def model_scores(model: Any, returns: list[float]) -> np.ndarray | None:
    """Normalized scores with the model's training dataset's references: from the dataset when it is
    on disk, else as recorded in the checkpoint; None when neither is known."""
    try:
        return normalized_score(model.dataset_id, returns)
    except Exception:  # the dataset is not on this machine
        refs = getattr(model, "dataset_ref_scores", None)
        return None if refs is None else scaled_score(returns, *refs)


def paper_return(scoring: PaperScoring, rewards: Any) -> float:
    """One episode's raw value by the paper's metric, from its per-step rewards (T,)."""
    rewards = np.asarray(rewards, dtype=np.float64)
    if scoring.metric == "steps_after_first_arrival":
        arrived = np.flatnonzero(rewards > 0)
        return float(len(rewards) - arrived[0]) if arrived.size else 0.0
    total = float(rewards.sum())
    return float(np.clip(total, *scoring.clip)) if scoring.clip is not None else total


def paper_scores(task: str, episode_rewards: list[Any]) -> np.ndarray | None:
    """Per episode, the paper's score: 100 * (paper_return - ref_min) / (ref_max - ref_min) on the
    paper's references (:class:`~habi_zoo.data.tasks.PaperScoring`); None for a task without one."""
    scoring = get_task(task).paper_scoring
    if scoring is None:
        return None
    raw = [paper_return(scoring, rewards) for rewards in episode_rewards]
    return scaled_score(raw, scoring.ref_min, scoring.ref_max)


T = TypeVar("T")

EPISODE_NOISE = "episode streams: NoiseStreams.for_episodes(seed + i)"
EVAL_VARIANTS: dict[str, tuple[dict[str, Any], bool]] = {
    "-n1": ({"n_candidates": 1}, True),
    "-n5": ({"n_candidates": 5}, True),
    "-stochastic": ({}, False),
}
"""The evaluation records kept beside a bundled checkpoint's main one (``zoo/evals/<name>.json``):
suffix -> (sampler overrides, deterministic). ``-n1``: one candidate; ``-n5``: five, the paper's HI,
kept beside a habit that decides by another rule; ``-stochastic``: sampled. A bundled file's
variants are measured again on the file that replaces it."""
"""How a deterministic evaluation draws its noise (recorded in every eval row)."""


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
    rewards: list[np.ndarray] | None = None
    """Per episode, the reward of every step (T_i,)."""

    @property
    def mean_return(self) -> float:
        return float(np.mean(self.returns))

    @property
    def return_se(self) -> float:
        return float(np.std(self.returns) / np.sqrt(len(self.returns)))

    def to_json(self) -> dict[str, Any]:
        """Every field as JSON values (rewards as lists)."""
        return {
            "name": self.name,
            "task": self.task,
            "dataset_id": self.dataset_id,
            "episodes": self.episodes,
            "returns": self.returns,
            "successes": self.successes,
            "decisions": self.decisions,
            "decision_seconds": self.decision_seconds,
            "action_digests": self.action_digests,
            "rewards": None if self.rewards is None else [np.asarray(r).tolist() for r in self.rewards],
        }

    @classmethod
    def from_json(cls, raw: dict[str, Any]) -> EvalResult:
        rewards = raw.get("rewards")
        return cls(
            raw["name"],
            raw["task"],
            raw["dataset_id"],
            int(raw["episodes"]),
            [float(r) for r in raw["returns"]],
            None if raw["successes"] is None else [bool(s) for s in raw["successes"]],
            int(raw["decisions"]),
            float(raw["decision_seconds"]),
            raw.get("action_digests"),
            None if rewards is None else [np.asarray(r, dtype=np.float32) for r in rewards],
        )

    @classmethod
    def concatenate(cls, name: str, parts: Sequence[EvalResult]) -> EvalResult:
        """Blocks of consecutive episodes, in episode order, as one result; decision time adds up."""
        first = parts[0]
        return cls(
            name,
            first.task,
            first.dataset_id,
            sum(p.episodes for p in parts),
            [r for p in parts for r in p.returns],
            _joined([p.successes for p in parts]),
            sum(p.decisions for p in parts),
            sum(p.decision_seconds for p in parts),
            _joined([p.action_digests for p in parts]),
            _joined([p.rewards for p in parts]),
        )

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
        paper = paper_scores(self.task, self.rewards) if self.rewards is not None else None
        if paper is not None:
            out["paper_score"] = float(paper.mean())
            out["paper_score_se"] = float(paper.std() / np.sqrt(len(paper)))
            out["paper_metric"] = get_task(self.task).paper_scoring.source  # type: ignore[union-attr]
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

    Episode i is reset with ``seed + i``, whatever env runs it, and observations of the active
    envs are batched into one ``predict`` call per step.

    - ``deterministic=True``: episode i draws its sampler noise from its own stream, seeded from
      ``seed + i`` (:meth:`~habi_zoo.common.noise.NoiseStreams.for_episodes`). Each episode then
      depends on its seed alone: episodes are independent, and the same whatever ``n_envs`` or
      split over processes (habi_zoo.distributed) plays them.
    - ``deterministic=False``: the model's own generator, seeded once with ``seed``, serves the
      whole batch (``predict()`` as a user loop calls it); episodes then depend on ``n_envs``.

    A model without a ``noise`` argument (e.g. a Stable-Baselines3 policy) is called plainly.
    """

    if episodes < 1 or n_envs < 1:
        raise ValueError(f"episodes and n_envs must be >= 1, got {episodes} and {n_envs}")
    envs = [make_env(task) for _ in range(min(n_envs, episodes))]
    returns: list[float] = [0.0] * episodes
    rewards: list[list[float]] = [[] for _ in range(episodes)]
    successes: list[bool] = [False] * episodes
    digests = [hashlib.sha256() for _ in range(episodes)]
    saw_success = False
    running: dict[int, tuple[int, Any]] = {}  # env index -> (episode, last observation)
    episode_noise = deterministic and isinstance(model, OfflineAlgorithm)
    streams: dict[int, NoiseStreams] = {}  # env index -> its episode's stream
    next_episode, decisions, seconds = 0, 0, 0.0
    bar = tqdm(total=episodes, desc=f"evaluating {name}", unit="episode", disable=not progress)

    def start(env_index: int) -> None:
        nonlocal next_episode
        if episode_noise:
            streams[env_index] = NoiseStreams.for_episodes([seed + next_episode])
        obs, _ = envs[env_index].reset(seed=seed + next_episode)
        running[env_index] = (next_episode, obs)
        next_episode += 1

    if hasattr(model, "warm_up"):
        model.warm_up(len(envs))  # e.g. HI's ONNX exports: seconds that are not decisions
    if not deterministic and hasattr(model, "set_random_seed"):
        model.set_random_seed(seed)
    try:
        for i in range(len(envs)):
            start(i)
        while running:
            order = sorted(running)
            observations = [running[i][1] for i in order]
            batch = _stack(observations)
            tic = time.perf_counter()
            if episode_noise:
                noise = NoiseStreams([g for i in order for g in streams[i].generators])
                actions, _ = model.predict(batch, deterministic=True, noise=noise)
            else:
                actions, _ = model.predict(batch, deterministic=deterministic)
            seconds += time.perf_counter() - tic
            decisions += len(order)
            for row, i in enumerate(order):
                episode, _ = running[i]
                digests[episode].update(np.ascontiguousarray(actions[row], dtype=np.float32).tobytes())
                obs, reward, terminated, truncated, info = envs[i].step(actions[row])
                returns[episode] += float(reward)
                rewards[episode].append(float(reward))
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
        [np.asarray(r, dtype=np.float32) for r in rewards],
    )


def _stack(observations: list[Any]) -> Any:
    """A list of observations (arrays or dicts of arrays) -> one batch."""
    first = observations[0]
    if isinstance(first, dict):
        return {key: _stack([o[key] for o in observations]) for key in first}
    return np.stack([np.asarray(o) for o in observations])


def _joined(lists: Sequence[list[T] | None]) -> list[T] | None:
    """The lists one after another, or None if any is None."""
    if any(values is None for values in lists):
        return None
    return [v for values in lists for v in values]  # type: ignore[union-attr]


def episode_blocks(episodes: int, n_blocks: int) -> list[tuple[int, int]]:
    """(first episode, count) of ``n_blocks`` near-equal contiguous blocks; empty blocks dropped."""
    if episodes < 1 or n_blocks < 1:
        raise ValueError(f"episodes and the number of blocks must be >= 1, got {episodes} and {n_blocks}")
    base, extra = divmod(episodes, n_blocks)
    blocks, start = [], 0
    for block in range(n_blocks):
        count = base + (1 if block < extra else 0)
        if count:
            blocks.append((start, count))
        start += count
    return blocks


def resumable_settings(model: OfflineAlgorithm, path: Path) -> dict[str, Any]:
    """What the blocks of a resumable evaluation depend on besides task and seed: the model file,
    its sha256 and the sampler settings it plays with."""
    return {"model": str(path), "sha256": sha256_file(path), "sampler": model._sampler_settings()}


def settings_key(settings: dict[str, Any]) -> str:
    """12 hex digits naming ``settings``, so that each file and sampler gets a resume folder of its own."""
    return hashlib.sha256(json.dumps(settings, sort_keys=True, default=str).encode()).hexdigest()[:12]


def evaluate_resumable(
    model: Any,
    task: str,
    episodes: int,
    n_envs: int,
    seed: int,
    folder: Path,
    settings: dict[str, Any],
    block_size: int = 10,
    name: str = "model",
) -> EvalResult:
    """A deterministic :func:`evaluate` played in blocks of ``block_size`` episodes, each saved to
    ``folder`` when done, so that an interrupted evaluation continues with its next block.

    Episode i depends on its seed alone, so the blocks together are the single run's episodes.
    ``settings`` (the model file, its sampler settings, ...) are recorded in the folder; a folder
    holding blocks of other settings is refused.
    """
    folder.mkdir(parents=True, exist_ok=True)
    recorded = folder / "settings.json"
    wanted = {"task": task, "seed": seed, **settings}
    if recorded.is_file() and json.loads(recorded.read_text()) != wanted:
        raise ValueError(f"{folder} holds evaluation blocks of other settings; remove it or use another folder")
    recorded.write_text(json.dumps(wanted, indent=2, sort_keys=True, default=str))
    parts = []
    for first, count in episode_blocks(episodes, max(1, -(-episodes // block_size))):
        path = folder / f"episodes-{first}-{count}.json"
        if path.is_file():
            parts.append(EvalResult.from_json(json.loads(path.read_text())))
            continue
        part = evaluate(model, task, count, min(n_envs, count), seed + first, True, name=name)
        tmp = path.with_suffix(".json.tmp")
        tmp.write_text(json.dumps(part.to_json()))
        os.replace(tmp, path)
        parts.append(part)
    return EvalResult.concatenate(name, parts)


def evaluation_row(model: Any, result: EvalResult, seed: int, n_envs: int, deterministic: bool) -> dict[str, Any]:
    """One row of ``habi-zoo eval --json``: the summary with the model's normalized scores, the
    decision rule (algorithm, sampler settings), the noise protocol, and every episode's return
    and action digest."""
    return (
        result.summary(model_scores(model, result.returns))
        | {"algo": model.algorithm_name, "n_candidates": getattr(model, "n_candidates", None)}
        | {"sampler": model._sampler_settings(), "seed": seed, "n_envs": n_envs, "deterministic": deterministic}
        | {"noise": EPISODE_NOISE if deterministic else f"model generator (seeded {seed})"}
        | {"returns": result.returns, "action_digests": result.action_digests}
    )


REGISTRY_RESULT_KEYS = (
    "normalized_score",
    "normalized_score_se",
    "paper_score",
    "paper_score_se",
    "paper_metric",
    "mean_return",
    "return_se",
    "success_rate",
    "episodes",
)


def registry_results(row: dict[str, Any]) -> dict[str, Any]:
    """The registry's ``results`` of an evaluation row: its scores rounded, and how it was measured."""
    out: dict[str, Any] = {
        k: (round(row[k], 3) if isinstance(row[k], float) else row[k]) for k in REGISTRY_RESULT_KEYS if k in row
    }
    out["decisions_per_second"] = round(float(row["decisions_per_second"]), 1)
    for key in ("seed", "n_envs", "deterministic", "noise", "sampler", "dataset_id"):
        if key in row:
            out[key] = row[key]
    return out
