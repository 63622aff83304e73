"""eps(x_t, t, s): the state-conditioned noise-prediction MLP of DQL's actor and DV's inverse dynamics."""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn

from habi_zoo.nn.embeddings import TimeEmbedding
from habi_zoo.nn.mlp import build_mlp


class NoiseNet(nn.Module):
    """eps(x_t, t, s): x_t (B, act_dim), t (B,) long, s (B, obs_dim) -> (B, act_dim)."""

    def __init__(self, obs_dim: int, act_dim: int, hidden: Sequence[int], time_dim: int = 16) -> None:
        super().__init__()
        self.act_dim, self.time_dim = act_dim, time_dim
        self.time_embedding = TimeEmbedding(time_dim)
        self.net = build_mlp(act_dim + time_dim + obs_dim, hidden, act_dim, "mish")

    def forward(self, x: torch.Tensor, t: torch.Tensor, obs: torch.Tensor) -> torch.Tensor:
        return self.net(torch.cat([x, self.time_embedding(t), obs], dim=-1))
