"""Forward noising and the DDPM reverse chain with x0 clipping."""

from __future__ import annotations

from collections.abc import Callable

import torch

from habi_zoo.diffusion.schedules import DiscreteSchedule

# eps_model(x_t (B, d), t (B,) long, cond (B, c)) -> predicted noise (B, d)
EpsModel = Callable[[torch.Tensor, torch.Tensor, torch.Tensor], torch.Tensor]


def _at(coef: torch.Tensor, t: torch.Tensor, like: torch.Tensor) -> torch.Tensor:
    """coef[t] shaped to broadcast against ``like`` (B, ...)."""
    return coef[t].reshape(-1, *([1] * (like.dim() - 1)))


def q_sample(schedule: DiscreteSchedule, x0: torch.Tensor, t: torch.Tensor, noise: torch.Tensor) -> torch.Tensor:
    """x_t = sqrt(abar_t) x0 + sqrt(1 - abar_t) noise; x0, noise (B, ...), t (B,)."""
    return _at(schedule.sqrt_alphas_cumprod, t, x0) * x0 + _at(schedule.sqrt_one_minus_alphas_cumprod, t, x0) * noise


def predict_x0(schedule: DiscreteSchedule, x_t: torch.Tensor, t: torch.Tensor, eps: torch.Tensor) -> torch.Tensor:
    """The x0 implied by a noise prediction at step t."""
    return (
        _at(schedule.sqrt_recip_alphas_cumprod, t, x_t) * x_t - _at(schedule.sqrt_recipm1_alphas_cumprod, t, x_t) * eps
    )


def epsilon_loss(
    eps_model: EpsModel,
    schedule: DiscreteSchedule,
    x0: torch.Tensor,
    cond: torch.Tensor,
    generator: torch.Generator | None = None,
) -> torch.Tensor:
    """Mean squared error of the noise prediction at a uniform random step (the DDPM loss)."""
    t = torch.randint(0, schedule.n_steps, (x0.shape[0],), device=x0.device, generator=generator)
    noise = torch.randn(x0.shape, device=x0.device, generator=generator)
    return torch.mean((eps_model(q_sample(schedule, x0, t, noise), t, cond) - noise) ** 2)


def ddpm_sample(
    eps_model: EpsModel,
    schedule: DiscreteSchedule,
    cond: torch.Tensor,
    dim: int,
    clip: float | None = 1.0,
    generator: torch.Generator | None = None,
    noise: torch.Tensor | None = None,
) -> torch.Tensor:
    """Run the T-step reverse chain for each row of ``cond`` (B, c); returns x0 samples (B, dim).

    x0 is clipped to [-clip, clip] at every step and at the end; no noise is added at the last
    step. Gradients flow through the chain when the caller has them enabled (DQL's actor loss).
    ``noise`` (T, B, dim), drawn from ``generator`` when not given: ``noise[T-1]`` is the initial
    sample and ``noise[i-1]`` the noise added at step i.
    """
    batch, steps = cond.shape[0], schedule.n_steps
    if noise is None:
        noise = torch.randn((steps, batch, dim), device=cond.device, generator=generator)
    x = noise[steps - 1]
    for i in reversed(range(steps)):
        t = torch.full((batch,), i, device=cond.device, dtype=torch.long)
        x0 = predict_x0(schedule, x, t, eps_model(x, t, cond))
        if clip is not None:
            x0 = x0.clamp(-clip, clip)
        mean = schedule.posterior_mean_coef_x0[i] * x0 + schedule.posterior_mean_coef_xt[i] * x
        x = mean + torch.exp(0.5 * schedule.posterior_log_variance[i]) * noise[i - 1] if i > 0 else mean
    return x.clamp(-clip, clip) if clip is not None else x
