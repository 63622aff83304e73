"""Everything ``--resume`` needs beyond the checkpoint: optimizer states, RNG states, step counts,
and tensors an algorithm trains on that are not weights (HI's labels of visited states).

Written as ``<checkpoint>.state.safetensors`` (tensors) with a JSON header in its metadata, so it
stays pickle-free like the checkpoint itself.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import torch
from safetensors import safe_open
from safetensors.torch import load_file, save_file


def _flatten_optimizer(name: str, optimizer: torch.optim.Optimizer) -> tuple[dict[str, torch.Tensor], dict[str, Any]]:
    state = optimizer.state_dict()
    tensors: dict[str, torch.Tensor] = {}
    scalars: dict[str, Any] = {}
    for param_id, values in state["state"].items():
        for key, value in values.items():
            if isinstance(value, torch.Tensor):
                tensors[f"{name}/{param_id}/{key}"] = value.detach().cpu().contiguous()
            else:
                scalars[f"{param_id}/{key}"] = value
    return tensors, {"param_groups": state["param_groups"], "scalars": scalars}


def _restore_optimizer(
    name: str, optimizer: torch.optim.Optimizer, tensors: dict[str, torch.Tensor], header: dict[str, Any]
) -> None:
    state: dict[int, dict[str, Any]] = {}
    prefix = f"{name}/"
    for key, value in tensors.items():
        if key.startswith(prefix):
            param_id, field = key[len(prefix) :].split("/", 1)
            state.setdefault(int(param_id), {})[field] = value
    for key, value in header["scalars"].items():
        param_id, field = key.split("/", 1)
        state.setdefault(int(param_id), {})[field] = value
    optimizer.load_state_dict({"state": state, "param_groups": header["param_groups"]})


MODEL_PREFIX = "model/"


def save_training_state(
    path: Path,
    optimizers: dict[str, torch.optim.Optimizer],
    generator: torch.Generator,
    extra: dict[str, Any],
    model_tensors: dict[str, torch.Tensor] | None = None,
) -> None:
    """Write optimizer and generator states, ``extra`` (JSON) and ``model_tensors`` atomically."""
    tensors: dict[str, torch.Tensor] = {"generator": generator.get_state()}
    tensors.update({MODEL_PREFIX + name: t.detach().cpu().contiguous() for name, t in (model_tensors or {}).items()})
    header: dict[str, Any] = {"optimizers": {}, "extra": extra}
    for name, optimizer in optimizers.items():
        opt_tensors, opt_header = _flatten_optimizer(name, optimizer)
        tensors.update(opt_tensors)
        header["optimizers"][name] = opt_header
    tmp = path.with_name(path.name + ".tmp")
    save_file(tensors, str(tmp), metadata={"header": json.dumps(header)})
    os.replace(tmp, path)


def load_training_state(
    path: Path, optimizers: dict[str, torch.optim.Optimizer], generator: torch.Generator
) -> tuple[dict[str, Any], dict[str, torch.Tensor]]:
    """Restore what :func:`save_training_state` wrote; returns its ``extra`` and ``model_tensors``."""

    with safe_open(str(path), framework="pt") as f:
        header = json.loads((f.metadata() or {})["header"])
    tensors = load_file(str(path))
    generator.set_state(tensors.pop("generator"))
    model_tensors = {k[len(MODEL_PREFIX) :]: tensors.pop(k) for k in list(tensors) if k.startswith(MODEL_PREFIX)}
    if set(header["optimizers"]) != set(optimizers):
        raise ValueError(f"{path} holds optimizers {sorted(header['optimizers'])}, the model has {sorted(optimizers)}")
    for name, optimizer in optimizers.items():
        _restore_optimizer(name, optimizer, tensors, header["optimizers"][name])
    return dict(header["extra"]), model_tensors
