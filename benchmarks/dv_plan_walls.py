"""How often a DV maze planner's plans pass through walls, start by start.

For each evaluation start (reset seeds 0..N-1) the planner samples ``--plans`` plans with its own
sampler, and the critic's choice among as many more is taken with ``best_plans``; each plan token's
xy is placed in the maze, and a token more than ``--depth`` inside a wall is a stretch the point
cannot follow.
Windows of the training dataset with the planner's horizon and stride are the control: a real
trajectory has none.

    python -m benchmarks.dv_plan_walls dv-maze2d-large --seeds 20 --plans 20
"""

from __future__ import annotations

import argparse
import json
from typing import Any

import numpy as np

from habi_zoo.algos import load_model
from habi_zoo.data.dataset import load_dataset
from habi_zoo.datagen.pointmaze import maze_of
from habi_zoo.envs import make_env


def wall_tokens(maze: Any, xy: np.ndarray, depth: float) -> np.ndarray:
    """Tokens of plans (..., 2) lying more than ``depth`` inside the walls (farther than that from
    every free cell's square): a bool array (...). The margin forgives a token a sampler placed a
    little past a corridor's edge, which the point can still follow."""
    grid = maze.maze_map
    free = [(r, c) for r in range(len(grid)) for c in range(len(grid[0])) if grid[r][c] != 1]
    centres = np.array([maze.cell_rowcol_to_xy(np.array(cell)) for cell in free])
    half = float(maze.maze_size_scaling) / 2
    points = xy.reshape(-1, 1, 2)
    outside = np.maximum(np.abs(points - centres[None]) - half, 0.0)  # (P, cells, 2)
    return (np.linalg.norm(outside, axis=2).min(axis=1) > depth).reshape(xy.shape[:-1])


def measure(name: str, seeds: int, plans: int, windows: int, depth: float) -> dict[str, Any]:
    model = load_model(name)
    task = model.task_name
    env = make_env(task)
    maze = maze_of(env)
    rows = []
    for seed in range(seeds):
        obs, _ = env.reset(seed=seed)
        sampled = model.plan(obs, plans)  # (N, H, obs_dim), token 0 the observation
        flat = model.adapter.to_batch(obs)[0]
        chosen, _ = model.best_plans(flat, plans)  # (1, H, obs_dim)
        rows.append(
            {
                "seed": seed,
                "start_x": round(float(obs["observation"][0]), 2),
                "wall_token_share": float(wall_tokens(maze, sampled[:, 1:, :2], depth).mean()),
                "chosen_wall_tokens": int(wall_tokens(maze, chosen[0, 1:, :2], depth).sum()),
            }
        )
    data = load_dataset(task, obs_keys=model.obs_keys)
    cfg = model.config
    data_windows = data.windows(cfg.horizon, cfg.stride, pad=True)
    picks = np.random.default_rng(0).choice(len(data_windows), size=min(windows, len(data_windows)), replace=False)
    control = float(wall_tokens(maze, data.window_states(data_windows, picks)[:, 1:, :2], depth).mean())
    return {
        "model": name,
        "plans": plans,
        "depth": depth,
        "tokens_per_plan": cfg.horizon - 1,
        "starts": rows,
        "dataset_windows": len(picks),
        "dataset_wall_token_share": control,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("model", help="a DV maze2d checkpoint (registry name or path)")
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--plans", type=int, default=20)
    parser.add_argument("--windows", type=int, default=2000, help="dataset windows for the control")
    parser.add_argument("--depth", type=float, default=0.25, help="how far inside a wall a token must lie to count")
    parser.add_argument("--out", help="also write the rows as JSON here")
    args = parser.parse_args()
    result = measure(args.model, args.seeds, args.plans, args.windows, args.depth)
    print("| seed | start x | plan tokens in walls | chosen plan's tokens in walls |")
    print("|---|---|---|---|")
    for row in result["starts"]:
        print(
            f"| {row['seed']} | {row['start_x']} | {100 * row['wall_token_share']:.0f}% "
            f"| {row['chosen_wall_tokens']} of {result['tokens_per_plan']} |"
        )
    print(f"dataset windows: {100 * float(result['dataset_wall_token_share']):.1f}% of tokens in walls")
    if args.out:
        with open(args.out, "w") as f:
            json.dump(result, f, indent=2)


if __name__ == "__main__":
    main()
