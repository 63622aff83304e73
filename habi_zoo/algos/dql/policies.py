"""DQL's networks: the noise-prediction actor, its EMA copy, a twin critic and its target."""

from __future__ import annotations

from collections.abc import Sequence

from torch import nn

from habi_zoo.common.ema import frozen_copy
from habi_zoo.nn.critics import TwinQ
from habi_zoo.nn.noise_net import NoiseNet


class DQLPolicy(nn.Module):
    """Every DQL network in one module, so one state_dict is the whole checkpoint."""

    def __init__(
        self,
        obs_dim: int,
        act_dim: int,
        hidden: Sequence[int],
        critic_hidden: Sequence[int],
        time_dim: int = 16,
    ) -> None:
        super().__init__()
        self.actor = NoiseNet(obs_dim, act_dim, hidden, time_dim)
        self.actor_ema = frozen_copy(self.actor)
        self.critic = TwinQ(obs_dim, act_dim, critic_hidden)
        self.critic_target = frozen_copy(self.critic)
