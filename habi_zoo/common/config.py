"""Base of the algorithms' hyperparameter dataclasses: unknown keys are errors, values are JSON."""

from __future__ import annotations

import dataclasses
from typing import Any, ClassVar, Self

from habi_zoo.common.naming import did_you_mean


@dataclasses.dataclass
class AlgoConfig:
    """Hyperparameters of one algorithm; subclasses add fields with defaults and docstrings."""

    algorithm: ClassVar[str] = ""

    @classmethod
    def field_names(cls) -> list[str]:
        return [f.name for f in dataclasses.fields(cls)]

    @classmethod
    def from_kwargs(cls, kwargs: dict[str, Any]) -> Self:
        """Build from keyword arguments; an unknown key names the closest valid ones."""
        names = cls.field_names()
        for key in kwargs:
            if key not in names:
                hint = did_you_mean(key, names)
                raise ValueError(f"unknown {cls.algorithm} hyperparameter {key!r}.{hint} Valid: {', '.join(names)}")
        config = cls(**kwargs)
        config.validate()
        return config

    def validate(self) -> None:
        """Raise ValueError for values out of range; subclasses extend it."""

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)
