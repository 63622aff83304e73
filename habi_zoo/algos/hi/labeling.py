"""Stage 1 of habitization: ask the teacher for candidate actions and values on dataset states.

Any object with ``propose(obs_batch (B, obs_dim), n) -> (actions (B, n, act_dim), values (B, n))``
is a teacher. Labels are cached on disk as safetensors chunks under a key made of the teacher's
fingerprint, the dataset checksum and the labeling settings, so an interrupted labeling resumes
where it stopped and a finished one is reused.
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

import numpy as np
import torch
from safetensors.numpy import load_file, save_file
from tqdm.auto import tqdm

from habi_zoo.common.files import cache_root


@runtime_checkable
class Teacher(Protocol):
    def propose(self, obs_batch: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]: ...


LABEL_CHOICES = ("best", "rule")
"""Which candidate is a state's a*: "best", the highest-valued; "rule", the one the teacher's own
decision rule keeps (its ``choose(values) -> (B,)`` indices, e.g. DQL's softmax draw)."""


@dataclass(frozen=True)
class Labels:
    """Teacher labels for S states (observation units, action units)."""

    state_index: np.ndarray  # (S,) rows of the dataset's state array
    best_actions: np.ndarray  # (S, act_dim): a*, the teacher's best candidate
    best_values: np.ndarray  # (S,)
    actions: np.ndarray  # (S, k, act_dim): the first k candidates
    values: np.ndarray  # (S, k)

    def __len__(self) -> int:
        return int(self.state_index.shape[0])


@dataclass(frozen=True)
class LabelingJob:
    """Everything stage 1 needs besides the teacher: ``states`` (M, obs_dim) of the dataset, the
    rows to label (S,), the candidate counts, the chunk size, the cache folder and the seed."""

    states: np.ndarray
    state_index: np.ndarray
    n_candidates: int
    n_stored: int
    batch_size: int
    folder: Path | None
    seed: int
    choice: str = "best"

    def missing_chunks(self) -> list[int]:
        """Numbers of the chunks not in the cache yet (all of them without a cache)."""
        chunks = label_chunks(self.state_index, self.batch_size)
        if self.folder is None:
            return list(range(len(chunks)))
        return [k for k, rows in enumerate(chunks) if cached_chunk(chunk_path(self.folder, k), rows) is None]


def default_cache_dir() -> Path:
    """``$HABI_ZOO_CACHE/labels`` or ``~/.cache/habi-zoo/labels``."""
    return cache_root() / "labels"


def teacher_fingerprint(teacher: Any) -> str | None:
    """A content hash of the teacher: ``teacher.fingerprint()`` if it has one, else the sha256 of its
    policy weights (habi-zoo algorithms); None when neither exists (labels are then not cached)."""
    if hasattr(teacher, "fingerprint"):
        return str(teacher.fingerprint())
    policy = getattr(teacher, "policy", None)
    if isinstance(policy, torch.nn.Module):
        digest = hashlib.sha256(type(teacher).__name__.encode())
        for name, tensor in sorted(policy.state_dict().items()):
            digest.update(name.encode())
            digest.update(tensor.detach().cpu().contiguous().numpy().tobytes())
        digest.update(json.dumps(getattr(teacher, "_sampler_settings", dict)(), sort_keys=True).encode())
        return digest.hexdigest()
    return None


def select_states(n_states: int, max_states: int | None, seed: int) -> np.ndarray:
    """All state rows, or a sorted random subset of ``max_states`` of them (reproducible by seed)."""
    if max_states is None or max_states >= n_states:
        return np.arange(n_states, dtype=np.int64)
    rng = np.random.default_rng(seed)
    return np.sort(rng.choice(n_states, size=max_states, replace=False)).astype(np.int64)


def label_chunks(state_index: np.ndarray, batch_size: int) -> list[np.ndarray]:
    """The state rows of each labeling chunk, in order: chunk k labels ``state_index[k*B:(k+1)*B]``."""
    return [state_index[i : i + batch_size] for i in range(0, len(state_index), batch_size)]


def chunk_path(folder: Path, number: int) -> Path:
    return folder / f"chunk_{number:06d}.safetensors"


def cached_chunk(path: Path | None, rows: np.ndarray) -> dict[str, np.ndarray] | None:
    """A finished chunk from the cache when it labels exactly ``rows``, else None."""
    if path is None or not path.is_file():
        return None
    part = load_file(path)
    return part if np.array_equal(part["state_index"], rows) else None


def label_chunk(
    teacher: Teacher,
    states: np.ndarray,
    rows: np.ndarray,
    n_candidates: int,
    n_stored: int,
    seed: int | None,
    choice: str = "best",
) -> dict[str, np.ndarray]:
    """Ask the teacher about ``states[rows]``: a* (the candidate ``choice`` names, one of
    :data:`LABEL_CHOICES`) and its value, and the first n_stored candidates.

    With a ``seed``, a teacher that has ``set_random_seed`` is reseeded first, so a chunk's labels
    do not depend on which process labels it or in what order.
    """
    if choice not in LABEL_CHOICES:
        raise ValueError(f"choice must be one of {', '.join(LABEL_CHOICES)}, got {choice!r}")
    choose = getattr(teacher, "choose", None)
    if choice == "rule" and not callable(choose):
        raise ValueError(
            f"labels by the teacher's own rule need a teacher with choose(values); {type(teacher).__name__} has none"
        )
    if seed is not None and hasattr(teacher, "set_random_seed"):
        teacher.set_random_seed(seed)
    actions, values = teacher.propose(states[rows], n_candidates)
    actions, values = np.asarray(actions, np.float32), np.asarray(values, np.float32)
    if actions.shape[:2] != (len(rows), n_candidates) or values.shape != (len(rows), n_candidates):
        raise ValueError(
            f"teacher.propose returned actions {actions.shape} and values {values.shape}; "
            f"expected ({len(rows)}, {n_candidates}, act_dim) and ({len(rows)}, {n_candidates})"
        )
    best = values.argmax(axis=1) if choose is None or choice == "best" else np.asarray(choose(values), np.int64)
    if best.shape != (len(rows),) or best.min(initial=0) < 0 or best.max(initial=0) >= n_candidates:
        raise ValueError(
            f"teacher.choose returned {best.shape} indices in [{best.min(initial=0)}, {best.max(initial=0)}]; "
            f"expected ({len(rows)},) indices in [0, {n_candidates - 1}]"
        )
    take = np.arange(len(rows))
    return {
        "state_index": rows,
        "best_actions": actions[take, best],
        "best_values": values[take, best],
        "actions": np.ascontiguousarray(actions[:, :n_stored]),
        "values": np.ascontiguousarray(values[:, :n_stored]),
    }


def save_chunk(path: Path, part: dict[str, np.ndarray]) -> None:
    tmp = path.with_suffix(".tmp")
    save_file(part, str(tmp))
    os.replace(tmp, path)  # a chunk is either complete or absent


def label_states(
    teacher: Teacher,
    states: np.ndarray,
    state_index: np.ndarray,
    n_candidates: int,
    n_stored: int,
    batch_size: int,
    cache_dir: Path | None,
    cache_key: str | None,
    progress: bool = True,
    seed: int | None = None,
    choice: str = "best",
) -> Labels:
    """Label ``states[state_index]`` with the teacher, chunk by chunk, resuming from the cache;
    ``choice`` as in :func:`label_chunk`.

    Chunk k is labeled with the teacher reseeded to ``seed + k`` when ``seed`` is given.
    """
    folder = cache_dir / cache_key if cache_dir is not None and cache_key is not None else None
    if folder is not None:
        folder.mkdir(parents=True, exist_ok=True)
    parts: list[dict[str, np.ndarray]] = []
    chunks = label_chunks(state_index, batch_size)
    for number, rows in enumerate(tqdm(chunks, desc="labeling with the teacher", unit="batch", disable=not progress)):
        path = chunk_path(folder, number) if folder is not None else None
        part = cached_chunk(path, rows)
        if part is None:
            part = label_chunk(
                teacher, states, rows, n_candidates, n_stored, None if seed is None else seed + number, choice
            )
            if path is not None:
                save_chunk(path, part)
        parts.append(part)
    merged = {key: np.concatenate([p[key] for p in parts]) for key in parts[0]}
    return Labels(**merged)


def cache_key(teacher_id: str | None, dataset_checksum: str, settings: dict[str, Any]) -> str | None:
    if teacher_id is None:
        return None
    payload = json.dumps({"teacher": teacher_id, "dataset": dataset_checksum, **settings}, sort_keys=True)
    return hashlib.sha256(payload.encode()).hexdigest()[:32]
