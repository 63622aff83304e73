"""Does ``torch.compile`` pay for DQL's training step on this CPU? Eager against compiled, one run.

    OMP_NUM_THREADS=1 python -m benchmarks.train_compile [--steps 20 --repeats 5]

Two identical DQL models (3x256, batch 256, halfcheetah's shape, random data); in one, every MLP
(actor, EMA actor, both critic heads and their targets) is compiled with inductor's default
mode. The first steps pay for compilation; then both train alternately and the median steps/s
of each is printed.
"""

from __future__ import annotations

import argparse
import statistics
import time

import torch

from benchmarks.train_speed import _random_dataset
from habi_zoo import DQL


def steps_per_second(model: DQL, steps: int) -> float:
    start = time.perf_counter()
    model.learn(steps, log_interval=0, reset_num_timesteps=False)
    return steps / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    torch.set_num_threads(1)
    eager, compiled = (DQL("MlpPolicy", _random_dataset(17, 6), seed=0) for _ in range(2))
    nets = compiled.policy
    for mlp in (nets.actor.net, nets.actor_ema.net, nets.critic.q1, nets.critic.q2):
        mlp.compile()
    for mlp in (nets.critic_target.q1, nets.critic_target.q2):
        mlp.compile()
    start = time.perf_counter()
    compiled.learn(3, log_interval=0)
    compile_seconds = time.perf_counter() - start
    eager.learn(3, log_interval=0)
    runs: dict[str, list[float]] = {"eager": [], "compiled": []}
    for _ in range(args.repeats):
        runs["eager"].append(steps_per_second(eager, args.steps))
        runs["compiled"].append(steps_per_second(compiled, args.steps))
    print(f"torch {torch.__version__}, 1 thread; first 3 compiled steps: {compile_seconds:.1f} s\n")
    print("| DQL 3x256, batch 256 | steps/s (median) | min - max |")
    print("|---|---|---|")
    for name, values in runs.items():
        print(f"| {name} | {statistics.median(values):.2f} | {min(values):.2f} - {max(values):.2f} |")


if __name__ == "__main__":
    main()
