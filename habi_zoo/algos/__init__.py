"""The offline algorithms: DQL (diffusion policy), DV (diffusion planner), HI (habitual inference)."""

from __future__ import annotations

import os
from typing import Any


def algorithms() -> dict[str, Any]:
    """``{"dql": DQL, "dv": DV, "hi": HI}``."""
    from habi_zoo.algos.dql import DQL
    from habi_zoo.algos.dv import DV
    from habi_zoo.algos.hi import HI

    return {"dql": DQL, "dv": DV, "hi": HI}


def load_model(name_or_path: str | os.PathLike[str], **kwargs: Any) -> Any:
    """Load any habi-zoo checkpoint (path, registry name or hub repo id), whatever its algorithm."""
    from habi_zoo.common.checkpoint import read_checkpoint
    from habi_zoo.registry import resolve

    path = resolve(name_or_path)
    algorithm = str(read_checkpoint(path)[0].get("algorithm", "")).lower()
    classes = algorithms()
    if algorithm not in classes:
        raise ValueError(f"{path} holds an unknown algorithm {algorithm!r}")
    return classes[algorithm].load(path, **kwargs)
