"""The checkpoint format: one zip of ``config.json`` and ``model.safetensors``; no pickle anywhere.

``config.json`` holds the algorithm name, ``format_version``, every hyperparameter, the spaces as
JSON, the observation key order, normalizer statistics, sampler settings, dataset provenance,
library versions and the sha256 of ``model.safetensors``. Loading never runs code from the file:
JSON is parsed, tensors are read by safetensors, and the digest is checked before either is used.
"""

from __future__ import annotations

import hashlib
import json
import os
import platform
import tempfile
import zipfile
from pathlib import Path
from typing import Any

import torch
from safetensors.torch import load as load_tensors
from safetensors.torch import save as save_tensors

FORMAT_VERSION = 1
SUPPORTED_FORMAT_VERSIONS = (1,)
CONFIG_MEMBER = "config.json"
WEIGHTS_MEMBER = "model.safetensors"


class CheckpointError(ValueError):
    """A checkpoint that cannot be used: unreadable, tampered, of an unknown version, or mismatched."""


def library_versions() -> dict[str, str]:
    import gymnasium
    import numpy
    import stable_baselines3

    from habi_zoo import __version__

    return {
        "habi_zoo": __version__,
        "torch": torch.__version__,
        "numpy": numpy.__version__,
        "stable_baselines3": stable_baselines3.__version__,
        "gymnasium": gymnasium.__version__,
        "python": platform.python_version(),
    }


def write_checkpoint(path: str | os.PathLike[str], config: dict[str, Any], tensors: dict[str, torch.Tensor]) -> Path:
    """Write the zip atomically (temp file, then rename); adds ``.zip`` when the name has no suffix."""
    path = Path(path)
    if path.suffix == "":
        path = path.with_suffix(".zip")
    weights = save_tensors({k: v.detach().cpu().contiguous() for k, v in tensors.items()})
    config = {
        **config,
        "format_version": FORMAT_VERSION,
        "library_versions": library_versions(),
        "weights_sha256": hashlib.sha256(weights).hexdigest(),
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as raw, zipfile.ZipFile(raw, "w", zipfile.ZIP_STORED) as zf:
            zf.writestr(CONFIG_MEMBER, json.dumps(config, indent=2, sort_keys=True))
            zf.writestr(WEIGHTS_MEMBER, weights)
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes the file private; a checkpoint is not
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def read_checkpoint(
    path: str | os.PathLike[str], device: torch.device | str = "cpu", expected_algorithm: str | None = None
) -> tuple[dict[str, Any], dict[str, torch.Tensor]]:
    """Read and verify a checkpoint; returns (config, tensors). Every failure is a CheckpointError."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"checkpoint {str(path)!r} does not exist")
    try:
        with zipfile.ZipFile(path) as zf:
            names = set(zf.namelist())
            if names != {CONFIG_MEMBER, WEIGHTS_MEMBER}:
                raise CheckpointError(
                    f"{path} is not a habi-zoo checkpoint: expected members {CONFIG_MEMBER} and {WEIGHTS_MEMBER}, "
                    f"found {sorted(names)}"
                )
            config_bytes = zf.read(CONFIG_MEMBER)
            weights = zf.read(WEIGHTS_MEMBER)
    except (zipfile.BadZipFile, OSError, EOFError) as exc:  # truncated download, flipped byte (CRC)...
        raise CheckpointError(f"{path} is not a readable checkpoint zip: {exc}") from exc
    try:
        config = json.loads(config_bytes)
    except json.JSONDecodeError as exc:
        raise CheckpointError(f"{path}: {CONFIG_MEMBER} is not valid JSON: {exc}") from exc
    version = config.get("format_version")
    if version not in SUPPORTED_FORMAT_VERSIONS:
        raise CheckpointError(
            f"{path} has checkpoint format_version {version!r}; this habi-zoo reads {list(SUPPORTED_FORMAT_VERSIONS)}"
        )
    if expected_algorithm is not None and config.get("algorithm") != expected_algorithm:
        raise CheckpointError(
            f"{path} holds a {config.get('algorithm')!r} model; load it with {config.get('algorithm')}.load"
        )
    digest = hashlib.sha256(weights).hexdigest()
    if digest != config.get("weights_sha256"):
        raise CheckpointError(
            f"{path}: the weights do not match their recorded sha256 (file corrupt or tampered); refusing to load"
        )
    try:
        tensors = load_tensors(weights)
    except Exception as exc:
        raise CheckpointError(f"{path}: {WEIGHTS_MEMBER} cannot be parsed: {exc}") from exc
    return config, {k: v.to(device) for k, v in tensors.items()}


def load_state_strict(module: torch.nn.Module, tensors: dict[str, torch.Tensor], source: str) -> None:
    """``load_state_dict`` whose missing, unexpected or mis-shaped tensors raise a CheckpointError."""
    own = module.state_dict()
    missing = sorted(set(own) - set(tensors))
    unexpected = sorted(set(tensors) - set(own))
    if missing or unexpected:
        raise CheckpointError(f"{source}: missing tensors {missing[:5]}, unexpected tensors {unexpected[:5]}")
    for name, value in own.items():
        if tuple(tensors[name].shape) != tuple(value.shape):
            raise CheckpointError(
                f"{source}: tensor {name!r} has shape {tuple(tensors[name].shape)}, "
                f"the model expects {tuple(value.shape)}"
            )
    module.load_state_dict(tensors)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
