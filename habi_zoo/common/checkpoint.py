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
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import gymnasium
import numpy
import stable_baselines3
import torch
from safetensors.torch import load as load_tensors
from safetensors.torch import save as save_tensors

from habi_zoo.version import __version__

FORMAT_VERSION = 1
SUPPORTED_FORMAT_VERSIONS = (1,)
CONFIG_MEMBER = "config.json"
WEIGHTS_MEMBER = "model.safetensors"


class CheckpointError(ValueError):
    """A checkpoint that cannot be used: unreadable, tampered, of an unknown version, or mismatched."""


ENVELOPE_KEYS = ("format_version", "library_versions", "weights_sha256")
"""What :func:`write_checkpoint` adds to a header: they describe the file, not the model."""


@dataclass(frozen=True)
class DatasetRecord:
    """The training dataset's provenance: its id, checksum and (ref_min, ref_max) scores if known."""

    id: str
    checksum: str
    ref_scores: tuple[float, float] | None = None


@dataclass(frozen=True)
class CheckpointHeader:
    """``config.json`` of a checkpoint, typed: written by ``OfflineAlgorithm.save`` and read by
    ``OfflineAlgorithm.load``, :func:`habi_zoo.algos.load_model` and the registry.

    ``observation_space`` and ``action_space`` are Minari's JSON forms of the gymnasium spaces;
    ``sampler`` holds the inference settings; ``extra`` an algorithm's own top-level fields
    (e.g. HI's ``teacher_rule``).
    """

    algorithm: str
    hyperparameters: dict[str, Any]
    observation_space: dict[str, Any] | str
    action_space: dict[str, Any] | str
    obs_keys: list[str] | None
    normalizer: dict[str, Any]
    dataset: DatasetRecord
    sampler: dict[str, Any] = field(default_factory=dict)
    task: str | None = None
    teacher_name: str | None = None
    seed: int | None = None
    num_timesteps: int = 0
    extra: dict[str, Any] = field(default_factory=dict)
    library_versions: dict[str, str] | None = None
    """The versions that wrote the file (read back; a new save records the current ones)."""
    omitted: tuple[str, ...] = ()
    """Submodules of the policy left out of an inference-only file (training-only weights)."""

    @property
    def algo(self) -> str:
        """The algorithm's key as in registry names and ``--algo``: ``"HI"`` -> ``"hi"``."""
        return self.algorithm.lower()

    def to_json(self) -> dict[str, Any]:
        """The JSON object of ``config.json`` (without the envelope :func:`write_checkpoint` adds)."""
        refs = self.dataset.ref_scores
        return {
            "algorithm": self.algorithm,
            "hyperparameters": self.hyperparameters,
            "observation_space": self.observation_space,
            "action_space": self.action_space,
            "obs_keys": list(self.obs_keys) if self.obs_keys else None,
            "normalizer": self.normalizer,
            "sampler": self.sampler,
            "dataset": {
                "id": self.dataset.id,
                "checksum": self.dataset.checksum,
                "ref_scores": list(refs) if refs else None,
            },
            "task": self.task,
            "teacher_name": self.teacher_name,
            "seed": self.seed,
            "num_timesteps": self.num_timesteps,
            **({"omitted": list(self.omitted)} if self.omitted else {}),
            **self.extra,
        }

    @classmethod
    def from_json(cls, raw: dict[str, Any], source: str = "config.json") -> CheckpointHeader:
        """Parse ``config.json``; a missing or ill-typed field is a CheckpointError naming it."""
        required = ("algorithm", "hyperparameters", "observation_space", "action_space", "normalizer", "dataset")
        missing = [key for key in required if key not in raw]
        if missing:
            raise CheckpointError(f"{source}: config.json is incomplete: missing {', '.join(missing)}")
        try:
            dataset = raw["dataset"]
            refs = dataset.get("ref_scores")
            known = {f for f in cls.__dataclass_fields__ if f != "extra"}
            return cls(
                algorithm=str(raw["algorithm"]),
                hyperparameters=dict(raw["hyperparameters"]),
                observation_space=raw["observation_space"],
                action_space=raw["action_space"],
                obs_keys=list(raw["obs_keys"]) if raw.get("obs_keys") else None,
                normalizer=dict(raw["normalizer"]),
                dataset=DatasetRecord(
                    str(dataset["id"]),
                    str(dataset["checksum"]),
                    (float(refs[0]), float(refs[1])) if refs else None,
                ),
                sampler=dict(raw.get("sampler") or {}),
                task=raw.get("task"),
                teacher_name=raw.get("teacher_name"),
                seed=None if raw.get("seed") is None else int(raw["seed"]),
                num_timesteps=int(raw.get("num_timesteps", 0)),
                extra={k: v for k, v in raw.items() if k not in known and k not in ENVELOPE_KEYS},
                library_versions=raw.get("library_versions"),
                omitted=tuple(str(part) for part in raw.get("omitted") or ()),
            )
        except (KeyError, TypeError, ValueError, AttributeError, IndexError) as exc:
            raise CheckpointError(f"{source}: config.json is incomplete or invalid: {exc!r}") from exc


def library_versions() -> dict[str, str]:
    return {
        "habi_zoo": __version__,
        "torch": torch.__version__,
        "numpy": numpy.__version__,
        "stable_baselines3": stable_baselines3.__version__,
        "gymnasium": gymnasium.__version__,
        "python": platform.python_version(),
    }


ZIP_TIME = (1980, 1, 1, 0, 0, 0)


def same_weights(first: str | os.PathLike[str], second: str | os.PathLike[str]) -> bool:
    """Whether two checkpoint files hold the same weights, whatever their zip metadata (the
    model-level comparison is :func:`habi_zoo.algos.same_model`)."""
    with zipfile.ZipFile(first) as a, zipfile.ZipFile(second) as b:
        return a.read(WEIGHTS_MEMBER) == b.read(WEIGHTS_MEMBER)


def write_checkpoint(
    path: str | os.PathLike[str], header: CheckpointHeader | dict[str, Any], tensors: dict[str, torch.Tensor]
) -> Path:
    """Write the zip atomically (temp file, then rename); adds ``.zip`` when the name has no suffix.

    ``header`` is a model's :class:`CheckpointHeader`, or any JSON object (the format's own tests).
    """
    path = Path(path)
    if path.suffix == "":
        path = path.with_suffix(".zip")
    weights = save_tensors({k: v.detach().cpu().contiguous() for k, v in tensors.items()})
    config = {
        **(header.to_json() if isinstance(header, CheckpointHeader) else header),
        "format_version": FORMAT_VERSION,
        "library_versions": library_versions(),
        "weights_sha256": hashlib.sha256(weights).hexdigest(),
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as raw, zipfile.ZipFile(raw, "w", zipfile.ZIP_STORED) as zf:
            # a fixed member time: the same model saved twice is the same file (sha256-keyed caches)
            zf.writestr(zipfile.ZipInfo(CONFIG_MEMBER, ZIP_TIME), json.dumps(config, indent=2, sort_keys=True))
            zf.writestr(zipfile.ZipInfo(WEIGHTS_MEMBER, ZIP_TIME), weights)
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


def read_header(path: str | os.PathLike[str], expected_algorithm: str | None = None) -> CheckpointHeader:
    """The verified, typed header of a checkpoint (its tensors are checked and dropped)."""
    config, _ = read_checkpoint(path, expected_algorithm=expected_algorithm)
    return CheckpointHeader.from_json(config, str(path))


def load_state_strict(
    module: torch.nn.Module, tensors: dict[str, torch.Tensor], source: str, omitted: Sequence[str] = ()
) -> None:
    """``load_state_dict`` whose missing, unexpected or mis-shaped tensors raise a CheckpointError.

    Tensors under the submodules named in ``omitted`` (an inference-only file) may be absent; they
    keep the module's own values.
    """
    own = module.state_dict()
    prefixes = tuple(f"{part}." for part in omitted)
    missing = sorted(k for k in set(own) - set(tensors) if not k.startswith(prefixes))
    unexpected = sorted(set(tensors) - set(own))
    if missing or unexpected:
        raise CheckpointError(f"{source}: missing tensors {missing[:5]}, unexpected tensors {unexpected[:5]}")
    for name, value in own.items():
        if name in tensors and tuple(tensors[name].shape) != tuple(value.shape):
            raise CheckpointError(
                f"{source}: tensor {name!r} has shape {tuple(tensors[name].shape)}, "
                f"the model expects {tuple(value.shape)}"
            )
    module.load_state_dict(tensors, strict=not omitted)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
