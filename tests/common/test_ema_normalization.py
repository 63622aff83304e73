import numpy as np
import pytest
import torch
from stable_baselines3.common.utils import polyak_update as sb3_polyak_update

from habi_zoo.common.ema import ema_update, frozen_weights, hard_update, polyak_update
from habi_zoo.common.normalization import GaussianNormalizer


def test_ema_moves_toward_the_model() -> None:
    model, ema = torch.nn.Linear(2, 2), torch.nn.Linear(2, 2)
    hard_update(ema, model)
    with torch.no_grad():
        model.weight.add_(1.0)
    before = ema.weight.clone()
    ema_update(ema, model, decay=0.9)
    torch.testing.assert_close(ema.weight, before + 0.1)


def test_polyak_update_equals_stable_baselines3s_bit_for_bit() -> None:
    torch.manual_seed(0)
    model, ours, theirs = (torch.nn.Sequential(torch.nn.Linear(3, 4), torch.nn.Linear(4, 1)) for _ in range(3))
    theirs.load_state_dict(ours.state_dict())
    for _ in range(3):
        polyak_update(ours, model, 0.005)
        sb3_polyak_update(model.parameters(), theirs.parameters(), 0.005)
    for a, b in zip(ours.parameters(), theirs.parameters(), strict=True):
        assert torch.equal(a, b)
    with pytest.raises(ValueError, match="parameters"):
        polyak_update(torch.nn.Linear(2, 2), model, 0.005)


def test_frozen_weights_pass_gradients_through_without_their_own() -> None:
    net, x = torch.nn.Linear(2, 1), torch.ones(1, 2, requires_grad=True)
    with frozen_weights(net):
        net(x).sum().backward()
    assert net.weight.grad is None and x.grad is not None
    assert net.weight.requires_grad  # restored


def test_normalizer_round_trip_and_json() -> None:
    data = np.random.default_rng(0).normal(3.0, 2.0, size=(1000, 3)).astype(np.float32)
    data[:, 2] = 5.0  # constant feature: std floored, no division by zero
    norm = GaussianNormalizer.fit(data)
    np.testing.assert_allclose(norm.unnormalize(norm.normalize(data)), data, rtol=1e-5, atol=1e-5)
    again = GaussianNormalizer.from_dict(norm.to_dict())
    np.testing.assert_array_equal(again.mean, norm.mean)
    with pytest.raises(ValueError, match="std must be positive"):
        GaussianNormalizer.from_dict({"type": "gaussian", "mean": [0.0], "std": [0.0]})
    with pytest.raises(ValueError, match="non-empty"):
        GaussianNormalizer.fit(np.zeros((0, 3)))
