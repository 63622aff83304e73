"""DV decision latency (one observation, H=32, N=50 plans, 20 DDIM steps) and training speed.

    OMP_NUM_THREADS=1 python benchmarks/dv_speed.py      # markdown table for docs/benchmarks.md

Weights are untrained (latency does not depend on them); the data are random arrays of maze2d's
shape (6-d states, 2-d actions). A decision is a full ``predict()``: 50 plans of 32 tokens
through the DiT 20 times, the horizon critic, then the 10-step inverse dynamics.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import torch

from benchmarks.dql_speed import random_dataset
from habi_zoo import DV


def measure(bf16: bool, calls: int, train_steps: int, obs_dim: int = 6, act_dim: int = 2) -> tuple[float, float]:
    """(seconds per single-observation decision, training steps/s)."""
    model = DV("MlpPolicy", random_dataset(obs_dim, act_dim, n=2000), seed=0, bf16_inference=bf16)
    one = np.zeros(obs_dim, np.float32)
    model.predict(one, deterministic=True)  # warm-up
    start = time.perf_counter()
    for _ in range(calls):
        model.predict(one, deterministic=True)
    latency = (time.perf_counter() - start) / calls
    model.learn(2, log_interval=0)
    start = time.perf_counter()
    model.learn(train_steps, log_interval=0)
    return latency, train_steps / (time.perf_counter() - start)


def training_speed(d_model: int, batch_size: int, bf16: bool, steps: int) -> float:
    """Gradient steps/s (planner + horizon critic + inverse dynamics) on maze2d-shaped random data."""
    model = DV(
        "MlpPolicy",
        random_dataset(6, 2, n=2000),
        seed=0,
        d_model=d_model,
        batch_size=batch_size,
        precision="bf16" if bf16 else "fp32",
    )
    model.learn(2, log_interval=0)
    start = time.perf_counter()
    model.learn(steps, log_interval=0)
    return steps / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--calls", type=int, default=5)
    parser.add_argument("--train-steps", type=int, default=20)
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    print(f"torch {torch.__version__}, {args.threads} thread(s)\n")
    print("| planner inference | predict, 1 obs, H=32, N=50, 20 steps | decisions/s | train steps/s (batch 128) |")
    print("|---|---|---|---|")
    for bf16 in (True, False):
        latency, train = measure(bf16, args.calls, args.train_steps)
        name = "bfloat16 planner copy (default; float32 without native bf16)" if bf16 else "float32"
        print(f"| {name} | {latency:.3f} s | {1 / latency:.2f} | {train:.1f} |", flush=True)
    print("\n| training (H=32) | d_model | batch | train steps/s |")
    print("|---|---|---|---|")
    for d_model, batch, bf16 in ((256, 128, False), (256, 128, True), (128, 128, False), (128, 64, False)):
        speed = training_speed(d_model, batch, bf16, args.train_steps // 2)
        print(f"| {'bf16 autocast' if bf16 else 'float32'} | {d_model} | {batch} | {speed:.1f} |", flush=True)


if __name__ == "__main__":
    main()
