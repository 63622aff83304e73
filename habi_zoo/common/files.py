"""Files written whole or not at all, and the cache folder they go to."""

from __future__ import annotations

import os
from pathlib import Path


def atomic_write_text(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file beside it and a rename: a reader never
    sees half a file, and a kill leaves the old one."""
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Like :func:`atomic_write_text`, through a temporary file of this process alone, so that
    processes writing the same file at once never mix their bytes."""
    tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
    tmp.write_bytes(data)
    os.replace(tmp, path)


def cache_root() -> Path:
    """``$HABI_ZOO_CACHE``, else ``~/.cache/habi-zoo``: the label and dataset caches live under it."""
    root = os.environ.get("HABI_ZOO_CACHE")
    return Path(root) if root else Path.home() / ".cache" / "habi-zoo"
