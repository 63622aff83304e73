"""Value networks."""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn

from habi_zoo.nn.attention import SelfAttention, feed_forward, sinusoidal_table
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


class HorizonCritic(nn.Module):
    """DV's plan critic: windows (B, H, obs_dim) -> value (B,), read at token 0.

    Linear embedding plus fixed sinusoidal token positions, then ``depth`` pre-norm blocks with
    the reference's residual x = LN(x); x += Attn(x); x += MLP(LN(x)).
    """

    def __init__(self, obs_dim: int, horizon: int, d_model: int = 256, depth: int = 2, n_heads: int = 4) -> None:
        super().__init__()
        self.embed = nn.Linear(obs_dim, d_model)
        self.register_buffer("positions", sinusoidal_table(horizon, d_model), persistent=False)
        self.norms1 = nn.ModuleList(nn.LayerNorm(d_model) for _ in range(depth))
        self.attns = nn.ModuleList(SelfAttention(d_model, n_heads) for _ in range(depth))
        self.norms2 = nn.ModuleList(nn.LayerNorm(d_model) for _ in range(depth))
        self.mlps = nn.ModuleList(feed_forward(d_model) for _ in range(depth))
        self.head = nn.Linear(d_model, 1)

    def forward(self, windows: torch.Tensor) -> torch.Tensor:
        positions: torch.Tensor = self.positions  # type: ignore[assignment]
        x = self.embed(windows) + positions[None, : windows.shape[1]]
        for norm1, attn, norm2, mlp in zip(self.norms1, self.attns, self.norms2, self.mlps, strict=True):
            x = norm1(x)
            x = x + attn(x)
            x = x + mlp(norm2(x))
        return self.head(x[:, 0]).squeeze(-1)


class StateValue(nn.Module):
    """V(s): (B, ..., obs_dim) -> (B, ...); 2 x (Linear 256 -> LayerNorm -> Mish) -> Linear 1."""

    def __init__(self, obs_dim: int, hidden: Sequence[int] = (256, 256)) -> None:
        super().__init__()
        self.net = build_mlp(obs_dim, hidden, 1, "mish", layer_norm=True)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.net(obs).squeeze(-1)
