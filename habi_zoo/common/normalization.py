"""Normalizers whose statistics travel with datasets and checkpoints as plain lists (JSON)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass(frozen=True)
class GaussianNormalizer:
    """x -> (x - mean) / std, per feature; ``std`` is floored at ``eps`` for constant features."""

    mean: np.ndarray
    std: np.ndarray

    @classmethod
    def fit(cls, data: np.ndarray, eps: float = 1e-3) -> GaussianNormalizer:
        """Statistics of ``data`` of shape (n, d)."""
        if data.ndim != 2 or data.shape[0] == 0:
            raise ValueError(f"expected a non-empty (n, d) array, got shape {data.shape}")
        data64 = data.astype(np.float64)
        std = np.maximum(data64.std(axis=0), eps)
        return cls(data64.mean(axis=0).astype(np.float32), std.astype(np.float32))

    def normalize(self, x: np.ndarray) -> np.ndarray:
        return ((x - self.mean) / self.std).astype(np.float32)

    def unnormalize(self, x: np.ndarray) -> np.ndarray:
        return (x * self.std + self.mean).astype(np.float32)

    def to_dict(self) -> dict[str, Any]:
        return {"type": "gaussian", "mean": self.mean.tolist(), "std": self.std.tolist()}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> GaussianNormalizer:
        if data.get("type") != "gaussian":
            raise ValueError(f"expected normalizer type 'gaussian', got {data.get('type')!r}")
        mean = np.asarray(data["mean"], dtype=np.float32)
        std = np.asarray(data["std"], dtype=np.float32)
        if mean.shape != std.shape or mean.ndim != 1:
            raise ValueError(f"normalizer mean {mean.shape} and std {std.shape} must be equal 1-d shapes")
        if not np.all(std > 0):
            raise ValueError("normalizer std must be positive")
        return cls(mean, std)
