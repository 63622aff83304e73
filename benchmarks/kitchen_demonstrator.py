"""Success rate, steps to completion and speed of the scripted FrankaKitchen-v1 demonstrator.

Rows: each sub-task alone; the four-task sequence ["microwave", "kettle", "light switch",
"slide cabinet"] in that order and in sampled orders; and four tasks sampled from all seven in
a sampled order. Every episode uses env seed = demonstrator seed = the row's seed (0..N-1, plus
an offset per row for the sampled orders), so a row is reproducible on its own.

    OMP_NUM_THREADS=1 MUJOCO_GL=egl python -m benchmarks.kitchen_demonstrator --seeds 50
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from habi_zoo.datagen.kitchen_demonstrator import TASKS, DemoSettings, make_kitchen_env, run_episode

SEQUENCE = ("microwave", "kettle", "light switch", "slide cabinet")
D4RL_HORIZON = 280  # max_episode_steps of FrankaKitchen-v1 and D4RL's kitchen tasks


@dataclass
class Row:
    """Outcomes of one benchmark row."""

    name: str
    max_steps: int
    successes: int = 0
    episodes: int = 0
    completion: list[int] = field(default_factory=list)  # steps to the last task, successful episodes
    per_task: dict[str, list[bool]] = field(default_factory=dict)
    env_steps: int = 0
    seconds: float = 0.0

    def cells(self) -> list[str]:
        steps = np.asarray(self.completion) if self.completion else np.asarray([np.nan])
        within = int(np.sum(steps <= D4RL_HORIZON)) if self.completion else 0
        rates = sorted((float(np.mean(v)), t) for t, v in self.per_task.items())
        worst = rates[0] if len(rates) > 1 and rates[0][0] < 1.0 else None
        return [
            self.name,
            f"{self.successes}/{self.episodes} ({100.0 * self.successes / max(self.episodes, 1):.0f}%)",
            f"{np.nanmean(steps):.0f}",
            f"{np.nanmedian(steps):.0f}",
            f"{np.nanmax(steps):.0f}",
            f"{within}/{self.episodes}",
            f"{worst[1]} {100 * worst[0]:.0f}%" if worst else "-",
            f"{self.env_steps / max(self.seconds, 1e-9):.0f}",
        ]


def run_row(name: str, orders: Callable[[int], list[str]], seeds: range, max_steps: int, noise: float) -> Row:
    """Run one episode per seed, the task order for each seed given by ``orders``."""
    row = Row(name, max_steps)
    settings = DemoSettings(noise_std=noise)
    for seed in seeds:
        tasks = orders(seed)
        env = make_kitchen_env(tasks, max_episode_steps=max_steps)
        try:
            result = run_episode(env, tasks, np.random.default_rng(seed), max_steps, settings, seed=seed)
        finally:
            env.close()
        row.episodes += 1
        row.successes += result.success
        if result.success:
            row.completion.append(max(s for s in result.completion_steps.values() if s is not None))
        for task, step in result.completion_steps.items():
            row.per_task.setdefault(task, []).append(step is not None)
        row.env_steps += result.steps
        row.seconds += result.seconds
    return row


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=50, help="episodes per row (seeds 0..N-1)")
    parser.add_argument("--noise", type=float, default=0.1, help="std of the Gaussian action noise")
    parser.add_argument("--single-steps", type=int, default=200, help="step limit of single-task episodes")
    parser.add_argument("--sequence-steps", type=int, default=450, help="step limit of four-task episodes")
    parser.add_argument("--rows", default="single,sequence,orders,mixed", help="comma-separated row groups")
    args = parser.parse_args(argv)
    if args.seeds < 1:
        parser.error("--seeds must be >= 1")
    groups = set(args.rows.split(","))
    unknown = groups - {"single", "sequence", "orders", "mixed"}
    if unknown:
        parser.error(f"unknown row groups {sorted(unknown)}; choose from single, sequence, orders, mixed")

    def permuted(pool: tuple[str, ...], offset: int) -> Callable[[int], list[str]]:
        return lambda seed: [str(t) for t in np.random.default_rng(offset + seed).permutation(pool)[:4]]

    def fixed(tasks: tuple[str, ...]) -> Callable[[int], list[str]]:
        return lambda _seed: list(tasks)

    plan: list[tuple[str, Callable[[int], list[str]], range, int]] = []
    if "single" in groups:
        plan += [(task, fixed((task,)), range(args.seeds), args.single_steps) for task in TASKS]
    if "sequence" in groups:
        plan.append(("4 tasks, D4RL order", fixed(SEQUENCE), range(args.seeds), args.sequence_steps))
    if "orders" in groups:
        seeds = range(1000, 1000 + args.seeds)
        plan.append(("4 tasks, sampled order", permuted(SEQUENCE, 0), seeds, args.sequence_steps))
    if "mixed" in groups:
        seeds = range(2000, 2000 + args.seeds)
        plan.append(("4 of 7 tasks, sampled", permuted(TASKS, 0), seeds, args.sequence_steps))

    header = ["row", "success", "mean steps", "median", "max", f"<= {D4RL_HORIZON} steps", "worst task", "steps/s"]
    start = time.perf_counter()
    rows = []
    for name, orders, seeds, max_steps in plan:
        rows.append(run_row(name, orders, seeds, max_steps, args.noise))
        print(f"done: {name} ({time.perf_counter() - start:.0f} s)", flush=True)
    total_steps = sum(r.env_steps for r in rows)
    total_seconds = sum(r.seconds for r in rows)
    print()
    print(
        f"noise std {args.noise}, {args.seeds} seeds per row, step limits {args.single_steps} / {args.sequence_steps}"
    )
    print()
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for row in rows:
        print("| " + " | ".join(row.cells()) + " |")
    print()
    rate = total_steps / total_seconds
    print(f"{total_steps} env steps in {total_seconds:.0f} s: {rate:.0f} steps/s (demonstrator + env, one thread)")


if __name__ == "__main__":
    main()
