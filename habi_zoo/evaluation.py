"""Scores: D4RL-style normalized scores with each dataset's own reference scores."""

from __future__ import annotations

from typing import Any

import numpy as np

from habi_zoo.data.dataset import OfflineDataset


def reference_scores(task_or_dataset: str | OfflineDataset | Any) -> tuple[float, float]:
    """(ref_min, ref_max) of a dataset: an OfflineDataset, a MinariDataset, a task name or an id."""
    if isinstance(task_or_dataset, OfflineDataset):
        refs = task_or_dataset.ref_scores
        name = task_or_dataset.dataset_id
    else:
        if isinstance(task_or_dataset, str):
            from habi_zoo.data.minari_io import open_minari

            task_or_dataset = open_minari(task_or_dataset)
        meta = task_or_dataset.storage.metadata
        name = task_or_dataset.spec.dataset_id
        lo, hi = meta.get("ref_min_score"), meta.get("ref_max_score")
        refs = (float(lo), float(hi)) if lo is not None and hi is not None else None
    if refs is None:
        raise ValueError(f"dataset {name!r} has no ref_min_score/ref_max_score in its metadata")
    if refs[1] == refs[0]:
        raise ValueError(f"dataset {name!r} has equal reference scores {refs}")
    return refs


def normalized_score(task_or_dataset: str | OfflineDataset | Any, returns: Any) -> np.ndarray:
    """100 * (return - ref_min) / (ref_max - ref_min): Minari's normalized score, D4RL-scaled.

    ``returns`` is a scalar or an array of episode returns; the result has the same shape.
    """
    lo, hi = reference_scores(task_or_dataset)
    return 100.0 * (np.asarray(returns, dtype=np.float64) - lo) / (hi - lo)
