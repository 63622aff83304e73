"""Where a habit parts from its teacher: their decisions on the dataset's states and on the states
each of them visits.

- On ``--states`` random dataset states: the habit's decision (its best of N prior samples) against
  the teacher's label (its best of ``--plans`` candidates), and the teacher's label against a second
  label with fresh noise, the floor any habit can reach; and how far the habit's N prior samples
  lie from their mean (near 0: the latent does not move the action, and N buys nothing).
- On ``--episodes`` episodes of the teacher, then of the habit: at every step, the other model's
  decision against the actor's, and the actor against itself.

A gap near its floor on the dataset's states that grows on the visited states says the habit fits
its labels and fails where the data do not reach; a gap far above the floor on the dataset's
states says it does not fit them.

    python -m benchmarks.habit_gap hi-hopper-medium dql-hopper-medium --states 2000 --episodes 3
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from habi_zoo.algos import load_model
from habi_zoo.analysis import best_candidates, rollout_gaps
from habi_zoo.data.dataset import load_dataset


def quantiles(distances: np.ndarray) -> dict[str, float]:
    return {
        "mean": float(np.mean(distances)),
        "median": float(np.median(distances)),
        "p90": float(np.quantile(distances, 0.9)),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("habit", help="registry name or checkpoint path of an HI habit")
    parser.add_argument("teacher", help="registry name or checkpoint path of its DQL or DV teacher")
    parser.add_argument("--task", help="default: the habit's own task")
    parser.add_argument("--plans", type=int, help="teacher candidates per label (default: the habit's own)")
    parser.add_argument("--states", type=int, default=2000)
    parser.add_argument("--episodes", type=int, default=3, help="0: the dataset states only")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, help="also write the numbers as JSON")
    args = parser.parse_args()

    habit, teacher = load_model(args.habit), load_model(args.teacher)
    task = args.task or habit.task_name
    if task is None:
        parser.error(f"{args.habit} records no task: pass --task")
    plans = args.plans or habit.config.label_candidates
    data = load_dataset(task)
    states = data.observations[data.obs_index].astype(np.float32)
    rows = np.random.default_rng(args.seed).choice(len(states), size=min(args.states, len(states)), replace=False)
    for model in (habit, teacher):
        model.set_random_seed(args.seed)
    label = best_candidates(teacher, states[rows], plans)
    relabel = best_candidates(teacher, states[rows], plans)
    samples, values = habit.sample_actions(states[rows], habit.n_candidates)  # what its predict chooses among
    decided = samples[np.arange(len(rows)), values.argmax(axis=1)]
    results = {
        "dataset states": {
            "habit vs teacher": quantiles(np.linalg.norm(decided - label, axis=1)),
            "teacher vs itself": quantiles(np.linalg.norm(relabel - label, axis=1)),
            "habit's samples from their mean": quantiles(
                np.linalg.norm(samples - samples.mean(axis=1, keepdims=True), axis=2).mean(axis=1)
            ),
        }
    }
    for actor_name, actor, other in (("teacher", teacher, habit), ("habit", habit, teacher)) if args.episodes else ():
        gaps = rollout_gaps(actor, other, task, args.episodes, args.seed)
        results[f"{actor_name}'s episodes"] = {
            "habit vs teacher": quantiles(np.concatenate([g.to_other for g in gaps])),
            f"{actor_name} vs itself": quantiles(np.concatenate([g.to_itself for g in gaps])),
            "returns": [g.episode_return for g in gaps],
            "steps": [len(g.to_other) for g in gaps],
        }

    print(
        f"| {args.habit} / {args.teacher} on {task} | habit vs teacher (median, p90) "
        "| floor: the actor vs itself | episodes |"
    )
    print("|---|---|---|---|")
    for where, row in results.items():
        gap = row["habit vs teacher"]
        floor = next(v for k, v in row.items() if k.endswith("vs itself"))
        episodes = (
            "-"
            if "steps" not in row
            else ", ".join(f"{s} steps, {r:.0f}" for s, r in zip(row["steps"], row["returns"], strict=True))
        )
        print(
            f"| {where} | {gap['median']:.3f}, {gap['p90']:.3f} "
            f"| {floor['median']:.3f}, {floor['p90']:.3f} | {episodes} |"
        )
    spread = results["dataset states"]["habit's samples from their mean"]
    print(f"\nthe habit's {habit.n_candidates} prior samples lie {spread['median']:.3f} (median) from their mean")
    if args.out:
        args.out.write_text(
            json.dumps(
                {"habit": args.habit, "teacher": args.teacher, "task": task, "plans": plans, "results": results},
                indent=2,
            )
        )


if __name__ == "__main__":
    main()
