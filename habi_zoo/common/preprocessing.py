"""Flattening of (possibly nested) Dict observations into one float vector, in a fixed key order.

A key path names one leaf of a nested Dict with ``/`` between levels, e.g. ``"desired_goal/kettle"``.
The order of the paths is part of a dataset's and a checkpoint's identity: it is recorded and
the same order is used by the data layer and by ``predict()``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from gymnasium import spaces


def leaf_paths(space: spaces.Space[Any]) -> list[str]:
    """All leaf key paths of a (nested) Dict space, depth first in the space's own key order."""
    if not isinstance(space, spaces.Dict):
        raise TypeError(f"expected a gymnasium Dict space, got {type(space).__name__}")
    paths: list[str] = []
    for key, sub in space.spaces.items():
        if isinstance(sub, spaces.Dict):
            paths.extend(f"{key}/{p}" for p in leaf_paths(sub))
        else:
            paths.append(key)
    return paths


def subspace(space: spaces.Space[Any], path: str) -> spaces.Box:
    """The Box at ``path`` inside a (nested) Dict space."""
    node: spaces.Space[Any] = space
    for part in path.split("/"):
        if not isinstance(node, spaces.Dict) or part not in node.spaces:
            raise KeyError(f"observation space has no key path {path!r}")
        node = node.spaces[part]
    if not isinstance(node, spaces.Box):
        raise TypeError(f"key path {path!r} is a {type(node).__name__}, expected a Box")
    return node


def flat_dim(space: spaces.Space[Any], keys: Sequence[str] | None) -> int:
    """Length of the flat vector for ``space`` under the key paths ``keys`` (None: a Box)."""
    if keys is None:
        if not isinstance(space, spaces.Box):
            raise TypeError(f"expected a Box observation space, got {type(space).__name__}")
        return int(np.prod(space.shape))
    return sum(int(np.prod(subspace(space, k).shape)) for k in keys)


def get_path(obs: Mapping[str, Any], path: str) -> Any:
    """The value at ``path`` of a nested observation dict; a missing key is a clear ValueError."""
    node: Any = obs
    for part in path.split("/"):
        if not isinstance(node, Mapping) or part not in node:
            have = sorted(node) if isinstance(node, Mapping) else type(node).__name__
            raise ValueError(f"observation is missing key {path!r} (found keys: {have})")
        node = node[part]
    return node


def flatten_dict_batch(obs: Mapping[str, Any], keys: Sequence[str], leading: int) -> np.ndarray:
    """Concatenate the leaves ``keys`` of a dict of arrays along the last axis.

    Each leaf has shape ``(*batch, d_k)`` where ``batch`` has ``leading`` dims (0 for one
    observation); the result has shape ``(*batch, sum d_k)`` and dtype float32.
    """
    parts = []
    for key in keys:
        value = np.asarray(get_path(obs, key), dtype=np.float32)
        batch_shape = value.shape[:leading]
        parts.append(value.reshape(*batch_shape, -1))
    return np.concatenate(parts, axis=-1)
