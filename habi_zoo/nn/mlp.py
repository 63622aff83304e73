"""MLP builders."""

from __future__ import annotations

from collections.abc import Sequence

from torch import nn

from habi_zoo.nn.activations import Mish

ACTIVATIONS: dict[str, type[nn.Module]] = {
    "mish": Mish,
    "relu": nn.ReLU,
    "tanh": nn.Tanh,
    "gelu": nn.GELU,
    "silu": nn.SiLU,
}


def build_mlp(
    in_dim: int, hidden: Sequence[int], out_dim: int, activation: str = "mish", layer_norm: bool = False
) -> nn.Sequential:
    """Linear layers ``in_dim -> hidden... -> out_dim`` with ``activation`` after each hidden layer.

    Input (..., in_dim), output (..., out_dim). ``layer_norm`` adds LayerNorm before each activation.
    """
    if activation not in ACTIVATIONS:
        raise ValueError(f"unknown activation {activation!r}; choose from {sorted(ACTIVATIONS)}")
    layers: list[nn.Module] = []
    width = in_dim
    for size in hidden:
        layers.append(nn.Linear(width, size))
        if layer_norm:
            layers.append(nn.LayerNorm(size))
        layers.append(ACTIVATIONS[activation]())
        width = size
    layers.append(nn.Linear(width, out_dim))
    return nn.Sequential(*layers)
