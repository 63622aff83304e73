"""Decisions whose every row is independent of the batch it is computed in.

CPU BLAS libraries multiply matrices of very few rows, or with a single output column, with other
kernels (matrix-vector products, narrow tails below the microkernel's height) than larger ones,
and those round differently. A decision's row would then change in the last bits with the batch
size, and an environment amplifies that until the same episode, played alone or beside nine
others, differs. Padding small batches to MIN_ROWS rows, and computing single-output layers as
plain dot products, keeps each row's numbers the same in every batch of the sizes a decision
uses (tests/nn/test_batch_invariance.py checks it on the machine that runs it). BLAS libraries
promise no such thing in general: on another CPU a few rows may still round differently.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

MIN_ROWS = 4


def pad_rows(x: torch.Tensor, rows: int = MIN_ROWS) -> torch.Tensor:
    """``x`` (B, ...) with zero rows appended up to ``rows``; ``x`` itself when B >= rows."""
    if x.shape[0] >= rows:
        return x
    return torch.cat([x, x.new_zeros((rows - x.shape[0], *x.shape[1:]))])


def padded_batch(batch: int, rows_per_item: int = 1) -> int:
    """The smallest batch >= ``batch`` whose products have at least MIN_ROWS rows, when every item
    contributes ``rows_per_item`` rows to them."""
    return max(batch, -(-MIN_ROWS // rows_per_item))


def rowwise_linear(x: torch.Tensor, weight: torch.Tensor, bias: torch.Tensor | None = None) -> torch.Tensor:
    """``F.linear`` whose rows do not depend on the batch: x (M, in), weight (out, in) -> (M, out)."""
    if weight.shape[0] == 1:
        out = (x * weight[0]).sum(dim=-1, keepdim=True)
        return out if bias is None else out + bias
    return F.linear(pad_rows(x), weight, bias)[: x.shape[0]]
