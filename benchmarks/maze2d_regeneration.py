"""Time the 1M-step maze2d regenerations and compare them with Minari's published metadata.

Runs ``habi-zoo datasets generate maze2d-<maze> --overwrite`` in a subprocess per maze (one at a
time, so the timings do not share the CPU), then prints a markdown table for docs/datasets.md.

    MINARI_DATASETS_PATH=/path/to/datasets python benchmarks/maze2d_regeneration.py umaze medium large
"""

from __future__ import annotations

import argparse
import resource
import subprocess
import sys
import time

import minari

from habi_zoo.data.minari_io import dataset_dir
from habi_zoo.data.tasks import get_task

# Minari's published D4RL/pointmaze/*-v2 metadata (reference scores over 100 episodes).
PUBLISHED_EPISODES = {"umaze": 13_210}


def regenerate(maze: str, steps: int) -> dict[str, float | int | str]:
    task = get_task(f"maze2d-{maze}")
    command = [
        sys.executable,
        "-m",
        "habi_zoo.cli.main",
        "datasets",
        "generate",
        task.name,
        "--steps",
        str(steps),
        "--overwrite",
        "--no-progress",
    ]
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    seconds = time.perf_counter() - start
    rss_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    assert task.regenerated_id is not None
    dataset = minari.load_dataset(task.regenerated_id)
    meta = dataset.storage.metadata
    size_mb = sum(p.stat().st_size for p in dataset_dir(task.regenerated_id).rglob("*") if p.is_file()) / 2**20
    return {
        "maze": maze,
        "steps": dataset.total_steps,
        "episodes": dataset.total_episodes,
        "published_episodes": PUBLISHED_EPISODES.get(maze, "-"),
        "ref_min": meta["ref_min_score"],
        "published_min": task.reference_scores.published_min or float("nan"),
        "ref_max": meta["ref_max_score"],
        "published_max": task.reference_scores.published_max or float("nan"),
        "seconds": seconds,
        "size_mb": size_mb,
        "max_rss_mb": rss_mb,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mazes", nargs="*", default=["umaze", "medium", "large"])
    parser.add_argument("--steps", type=int, default=1_000_000)
    args = parser.parse_args()
    print(
        "| dataset | steps | episodes (Minari) | ref_min (Minari) | ref_max (Minari) | ref_max error "
        "| wall time | disk | peak RSS |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for maze in args.mazes:
        r = regenerate(maze, args.steps)
        err = 100 * (float(r["ref_max"]) - float(r["published_max"])) / float(r["published_max"])
        print(
            f"| habi-zoo/pointmaze/{maze}-v2 | {r['steps']:,} "
            f"| {r['episodes']:,} ({r['published_episodes']}) "
            f"| {float(r['ref_min']):.2f} ({float(r['published_min']):.2f}) "
            f"| {float(r['ref_max']):.2f} ({float(r['published_max']):.2f}) | {err:+.2f}% "
            f"| {float(r['seconds']):.0f} s | {float(r['size_mb']):.0f} MB "
            f"| {float(r['max_rss_mb']):.0f} MB |",
            flush=True,
        )


if __name__ == "__main__":
    main()
