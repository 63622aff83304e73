"""Summarize habi-zoo's antmaze datasets: how often their episodes reach the goal, and how often the ant flips.

Reads every ``habi-zoo/antmaze/<level>-v0`` on disk (``habi-zoo datasets generate antmaze-<level>``
writes them) and prints a markdown table for docs/datasets.md. From each episode's infos:
``success`` (within 0.45 m of the goal); from its observations, flips (a step whose torso's z axis
points below the horizon: a flipped ant stays on its back, AntMaze has no healthy-z termination).
With ``--follower-episodes N``, also how the noiseless follower of the bundled goal ant (what
Minari's ref_max averages) does from each maze's eval start to its eval goal, reset seeds 1000...

    MINARI_DATASETS_PATH=/path/to/datasets python -m benchmarks.antmaze_datasets --follower-episodes 20
"""

from __future__ import annotations

import argparse

import minari
import numpy as np

from habi_zoo.data.minari_io import is_local
from habi_zoo.data.tasks import TASKS
from habi_zoo.datagen.ant_state import UPRIGHT_MIN, upright
from habi_zoo.datagen.antmaze import AntMazeRecipe
from habi_zoo.datagen.goal_ant import GoalAntFollower, load_goal_policy
from habi_zoo.datagen.goal_ant_file import bundled_goal_ant_path
from habi_zoo.datagen.pointmaze import maze_of
from habi_zoo.envs.make_env import make_env

FOLLOWER_SEED = 1000


def follower_on_eval(task_name: str, episodes: int) -> tuple[int, float | None, float]:
    """(episodes reaching the goal, median first arrival step or None, mean return) of the noiseless follower."""
    recipe = AntMazeRecipe()
    env = make_env(task_name)
    follower = GoalAntFollower(
        maze_of(env), load_goal_policy(bundled_goal_ant_path(0)), recipe.switch_radius, recipe.planner
    )
    first, returns = [], []
    for episode in range(episodes):
        obs, _ = env.reset(seed=FOLLOWER_SEED + episode)
        follower.reset(obs)
        rewards = []
        for _ in range(recipe.episode_steps):
            obs, reward, terminated, truncated, _ = env.step(follower(obs))
            rewards.append(float(reward))
            if terminated or truncated:
                break
        arrived = np.flatnonzero(np.asarray(rewards) > 0)
        if arrived.size:
            first.append(int(arrived[0]))
        returns.append(float(np.sum(rewards)))
    env.close()
    return len(first), (float(np.median(first)) if first else None), float(np.mean(returns))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--follower-episodes", type=int, default=0)
    args = parser.parse_args()
    print(
        "| dataset | episodes | reaching their goal | with a flip | first arrival, median (quartiles) "
        "| steps at the goal | mean return | ref_min / ref_max |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for task in TASKS.values():
        if task.family != "antmaze" or task.regenerated_id is None or not is_local(task.regenerated_id):
            continue
        dataset = minari.load_dataset(task.regenerated_id)
        reached, flipped, first, returns = [], [], [], []
        for episode in dataset.iterate_episodes():
            success = np.asarray(episode.infos["success"], dtype=bool)
            reached.append(bool(success.any()))
            states = np.asarray(episode.observations["observation"])
            flipped.append(any(upright(state) < UPRIGHT_MIN for state in states))
            if success.any():
                first.append(int(np.argmax(success)))
            returns.append(float(np.sum(episode.rewards)))
        meta = dataset.storage.metadata
        quartiles = np.percentile(first, [25, 50, 75]) if first else [np.nan] * 3
        print(
            f"| `{task.regenerated_id}` | {len(returns):,} | {np.mean(reached):.1%} | {np.mean(flipped):.1%} "
            f"| {quartiles[1]:.0f} ({quartiles[0]:.0f}-{quartiles[2]:.0f}) "
            f"| {np.sum(returns) / dataset.total_steps:.1%} | {np.mean(returns):.1f} "
            f"| {meta['ref_min_score']:.2f} / {meta['ref_max_score']:.2f} |"
        )
    if args.follower_episodes:
        print()
        for name in ("antmaze-medium-diverse", "antmaze-large-diverse"):  # the eval map is the maze's, play or diverse
            reached, median, mean_return = follower_on_eval(name, args.follower_episodes)
            print(
                f"{name} eval map: the follower reached the goal in {reached} of {args.follower_episodes} "
                f"(median first arrival {median}), mean return {mean_return:.1f}"
            )


if __name__ == "__main__":
    main()
