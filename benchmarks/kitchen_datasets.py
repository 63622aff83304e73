"""Summarize the scripted kitchen datasets: sizes and the diversity measures in their metadata.

Reads every ``habi-zoo/kitchen/<level>-scripted-v0`` on disk (``habi-zoo datasets generate
kitchen-<level>-scripted`` writes them) and prints markdown tables for docs/datasets.md.

    MINARI_DATASETS_PATH=/path/to/datasets python -m benchmarks.kitchen_datasets
"""

from __future__ import annotations

import minari
import numpy as np

from habi_zoo.data.minari_io import is_local
from habi_zoo.data.tasks import get_task
from habi_zoo.datagen.kitchen import LEVELS
from habi_zoo.datagen.kitchen_scripts import TASKS as SUBTASKS


def main() -> None:
    rows, spreads = [], []
    for level in LEVELS:
        task = get_task(f"kitchen-{level}-scripted")
        dataset_id = str(task.regenerated_id)
        if not is_local(dataset_id):
            continue
        dataset = minari.load_dataset(dataset_id)
        meta = dataset.storage.metadata["habi_zoo_recipe"]
        div = meta["diversity"]
        final = np.array([float(e.rewards[-1]) for e in dataset.iterate_episodes()])
        length = div["episode_length"]
        rows.append(
            f"| {dataset_id} | {dataset.total_episodes:,} | {dataset.total_steps:,} | {length['mean']:.0f} "
            f"({length['min']}-{length['max']}) | {div['episodes_with_all_four_targets']} | {final.mean():.2f} "
            f"| {div['distinct_plans']} | {div['distinct_task_orders_of_completion']} | "
            f"{len(meta['episode_indices'])} of {max(meta['episode_indices']) + 1} |"
        )
        spread = div["contact_point_spread_cm"]
        cells = [f"{spread[t]:.1f} cm" if t in spread else "-" for t in SUBTASKS]
        attempts = [f"{div['planned_tasks_done_per_task'][t]}/{div['attempts_per_task'][t]}" for t in SUBTASKS]
        pairs = (f"{a} ({c})" if a != "0/0" else "-" for a, c in zip(attempts, cells, strict=True))
        spreads.append(f"| {task.name} | " + " | ".join(pairs) + " |")
    print(
        "| dataset | episodes | transitions | episode length mean (min-max) | episodes with all 4 targets "
        "| mean targets done at the end | distinct plans | distinct completion orders | kept of demonstrated |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))
    print()
    print("Planned sub-tasks done / attempted, and the spread of the end-effector position at completion:")
    print()
    print("| dataset | " + " | ".join(SUBTASKS) + " |")
    print("|---|" + "---|" * len(SUBTASKS))
    print("\n".join(spreads))


if __name__ == "__main__":
    main()
