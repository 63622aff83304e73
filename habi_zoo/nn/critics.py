"""Value networks."""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn

from habi_zoo.nn.mlp import build_mlp


class TwinQ(nn.Module):
    """Two independent Q(s, a) heads over concat[s, a]: (B, obs_dim), (B, act_dim) -> 2 x (B,)."""

    def __init__(
        self, obs_dim: int, act_dim: int, hidden: Sequence[int] = (256, 256, 256), activation: str = "mish"
    ) -> None:
        super().__init__()
        self.q1 = build_mlp(obs_dim + act_dim, hidden, 1, activation)
        self.q2 = build_mlp(obs_dim + act_dim, hidden, 1, activation)

    def forward(self, obs: torch.Tensor, action: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        x = torch.cat([obs, action], dim=-1)
        return self.q1(x).squeeze(-1), self.q2(x).squeeze(-1)

    def q_min(self, obs: torch.Tensor, action: torch.Tensor) -> torch.Tensor:
        q1, q2 = self(obs, action)
        return torch.minimum(q1, q2)
