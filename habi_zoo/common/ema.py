"""Exponential moving averages and frozen copies of network weights (EMA actors, target critics)."""

from __future__ import annotations

import copy
from collections.abc import Iterator
from contextlib import contextmanager
from typing import TypeVar

import torch
from torch import nn

ModuleT = TypeVar("ModuleT", bound=nn.Module)


def frozen_copy(module: ModuleT) -> ModuleT:
    """A deep copy without gradients: the start of an EMA or target network."""
    return copy.deepcopy(module).requires_grad_(False)


@contextmanager
def frozen_weights(module: nn.Module) -> Iterator[None]:
    """Inside the block ``module``'s parameters get no gradients (gradients still flow through it)."""
    module.requires_grad_(False)
    try:
        yield
    finally:
        module.requires_grad_(True)


@torch.no_grad()
def ema_update(ema_model: nn.Module, model: nn.Module, decay: float) -> None:
    """ema <- decay * ema + (1 - decay) * model, all parameters in one foreach lerp (buffers are copied)."""
    ema_params, params = _paired_parameters(ema_model, model)
    torch._foreach_lerp_(ema_params, params, 1.0 - decay)
    for ema_b, b in zip(ema_model.buffers(), model.buffers(), strict=True):
        ema_b.copy_(b)


@torch.no_grad()
def polyak_update(target_model: nn.Module, model: nn.Module, tau: float) -> None:
    """target <- (1 - tau) * target + tau * model: Stable-Baselines3's polyak_update, with foreach ops."""
    targets, params = _paired_parameters(target_model, model)
    torch._foreach_mul_(targets, 1.0 - tau)
    torch._foreach_add_(targets, params, alpha=tau)


def _paired_parameters(copy_: nn.Module, model: nn.Module) -> tuple[list[torch.Tensor], list[torch.Tensor]]:
    copies: list[torch.Tensor] = list(copy_.parameters())
    params: list[torch.Tensor] = list(model.parameters())
    if len(copies) != len(params):
        raise ValueError(f"the copy has {len(copies)} parameters, the model {len(params)}")
    return copies, params


@torch.no_grad()
def hard_update(target: nn.Module, source: nn.Module) -> None:
    """target <- source."""
    target.load_state_dict(source.state_dict())
