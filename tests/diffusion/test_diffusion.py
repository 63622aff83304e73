import math

import pytest
import torch

from habi_zoo.diffusion.sampler import ddpm_sample, epsilon_loss, predict_x0, q_sample
from habi_zoo.diffusion.schedules import DiscreteSchedule, vp_betas


def test_vp_betas_follow_dql_formula() -> None:
    betas = vp_betas(5)
    t, big_t = 3, 5
    expected = 1 - math.exp(-0.1 / big_t - 0.5 * (10 - 0.1) * (2 * t - 1) / big_t**2)
    assert betas[t - 1].item() == pytest.approx(expected)
    assert torch.all(betas[1:] > betas[:-1])


@pytest.mark.parametrize("name", ["vp", "linear", "cosine"])
def test_schedule_coefficients_are_consistent(name: str) -> None:
    s = DiscreteSchedule.named(name, 10)
    assert torch.all(s.alphas_cumprod[1:] < s.alphas_cumprod[:-1])
    torch.testing.assert_close(s.sqrt_alphas_cumprod**2 + s.sqrt_one_minus_alphas_cumprod**2, torch.ones(10))
    # posterior mean of x_t built from the true x0 and noise-free x_t is a convex-like blend
    assert torch.all(s.posterior_mean_coef_x0 > 0) and torch.all(s.posterior_mean_coef_xt >= 0)
    with pytest.raises(ValueError, match="unknown schedule"):
        DiscreteSchedule.named("sigmoid", 10)


def test_predict_x0_inverts_q_sample() -> None:
    s = DiscreteSchedule.named("vp", 5)
    x0, noise, t = torch.randn(6, 3), torch.randn(6, 3), torch.tensor([0, 1, 2, 3, 4, 2])
    torch.testing.assert_close(predict_x0(s, q_sample(s, x0, t, noise), t, noise), x0, atol=1e-4, rtol=1e-4)


def test_ddpm_with_the_oracle_denoiser_returns_the_target() -> None:
    s = DiscreteSchedule.named("vp", 5)
    target = torch.tensor([0.3, -0.7])

    def oracle(x: torch.Tensor, t: torch.Tensor, cond: torch.Tensor) -> torch.Tensor:
        a = s.sqrt_alphas_cumprod[t][:, None]
        return (x - a * target) / s.sqrt_one_minus_alphas_cumprod[t][:, None]

    samples = ddpm_sample(oracle, s, torch.zeros(100, 1), 2, generator=torch.Generator().manual_seed(0))
    torch.testing.assert_close(samples, target.expand(100, 2), atol=1e-4, rtol=0)
    assert epsilon_loss(oracle, s, target.expand(64, 2), torch.zeros(64, 1)).item() < 1e-8


def test_ddpm_clips_and_reproduces_with_explicit_noise() -> None:
    s = DiscreteSchedule.named("vp", 5)

    def wild(x: torch.Tensor, t: torch.Tensor, cond: torch.Tensor) -> torch.Tensor:
        return -10 * torch.ones_like(x)

    noise = torch.randn(5, 50, 2, generator=torch.Generator().manual_seed(1))
    a = ddpm_sample(wild, s, torch.zeros(50, 1), 2, clip=1.0, noise=noise)
    b = ddpm_sample(wild, s, torch.zeros(50, 1), 2, clip=1.0, noise=noise)
    assert a.abs().max() <= 1.0 and torch.equal(a, b)
