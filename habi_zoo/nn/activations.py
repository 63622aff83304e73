"""Mish, x tanh(softplus(x)), in the form every habi-zoo network and kernel uses.

x tanh(softplus(x)) = x n / (n + 2) with n = e^x (e^x + 2): one exp instead of softplus and
tanh, whose kernels are scalar on CPUs (``torch.nn.functional.mish`` is about 3x slower
forward). For x > 20 the ratio is 1 in float32, so clamping the exponent changes nothing.
For training, :class:`Mish` computes the derivative in the forward pass, while e and n are at
hand, so that the backward pass is one multiplication.
"""

from __future__ import annotations

from typing import Any

import torch
from torch import nn

EXP_CLAMP = 20.0
LOW_PRECISION = (torch.bfloat16, torch.float16)


def mish(x: torch.Tensor) -> torch.Tensor:
    """Mish of any shape and dtype, without autograd bookkeeping (inference kernels, exported graphs)."""
    e = torch.exp(torch.clamp(x, max=EXP_CLAMP))
    n = (e + 2.0).mul_(e)
    return n.div_(n + 2.0).mul_(x)


class _MishFunction(torch.autograd.Function):
    """Mish with mish'(x) = t + 4 x (n - e) / (n + 2)^2 (t = n / (n + 2)), saved in the forward."""

    @staticmethod
    def forward(ctx: Any, x: torch.Tensor) -> torch.Tensor:
        xf = x.float() if x.dtype in LOW_PRECISION else x  # the exp and ratio at least in float32
        e = torch.exp(torch.clamp(xf, max=EXP_CLAMP))
        n = (e + 2.0).mul_(e)
        d = n + 2.0
        t = n / d
        y = (xf * t).to(x.dtype)
        n.sub_(e).mul_(xf).mul_(4.0).div_(d).div_(d).add_(t)  # n is now mish'(x)
        ctx.save_for_backward(n)
        return y

    @staticmethod
    def backward(ctx: Any, grad_output: torch.Tensor) -> torch.Tensor:
        (derivative,) = ctx.saved_tensors
        return (grad_output * derivative).to(grad_output.dtype)


class Mish(nn.Mish):
    """``nn.Mish`` with the fast form above, forward and backward (same module type and state)."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if torch.is_grad_enabled() and x.requires_grad:
            out: torch.Tensor = _MishFunction.apply(x)
            return out
        if x.dtype in LOW_PRECISION:  # as the training form: the exp and ratio in float32
            return mish(x.float()).to(x.dtype)
        return mish(x)
