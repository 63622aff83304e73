"""Which tasks habi-zoo can generate data for, and generating one with its default recipe."""

from __future__ import annotations

import fcntl
from collections.abc import Iterator
from contextlib import contextmanager

from habi_zoo.data.minari_io import DatasetNotFoundError, datasets_root, resolve_dataset_id
from habi_zoo.data.tasks import get_task
from habi_zoo.datagen.antmaze import generate_antmaze
from habi_zoo.datagen.kitchen import generate_kitchen
from habi_zoo.datagen.locomotion import generate_locomotion, parse_dataset_name
from habi_zoo.datagen.pointmaze import generate_pointmaze
from habi_zoo.datagen.staging import WORK_DIRNAME, remove_stale_staging


class CannotGenerate(ValueError):
    """The task's data cannot be generated here; the message says why."""


def generator_family(name: str) -> str:
    """``locomotion``, ``kitchen``, ``maze2d`` or ``antmaze``: the generator that writes ``name``'s data.

    ``name`` is a task or a locomotion dataset name (``hopper-expert``); raises CannotGenerate.
    """
    if parse_dataset_name(name) is not None:
        return "locomotion"
    task = get_task(name)
    if task.family in ("kitchen", "maze2d", "antmaze") and task.regenerable:
        return task.family
    reason = task.data_status if not task.regenerable else "its generator is not part of this release yet"
    raise CannotGenerate(f"cannot generate {task.name!r}: {reason}")


def kitchen_level(name: str) -> str:
    """``kitchen-partial-scripted`` -> ``partial``."""
    return name.removeprefix("kitchen-").removesuffix("-scripted")


def _lock_key(name: str) -> str:
    """Datasets that share intermediate work share a lock: a locomotion env's levels share one SAC run."""
    parsed = parse_dataset_name(name)
    return parsed[0] if parsed is not None else name


@contextmanager
def generation_lock(name: str) -> Iterator[None]:
    """Held while ``name``'s data are generated, so that two processes never write them at once."""
    folder = datasets_root() / WORK_DIRNAME
    folder.mkdir(parents=True, exist_ok=True)
    with open(folder / f"{_lock_key(name)}.lock", "w") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


def _generate(name: str, family: str, progress: bool) -> str:
    """``name``'s dataset with its default recipe: what ``habi-zoo datasets generate NAME`` writes."""
    remove_stale_staging()
    if family == "locomotion":
        return generate_locomotion(name, progress=progress)
    if family == "kitchen":
        return generate_kitchen(kitchen_level(name), progress=progress)
    if family == "antmaze":
        return generate_antmaze(name, progress=progress)
    return generate_pointmaze(get_task(name).name, progress=progress)


def ensure_dataset(task_name: str, progress: bool = True) -> str:
    """The dataset id ``task_name`` trains on; generated with the default recipe when none is on disk.

    Safe to call from several processes at once: the second waits, then finds the first's dataset.
    """
    try:
        return resolve_dataset_id(task_name)
    except DatasetNotFoundError:
        family = generator_family(task_name)  # a task that cannot be generated fails here
    with generation_lock(task_name):
        try:
            return resolve_dataset_id(task_name)
        except DatasetNotFoundError:
            return _generate(task_name, family, progress)
