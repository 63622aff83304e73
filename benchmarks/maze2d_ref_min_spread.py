"""How noisy is a maze2d ref_min? The random-policy return over 100 episodes, for several seeds.

Minari's ref_min_score is the mean return of uniform random actions over 100 episodes of the
eval env, reset with seed 123. This repeats that estimate with the random policy's action
space seeded differently, to show the spread that the published value is one draw from.

    python benchmarks/maze2d_ref_min_spread.py large --seeds 123 0 1 2 3 4 5 6
"""

from __future__ import annotations

import argparse

import numpy as np
from minari.utils import get_average_reference_score

from habi_zoo.envs import make_env


def random_policy_score(task: str, seed: int, episodes: int = 100) -> float:
    env = make_env(task)
    env.action_space.seed(seed)
    try:
        return float(get_average_reference_score(env, lambda _obs: env.action_space.sample(), episodes))
    finally:
        env.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("maze", choices=["umaze", "medium", "large"])
    parser.add_argument("--seeds", type=int, nargs="+", default=[123, 0, 1, 2, 3, 4, 5, 6])
    parser.add_argument("--episodes", type=int, default=100)
    args = parser.parse_args()
    scores = [random_policy_score(f"maze2d-{args.maze}", s, args.episodes) for s in args.seeds]
    print(
        f"| maze2d-{args.maze} | "
        + ", ".join(f"{s}: {v:.2f}" for s, v in zip(args.seeds, scores, strict=True))
        + f" | mean {np.mean(scores):.2f}, sd {np.std(scores):.2f} |"
    )


if __name__ == "__main__":
    main()
