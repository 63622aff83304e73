"""HI decision speed beside its teachers', measured in one run on one thread.

    OMP_NUM_THREADS=1 python benchmarks/hi_speed.py     # markdown table for docs/benchmarks.md

Paper-size networks with untrained weights (speed does not depend on them), on random data of
each task's shape. Every figure is a full public ``predict()`` call: validation, normalization,
sampling, selection, clipping. HI: latent 256, hidden 256, N=5 (batches also with the opt-in
bfloat16 kernel); DQL: 3x256, N=50, 5 steps; DV: H=32, N=50, 20 DDIM steps, bfloat16 planner copy.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable

import numpy as np
import torch

from benchmarks.dql_speed import random_dataset
from habi_zoo import DQL, DV, HI

CASES = [("maze2d", 6, 2), ("kitchen", 59, 9)]


def per_call(fn: Callable[[], object], calls: int, repeats: int = 5) -> float:
    """Median seconds per call over ``repeats`` runs of ``calls`` calls, after a warm-up."""
    for _ in range(max(calls // 10, 1)):
        fn()
    runs = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        runs.append((time.perf_counter() - start) / calls)
    return statistics.median(runs)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--no-dv", action="store_true", help="skip the (slow) DV teacher")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    print(f"torch {torch.__version__}, numpy {np.__version__}, {args.threads} thread(s)\n")
    print("| task shape | model | 1 obs: latency | 1 obs: decisions/s | batch 100: decisions/s | HI speed-up |")
    print("|---|---|---|---|---|---|")
    for name, obs_dim, act_dim in CASES:
        data = random_dataset(obs_dim, act_dim, n=500)
        one, batch = np.zeros(obs_dim, np.float32), np.zeros((100, obs_dim), np.float32)
        hi = HI("MlpPolicy", data, seed=0)
        hi_one = per_call(lambda: hi.predict(one), 2000)  # noqa: B023
        hi_batch = per_call(lambda: hi.predict(batch), 100) / 100  # noqa: B023
        print(
            f"| {name} ({obs_dim}->{act_dim}) | HI, N=5 | {hi_one * 1e6:.0f} us | {1 / hi_one:,.0f} "
            f"| {1 / hi_batch:,.0f} | 1x |",
            flush=True,
        )
        hi.batch_precision = "bfloat16"
        hi_bf16 = per_call(lambda: hi.predict(batch), 100) / 100  # noqa: B023
        print(f"| {name} ({obs_dim}->{act_dim}) | HI, N=5, batch_precision=bfloat16 | - | - | {1 / hi_bf16:,.0f} | - |")
        teachers: list[tuple[str, object, int]] = [("DQL, N=50", DQL("MlpPolicy", data, seed=0), 100)]
        if not args.no_dv:
            teachers.append(("DV, N=50, H=32", DV("MlpPolicy", data, seed=0), 3))
        for label, teacher, calls in teachers:
            t_one = per_call(lambda: teacher.predict(one), calls, repeats=3)  # type: ignore[attr-defined]  # noqa: B023
            print(
                f"| {name} ({obs_dim}->{act_dim}) | {label} | {t_one * 1e3:.1f} ms | {1 / t_one:,.1f} | - "
                f"| HI is {t_one / hi_one:,.0f}x faster |",
                flush=True,
            )


if __name__ == "__main__":
    main()
