"""Embeddings of diffusion time (or token index)."""

from __future__ import annotations

import math

import torch
from torch import nn

from habi_zoo.nn.activations import Mish


class SinusoidalEmbedding(nn.Module):
    """t (B,) -> (B, dim): [sin(t w_k), cos(t w_k)] with w_k = 10000^(-k / (dim/2 - 1))."""

    def __init__(self, dim: int) -> None:
        super().__init__()
        if dim < 4 or dim % 2:
            raise ValueError(f"embedding dim must be even and >= 4, got {dim}")
        half = dim // 2
        freqs = torch.exp(torch.arange(half, dtype=torch.float32) * (-math.log(10000.0) / (half - 1)))
        self.register_buffer("freqs", freqs, persistent=False)

    def forward(self, t: torch.Tensor) -> torch.Tensor:
        freqs: torch.Tensor = self.freqs  # type: ignore[assignment]
        angles = t.float()[:, None] * freqs[None, :]
        return torch.cat([angles.sin(), angles.cos()], dim=-1)


class TimeEmbedding(nn.Module):
    """DQL's time embedding: sinusoidal(dim) -> Linear(dim, 2 dim) -> Mish -> Linear(2 dim, dim)."""

    def __init__(self, dim: int = 16) -> None:
        super().__init__()
        self.net = nn.Sequential(SinusoidalEmbedding(dim), nn.Linear(dim, 2 * dim), Mish(), nn.Linear(2 * dim, dim))

    def forward(self, t: torch.Tensor) -> torch.Tensor:
        return self.net(t)
