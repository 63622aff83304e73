"""Discrete noise schedules and the coefficients DDPM needs."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import torch


def vp_betas(n_steps: int, beta_min: float = 0.1, beta_max: float = 10.0) -> torch.Tensor:
    """Discretized VP-SDE schedule (DQL): beta_t = 1 - exp(-b_min/T - (b_max - b_min)(2t - 1)/(2T^2)), t=1..T."""
    if n_steps < 1:
        raise ValueError(f"n_steps must be >= 1, got {n_steps}")
    t = torch.arange(1, n_steps + 1, dtype=torch.float64)
    return 1.0 - torch.exp(-beta_min / n_steps - 0.5 * (beta_max - beta_min) * (2 * t - 1) / n_steps**2)


def linear_betas(n_steps: int, beta_start: float = 1e-4, beta_end: float = 2e-2) -> torch.Tensor:
    """DDPM's linear schedule."""
    return torch.linspace(beta_start, beta_end, n_steps, dtype=torch.float64)


def cosine_betas(n_steps: int, s: float = 0.008) -> torch.Tensor:
    """Nichol & Dhariwal's cosine schedule, betas clipped to 0.999."""
    steps = torch.arange(n_steps + 1, dtype=torch.float64) / n_steps
    f = torch.cos((steps + s) / (1 + s) * math.pi / 2) ** 2
    return (1 - f[1:] / f[:-1]).clamp(max=0.999)


SCHEDULES: dict[str, Callable[[int], torch.Tensor]] = {"vp": vp_betas, "linear": linear_betas, "cosine": cosine_betas}


@dataclass(frozen=True)
class DiscreteSchedule:
    """All per-step coefficients of a T-step DDPM, as float32 tensors of shape (T,).

    Index i = 0..T-1 is the noise level after i + 1 forward steps.
    """

    betas: torch.Tensor
    alphas_cumprod: torch.Tensor
    sqrt_alphas_cumprod: torch.Tensor
    sqrt_one_minus_alphas_cumprod: torch.Tensor
    sqrt_recip_alphas_cumprod: torch.Tensor
    sqrt_recipm1_alphas_cumprod: torch.Tensor
    posterior_mean_coef_x0: torch.Tensor
    posterior_mean_coef_xt: torch.Tensor
    posterior_log_variance: torch.Tensor

    @property
    def n_steps(self) -> int:
        return int(self.betas.shape[0])

    @classmethod
    def from_betas(cls, betas: torch.Tensor) -> DiscreteSchedule:
        betas = betas.double()
        alphas = 1.0 - betas
        cumprod = torch.cumprod(alphas, dim=0)
        cumprod_prev = torch.cat([torch.ones(1, dtype=torch.float64), cumprod[:-1]])
        posterior_var = betas * (1.0 - cumprod_prev) / (1.0 - cumprod)
        # The first posterior variance is 0; log-clip it with the second, as DDPM does.
        log_var = (
            torch.log(torch.cat([posterior_var[1:2], posterior_var[1:]]))
            if len(betas) > 1
            else torch.log(betas.clamp(min=1e-20))
        )
        values = dict(
            betas=betas,
            alphas_cumprod=cumprod,
            sqrt_alphas_cumprod=cumprod.sqrt(),
            sqrt_one_minus_alphas_cumprod=(1.0 - cumprod).sqrt(),
            sqrt_recip_alphas_cumprod=(1.0 / cumprod).sqrt(),
            sqrt_recipm1_alphas_cumprod=(1.0 / cumprod - 1.0).sqrt(),
            posterior_mean_coef_x0=betas * cumprod_prev.sqrt() / (1.0 - cumprod),
            posterior_mean_coef_xt=(1.0 - cumprod_prev) * alphas.sqrt() / (1.0 - cumprod),
            posterior_log_variance=log_var,
        )
        return cls(**{k: v.float() for k, v in values.items()})

    @classmethod
    def named(cls, name: str, n_steps: int) -> DiscreteSchedule:
        if name not in SCHEDULES:
            raise ValueError(f"unknown schedule {name!r}; choose from {sorted(SCHEDULES)}")
        return cls.from_betas(SCHEDULES[name](n_steps))

    def to(self, device: torch.device | str) -> DiscreteSchedule:
        return DiscreteSchedule(**{k: getattr(self, k).to(device) for k in self.__dataclass_fields__})


@dataclass(frozen=True)
class ContinuousVP:
    """Continuous-time VP schedule with a linear beta(t): log alpha(t) = -(b1 - b0) t^2 / 4 - b0 t / 2.

    x_t = alpha(t) x0 + sigma(t) eps with sigma = sqrt(1 - alpha^2), t in [t_min, 1].
    """

    beta_min: float = 0.1
    beta_max: float = 20.0
    t_min: float = 1e-3

    def alpha(self, t: torch.Tensor) -> torch.Tensor:
        return torch.exp(-(self.beta_max - self.beta_min) * t**2 / 4 - self.beta_min * t / 2)

    def sigma(self, t: torch.Tensor) -> torch.Tensor:
        return torch.sqrt(1.0 - self.alpha(t) ** 2)
