"""Loading a dataset: every episode through Minari against the flat-array cache of ``load_dataset``.

Each task's dataset is loaded three times in one process: ``cache=False`` (every episode read
through Minari), then with an empty cache (read and written), then from the cache. The cache lives
in a temporary folder, so the user's ``$HABI_ZOO_CACHE`` is not touched.

    python -m benchmarks.dataset_loading maze2d-umaze maze2d-medium
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time

import numpy as np

from habi_zoo.data.dataset import OfflineDataset, load_dataset


def _timed(task: str, cache: bool) -> tuple[OfflineDataset, float]:
    start = time.perf_counter()
    data = load_dataset(task, cache=cache)
    return data, time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tasks", nargs="+")
    args = parser.parse_args()
    print(
        "| task | dataset | episodes | transitions | Minari, every episode (s) | first cached load (s) "
        "| from the cache (s) |"
    )
    print("|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as cache:
        os.environ["HABI_ZOO_CACHE"] = cache
        for task in args.tasks:
            uncached, minari_s = _timed(task, cache=False)
            _, first_s = _timed(task, cache=True)
            cached, cached_s = _timed(task, cache=True)
            np.testing.assert_array_equal(cached.observations, uncached.observations)
            np.testing.assert_array_equal(cached.obs_index, uncached.obs_index)
            print(
                f"| {task} | {cached.dataset_id} ({cached.checksum[:8]}) | {cached.n_episodes:,} "
                f"| {cached.n_transitions:,} | {minari_s:.1f} | {first_s:.1f} | {cached_s:.2f} |",
                flush=True,
            )


if __name__ == "__main__":
    main()
