"""The optimizers of habi-zoo's algorithms, built with PyTorch's fused kernels.

A fused Adam step updates every parameter of a network in one kernel, instead of a dozen small
ops per tensor; its updates equal the per-tensor loop's to float32 rounding.
"""

from __future__ import annotations

from collections.abc import Iterable

import torch


def adam(params: Iterable[torch.nn.Parameter], lr: float, weight_decay: float = 0.0) -> torch.optim.Adam:
    """Adam with L2 weight decay (``torch.optim.Adam``'s), fused."""
    return torch.optim.Adam(params, lr=lr, weight_decay=weight_decay, fused=True)


def adamw(params: Iterable[torch.nn.Parameter], lr: float, weight_decay: float) -> torch.optim.AdamW:
    """AdamW (decoupled weight decay), fused."""
    return torch.optim.AdamW(params, lr=lr, weight_decay=weight_decay, fused=True)
