"""The flat-array cache of datasets: an ``OfflineDataset``'s arrays as one ``.npz`` per data files and
observation keys, so that a load need not read every episode through Minari again."""

from __future__ import annotations

import hashlib
import io
import json
import zipfile
from pathlib import Path
from typing import Any

import numpy as np

from habi_zoo.common.files import atomic_write_bytes, cache_root

_FLAT_ARRAYS = ("observations", "actions", "rewards", "terminals", "timeouts", "episode_lengths")
_CACHE_FORMAT = 1


def cache_name(checksum: str, keys: tuple[str, ...] | None) -> str:
    """The entry of the data files with sha256 ``checksum``, flattened with observation ``keys``."""
    tag = hashlib.sha256(json.dumps([_CACHE_FORMAT, list(keys) if keys else None]).encode()).hexdigest()[:12]
    return f"{checksum[:32]}-{tag}.npz"


def read_flat(path: Path) -> dict[str, np.ndarray] | None:
    """The cached flat arrays, or None when the file is absent, unreadable or inconsistent."""
    if not path.is_file():
        return None
    try:
        with np.load(path, allow_pickle=False) as npz:
            flat = {name: npz[name] for name in _FLAT_ARRAYS}
    except (OSError, ValueError, KeyError, zipfile.BadZipFile):
        return None
    lengths = flat["episode_lengths"]
    n = int(lengths.sum())
    consistent = (
        lengths.ndim == 1
        and len(lengths) > 0
        and len(flat["actions"]) == len(flat["rewards"]) == len(flat["terminals"]) == len(flat["timeouts"]) == n
        and len(flat["observations"]) == n + len(lengths)
    )
    return flat if consistent else None


def write_flat(path: Path, flat: dict[str, np.ndarray]) -> None:
    """Write the cache file whole or not at all; a cache that cannot be written is skipped."""
    buffer = io.BytesIO()
    members: dict[str, Any] = flat  # Any: mypy checks the ** of a dict against savez's allow_pickle: bool
    np.savez(buffer, **members)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_bytes(path, buffer.getvalue())
    except OSError:
        return


def dataset_cache_dir() -> Path:
    """``$HABI_ZOO_CACHE/datasets`` or ``~/.cache/habi-zoo/datasets``."""
    return cache_root() / "datasets"
