"""Which critic should pick among a habit's candidates: its own latent critic, or its DQL teacher's?

HI decides by sampling N latents from its prior, decoding them, and keeping the candidate its
latent critic Q(z, a) values most. The Habi release ranks the same candidates with the teacher
DQL's critic on MuJoCo and AntMaze instead (``use_pretrained_dql_critic: 2``). This plays the
habit under both rules (``--candidates`` per decision, argmax) on the same episodes.

Candidates come from the habit's own generator, seeded once per rule with ``--seed`` (the
``deterministic=False`` path of :func:`habi_zoo.evaluation.evaluate`): both rules see the same
episode seeds, and their scores depend on ``--n-envs``.

    python -m benchmarks.habit_selection hi-hopper-medium dql-hopper-medium --episodes 100 --candidates 5 20
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

import numpy as np

from habi_zoo.algos import load_model
from habi_zoo.evaluation import evaluate, normalized_score


class CriticChoice:
    """A habit whose N decoded prior samples per state are ranked by ``critic``: "latent" (its own)
    or "teacher" (the DQL teacher's min-Q). ``predict`` maps observations (B, obs_dim) to (B, act_dim)."""

    def __init__(self, habit: Any, teacher: Any, n: int, critic: str) -> None:
        self.habit, self.teacher, self.n, self.critic = habit, teacher, n, critic

    def set_random_seed(self, seed: int) -> None:
        self.habit.set_random_seed(seed)

    def predict(self, observations: np.ndarray, deterministic: bool = False) -> tuple[np.ndarray, None]:
        batch = np.asarray(observations, np.float32)
        actions, latent_values = self.habit.sample_actions(batch, self.n)
        values = latent_values if self.critic == "latent" else self.teacher.action_values(batch, actions)
        return actions[np.arange(len(batch)), values.argmax(axis=1)], None


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("habit", help="registry name or checkpoint path of an HI habit")
    parser.add_argument("teacher", help="registry name or checkpoint path of its DQL teacher")
    parser.add_argument("--task", help="default: the habit's own task")
    parser.add_argument("--candidates", type=int, nargs="+", default=[5])
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--n-envs", type=int, default=10)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, help="also write the rows as JSON")
    args = parser.parse_args()

    habit, teacher = load_model(args.habit), load_model(args.teacher)
    if not hasattr(teacher, "action_values"):
        parser.error(f"{args.teacher} is a {type(teacher).__name__}: the teacher must be a DQL checkpoint")
    task = args.task or habit.task_name
    if task is None:
        parser.error(f"{args.habit} records no task: pass --task")
    rows = []
    for n in args.candidates:
        for critic in ("latent", "teacher"):
            name = f"{critic} critic, N={n}"
            result = evaluate(
                CriticChoice(habit, teacher, n, critic),
                task,
                episodes=args.episodes,
                n_envs=args.n_envs,
                seed=args.seed,
                deterministic=False,
                name=name,
            )
            row = {"critic": critic, "candidates": n, **result.summary(normalized_score(task, result.returns))}
            rows.append(row)
            print(
                f"{name}: {row['normalized_score']:.1f} +- {row['normalized_score_se']:.1f} "
                f"(return {row['mean_return']:.1f})",
                flush=True,
            )
    if args.out:
        args.out.write_text(json.dumps({"habit": args.habit, "teacher": args.teacher, "task": task, "rows": rows}))


if __name__ == "__main__":
    main()
