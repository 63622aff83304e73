"""DiT over a sequence of state tokens (DV's planner): adaLN-Zero blocks conditioned on diffusion time."""

from __future__ import annotations

import math

import torch
from torch import nn

from habi_zoo.nn.activations import Mish
from habi_zoo.nn.attention import SelfAttention, feed_forward, sinusoidal_table


class FourierTimeEmbedding(nn.Module):
    """t (B,) -> (B, dim): fixed random frequencies (scale 16), cos/sin, then Linear -> Mish -> Linear."""

    def __init__(self, dim: int = 128, n_freqs: int = 16, scale: float = 16.0, seed: int = 0) -> None:
        super().__init__()
        freqs = torch.randn(n_freqs, generator=torch.Generator().manual_seed(seed)) * scale
        self.register_buffer("freqs", freqs)  # persistent: it is part of the trained model
        self.net = nn.Sequential(nn.Linear(2 * n_freqs, dim), Mish(), nn.Linear(dim, dim))

    def forward(self, t: torch.Tensor) -> torch.Tensor:
        freqs: torch.Tensor = self.freqs  # type: ignore[assignment]
        angles = 2 * math.pi * t.float()[:, None] * freqs[None, :]
        return self.net(torch.cat([angles.cos(), angles.sin()], dim=-1))


def _modulate(x: torch.Tensor, shift: torch.Tensor, scale: torch.Tensor) -> torch.Tensor:
    return x * (1 + scale[:, None, :]) + shift[:, None, :]


class DiTBlock(nn.Module):
    """x + gate * Attn(adaLN(x)), then x + gate * MLP(adaLN(x)); modulation zero-initialized."""

    def __init__(self, d_model: int, n_heads: int) -> None:
        super().__init__()
        self.norm1 = nn.LayerNorm(d_model, elementwise_affine=False, eps=1e-6)
        self.attn = SelfAttention(d_model, n_heads)
        self.norm2 = nn.LayerNorm(d_model, elementwise_affine=False, eps=1e-6)
        self.mlp = feed_forward(d_model)
        self.modulation = nn.Linear(d_model, 6 * d_model)
        nn.init.zeros_(self.modulation.weight)
        nn.init.zeros_(self.modulation.bias)

    def forward(self, x: torch.Tensor, cond: torch.Tensor) -> torch.Tensor:
        shift1, scale1, gate1, shift2, scale2, gate2 = self.modulation(cond).chunk(6, dim=-1)
        x = x + gate1[:, None, :] * self.attn(_modulate(self.norm1(x), shift1, scale1))
        return x + gate2[:, None, :] * self.mlp(_modulate(self.norm2(x), shift2, scale2))


class DiT1d(nn.Module):
    """eps(x_t, t): plans (B, H, obs_dim) and times (B,) -> predicted noise (B, H, obs_dim)."""

    def __init__(
        self, obs_dim: int, horizon: int, d_model: int = 256, depth: int = 2, n_heads: int = 4, time_dim: int = 128
    ) -> None:
        super().__init__()
        self.x_proj = nn.Linear(obs_dim, d_model)
        self.register_buffer("positions", sinusoidal_table(horizon, d_model), persistent=False)
        self.time = nn.Sequential(
            FourierTimeEmbedding(time_dim),
            nn.Linear(time_dim, d_model),
            Mish(),
            nn.Linear(d_model, d_model),
            Mish(),
        )
        self.blocks = nn.ModuleList(DiTBlock(d_model, n_heads) for _ in range(depth))
        self.final_norm = nn.LayerNorm(d_model, elementwise_affine=False, eps=1e-6)
        self.final_modulation = nn.Linear(d_model, 2 * d_model)
        self.final = nn.Linear(d_model, obs_dim)
        for layer in (self.final_modulation, self.final):
            nn.init.zeros_(layer.weight)
            nn.init.zeros_(layer.bias)

    def forward(self, x: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        positions: torch.Tensor = self.positions  # type: ignore[assignment]
        h = self.x_proj(x) + positions[None, : x.shape[1]]
        cond = self.time(t).to(h.dtype)  # the time embedding may stay float32 in a bf16 copy
        for block in self.blocks:
            h = block(h, cond)
        shift, scale = self.final_modulation(cond).chunk(2, dim=-1)
        return self.final(_modulate(self.final_norm(h), shift, scale))
