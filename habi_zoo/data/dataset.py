"""OfflineDataset: a Minari dataset flattened into arrays, with provenance and statistics."""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np
from gymnasium import spaces
from tqdm.auto import tqdm

from habi_zoo.common.normalization import GaussianNormalizer
from habi_zoo.common.preprocessing import flatten_dict_batch, leaf_paths
from habi_zoo.data.batches import TrajectoryWindows, TransitionBatch, make_windows
from habi_zoo.data.flat_cache import cache_name, dataset_cache_dir, read_flat, write_flat
from habi_zoo.data.minari_io import dataset_checksum, open_minari
from habi_zoo.data.tasks import TASK_METADATA_KEY, TASKS, Task, task_for_dataset_id


@dataclass
class OfflineDataset:
    """Flat arrays of an offline dataset.

    ``observations`` holds every state once, including each episode's final observation, so
    there are ``n_transitions + n_episodes`` rows; transition ``i`` goes from
    ``observations[obs_index[i]]`` to ``observations[obs_index[i] + 1]``.
    """

    observations: np.ndarray  # (S, obs_dim) float32, dict observations flattened in ``obs_keys`` order
    actions: np.ndarray  # (N, act_dim) float32
    rewards: np.ndarray  # (N,) float32
    terminals: np.ndarray  # (N,) bool
    timeouts: np.ndarray  # (N,) bool
    obs_index: np.ndarray  # (N,) int64
    episode_state_starts: np.ndarray  # (E,) int64
    episode_lengths: np.ndarray  # (E,) int64, transitions per episode
    observation_space: spaces.Space[Any]
    action_space: spaces.Box
    obs_keys: tuple[str, ...] | None
    dataset_id: str
    checksum: str
    task: Task | None = None
    metadata: dict[str, Any] = field(default_factory=dict)

    # ---- construction -------------------------------------------------------------------

    @classmethod
    def from_minari(
        cls,
        minari_dataset: Any,
        obs_keys: Sequence[str] | None = None,
        progress: bool = False,
        cache_dir: Path | None = None,
    ) -> OfflineDataset:
        """Flatten a loaded ``minari.MinariDataset``; ``obs_keys`` defaults to the task's keys.

        With ``cache_dir``, the flat arrays are kept there under the data files' checksum and the
        observation keys, so a later load of the same files reads one ``.npz`` instead of every
        episode.
        """
        dataset_id = minari_dataset.spec.dataset_id
        metadata = dict(minari_dataset.storage.metadata)
        task = task_for_dataset_id(dataset_id) or TASKS.get(metadata.get(TASK_METADATA_KEY, ""))
        obs_space = minari_dataset.observation_space
        keys = _choose_keys(obs_space, obs_keys if obs_keys is not None else (task.obs_keys if task else None))
        checksum = dataset_checksum(dataset_id)
        cache_file = cache_dir / cache_name(checksum, keys) if cache_dir is not None else None
        flat = read_flat(cache_file) if cache_file is not None else None
        if flat is None:
            flat = _flatten_episodes(minari_dataset, keys, progress)
            if cache_file is not None:
                write_flat(cache_file, flat)
        lengths = flat.pop("episode_lengths")
        return cls._from_flat(
            flat,
            lengths,
            observation_space=obs_space,
            action_space=minari_dataset.action_space,
            obs_keys=keys,
            dataset_id=dataset_id,
            checksum=checksum,
            task=task,
            metadata=metadata,
        )

    @classmethod
    def from_episode_arrays(
        cls,
        observations: Sequence[np.ndarray],
        actions: Sequence[np.ndarray],
        rewards: Sequence[np.ndarray],
        terminals: Sequence[np.ndarray],
        timeouts: Sequence[np.ndarray],
        *,
        observation_space: spaces.Space[Any],
        action_space: spaces.Box,
        obs_keys: tuple[str, ...] | None,
        dataset_id: str,
        checksum: str | None = None,
        task: Task | None = None,
        metadata: dict[str, Any] | None = None,
    ) -> OfflineDataset:
        """Build from per-episode arrays: observations (T+1, d), the rest with T rows each."""
        lengths = _episode_lengths(observations, actions)
        arrays = _concatenate(observations, actions, rewards, terminals, timeouts)
        return cls._from_flat(
            arrays,
            lengths,
            observation_space=observation_space,
            action_space=action_space,
            obs_keys=obs_keys,
            dataset_id=dataset_id,
            checksum=_array_checksum(arrays) if checksum is None else checksum,
            task=task,
            metadata=metadata,
        )

    @classmethod
    def _from_flat(
        cls,
        arrays: dict[str, np.ndarray],
        lengths: np.ndarray,
        *,
        observation_space: spaces.Space[Any],
        action_space: spaces.Box,
        obs_keys: tuple[str, ...] | None,
        dataset_id: str,
        checksum: str,
        task: Task | None,
        metadata: dict[str, Any] | None,
    ) -> OfflineDataset:
        """From the concatenated arrays of :func:`_concatenate` and the (E,) episode lengths."""
        state_starts = np.concatenate([[0], np.cumsum(lengths + 1)[:-1]]).astype(np.int64)
        transition_starts = np.cumsum(lengths) - lengths
        obs_index = np.arange(int(lengths.sum()), dtype=np.int64) + np.repeat(state_starts - transition_starts, lengths)
        return cls(
            **arrays,
            obs_index=obs_index,
            episode_state_starts=state_starts,
            episode_lengths=lengths,
            observation_space=observation_space,
            action_space=action_space,
            obs_keys=obs_keys,
            dataset_id=dataset_id,
            checksum=checksum,
            task=task,
            metadata=metadata or {},
        )

    # ---- views --------------------------------------------------------------------------

    @property
    def n_transitions(self) -> int:
        return int(self.actions.shape[0])

    @property
    def n_episodes(self) -> int:
        return int(self.episode_lengths.shape[0])

    @property
    def obs_dim(self) -> int:
        return int(self.observations.shape[1])

    @property
    def act_dim(self) -> int:
        return int(self.actions.shape[1])

    def transitions(self, rows: np.ndarray | None = None) -> TransitionBatch:
        """Transitions ``rows`` (default: all) as a :class:`TransitionBatch`."""
        idx = self.obs_index if rows is None else self.obs_index[rows]
        sel = slice(None) if rows is None else rows
        return TransitionBatch(
            observations=self.observations[idx],
            actions=self.actions[sel],
            rewards=self.rewards[sel],
            next_observations=self.observations[idx + 1],
            terminals=self.terminals[sel],
            timeouts=self.timeouts[sel],
        )

    def sample_transitions(self, batch_size: int, rng: np.random.Generator) -> TransitionBatch:
        return self.transitions(rng.integers(0, self.n_transitions, size=batch_size))

    def windows(self, horizon: int, stride: int, pad: bool = True) -> TrajectoryWindows:
        """Windows of ``horizon`` states ``stride`` steps apart (see :class:`TrajectoryWindows`)."""
        return make_windows(self.obs_index, self.episode_state_starts, self.episode_lengths, horizon, stride, pad)

    def window_states(self, windows: TrajectoryWindows, rows: np.ndarray) -> np.ndarray:
        """States of windows ``rows``: (len(rows), horizon, obs_dim)."""
        return self.observations[windows.state_indices(rows)]

    @cached_property
    def obs_normalizer(self) -> GaussianNormalizer:
        """Per-feature mean/std over all states."""
        return GaussianNormalizer.fit(self.observations)

    @property
    def ref_scores(self) -> tuple[float, float] | None:
        """The dataset's own (ref_min_score, ref_max_score), when its metadata has both."""
        lo, hi = self.metadata.get("ref_min_score"), self.metadata.get("ref_max_score")
        return (float(lo), float(hi)) if lo is not None and hi is not None else None

    def summary(self) -> dict[str, Any]:
        """Counts and statistics for ``habi-zoo datasets info``."""
        returns = np.add.reduceat(self.rewards, np.concatenate([[0], np.cumsum(self.episode_lengths)[:-1]]))
        return {
            "dataset_id": self.dataset_id,
            "task": self.task.name if self.task else None,
            "episodes": self.n_episodes,
            "transitions": self.n_transitions,
            "obs_keys": list(self.obs_keys) if self.obs_keys else None,
            "obs_dim": self.obs_dim,
            "act_dim": self.act_dim,
            "mean_episode_length": float(self.episode_lengths.mean()),
            "mean_episode_return": float(returns.mean()),
            "terminals": int(self.terminals.sum()),
            "timeouts": int(self.timeouts.sum()),
            "ref_min_score": self.metadata.get("ref_min_score"),
            "ref_max_score": self.metadata.get("ref_max_score"),
            "checksum": self.checksum,
        }


def _choose_keys(space: spaces.Space[Any], keys: Sequence[str] | None) -> tuple[str, ...] | None:
    if not isinstance(space, spaces.Dict):
        if keys:
            raise ValueError(f"obs_keys {list(keys)} given but the observation space is a {type(space).__name__}")
        return None
    available = leaf_paths(space)
    chosen = tuple(keys) if keys else tuple(available)
    for key in chosen:
        if key not in available:
            raise ValueError(f"observation key {key!r} is not in the dataset (keys: {available})")
    return chosen


def _episode_lengths(observations: Sequence[np.ndarray], actions: Sequence[np.ndarray]) -> np.ndarray:
    """(E,) transitions per episode; each episode has one observation more than actions."""
    lengths = np.asarray([len(a) for a in actions], dtype=np.int64)
    for i, (obs, n) in enumerate(zip(observations, lengths, strict=True)):
        if len(obs) != n + 1:
            raise ValueError(f"episode {i}: expected {n + 1} observations for {n} actions, got {len(obs)}")
    return lengths


def _concatenate(
    observations: Sequence[np.ndarray],
    actions: Sequence[np.ndarray],
    rewards: Sequence[np.ndarray],
    terminals: Sequence[np.ndarray],
    timeouts: Sequence[np.ndarray],
) -> dict[str, np.ndarray]:
    """The episodes' arrays end to end: observations (S, d) float32, actions (N, a), rewards,
    terminals and timeouts (N,)."""
    return dict(
        observations=np.concatenate(observations).astype(np.float32),
        actions=np.concatenate(actions).astype(np.float32),
        rewards=np.concatenate(rewards).astype(np.float32),
        terminals=np.concatenate(terminals).astype(bool),
        timeouts=np.concatenate(timeouts).astype(bool),
    )


def _flatten_episodes(minari_dataset: Any, keys: tuple[str, ...] | None, progress: bool) -> dict[str, np.ndarray]:
    """Every episode of ``minari_dataset`` read and concatenated, with its (E,) ``episode_lengths``."""
    episodes = minari_dataset.iterate_episodes()
    if progress:
        episodes = tqdm(episodes, total=minari_dataset.total_episodes, desc=f"loading {minari_dataset.spec.dataset_id}")
    obs_parts, act_parts, rew_parts, term_parts, trunc_parts = [], [], [], [], []
    for ep in episodes:
        obs = ep.observations
        flat = flatten_dict_batch(obs, keys, leading=1) if keys else np.asarray(obs, np.float32)
        obs_parts.append(flat.reshape(flat.shape[0], -1))
        act_parts.append(np.asarray(ep.actions, np.float32).reshape(len(ep.actions), -1))
        rew_parts.append(np.asarray(ep.rewards, np.float32))
        term_parts.append(np.asarray(ep.terminations, bool))
        trunc_parts.append(np.asarray(ep.truncations, bool))
    if not act_parts:
        raise ValueError(f"dataset {minari_dataset.spec.dataset_id!r} has no episodes")
    lengths = _episode_lengths(obs_parts, act_parts)
    return _concatenate(obs_parts, act_parts, rew_parts, term_parts, trunc_parts) | {"episode_lengths": lengths}


def _array_checksum(arrays: dict[str, np.ndarray]) -> str:
    digest = hashlib.sha256()
    for name in sorted(arrays):
        digest.update(name.encode())
        digest.update(np.ascontiguousarray(arrays[name]).tobytes())
    return digest.hexdigest()


def load_dataset(
    task_or_id: str,
    download: bool = False,
    obs_keys: Sequence[str] | None = None,
    progress: bool = False,
    cache: bool = True,
) -> OfflineDataset:
    """Load a task's dataset (official -> regenerated -> error) or a Minari id as an OfflineDataset.

    ``cache``: keep and reuse its flat arrays under ``$HABI_ZOO_CACHE/datasets`` (see
    :meth:`OfflineDataset.from_minari`).
    """
    return OfflineDataset.from_minari(
        open_minari(task_or_id, download=download),
        obs_keys=obs_keys,
        progress=progress,
        cache_dir=dataset_cache_dir() if cache else None,
    )
