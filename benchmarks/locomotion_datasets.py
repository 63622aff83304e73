"""Summarize the regenerated locomotion datasets beside D4RL's figures for the originals.

Reads every ``habi-zoo/<env>/<level>-v0`` on disk (``habi-zoo datasets generate ...`` writes
them) and prints a markdown table for docs/datasets.md: size, mean episode return, normalized
score, the SAC run's stopping step and return, and whether a medium dataset is within 15% of
D4RL's medium level.

    MINARI_DATASETS_PATH=/path/to/datasets python -m benchmarks.locomotion_datasets
"""

from __future__ import annotations

import argparse
import json

import minari
import numpy as np

from habi_zoo.data.minari_io import is_local
from habi_zoo.datagen.locomotion import ENVS, LEVELS, dataset_id_for

# D4RL v2's dataset sizes (transitions); medium returns are the approximate levels of the issue
# and reference/data-recipes.md, not exact statistics of D4RL's files.
D4RL_TRANSITIONS = {
    ("hopper", "medium-replay"): 402_000,
    ("halfcheetah", "medium-replay"): 202_000,
    ("walker2d", "medium-replay"): 302_000,
}
D4RL_DEFAULT_TRANSITIONS = {"medium": 1_000_000, "expert": 1_000_000, "medium-expert": 2_000_000}
MEDIUM_TOLERANCE = 0.15


def summarize(env: str, level: str) -> dict[str, object] | None:
    dataset_id = dataset_id_for(env, level)
    if not is_local(dataset_id):
        return None
    dataset = minari.load_dataset(dataset_id)
    returns = np.array([float(np.sum(e.rewards)) for e in dataset.iterate_episodes()])
    meta = dataset.storage.metadata
    spec = ENVS[env]
    mean = float(returns.mean())
    recipe = meta.get("habi_zoo_recipe", {})
    if level == "medium-expert":  # the SAC facts live in the medium part's metadata
        recipe = next((p for p in recipe.get("parts_metadata", []) if p.get("level") == "medium"), {})
    row: dict[str, object] = {
        "dataset": dataset_id,
        "transitions": int(dataset.total_steps),
        "episodes": int(dataset.total_episodes),
        "mean_return": mean,
        "normalized": 100 * (mean - spec.ref_min) / (spec.ref_max - spec.ref_min),
        "d4rl_transitions": D4RL_TRANSITIONS.get((env, level), D4RL_DEFAULT_TRANSITIONS.get(level)),
        "sac_stop_step": recipe.get("sac_stop_step"),
        "sac_stop_return": recipe.get("sac_stop_return"),
        "sac_medium_step": recipe.get("sac_medium_step"),
    }
    if level == "medium":
        row["d4rl_medium_level"] = spec.medium_return
        row["within_15pct"] = abs(mean - spec.medium_return) <= MEDIUM_TOLERANCE * spec.medium_return
    return row


def _fmt(value: object, digits: int = 1) -> str:
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return f"{value:,}"
    if isinstance(value, float):
        return f"{value:,.{digits}f}"
    return str(value)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print the rows as JSON")
    args = parser.parse_args()
    rows = [r for env in ENVS for level in LEVELS if (r := summarize(env, level)) is not None]
    if args.json:
        print(json.dumps(rows, indent=2))
        return
    print(
        "| dataset | transitions (D4RL) | episodes | mean return | normalized | SAC stop step (medium policy) | "
        "SAC stop return | D4RL medium level | within 15% |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(
            f"| {r['dataset']} | {_fmt(r['transitions'])} ({_fmt(r['d4rl_transitions'])}) | {_fmt(r['episodes'])} "
            f"| {_fmt(r['mean_return'])} | {_fmt(r['normalized'])} "
            f"| {_fmt(r['sac_stop_step'])} ({_fmt(r['sac_medium_step'])}) "
            f"| {_fmt(r['sac_stop_return'])} | {_fmt(r.get('d4rl_medium_level'), 0)} | {_fmt(r.get('within_15pct'))} |"
        )


if __name__ == "__main__":
    main()
