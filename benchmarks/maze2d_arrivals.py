"""What a maze2d dataset shows of being at the goal: how fast its controller arrives, and how many
states stand still near their own goal.

The evaluation pays a reward for every step within reach of a fixed goal, so a policy scores by
arriving and staying. The data's waypoint controller takes a new goal on arrival (the episode is
truncated there), so a Q-learner or a habit learns staying only from what this prints.

    python -m benchmarks.maze2d_arrivals umaze medium large
"""

from __future__ import annotations

import argparse

import numpy as np

from habi_zoo.data.dataset import load_dataset


def arrival_statistics(maze: str, near: float, slow: float) -> dict[str, float]:
    """Counts and speeds over the transitions of ``maze``'s dataset (observation: x, y, vx, vy; goal: x, y)."""
    data = load_dataset(f"maze2d-{maze}", obs_keys=("observation", "desired_goal"))
    batch = data.transitions()
    obs = batch.observations
    speed = np.linalg.norm(obs[:, 2:4], axis=1)
    to_goal = np.linalg.norm(obs[:, 0:2] - obs[:, 4:6], axis=1)
    rewarded = batch.rewards > 0
    return {
        "transitions": float(len(obs)),
        "rewarded": float(rewarded.sum()),
        "rewarded_that_end_their_episode": float((rewarded & (batch.timeouts | batch.terminals)).sum()),
        "median_speed_at_arrival": float(np.median(speed[rewarded])),
        "p10_speed_at_arrival": float(np.percentile(speed[rewarded], 10)),
        "median_speed": float(np.median(speed)),
        "near_and_slow": float(((to_goal <= near) & (speed < slow)).sum()),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mazes", nargs="+", choices=["umaze", "medium", "large"])
    parser.add_argument("--near", type=float, default=1.0, help="distance to the state's own goal")
    parser.add_argument("--slow", type=float, default=1.0, help="speed below which a state stands still")
    args = parser.parse_args()
    print(
        "| maze | transitions | rewarded (ending their episode) | speed at arrival: median (p10) "
        f"| median speed | within {args.near} of the goal below speed {args.slow} |"
    )
    print("|---|---|---|---|---|---|")
    for maze in args.mazes:
        s = arrival_statistics(maze, args.near, args.slow)
        print(
            f"| {maze} | {s['transitions']:,.0f} | {s['rewarded']:,.0f} ({s['rewarded_that_end_their_episode']:,.0f}) "
            f"| {s['median_speed_at_arrival']:.2f} ({s['p10_speed_at_arrival']:.2f}) | {s['median_speed']:.2f} "
            f"| {s['near_and_slow']:,.0f} |"
        )


if __name__ == "__main__":
    main()
