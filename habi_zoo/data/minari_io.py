"""Finding, loading and fingerprinting Minari datasets, with the real ``minari`` code paths.

Resolution of a task name: the official dataset when it is on disk (or, with
``download=True``, downloadable), else the dataset habi-zoo regenerated, else a
:class:`DatasetNotFoundError` that names both ways to get it.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path
from typing import Any

import minari

from habi_zoo.data.tasks import TASKS, Task, get_task


class DatasetNotFoundError(FileNotFoundError):
    """No usable dataset for a task or id; the message says how to get one."""


class DatasetCorruptError(RuntimeError):
    """A dataset exists on disk but cannot be read."""


def datasets_root() -> Path:
    """Minari's datasets folder: ``$MINARI_DATASETS_PATH`` or ``~/.minari/datasets``."""
    env = os.environ.get("MINARI_DATASETS_PATH")
    return Path(env) if env else Path.home() / ".minari" / "datasets"


def dataset_dir(dataset_id: str) -> Path:
    """Folder of a dataset id under :func:`datasets_root` (it need not exist)."""
    return datasets_root() / dataset_id


def is_local(dataset_id: str) -> bool:
    """Whether a complete dataset (metadata and data file) for ``dataset_id`` is on disk."""
    data = dataset_dir(dataset_id) / "data"
    return (data / "metadata.json").is_file() and any(data.glob("main_data.*"))


def _missing_message(task: Task) -> str:
    lines = [f"No dataset for task {task.name!r} on disk (datasets folder: {datasets_root()})."]
    if task.official_id:
        lines.append(f"  official:    {task.download_command()}   (needs internet)")
    if task.regenerated_id:
        lines.append(f"  regenerated: {task.generate_command()}   (writes {task.regenerated_id})")
    else:
        lines.append(f"  regenerated: none possible here ({task.data_status})")
    return "\n".join(lines)


def resolve_dataset_id(task_or_id: str, download: bool = False) -> str:
    """The dataset id a task name or dataset id stands for, checked to exist (or be downloadable).

    A task name resolves official -> regenerated -> error; a dataset id must itself be present,
    or be downloaded when ``download`` is set.
    """
    if task_or_id in TASKS:
        task = TASKS[task_or_id]
        if task.official_id and is_local(task.official_id):
            return task.official_id
        if task.official_id and download:
            try:
                minari.download_dataset(task.official_id)
                return task.official_id
            except Exception as exc:  # no network, no such remote, ...: fall back to regenerated
                download_error: Exception | None = exc
        else:
            download_error = None
        if task.regenerated_id and is_local(task.regenerated_id):
            return task.regenerated_id
        message = _missing_message(task)
        if download_error is not None:
            message += f"\n(download of {task.official_id} failed: {download_error})"
        raise DatasetNotFoundError(message)
    if "/" not in task_or_id:
        get_task(task_or_id)  # neither a task nor an id: raise with the closest task names
    if is_local(task_or_id):
        return task_or_id
    if download:
        try:
            minari.download_dataset(task_or_id)
            return task_or_id
        except Exception as exc:
            raise DatasetNotFoundError(
                f"Dataset {task_or_id!r} is not on disk and could not be downloaded: {exc}"
            ) from exc
    raise DatasetNotFoundError(
        f"Dataset {task_or_id!r} is not on disk (datasets folder: {datasets_root()}). "
        f"Get it with `minari download {task_or_id}`, or load it with download=True."
    )


def open_minari(task_or_id: str, download: bool = False) -> Any:
    """``minari.load_dataset`` on the resolved id; unreadable files give DatasetCorruptError."""
    dataset_id = resolve_dataset_id(task_or_id, download=download)
    try:
        dataset = minari.load_dataset(dataset_id, download=False)
        if dataset.total_episodes > 0:  # read one episode, so a corrupt data file fails here
            list(dataset.storage.get_episodes([0]))
    except Exception as exc:
        raise DatasetCorruptError(
            f"Dataset {dataset_id!r} at {dataset_dir(dataset_id)} cannot be read "
            f"({type(exc).__name__}: {exc}). "
            f"Delete it (`minari delete {dataset_id}`) and regenerate or download it again."
        ) from exc
    return dataset


def dataset_checksum(dataset_id: str) -> str:
    """sha256 over the dataset's data files (names and bytes, sorted): its provenance fingerprint."""
    data = dataset_dir(dataset_id) / "data"
    digest = hashlib.sha256()
    for path in sorted(p for p in data.rglob("*") if p.is_file()):
        digest.update(path.relative_to(data).as_posix().encode())
        with path.open("rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                digest.update(block)
    return digest.hexdigest()


def list_local_ids() -> list[str]:
    """Ids of all complete datasets under :func:`datasets_root`."""
    root = datasets_root()
    if not root.is_dir():
        return []
    ids = []
    for meta in root.rglob("data/metadata.json"):
        dataset_id = meta.parent.parent.relative_to(root).as_posix()
        if not any(part.startswith(".") for part in Path(dataset_id).parts) and is_local(dataset_id):
            ids.append(dataset_id)
    return sorted(ids)
