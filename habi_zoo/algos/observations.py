"""Turning what users pass to ``predict()`` into one validated float32 batch, and back."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from gymnasium import spaces

from habi_zoo.common.preprocessing import get_path, subspace


class ObservationAdapter:
    """Validates and flattens observations of ``observation_space`` into (B, obs_dim) float32.

    Box spaces take an array of the space's shape (one observation) or (n, *shape) (a batch).
    Dict spaces take a mapping with at least the leaves ``obs_keys``, each of its own shape or
    with a leading batch dim; they are concatenated in ``obs_keys`` order.
    """

    def __init__(self, observation_space: spaces.Space[Any], obs_keys: Sequence[str] | None) -> None:
        self.observation_space = observation_space
        self.obs_keys = tuple(obs_keys) if obs_keys else None
        if self.obs_keys is None:
            if not isinstance(observation_space, spaces.Box):
                raise TypeError(f"a {type(observation_space).__name__} observation space needs obs_keys")
            self._box_shape = tuple(observation_space.shape)
            self.obs_dim = int(np.prod(self._box_shape))
        else:
            self._leaf_shapes = [tuple(subspace(observation_space, k).shape) for k in self.obs_keys]
            self.obs_dim = sum(int(np.prod(s)) for s in self._leaf_shapes)
            self._flat_keys = all("/" not in key for key in self.obs_keys)
            self._flat_leaves = all(len(shape) == 1 for shape in self._leaf_shapes)

    def to_batch(self, observation: Any) -> tuple[np.ndarray, bool]:
        """(batch (B, obs_dim) float32, whether a single observation was given)."""
        if isinstance(observation, tuple) and len(observation) == 2 and isinstance(observation[1], dict):
            raise ValueError("predict() got an (obs, info) tuple: pass only the observation returned by reset()")
        if self.obs_keys is None:
            batch, single = self._box(observation)
        else:
            batch, single = self._dict(observation)
        # One float64 sum instead of isfinite().all(): NaN and inf propagate, and float32 values
        # cannot overflow a float64 sum; it is the cheaper check inside a decision loop.
        if not math.isfinite(batch.sum(dtype=np.float64)):
            raise ValueError("observation contains NaN or inf")
        return batch, single

    def _box(self, observation: Any) -> tuple[np.ndarray, bool]:
        if isinstance(observation, Mapping):
            raise ValueError(f"expected an array observation of shape {self._box_shape}, got a dict")
        obs = np.asarray(observation, dtype=np.float32)
        if obs.shape == self._box_shape:
            return obs.reshape(1, self.obs_dim), True
        if obs.ndim == len(self._box_shape) + 1 and obs.shape[1:] == self._box_shape:
            return obs.reshape(obs.shape[0], self.obs_dim), False
        raise ValueError(
            f"expected an observation of shape {self._box_shape} "
            f"or a batch (n, {', '.join(map(str, self._box_shape))}), "
            f"got shape {obs.shape}"
        )

    def _dict(self, observation: Any) -> tuple[np.ndarray, bool]:
        assert self.obs_keys is not None
        if not isinstance(observation, Mapping):
            raise ValueError(
                f"expected a dict observation with keys {list(self.obs_keys)}, got {type(observation).__name__}"
            )
        try:  # plain lookups when no key is nested; get_path names a missing key
            values = [observation[key] for key in self.obs_keys] if self._flat_keys else None
        except KeyError:
            values = None
        if values is None:
            values = [get_path(observation, key) for key in self.obs_keys]
        if [np.shape(value) for value in values] == self._leaf_shapes:
            # one observation, the decision loop's case: one concatenate with the cast, skipping
            # the per-key checks below, which would dominate a fast habit's decision
            leaves = values if self._flat_leaves else [np.ravel(value) for value in values]
            return np.concatenate(leaves, dtype=np.float32, casting="unsafe")[None], True
        parts, single, batch_size = [], None, None
        for key, shape, raw in zip(self.obs_keys, self._leaf_shapes, values, strict=True):
            value = np.asarray(raw, dtype=np.float32)
            if value.shape == shape:
                is_single, n = True, 1
            elif value.ndim == len(shape) + 1 and value.shape[1:] == shape:
                is_single, n = False, value.shape[0]
            else:
                raise ValueError(f"observation[{key!r}] should have shape {shape} or (n, *{shape}), got {value.shape}")
            if single is None:
                single, batch_size = is_single, n
            elif (is_single, n) != (single, batch_size):
                raise ValueError(
                    f"observation[{key!r}] has a batch size different from observation[{self.obs_keys[0]!r}]"
                )
            parts.append(value.reshape(n, -1))
        return np.concatenate(parts, axis=1), bool(single)
