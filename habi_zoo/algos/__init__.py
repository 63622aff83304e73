"""The offline algorithms, and the one list of them: DQL (diffusion policy), DV (diffusion planner),
HI (habitual inference). Every CLI, the registry's tests and :func:`load_model` read it here."""

from __future__ import annotations

import dataclasses
import importlib
import os
from typing import TYPE_CHECKING, Any

from habi_zoo.common.checkpoint import CheckpointHeader, read_header, same_weights
from habi_zoo.registry import resolve

if TYPE_CHECKING:
    from habi_zoo.algos.base import OfflineAlgorithm

ALGORITHMS: dict[str, str] = {
    "dql": "habi_zoo.algos.dql:DQL",
    "dv": "habi_zoo.algos.dv:DV",
    "hi": "habi_zoo.algos.hi:HI",
}
"""Algorithm key (lower case, as in registry names and ``--algo``) -> ``module:class``, imported lazily."""

ALGORITHM_NAMES: tuple[str, ...] = tuple(ALGORITHMS)

TEACHER_ALGORITHMS: tuple[str, ...] = ("dql", "dv")
"""The algorithms whose models can label states for HI (they implement ``propose``)."""


def algorithm_key(name: str) -> str:
    """``"HI"``, ``"hi"`` -> ``"hi"``; an unknown name is a ValueError listing the known ones."""
    key = str(name).lower()
    if key not in ALGORITHMS:
        raise ValueError(f"unknown algorithm {name!r}; choose from {', '.join(ALGORITHM_NAMES)}")
    return key


def algorithm_class(name: str) -> type[OfflineAlgorithm]:
    """The class of an algorithm key or name (``"hi"`` or ``"HI"`` -> :class:`~habi_zoo.algos.hi.HI`)."""
    module, attribute = ALGORITHMS[algorithm_key(name)].split(":")
    cls: type[OfflineAlgorithm] = getattr(importlib.import_module(module), attribute)
    return cls


def algorithms() -> dict[str, type[OfflineAlgorithm]]:
    """``{"dql": DQL, "dv": DV, "hi": HI}``."""
    return {key: algorithm_class(key) for key in ALGORITHMS}


def load_model(
    name_or_path: str | os.PathLike[str], *, algorithms_allowed: tuple[str, ...] = ALGORITHM_NAMES, **kwargs: Any
) -> Any:
    """Load any habi-zoo checkpoint (path, registry name or hub repo id), whatever its algorithm.

    ``algorithms_allowed`` narrows what the file may hold (e.g. :data:`TEACHER_ALGORITHMS`).
    """
    path = resolve(name_or_path)
    held = read_header(path).algorithm
    if algorithm_key(held) not in algorithms_allowed:
        wanted = " or ".join(a.upper() for a in algorithms_allowed)
        raise ValueError(f"{path} holds a {held!r} model; expected {wanted}")
    return algorithm_class(held).load(path, **kwargs)


def same_model(first: str | os.PathLike[str], second: str | os.PathLike[str]) -> bool:
    """Whether two checkpoint files hold the same model: the same weights and header, each file's
    hyperparameters completed with the defaults of keys added since it was written, whatever the
    zip metadata or the library versions that wrote them."""
    if not same_weights(first, second):
        return False
    completed = [_completed_header(read_header(path)) for path in (first, second)]
    return completed[0] == completed[1]


def _completed_header(header: CheckpointHeader) -> CheckpointHeader:
    """``header`` with its hyperparameters as its algorithm's config reads them, and no versions."""
    cls = algorithm_class(header.algorithm)
    config = cls.config_class.from_kwargs(header.hyperparameters).to_dict()
    inference = set(cls.sampler_class.names())  # saved once, as the header's sampler
    hyperparameters = {k: v for k, v in config.items() if k not in inference}
    return dataclasses.replace(header, hyperparameters=hyperparameters, library_versions=None)
