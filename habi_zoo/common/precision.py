"""Training precision: ``fp32``, or ``bf16`` (bfloat16 compute over float32 master weights).

Under ``bf16`` the forward passes of a training step run in ``torch.autocast`` with bfloat16, so
matmuls and their backward run in bfloat16 while weights, optimizer states, EMA copies, losses
and checkpoints stay float32. That pays only where the hardware multiplies bfloat16 natively
(AMX or AVX512-BF16 CPUs, recent GPUs); elsewhere oneDNN emulates it, many times slower than
float32, and asking for it warns.
"""

from __future__ import annotations

import functools
import warnings

import torch

PRECISIONS = ("fp32", "bf16")


@functools.cache
def _cpu_has_native_bf16() -> bool:
    return bool(torch.backends.mkldnn.is_available() and torch.ops.mkldnn._is_mkldnn_bf16_supported())


def native_bf16(device: torch.device) -> bool:
    """Whether ``device`` multiplies bfloat16 natively (not emulated)."""
    if device.type == "cuda":
        return bool(torch.cuda.is_bf16_supported())
    if device.type == "cpu":
        return _cpu_has_native_bf16()
    return False


def check_precision(precision: str) -> None:
    if precision not in PRECISIONS:
        raise ValueError(f"precision must be one of {', '.join(PRECISIONS)}, got {precision!r}")


def training_autocast(precision: str, device: torch.device) -> torch.autocast:
    """The autocast context of a training step's forward passes (disabled under ``fp32``)."""
    check_precision(precision)
    return torch.autocast(device_type=device.type, dtype=torch.bfloat16, enabled=precision == "bf16")


def warn_if_emulated(precision: str, device: torch.device) -> None:
    """Warn when ``bf16`` is asked for on a device that would only emulate it."""
    if precision == "bf16" and not native_bf16(device):
        warnings.warn(
            f"precision='bf16' on a {device.type} without native bfloat16 matmuls (AMX or AVX512-BF16 "
            "on CPUs): they are emulated and train far slower than precision='fp32'",
            UserWarning,
            stacklevel=3,
        )
