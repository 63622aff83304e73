"""Wall time of an evaluation in one process against the same episodes split over a local Ray.

    OMP_NUM_THREADS=1 python -m benchmarks.distributed_eval CHECKPOINT [--episodes 20] [--workers 2]

CHECKPOINT is a path or registry name whose training dataset is on this machine. Both runs use one
env per process (so their returns must be equal, which is checked) and one torch thread per
process. Ray's start-up is excluded; the workers are warmed up with one short split evaluation
first, so the figure is the steady-state speed-up a sweep or a long evaluation sees.
"""

from __future__ import annotations

import argparse
import os
import time

import torch

from habi_zoo.algos import load_model
from habi_zoo.distributed import connect
from habi_zoo.distributed.evaluation import distributed_evaluate
from habi_zoo.evaluation import evaluate


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("checkpoint")
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 2)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    torch.set_num_threads(1)

    model = load_model(args.checkpoint)
    task = model.task_name
    start = time.perf_counter()
    single = evaluate(model, task, args.episodes, n_envs=1, seed=args.seed)
    single_s = time.perf_counter() - start

    connect(num_cpus=args.workers)
    distributed_evaluate(args.checkpoint, task, args.workers, seed=10_000, n_shards=args.workers)  # warm-up
    start = time.perf_counter()
    split = distributed_evaluate(args.checkpoint, task, args.episodes, seed=args.seed, n_shards=args.workers)
    split_s = time.perf_counter() - start
    if split.returns != single.returns or split.action_digests != single.action_digests:
        raise SystemExit("the split evaluation played different episodes than the single process")

    print(f"| checkpoint | task | episodes | one process | {args.workers} Ray workers | speed-up |")
    print("|---|---|---|---|---|---|")
    print(
        f"| {args.checkpoint} | {task} | {args.episodes} | {single_s:.1f} s | {split_s:.1f} s "
        f"| {single_s / split_s:.2f}x |"
    )


if __name__ == "__main__":
    main()
