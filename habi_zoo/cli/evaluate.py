"""``habi-zoo eval NAME...``: fixed-seed episodes, normalized score +- SE, side by side."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from habi_zoo.algos import ALGORITHM_NAMES, load_model
from habi_zoo.algos.hyperparams import parse_overrides
from habi_zoo.common.checkpoint import CheckpointError
from habi_zoo.common.ray_runtime import RayNotInstalledError
from habi_zoo.data.tasks import UnknownTaskError, get_task
from habi_zoo.distributed.evaluation import distributed_evaluate
from habi_zoo.evaluation import evaluate, evaluate_resumable, evaluation_row, resumable_settings, settings_key
from habi_zoo.registry import RegistryError, resolve
from habi_zoo.runs.folders import newest_finished_model


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="habi-zoo eval", description="Evaluate checkpoints side by side.")
    parser.add_argument("names", nargs="*", help="checkpoint paths, registry names or hub repo ids")
    parser.add_argument("--algo", choices=ALGORITHM_NAMES, help="with --env: the newest local run")
    parser.add_argument("--env", metavar="TASK")
    parser.add_argument("-f", "--log-folder", type=Path, default=Path("logs"))
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--n-envs", type=int, default=1)
    parser.add_argument("--seed", type=int, default=0, help="episode i starts with seed + i")
    parser.add_argument("--stochastic", action="store_true", help="sample actions instead of deterministic=True")
    parser.add_argument("--n-candidates", type=int, help="override the models' candidates per decision")
    parser.add_argument(
        "--sampler",
        nargs="*",
        default=[],
        metavar="KEY=VALUE",
        help="other inference settings, e.g. sampling_steps=10 for DV (a wrong key lists the valid ones)",
    )
    parser.add_argument("--json", type=Path, help="write the results as JSON")
    parser.add_argument("--ray", action="store_true", help="split the episodes over the workers of a local Ray")
    parser.add_argument("--address", help="split the episodes over the Ray cluster at this address")
    parser.add_argument("--shards", type=int, help="with Ray: episode blocks (default: the cluster's CPUs)")
    parser.add_argument(
        "--resume-dir",
        type=Path,
        help="save each block of 10 episodes under this folder (a subfolder per model file and sampler) as it "
        "finishes; a rerun continues where an interrupted one stopped (deterministic mode, one process)",
    )
    parser.add_argument("--no-progress", action="store_true")
    return parser


def evaluate_models(
    names: Sequence[str],
    episodes: int,
    n_envs: int,
    seed: int,
    deterministic: bool,
    n_candidates: int | None = None,
    progress: bool = True,
    ray_address: str | None = None,
    use_ray: bool = False,
    shards: int | None = None,
    sampler: dict[str, Any] | None = None,
    resume_dir: Path | None = None,
) -> list[dict[str, Any]]:
    """One summary row per model. With ``use_ray`` (a local Ray) or ``ray_address`` the episodes are
    split over Ray workers; each episode is the single process's. With ``resume_dir`` (deterministic,
    no Ray) each block of episodes is saved as it finishes (:func:`~habi_zoo.evaluation.evaluate_resumable`)."""
    if resume_dir is not None and (not deterministic or use_ray or ray_address):
        raise ValueError("--resume-dir plays deterministic episodes in one process: drop --stochastic and Ray")

    rows = []
    for name in names:
        overrides: dict[str, Any] = ({"n_candidates": n_candidates} if n_candidates else {}) | (sampler or {})
        model = load_model(name, **overrides)
        task = model.task_name
        if task is None:
            raise ValueError(f"{name}: the checkpoint records no task; it cannot be evaluated by name")
        if use_ray or ray_address:
            result = distributed_evaluate(
                str(name), task, episodes, seed, deterministic, n_envs, shards, overrides, ray_address
            )
        elif resume_dir is not None:
            settings = resumable_settings(model, resolve(name))
            folder = resume_dir / f"{Path(name).stem}-{settings_key(settings)}-seed{seed}"
            result = evaluate_resumable(model, task, episodes, n_envs, seed, folder, settings, name=str(name))
        else:
            result = evaluate(model, task, episodes, n_envs, seed, deterministic, name=str(name), progress=progress)
        rows.append(evaluation_row(model, result, seed, n_envs, deterministic))
    return rows


def format_table(rows: list[dict[str, Any]]) -> str:
    """Markdown table of the rows; a footnote explains the paper's-metric column when it is there."""
    lines = [
        "| model | algo | task | dataset | episodes | normalized score | paper's metric* | raw return | success "
        "| decisions/s |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        score = f"{r['normalized_score']:.1f} +- {r['normalized_score_se']:.1f}" if "normalized_score" in r else "n/a"
        paper = f"{r['paper_score']:.1f} +- {r['paper_score_se']:.1f}" if "paper_score" in r else "-"
        success = f"{100 * r['success_rate']:.0f}%" if r["success_rate"] is not None else "-"
        lines.append(
            f"| {r['name']} | {r['algo']} | {r['task']} | {r['dataset_id']} | {r['episodes']} | {score} | {paper} "
            f"| {r['mean_return']:.1f} +- {r['return_se']:.1f} | {success} | {r['decisions_per_second']:,.1f} |"
        )
    metrics = sorted({r["paper_metric"] for r in rows if "paper_metric" in r})
    if metrics:
        lines.append("")
        lines.append(
            "*the Habi paper's scoring applied to these episodes (" + "; ".join(metrics) + "). "
            "The normalized score uses the training dataset's own references. Neither column is a D4RL result "
            "unless the dataset is D4RL's."
        )
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    names = list(args.names)
    if args.algo or args.env:
        if not (args.algo and args.env):
            parser.error("--algo and --env go together")
        try:
            names.append(str(newest_finished_model(args.log_folder, args.algo, get_task(args.env).name)))
        except (UnknownTaskError, FileNotFoundError) as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
    if not names:
        parser.error("give checkpoint names or --algo and --env")
    if args.episodes < 1 or args.n_envs < 1:
        parser.error("--episodes and --n-envs must be >= 1")
    try:
        rows = evaluate_models(
            names,
            args.episodes,
            args.n_envs,
            args.seed,
            not args.stochastic,
            args.n_candidates,
            progress=not args.no_progress,
            ray_address=args.address,
            use_ray=args.ray,
            shards=args.shards,
            sampler=parse_overrides(args.sampler),
            resume_dir=args.resume_dir,
        )
    except (RegistryError, CheckpointError, UnknownTaskError, ValueError, RayNotInstalledError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(format_table(rows))
    if args.json:
        args.json.write_text(json.dumps(rows, indent=2))
    return 0
