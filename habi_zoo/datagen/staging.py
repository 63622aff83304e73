"""Atomic dataset writes: build a Minari dataset in a staging folder, then rename it into place."""

from __future__ import annotations

import os
import shutil
import uuid
from pathlib import Path
from types import TracebackType

from minari.namespace import create_namespace, list_local_namespaces

from habi_zoo.data.minari_io import dataset_dir, datasets_root, is_local

STAGING_DIRNAME = ".habi-zoo-staging"
WORK_DIRNAME = ".habi-zoo-work"
"""Beside the datasets: resumable intermediate work (SAC runs, kitchen shards), never a dataset id."""


class DatasetExistsError(FileExistsError):
    """The target dataset id already exists and overwriting was not asked for."""


class StagedDataset:
    """Context manager: inside it, ``MINARI_DATASETS_PATH`` points at a private staging root.

    ``commit()`` moves the finished dataset to its final id under the real datasets root; leaving
    the block without a commit (an error, Ctrl-C) deletes the staging folder, so nothing
    half-written ever sits under the final id. The staging root is on the same filesystem as the
    final one, so the move is a rename.
    """

    def __init__(self, dataset_id: str, overwrite: bool = False) -> None:
        self.dataset_id = dataset_id
        self.overwrite = overwrite
        self.final_root = datasets_root()
        self.staging_root = self.final_root / STAGING_DIRNAME / f"{os.getpid()}-{uuid.uuid4().hex[:8]}"
        self._previous_env: str | None = None
        self._committed = False

    def __enter__(self) -> StagedDataset:
        if is_local(self.dataset_id) and not self.overwrite:
            raise DatasetExistsError(
                f"dataset {self.dataset_id!r} already exists at {dataset_dir(self.dataset_id)}; "
                "pass --overwrite to replace it (the old one is kept until the new one is complete)"
            )
        self.staging_root.mkdir(parents=True)
        self._previous_env = os.environ.get("MINARI_DATASETS_PATH")
        os.environ["MINARI_DATASETS_PATH"] = str(self.staging_root)
        return self

    def _restore_env(self) -> None:
        if self._previous_env is None:
            os.environ.pop("MINARI_DATASETS_PATH", None)
        else:
            os.environ["MINARI_DATASETS_PATH"] = self._previous_env

    def commit(self) -> Path:
        """Move the staged dataset to its final place; returns the final folder."""
        staged = self.staging_root / self.dataset_id
        if not (staged / "data" / "metadata.json").is_file():
            raise RuntimeError(f"nothing was staged for {self.dataset_id!r} at {staged}")
        self._restore_env()
        final = self.final_root / self.dataset_id
        final.parent.mkdir(parents=True, exist_ok=True)
        if final.exists():  # only with overwrite: swap the old one out, then delete it
            trash = self.staging_root / "replaced"
            os.replace(final, trash)
        os.replace(staged, final)
        self._ensure_namespace_metadata()
        self._committed = True
        return final

    def _ensure_namespace_metadata(self) -> None:
        namespace = self.dataset_id.rsplit("/", 1)[0] if "/" in self.dataset_id else None
        if namespace and namespace not in list_local_namespaces():
            create_namespace(namespace)

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        if not self._committed:
            self._restore_env()
        shutil.rmtree(self.staging_root, ignore_errors=True)
        parent = self.staging_root.parent
        if parent.is_dir() and not any(parent.iterdir()):
            parent.rmdir()


def remove_stale_staging() -> list[Path]:
    """Delete staging folders of processes that no longer run (e.g. killed with SIGKILL)."""
    removed: list[Path] = []
    root = datasets_root() / STAGING_DIRNAME
    if not root.is_dir():
        return removed
    for folder in root.iterdir():
        pid_text = folder.name.split("-", 1)[0]
        if pid_text.isdigit() and not _pid_alive(int(pid_text)):
            shutil.rmtree(folder, ignore_errors=True)
            removed.append(folder)
    return removed


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True
