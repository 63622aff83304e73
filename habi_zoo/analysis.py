"""Comparing action distributions: teacher candidates, habit samples and the dataset's actions.

Used by the notebooks (the Habi paper's Figure 5): for a state, many teacher candidates against
many habit prior samples, their energy distance, and a baseline of the dataset's actions taken
in the nearest dataset states.
"""

from __future__ import annotations

import numpy as np

from habi_zoo.data.dataset import OfflineDataset


def energy_distance(x: np.ndarray, y: np.ndarray) -> float:
    """Energy distance between samples x (n, d) and y (m, d): 2 E|X-Y| - E|X-X'| - E|Y-Y'| (>= 0).

    Zero when the two distributions are equal; V-statistic form (pairs with themselves included).
    """
    x, y = np.atleast_2d(np.asarray(x, np.float64)), np.atleast_2d(np.asarray(y, np.float64))
    if x.shape[1] != y.shape[1]:
        raise ValueError(f"samples must have the same dimension, got {x.shape} and {y.shape}")

    def mean_distance(a: np.ndarray, b: np.ndarray) -> float:
        return float(np.linalg.norm(a[:, None, :] - b[None, :, :], axis=-1).mean())

    return 2.0 * mean_distance(x, y) - mean_distance(x, x) - mean_distance(y, y)


def nearest_dataset_actions(dataset: OfflineDataset, obs: np.ndarray, k: int) -> np.ndarray:
    """The actions (k, act_dim) the dataset took in the k states nearest to ``obs`` (obs_dim,).

    Distances are Euclidean in normalized state space, so no coordinate dominates by its units.
    """
    states = dataset.observations[dataset.obs_index]
    mean, std = states.mean(axis=0), states.std(axis=0) + 1e-6
    query = (np.asarray(obs, np.float64).reshape(1, -1) - mean) / std
    if query.shape[1] != states.shape[1]:
        raise ValueError(f"obs has {query.shape[1]} dimensions, the dataset's states have {states.shape[1]}")
    distances = np.linalg.norm((states - mean) / std - query, axis=1)
    nearest = np.argpartition(distances, min(k, len(distances) - 1))[:k]
    return dataset.actions[nearest]


def pca_projection(*samples: np.ndarray, dims: int = 2) -> list[np.ndarray]:
    """Project every (n_i, d) array onto the top ``dims`` principal axes of all of them together."""
    stacked = np.concatenate([np.asarray(s, np.float64) for s in samples])
    centre = stacked.mean(axis=0)
    _, _, vt = np.linalg.svd(stacked - centre, full_matrices=False)
    axes = vt[:dims].T
    return [(np.asarray(s, np.float64) - centre) @ axes for s in samples]
