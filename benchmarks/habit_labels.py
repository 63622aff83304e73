"""What a teacher's labels look like to its habit: the issue-25 diagnostics of a weak habit.

For ``--queries`` random dataset states of the task, and each of their ``--neighbours`` nearest
dataset states (standardized coordinates):

- the teacher's best action among ``n`` candidates (``propose``, as HI's labeling asks it), and how
  far the labels of a state and its neighbours lie apart, against random pairs of labels: a habit
  regresses onto these labels, so neighbours that disagree are averaged into a poor action;
- for a DV teacher on a goal task (maze2d), how often the plan its critic ranks first comes
  within ``--radius`` of the goal.

    python -m benchmarks.habit_labels dv-maze2d-medium --plans 20 50 --queries 200 --neighbours 5
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from habi_zoo.algos import load_model
from habi_zoo.analysis import best_candidates, goal_reach_rate, label_disagreement, nearest_states
from habi_zoo.data.dataset import load_dataset


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("teacher", help="registry name or checkpoint path of a DQL or DV teacher")
    parser.add_argument("--task", help="default: the teacher's own task")
    parser.add_argument("--plans", type=int, nargs="+", default=[20, 50], help="candidates per label")
    parser.add_argument("--queries", type=int, default=200)
    parser.add_argument("--neighbours", type=int, default=5)
    parser.add_argument("--radius", type=float, default=0.5, help="goal radius (maze2d succeeds at 0.45)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, help="also write the numbers as JSON")
    args = parser.parse_args()

    teacher = load_model(args.teacher)
    task = args.task or teacher.task_name
    if task is None:
        parser.error(f"{args.teacher} records no task: pass --task")
    data = load_dataset(task)
    states = data.observations[data.obs_index].astype(np.float32)
    rng = np.random.default_rng(args.seed)
    queries = rng.choice(len(states), size=args.queries, replace=False)
    groups = np.concatenate([queries[:, None], nearest_states(states, states[queries], args.neighbours)], axis=1)
    rows, inverse = np.unique(groups, return_inverse=True)
    goal_keys = data.obs_keys or ()
    results = []
    header = "neighbour label distance | random pairs | ratio | best plan reaches the goal"
    print(f"| {args.teacher} on {task} | {header} |")
    print("|---|---|---|---|---|")
    for n in args.plans:
        teacher.set_random_seed(args.seed)
        labels = best_candidates(teacher, states[rows], n)
        within, between = label_disagreement(labels, inverse.reshape(groups.shape), rng)
        reach = None
        if hasattr(teacher, "best_plans") and "desired_goal" in goal_keys:
            goal = slice(states.shape[1] - 2, states.shape[1])  # desired_goal is flattened last
            plans, _ = teacher.best_plans(states[queries], n)
            reach = goal_reach_rate(plans, states[queries][:, goal], slice(0, 2), args.radius)
        results.append({"plans": n, "neighbour_distance": within, "random_distance": between, "goal_reach": reach})
        shown = "-" if reach is None else f"{100 * reach:.0f}%"
        print(f"| {n} plans | {within:.3f} | {between:.3f} | {within / between:.2f} | {shown} |")
    if args.out:
        args.out.write_text(json.dumps({"teacher": args.teacher, "task": task, "rows": results}, indent=2))


if __name__ == "__main__":
    main()
