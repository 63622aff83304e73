import pytest
import torch

from habi_zoo.nn.activations import Mish, mish
from habi_zoo.nn.mlp import build_mlp

# every regime: underflowing e^x, the curved middle, and past the exponent's clamp
X = torch.cat([torch.linspace(-100, -20, 41), torch.linspace(-20, 20, 801), torch.linspace(20, 100, 41)])


def test_mish_matches_the_reference_in_value() -> None:
    torch.testing.assert_close(mish(X), torch.nn.functional.mish(X), atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(Mish()(X), torch.nn.functional.mish(X), atol=1e-5, rtol=1e-5)


def test_mish_matches_the_reference_in_gradient() -> None:
    x = X.clone().requires_grad_(True)
    upstream = torch.randn(X.shape, generator=torch.Generator().manual_seed(0))
    ours = torch.autograd.grad(Mish()(x), x, upstream)[0]
    reference = torch.autograd.grad(torch.nn.functional.mish(x), x, upstream)[0]
    assert torch.isfinite(ours).all()
    torch.testing.assert_close(ours, reference, atol=1e-5, rtol=1e-4)
    assert torch.autograd.gradcheck(Mish(), torch.linspace(-6, 6, 25, dtype=torch.float64, requires_grad=True))


def test_mish_keeps_bfloat16_activations_bfloat16() -> None:
    x = X.bfloat16().requires_grad_(True)
    y = Mish()(x)
    assert y.dtype == torch.bfloat16
    (grad,) = torch.autograd.grad(y.float().sum(), x)
    assert grad.dtype == torch.bfloat16
    torch.testing.assert_close(y.float(), torch.nn.functional.mish(X), atol=0.05, rtol=0.01)


@pytest.mark.parametrize("grad", [True, False])
def test_mlp_with_fast_mish_trains_like_the_reference(grad: bool) -> None:
    torch.manual_seed(0)
    ours = build_mlp(5, [16, 16], 3, "mish")
    reference = build_mlp(5, [16, 16], 3, "mish")
    reference.load_state_dict(ours.state_dict())
    for i, module in enumerate(reference):
        if isinstance(module, torch.nn.Mish):
            reference[i] = torch.nn.Mish()  # PyTorch's own kernel
    x = torch.randn(32, 5)
    with torch.set_grad_enabled(grad):
        torch.testing.assert_close(ours(x), reference(x), atol=1e-5, rtol=1e-5)
    if grad:
        ours(x).square().sum().backward()
        reference(x).square().sum().backward()
        for a, b in zip(ours.parameters(), reference.parameters(), strict=True):
            torch.testing.assert_close(a.grad, b.grad, atol=1e-5, rtol=1e-4)
