"""How far a goal-reaching teacher gets before it reaches anything: per episode, the distance it
walked, how near it came to the goal, and whether the ant fell (``habi_zoo.analysis.goal_approach_episodes``).

A curve point of 0.0 says only that no episode reached the goal; this says whether the ant stands,
walks, heads the right way or falls.

    python -m benchmarks.antmaze_teacher_progress dql-antmaze-medium-diverse --episodes 3 --seed 500 \
        --stochastic --sampler inference_actor=online
    python -m benchmarks.antmaze_teacher_progress RUN/checkpoints/step_40000.zip --episodes 10
"""

from __future__ import annotations

import argparse
import json
from dataclasses import asdict
from pathlib import Path

import numpy as np

from habi_zoo.algos import load_model
from habi_zoo.algos.hyperparams import parse_overrides
from habi_zoo.analysis import GoalApproach, goal_approach_episodes


def row(approach: GoalApproach) -> str:
    fell = "-" if approach.fell_at is None else str(approach.fell_at)
    return (
        f"| {np.round(approach.start, 1).tolist()} | {np.round(approach.goal, 1).tolist()} "
        f"| {np.round(approach.end, 1).tolist()} | {approach.path_length:.1f} "
        f"| {np.linalg.norm(approach.start - approach.goal):.1f} | {approach.min_distance:.1f} | {fell} "
        f"| {approach.episode_return:.0f} |"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="+", help="checkpoint paths or registry names")
    parser.add_argument("--episodes", type=int, default=3)
    parser.add_argument("--seed", type=int, default=0, help="episode i resets with seed + i")
    parser.add_argument("--stochastic", action="store_true", help="sample instead of deterministic=True")
    parser.add_argument("--sampler", nargs="*", default=[], metavar="KEY=VALUE", help="inference settings")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    records = {}
    for name in args.names:
        model = load_model(name, **parse_overrides(args.sampler))
        approaches = goal_approach_episodes(
            model, model.task_name, args.episodes, args.seed, deterministic=not args.stochastic
        )
        print(f"\n{name} on {model.task_name}, {args.episodes} episodes from seed {args.seed}\n")
        print("| start | goal | end | walked (m) | start to goal (m) | nearest (m) | fell at step | return |")
        print("|---|---|---|---|---|---|---|---|")
        for approach in approaches:
            print(row(approach), flush=True)
        records[name] = [
            {key: value.tolist() if isinstance(value, np.ndarray) else value for key, value in asdict(a).items()}
            for a in approaches
        ]
    if args.json:
        args.json.write_text(json.dumps({"seed": args.seed, "stochastic": args.stochastic, "runs": records}, indent=2))


if __name__ == "__main__":
    main()
