import pytest
import torch

from habi_zoo.nn.critics import TwinQ
from habi_zoo.nn.embeddings import SinusoidalEmbedding, TimeEmbedding
from habi_zoo.nn.mlp import build_mlp


def test_build_mlp_shapes_and_layers() -> None:
    mlp = build_mlp(5, [8, 8], 3, "mish", layer_norm=True)
    assert mlp(torch.zeros(4, 5)).shape == (4, 3)
    assert sum(isinstance(m, torch.nn.Linear) for m in mlp) == 3
    assert sum(isinstance(m, torch.nn.LayerNorm) for m in mlp) == 2
    with pytest.raises(ValueError, match="unknown activation 'swish'"):
        build_mlp(5, [8], 3, "swish")


def test_sinusoidal_embedding_separates_steps() -> None:
    emb = SinusoidalEmbedding(16)(torch.arange(5))
    assert emb.shape == (5, 16)
    assert torch.allclose(emb[0, :8], torch.zeros(8)) and torch.allclose(emb[0, 8:], torch.ones(8))
    assert torch.cdist(emb, emb).fill_diagonal_(1.0).min() > 0.1
    with pytest.raises(ValueError, match="even"):
        SinusoidalEmbedding(15)


def test_time_embedding_and_twin_q_shapes() -> None:
    assert TimeEmbedding(16)(torch.tensor([0, 4])).shape == (2, 16)
    critic = TwinQ(3, 2, hidden=(8, 8))
    q1, q2 = critic(torch.zeros(7, 3), torch.zeros(7, 2))
    assert q1.shape == q2.shape == (7,)
    assert torch.equal(critic.q_min(torch.zeros(7, 3), torch.zeros(7, 2)), torch.minimum(q1, q2))
    assert not torch.equal(q1, q2)  # independent heads
