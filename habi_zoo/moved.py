"""Import paths that moved after 0.1.0, kept working for one release with a DeprecationWarning.

``import habi_zoo.common.base_class`` (or ``from ... import``) gives the module at its new home,
``habi_zoo.algos.base``, and warns once. Each old path is an alias of the very same module object,
so ``isinstance`` checks and monkeypatches see one class, not a copy.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.util
import sys
import warnings
from collections.abc import Sequence
from importlib.machinery import ModuleSpec
from types import ModuleType

MOVED: dict[str, str] = {
    "habi_zoo.common.base_class": "habi_zoo.algos.base",
    "habi_zoo.common.hyperparams": "habi_zoo.algos.hyperparams",
    "habi_zoo.common.policies": "habi_zoo.algos.observations",
    "habi_zoo.data.generate": "habi_zoo.datagen",
    "habi_zoo.distributed.runtime": "habi_zoo.common.ray_runtime",
    "habi_zoo.distributed.labeling": "habi_zoo.algos.hi.sharded_labeling",
}
"""Old module (or package: its submodules follow) -> new home."""


def new_name(old: str) -> str | None:
    """The new home of ``old``, a moved module or a submodule of a moved package; else None."""
    for prefix, target in MOVED.items():
        if old == prefix or old.startswith(prefix + "."):
            return target + old[len(prefix) :]
    return None


class _AliasLoader(importlib.abc.Loader):
    def __init__(self, target: str) -> None:
        self.target = target
        self.target_spec: ModuleSpec | None = None

    def create_module(self, spec: ModuleSpec) -> ModuleType:
        warnings.warn(
            f"{spec.name} moved to {self.target}; the old path goes in the next release",
            DeprecationWarning,
            stacklevel=2,
        )
        module = importlib.import_module(self.target)
        self.target_spec = module.__spec__
        return module

    def exec_module(self, module: ModuleType) -> None:
        # the import system stamped the alias's spec on the module: give it back its own
        module.__spec__ = self.target_spec


class MovedModuleFinder(importlib.abc.MetaPathFinder):
    """Finds the old paths of :data:`MOVED` and loads their new homes."""

    def find_spec(
        self, fullname: str, path: Sequence[str] | None, target: ModuleType | None = None
    ) -> ModuleSpec | None:
        target_name = new_name(fullname)
        if target_name is None:
            return None
        return importlib.util.spec_from_loader(fullname, _AliasLoader(target_name))


def install() -> None:
    """Put the finder first on ``sys.meta_path`` (once): a submodule of a moved package would
    otherwise be found again through the alias's ``__path__`` and executed a second time."""
    if not any(isinstance(finder, MovedModuleFinder) for finder in sys.meta_path):
        sys.meta_path.insert(0, MovedModuleFinder())
