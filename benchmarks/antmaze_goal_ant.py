"""Issue 26, route 2: how well a goal-reaching ant reaches goals, in open space and through AntMazes.

Open space: ``goal_reach_rate`` (goals 2-8 m away in evenly spread directions, 500 steps, success
within 0.45 m). Mazes: the ant follows the route of the fewest cells (``GoalAntFollower``,
Minari's switch radius 0.45; ``--planner dfs`` for Farama's depth-first search) over ``--pairs``
random (start, goal) pairs (reset seeds 0..pairs-1) of AntMaze_Medium-v4 and AntMaze_Large-v4, 1,000 steps each.

    python -m benchmarks.antmaze_goal_ant --model RUN/snapshots/step-00050000.zip --pairs 50
    python -m benchmarks.antmaze_goal_ant --runner --pairs 50   # the steered TRPO runner alone
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import torch

from habi_zoo.datagen.ant_route import random_pairs_env, run_to_goal
from habi_zoo.datagen.goal_ant import (
    GoalAntFollower,
    RunnerGoalPolicy,
    goal_reach_rate,
    load_goal_policy,
    load_runner,
)
from habi_zoo.datagen.pointmaze import PLANNERS

MAZES = ("antmaze-medium-play", "antmaze-large-play")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--model", type=Path, help="a goal-ant snapshot (RUN/snapshots/step-*.zip) or bundled file")
    source.add_argument("--runner", action="store_true", help="the steered TRPO runner alone")
    parser.add_argument("--open-episodes", type=int, default=40)
    parser.add_argument("--pairs", type=int, default=50)
    parser.add_argument(
        "--planner", choices=PLANNERS, default="shortest", help="the route's cell planner (default: the fewest cells)"
    )
    parser.add_argument("--out", type=Path, default=None, help="also write the results as JSON")
    args = parser.parse_args()
    torch.set_num_threads(1)
    policy = load_goal_policy(args.model) if args.model is not None else RunnerGoalPolicy(load_runner(None))
    results: dict[str, object] = {"source": str(args.model) if args.model else "steered TRPO", "planner": args.planner}
    if args.open_episodes:
        results["open_space"] = goal_reach_rate(policy, args.open_episodes, seed=20_000)
        print(f"open space, {args.open_episodes} goals: {results['open_space']}", flush=True)
    if args.pairs:
        for task in MAZES:
            env = random_pairs_env(task)
            follower = GoalAntFollower(env.unwrapped.maze, policy, planner=args.planner)
            runs = [run_to_goal(env, follower, seed) for seed in range(args.pairs)]
            env.close()
            reached = [r.success_step for r in runs if r.success_step is not None]
            results[task] = {
                "success": len(reached) / args.pairs,
                "fell": sum(r.fell for r in runs) / args.pairs,
                "median_steps": float(np.median(reached)) if reached else None,
                "median_final_distance": float(np.median([r.final_distance for r in runs])),
            }
            print(f"{task}, {args.pairs} pairs: {results[task]}", flush=True)
    if args.out is not None:
        args.out.write_text(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
