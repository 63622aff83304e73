"""Issue 26, route 2: how well a goal-reaching ant reaches goals, in open space and through AntMazes.

Open space: ``goal_reach_rate`` (goals 2-8 m away in evenly spread directions, 500 steps, success
within 0.45 m). Mazes: the ant follows the depth-first-search route (``GoalAntFollower``, Minari's
switch radius 0.45) over ``--pairs`` random (start, goal) pairs (reset seeds 0..pairs-1) of
AntMaze_Medium-v4 and AntMaze_Large-v4, 1,000 steps each.

    python -m benchmarks.antmaze_goal_ant --model RUN/snapshots/step-00050000.zip --pairs 50
    python -m benchmarks.antmaze_goal_ant --demonstrator --pairs 0   # the steered TRPO runner, open space
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

import numpy as np
import torch
from stable_baselines3 import SAC

from habi_zoo.datagen.ant_route import run_to_goal
from habi_zoo.datagen.ant_steering import SteeringSettings
from habi_zoo.datagen.experts import default_experts_dir
from habi_zoo.datagen.goal_ant import GoalAntFollower, SteeredDemonstrator, deterministic_actor, goal_reach_rate
from habi_zoo.envs.make_env import make_env

MAZES = ("antmaze-medium-play", "antmaze-large-play")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--model", type=Path, help="a goal-ant SAC zip (a run's snapshot)")
    source.add_argument("--demonstrator", action="store_true", help="the steered TRPO runner instead")
    parser.add_argument("--open-episodes", type=int, default=40)
    parser.add_argument("--pairs", type=int, default=50)
    parser.add_argument("--out", type=Path, default=None, help="also write the results as JSON")
    args = parser.parse_args()
    torch.set_num_threads(1)
    new_episode = None
    if args.model is not None:
        act = deterministic_actor(SAC.load(args.model, device="cpu"))
    else:
        from habi_zoo.datagen.ant_expert import AntExpert

        demonstrator = SteeredDemonstrator(AntExpert(default_experts_dir()), 1, SteeringSettings())

        def act(obs: np.ndarray) -> np.ndarray:
            return demonstrator(obs[None])[0]

        def new_episode() -> None:
            demonstrator.restart(np.ones(1, dtype=bool))

    results: dict[str, object] = {"source": str(args.model) if args.model else "steered TRPO"}
    results["open_space"] = goal_reach_rate(act, args.open_episodes, seed=20_000, new_episode=new_episode)
    print(f"open space, {args.open_episodes} goals: {results['open_space']}", flush=True)
    if args.pairs and args.model is not None:
        for task in MAZES:
            env: Any = make_env(task)  # an AntMaze, not a vector env
            runs = [run_to_goal(env, GoalAntFollower(env.unwrapped.maze, act), seed) for seed in range(args.pairs)]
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
