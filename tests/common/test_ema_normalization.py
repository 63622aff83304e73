import numpy as np
import pytest
import torch

from habi_zoo.common.ema import ema_update, hard_update
from habi_zoo.common.normalization import GaussianNormalizer


def test_ema_moves_toward_the_model() -> None:
    model, ema = torch.nn.Linear(2, 2), torch.nn.Linear(2, 2)
    hard_update(ema, model)
    with torch.no_grad():
        model.weight.add_(1.0)
    before = ema.weight.clone()
    ema_update(ema, model, decay=0.9)
    torch.testing.assert_close(ema.weight, before + 0.1)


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
