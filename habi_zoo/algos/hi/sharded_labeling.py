"""Stage-1 labeling sharded over Ray workers, for slow teachers (a DV plans for tens of ms a state).

The driver lists the chunks missing from the cache, deals them round-robin to the workers, and each
worker loads the teacher from its checkpoint and writes finished chunks into the same cache folder
the single-process labeling reads. Chunk k is labeled with the teacher reseeded to ``seed + k`` in
both paths, so a sharded labeling gives the same labels as a single process.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import torch

from habi_zoo.algos import TEACHER_ALGORITHMS, load_model
from habi_zoo.algos.hi.labeling import LabelingJob, cached_chunk, chunk_path, label_chunk, label_chunks, save_chunk
from habi_zoo.common.ray_runtime import connect


def _label_shard(
    teacher_source: str, states: np.ndarray, chunks: list[tuple[int, np.ndarray]], job: dict[str, Any]
) -> int:
    """Runs in a worker: label these (number, rows) chunks and save each as it is done."""

    torch.set_num_threads(1)
    teacher = load_model(teacher_source, algorithms_allowed=TEACHER_ALGORITHMS)
    folder = Path(job["folder"])
    for number, rows in chunks:
        if cached_chunk(chunk_path(folder, number), rows) is not None:  # done by an earlier attempt
            continue
        part = label_chunk(
            teacher, states, rows, job["n_candidates"], job["n_stored"], job["seed"] + number, job["choice"]
        )
        save_chunk(chunk_path(folder, number), part)
    return len(chunks)


def label_on_ray(job: LabelingJob, teacher_source: str, workers: int | None = None, address: str | None = None) -> int:
    """Label the job's missing chunks on ``workers`` Ray workers (default: the cluster's CPUs).

    Needs a cache folder every worker can write (a shared filesystem on a real cluster).
    Returns the number of chunks labeled.
    """
    if job.folder is None:
        raise ValueError("sharded labeling writes into the label cache; give HI a label_cache folder")
    missing = job.missing_chunks()
    if not missing:
        return 0
    ray = connect(address)
    if workers is None:
        workers = max(1, int(ray.cluster_resources().get("CPU", 1)))
    job.folder.mkdir(parents=True, exist_ok=True)
    chunks = label_chunks(job.state_index, job.batch_size)
    shards = [[(k, chunks[k]) for k in missing[w::workers]] for w in range(workers)]
    settings = {
        "folder": str(job.folder),
        "n_candidates": job.n_candidates,
        "n_stored": job.n_stored,
        "seed": job.seed,
        "choice": job.choice,
    }
    states = ray.put(job.states)
    remote = ray.remote(num_cpus=1, max_retries=3)(_label_shard)
    return int(sum(ray.get([remote.remote(teacher_source, states, shard, settings) for shard in shards if shard])))
