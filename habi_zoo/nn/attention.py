"""Multi-head self-attention over token sequences."""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn


class SelfAttention(nn.Module):
    """(B, H, d) -> (B, H, d) with ``n_heads`` heads and scaled dot-product attention."""

    def __init__(self, d_model: int, n_heads: int) -> None:
        super().__init__()
        if d_model % n_heads:
            raise ValueError(f"d_model {d_model} is not divisible by n_heads {n_heads}")
        self.n_heads = n_heads
        self.qkv = nn.Linear(d_model, 3 * d_model)
        self.out = nn.Linear(d_model, d_model)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        b, h, d = x.shape
        q, k, v = self.qkv(x).view(b, h, 3, self.n_heads, d // self.n_heads).permute(2, 0, 3, 1, 4)
        y = F.scaled_dot_product_attention(q, k, v)
        return self.out(y.transpose(1, 2).reshape(b, h, d))


def feed_forward(d_model: int, expansion: int = 4) -> nn.Sequential:
    """Linear(d, 4d) -> GELU -> Linear(4d, d).

    Exact (erf) GELU rather than the reference DiT's tanh approximation: on CPUs the tanh form's
    kernel is several times slower in bf16, a large share of a DV decision (docs/benchmarks.md).
    """
    return nn.Sequential(nn.Linear(d_model, expansion * d_model), nn.GELU(), nn.Linear(expansion * d_model, d_model))


def sinusoidal_table(n_positions: int, dim: int) -> torch.Tensor:
    """Fixed (n_positions, dim) sinusoidal position embeddings."""
    position = torch.arange(n_positions, dtype=torch.float32)[:, None]
    freqs = torch.exp(torch.arange(0, dim, 2, dtype=torch.float32) * (-torch.log(torch.tensor(10000.0)) / dim))
    table = torch.zeros(n_positions, dim)
    table[:, 0::2] = torch.sin(position * freqs)
    table[:, 1::2] = torch.cos(position * freqs)
    return table
