"""Samplers for the continuous VP schedule, with inpainting of fixed entries."""

from __future__ import annotations

from collections.abc import Callable

import torch

from habi_zoo.diffusion.schedules import ContinuousVP

# eps_model(x_t (B, ...), t (B,) float) -> predicted noise like x_t
ContinuousEpsModel = Callable[[torch.Tensor, torch.Tensor], torch.Tensor]


def inpaint(x: torch.Tensor, fixed: torch.Tensor | None, mask: torch.Tensor | None) -> torch.Tensor:
    """x with the entries where ``mask`` is True replaced by ``fixed`` (broadcast over the batch)."""
    if fixed is None or mask is None:
        return x
    return torch.where(mask, fixed, x)


def continuous_epsilon_loss(
    eps_model: ContinuousEpsModel,
    schedule: ContinuousVP,
    x0: torch.Tensor,
    mask: torch.Tensor | None = None,
    generator: torch.Generator | None = None,
) -> torch.Tensor:
    """MSE of the noise prediction at t ~ U[t_min, 1], over the entries that are not fixed.

    ``mask`` (same trailing shape as x0, True = fixed) keeps those entries at their clean value
    while noising, as the sampler does by inpainting.
    """
    t = schedule.t_min + (1 - schedule.t_min) * torch.rand(x0.shape[0], device=x0.device, generator=generator)
    noise = torch.randn(x0.shape, device=x0.device, generator=generator)
    shape = (-1, *([1] * (x0.dim() - 1)))
    x_t = schedule.alpha(t).view(shape) * x0 + schedule.sigma(t).view(shape) * noise
    x_t = inpaint(x_t, x0, mask)
    error = (eps_model(x_t, t) - noise) ** 2
    if mask is None:
        return error.mean()
    free = (~mask).expand_as(error).float()
    return (error * free).sum() / free.sum().clamp(min=1.0)


def ddim_sample(
    eps_model: ContinuousEpsModel,
    schedule: ContinuousVP,
    shape: tuple[int, ...],
    n_steps: int = 20,
    fixed: torch.Tensor | None = None,
    mask: torch.Tensor | None = None,
    generator: torch.Generator | None = None,
    temperature: float = 1.0,
    device: torch.device | str = "cpu",
    noise: torch.Tensor | None = None,
) -> torch.Tensor:
    """Deterministic DDIM from t=1 to t_min on a uniform grid of ``n_steps`` steps.

    ``fixed`` / ``mask`` inpaint known entries (DV's current state as the first plan token) before
    every model call and in the result. The initial sample is ``temperature * noise``, ``noise``
    (``shape``) drawn from ``generator`` when not given.
    """
    if noise is None:
        noise = torch.randn(shape, device=device, generator=generator)
    elif tuple(noise.shape) != tuple(shape):
        raise ValueError(f"noise must have shape {tuple(shape)}, got {tuple(noise.shape)}")
    x = temperature * noise
    grid = torch.linspace(1.0, schedule.t_min, n_steps + 1, device=device)
    alphas, sigmas = schedule.alpha(grid), schedule.sigma(grid)
    for i in range(n_steps):
        x = inpaint(x, fixed, mask)
        t = grid[i].expand(shape[0])
        eps = eps_model(x, t)
        x0 = (x - sigmas[i] * eps) / alphas[i]
        x = alphas[i + 1] * x0 + sigmas[i + 1] * eps
    return inpaint(x, fixed, mask)
