"""Tiny datasets for DQL tests."""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from habi_zoo.data.dataset import OfflineDataset

PEAK = 0.6


def bandit_dataset(n: int = 4000, seed: int = 0) -> OfflineDataset:
    """One-step episodes: a ~ U[-1, 1] regardless of the (random) state, reward peaks at a = 0.6."""
    rng = np.random.default_rng(seed)
    obs = rng.normal(size=(n, 2, 1)).astype(np.float32)
    actions = rng.uniform(-1, 1, size=(n, 1, 1)).astype(np.float32)
    rewards = 1.0 - 4.0 * (actions[:, :, 0] - PEAK) ** 2
    return OfflineDataset.from_episode_arrays(
        list(obs),
        list(actions),
        list(rewards),
        [np.ones(1, bool)] * n,
        [np.zeros(1, bool)] * n,
        observation_space=spaces.Box(-np.inf, np.inf, (1,)),
        action_space=spaces.Box(-1, 1, (1,)),
        obs_keys=None,
        dataset_id="test/bandit-v0",
    )


def at_goal_dataset(n_episodes: int = 20, length: int = 10, seed: int = 0) -> OfflineDataset:
    """Minari-antmaze-like episodes spent at the goal: reward 1 at every step, never terminal."""
    rng = np.random.default_rng(seed)
    return OfflineDataset.from_episode_arrays(
        [rng.normal(size=(length + 1, 1)).astype(np.float32) for _ in range(n_episodes)],
        [rng.uniform(-1, 1, size=(length, 1)).astype(np.float32) for _ in range(n_episodes)],
        [np.ones(length, np.float32)] * n_episodes,
        [np.zeros(length, bool)] * n_episodes,
        [np.r_[np.zeros(length - 1), 1].astype(bool)] * n_episodes,
        observation_space=spaces.Box(-np.inf, np.inf, (1,)),
        action_space=spaces.Box(-1, 1, (1,)),
        obs_keys=None,
        dataset_id="test/at-goal-v0",
    )


def dict_dataset(n_episodes: int = 20, length: int = 10, seed: int = 0) -> OfflineDataset:
    """Random episodes with Dict observations {observation (3), desired_goal (2)} and 2-d actions in [-2, 2]."""
    rng = np.random.default_rng(seed)
    space = spaces.Dict(
        {"desired_goal": spaces.Box(-np.inf, np.inf, (2,)), "observation": spaces.Box(-np.inf, np.inf, (3,))}
    )
    obs = [rng.normal(size=(length + 1, 5)).astype(np.float32) for _ in range(n_episodes)]
    actions = [rng.uniform(-2, 2, size=(length, 2)).astype(np.float32) for _ in range(n_episodes)]
    rewards = [-np.abs(a).sum(axis=1) for a in actions]
    return OfflineDataset.from_episode_arrays(
        obs,
        actions,
        rewards,
        [np.zeros(length, bool)] * n_episodes,
        [np.r_[np.zeros(length - 1), 1].astype(bool)] * n_episodes,
        observation_space=space,
        action_space=spaces.Box(-2, 2, (2,)),
        obs_keys=("observation", "desired_goal"),
        dataset_id="test/dict-v0",
    )


TINY = {"hidden_sizes": [16, 16], "critic_hidden_sizes": [16, 16], "batch_size": 32, "ema_start": 10}
