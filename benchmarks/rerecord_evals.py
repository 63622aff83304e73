"""Re-record the bundled checkpoints' evaluations (zoo/evals) under the current evaluation protocol.

    python -m benchmarks.rerecord_evals                      # every file in zoo/evals
    python -m benchmarks.rerecord_evals --only hi- dql-      # files whose names start so
    python -m benchmarks.rerecord_evals --table              # print the main results as one table

``zoo/evals/<name>.json`` is the registry entry's main result: it is re-evaluated with the bundled
file's own inference settings, and ``checkpoints.yaml`` gets its new results. The variants beside
it keep their meaning: ``<name>-n1.json`` with one candidate, ``<name>-stochastic.json`` in the
sampled mode. Every file keeps its episodes, envs and seed.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import torch

from habi_zoo.cli.evaluate import evaluate_models, format_table
from habi_zoo.cli.zoo import eval_results
from habi_zoo.evaluation import EPISODE_NOISE, EVAL_VARIANTS
from habi_zoo.registry import load_registry, record_results
from habi_zoo.resources import resource_path


def variant_of(stem: str, names: set[str]) -> tuple[str, dict[str, int], bool]:
    """(registry name, sampler overrides, deterministic) of the evaluation file ``stem``."""
    if stem in names:
        return stem, {}, True
    for suffix, (overrides, deterministic) in EVAL_VARIANTS.items():
        if stem.endswith(suffix) and stem[: -len(suffix)] in names:
            return stem[: -len(suffix)], overrides, deterministic
    raise ValueError(f"zoo/evals/{stem}.json names no bundled checkpoint")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", nargs="*", default=[], help="prefixes of the files to redo")
    parser.add_argument("--skip-done", action="store_true", help="skip files already under the current protocol")
    parser.add_argument("--table", action="store_true", help="only print the main results (docs/results.md)")
    parser.add_argument(
        "--resume-dir",
        type=Path,
        default=Path.home() / ".cache" / "habi-zoo" / "evals",
        help="blocks of finished episodes, so an interrupted re-recording continues (deterministic files)",
    )
    args = parser.parse_args()
    torch.set_num_threads(1)
    evals = resource_path("zoo") / "evals"
    names = {n for n, e in load_registry().items() if e.status == "bundled"}
    if args.table:
        rows = [
            json.loads((evals / f"{n}.json").read_text())[0] for n in sorted(names) if (evals / f"{n}.json").is_file()
        ]
        current = [r for r in rows if r.get("noise") == EPISODE_NOISE]
        print(format_table(current))
        print(f"\n{len(rows) - len(current)} main results not yet re-recorded under the current protocol")
        return
    for path in sorted(evals.glob("*.json")):
        if args.only and not any(path.stem.startswith(p) for p in args.only):
            continue
        [old] = json.loads(path.read_text())
        if args.skip_done and (old.get("noise") == EPISODE_NOISE or str(old.get("noise")).startswith("model")):
            continue
        name, overrides, deterministic = variant_of(path.stem, names)
        [row] = evaluate_models(
            [name],
            old["episodes"],
            old["n_envs"],
            old["seed"],
            deterministic,
            sampler=overrides,
            progress=False,
            resume_dir=args.resume_dir if deterministic else None,
        )
        path.write_text(json.dumps([row], indent=2))
        if path.stem == name:
            record_results(name, eval_results(path, name))
        score = row.get("normalized_score", float("nan"))
        was = old.get("normalized_score", float("nan"))
        print(f"{path.stem}: {score:.1f} +- {row.get('normalized_score_se', 0):.1f} (was {was:.1f})", flush=True)


if __name__ == "__main__":
    main()
