"""``habi-zoo datasets {list,info,generate,train-ant,bundle-ant,sample}``."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from habi_zoo.data.dataset import load_dataset
from habi_zoo.data.minari_io import (
    datasets_root,
    is_local,
    list_local_ids,
)
from habi_zoo.data.tasks import TASKS, UnknownTaskError, get_task
from habi_zoo.datagen.antmaze import AntMazeRecipe, generate_antmaze
from habi_zoo.datagen.by_task import CannotGenerate, generation_lock, generator_family, kitchen_level
from habi_zoo.datagen.goal_ant import (
    GoalAntRecipe,
    bundle_goal_ant_run,
    bundled_recipe,
    same_settings,
    train_goal_ant,
)
from habi_zoo.datagen.goal_ant_file import bundled_goal_ant_path, read_goal_ant_file
from habi_zoo.datagen.kitchen import KitchenRecipe, generate_kitchen
from habi_zoo.datagen.locomotion import LocomotionRecipe, generate_locomotion, parse_dataset_name, work_root
from habi_zoo.datagen.pointmaze import PLANNERS, PointMazeRecipe, generate_pointmaze
from habi_zoo.datagen.sample import collect_sample_dataset
from habi_zoo.datagen.staging import remove_stale_staging


def _positive_int(text: str) -> int:
    try:
        value = int(float(text))  # accept 1e6
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if value < 1 or value != float(text):
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}")
    return value


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="habi-zoo datasets", description="Task datasets: list, inspect, regenerate.")
    sub = parser.add_subparsers(dest="action", required=True)
    sub.add_parser("list", help="every task with the status of its official and regenerated datasets")
    info = sub.add_parser("info", help="summary of a task's (or dataset id's) dataset")
    info.add_argument("name", help="task name (e.g. maze2d-umaze) or Minari dataset id")
    info.add_argument("--json", action="store_true", help="print the summary as JSON")
    gen = sub.add_parser("generate", help="regenerate a task's dataset with its recipe")
    gen.add_argument(
        "task",
        help="task name (e.g. maze2d-umaze, hopper-medium-replay) or a locomotion dataset (e.g. walker2d-expert)",
    )
    gen.add_argument(
        "--steps", type=_positive_int, default=None, help="environment steps of rollouts (default: the recipe's 1M)"
    )
    gen.add_argument(
        "--seed",
        type=int,
        default=None,
        help="seed (default: the recipe's: 123 pointmaze, 1 locomotion rollouts, 0 kitchen)",
    )
    kitchen = gen.add_argument_group("kitchen-*-scripted (habi-zoo's scripted demonstrator)")
    kitchen.add_argument(
        "--episodes", type=_positive_int, default=None, help="episodes to write (default 200 complete, 600 otherwise)"
    )
    kitchen.add_argument("--noise", type=float, default=None, help="std of the action noise (default 0.1)")
    antmaze = gen.add_argument_group("antmaze-* (Minari's recipe, driven by habi-zoo's goal-reaching ant)")
    antmaze.add_argument(
        "--goal-ant", default=None, help="the goal-ant file (default: the checkout's zoo/datagen/goal-ant-seed0.zip)"
    )
    antmaze.add_argument(
        "--planner", choices=PLANNERS, default=None, help="the route's cell planner (default: shortest)"
    )
    loco = gen.add_argument_group("locomotion (D4RL's procedure: SAC medium, its replay buffer, TQC expert)")
    loco.add_argument("--sac-seed", type=int, default=None, help="seed of the medium SAC run (default 0)")
    loco.add_argument(
        "--stop-return",
        type=float,
        default=None,
        help="SAC stops once its evaluations reach this mean return (default: D4RL's medium level)",
    )
    loco.add_argument(
        "--stop-window",
        type=_positive_int,
        default=None,
        help="SAC stops when the mean of this many latest evaluations reaches the stop return (default 3)",
    )
    loco.add_argument("--sac-max-steps", type=_positive_int, default=None, help="SAC gives up after this many steps")
    loco.add_argument(
        "--experts-dir",
        default=None,
        help="folder of DLR-RM/rl-trained-agents holding tqc/<Env>-v3_1/ (default: $HABI_ZOO_EXPERTS_DIR, "
        "else shared/data/rl-trained-agents beside the checkout)",
    )
    gen.add_argument(
        "--ref-episodes",
        type=_positive_int,
        default=100,
        help="episodes for each reference score (default 100)",
    )
    gen.add_argument("--overwrite", action="store_true", help="replace an existing dataset once the new one is done")
    gen.add_argument("--no-progress", action="store_true", help="no progress bar")
    ant = sub.add_parser(
        "train-ant",
        help="train (or resume) the goal-reaching SAC ant that antmaze data need (Minari's recipe, resumable)",
    )
    ant.add_argument("--gradient-steps", type=_positive_int, default=None, help="the run's cap (default 1M)")
    ant.add_argument("--seed", type=int, default=0)
    ant.add_argument("--n-envs", type=_positive_int, default=None, help="env steps per gradient step (default 16)")
    ant.add_argument(
        "--residual-scale",
        type=float,
        default=None,
        help="learn a correction of at most this size to the steered TRPO runner (default 0: plain SAC)",
    )
    ant.add_argument(
        "--net-arch", type=_positive_int, nargs="+", default=None, help="hidden widths (default: 256 256 256 256)"
    )
    ant.add_argument(
        "--learning-starts", type=int, default=None, help="env steps played before the first gradient step (10,000)"
    )
    ant.add_argument("--eval-every", type=_positive_int, default=None, help="gradient steps between evaluations")
    ant.add_argument("--work-dir", default=None, help="folder of the run (default: the SAC runs' folder)")
    ant.add_argument("--experts-dir", default=None, help="folder of DLR-RM/rl-trained-agents (for --residual-scale)")
    ant.add_argument(
        "--bundled",
        default=None,
        help="without a run folder, go on from this goal-ant file (default: the checkout's "
        "zoo/datagen/goal-ant-seed<SEED>.zip when it was trained with these settings)",
    )
    ant.add_argument("--no-bundled", action="store_true", help="without a run folder, start from scratch")
    bundle_ant = sub.add_parser(
        "bundle-ant",
        help="write a train-ant run's weights and record as a goal-ant file (no replay buffer, no pickle)",
    )
    bundle_ant.add_argument("--seed", type=int, default=0)
    bundle_ant.add_argument("--work-dir", default=None, help="folder of the run (default: the SAC runs' folder)")
    bundle_ant.add_argument("--out", default=None, help="the file (default: zoo/datagen/goal-ant-seed<SEED>.zip)")
    sample = sub.add_parser(
        "sample",
        help="collect a small dataset in a task's real env with random actions "
        "(for tests; never stored under an official or regenerated id)",
    )
    sample.add_argument("task")
    sample.add_argument("--steps", type=_positive_int, default=1000)
    sample.add_argument("--seed", type=int, default=0)
    sample.add_argument("--id", dest="dataset_id", default=None, help="dataset id (default habi-zoo-sample/...)")
    return parser


def _cmd_list() -> int:
    print(f"datasets folder: {datasets_root()}")
    rows = [("task", "official dataset", "regenerated dataset", "status")]
    for task in TASKS.values():
        official = (
            f"{task.official_id} [{'on disk' if is_local(task.official_id) else 'absent'}]" if task.official_id else "-"
        )
        regen = (
            f"{task.regenerated_id} [{'on disk' if is_local(task.regenerated_id) else 'not generated'}]"
            if task.regenerated_id
            else "-"
        )
        rows.append((task.name, official, regen, task.data_status))
    widths = [max(len(r[i]) for r in rows) for i in range(3)]
    for row in rows:
        print("  ".join(cell.ljust(w) for cell, w in zip(row[:3], widths, strict=True)) + "  " + row[3])
    known = {i for t in TASKS.values() for i in (t.official_id, t.regenerated_id) if i}
    others = [i for i in list_local_ids() if i not in known]
    if others:
        print("\nother datasets on disk: " + ", ".join(others))
    return 0


def _cmd_info(name: str, as_json: bool) -> int:
    summary = load_dataset(name, progress=sys.stderr.isatty()).summary()
    if as_json:
        print(json.dumps(summary, indent=2))
    else:
        width = max(len(k) for k in summary)
        for key, value in summary.items():
            print(f"{key.ljust(width)}  {value}")
    return 0


def _cmd_generate(args: argparse.Namespace) -> int:
    try:
        family = generator_family(args.task)
    except CannotGenerate as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    with generation_lock(args.task):
        if family == "locomotion":
            return _cmd_generate_locomotion(args)
        if family == "kitchen":
            return _cmd_generate_kitchen(args)
        if family == "antmaze":
            return _cmd_generate_antmaze(args)
        return _cmd_generate_pointmaze(args)


def _cmd_generate_antmaze(args: argparse.Namespace) -> int:
    task = get_task(args.task)
    remove_stale_staging()
    overrides = {
        key: value
        for key, value in (("steps", args.steps), ("seed", args.seed), ("planner", args.planner))
        if value is not None
    }
    recipe = AntMazeRecipe(ref_episodes=args.ref_episodes, **overrides)
    dataset_id = generate_antmaze(
        task.name,
        recipe,
        goal_ant=Path(args.goal_ant) if args.goal_ant else None,
        experts_dir=Path(args.experts_dir) if args.experts_dir else None,
        progress=not args.no_progress,
        overwrite=args.overwrite,
    )
    print(f"wrote {dataset_id} to {datasets_root() / dataset_id}")
    return _cmd_info(dataset_id, as_json=False)


def _cmd_generate_pointmaze(args: argparse.Namespace) -> int:
    task = get_task(args.task)
    remove_stale_staging()
    recipe = PointMazeRecipe(ref_episodes=args.ref_episodes)
    overrides = {k: v for k, v in (("steps", args.steps), ("seed", args.seed)) if v is not None}
    recipe = PointMazeRecipe(**{**recipe.__dict__, **overrides})
    dataset_id = generate_pointmaze(task.name, recipe, progress=not args.no_progress, overwrite=args.overwrite)
    print(f"wrote {dataset_id} to {datasets_root() / dataset_id}")
    return _cmd_info(dataset_id, as_json=False)


def _cmd_generate_kitchen(args: argparse.Namespace) -> int:
    if args.steps is not None:
        raise ValueError("kitchen datasets are sized in episodes: use --episodes, not --steps")
    level = kitchen_level(args.task)
    overrides = {
        key: value
        for key, value in (("episodes", args.episodes), ("seed", args.seed), ("noise_std", args.noise))
        if value is not None
    }
    remove_stale_staging()
    dataset_id = generate_kitchen(
        level, KitchenRecipe(level=level, **overrides), progress=not args.no_progress, overwrite=args.overwrite
    )
    print(f"wrote {dataset_id} to {datasets_root() / dataset_id}")
    return _cmd_info(dataset_id, as_json=False)


def _cmd_generate_locomotion(args: argparse.Namespace) -> int:
    parsed = parse_dataset_name(args.task)
    assert parsed is not None
    overrides = {
        key: value
        for key, value in (
            ("rollout_steps", args.steps),
            ("rollout_seed", args.seed),
            ("sac_seed", args.sac_seed),
            ("stop_return", args.stop_return),
            ("sac_stop_window", args.stop_window),
            ("sac_max_steps", args.sac_max_steps),
        )
        if value is not None
    }
    remove_stale_staging()
    dataset_id = generate_locomotion(
        args.task,
        LocomotionRecipe(env=parsed[0], **overrides),
        experts_dir=Path(args.experts_dir) if args.experts_dir else None,
        progress=not args.no_progress,
        overwrite=args.overwrite,
    )
    print(f"wrote {dataset_id} to {datasets_root() / dataset_id}")
    return _cmd_info(dataset_id, as_json=False)


def _cmd_train_ant(args: argparse.Namespace) -> int:
    overrides: dict[str, Any] = {
        key: value
        for key, value in (
            ("gradient_steps", args.gradient_steps),
            ("n_envs", args.n_envs),
            ("net_arch", tuple(args.net_arch) if args.net_arch else None),
            ("learning_starts", args.learning_starts),
            ("residual_scale", args.residual_scale),
            ("eval_every", args.eval_every),
        )
        if value is not None
    }
    recipe = GoalAntRecipe(seed=args.seed, **overrides)
    work_dir = Path(args.work_dir) if args.work_dir else work_root()
    experts_dir = Path(args.experts_dir) if args.experts_dir else None
    _, progress = train_goal_ant(recipe, work_dir, experts_dir=experts_dir, bundled=_bundled_start(args, recipe))
    steps = f"{progress.gradient_steps} gradient steps, {progress.env_steps} env steps"
    print(f"{recipe.run_name()} in {work_dir}: {steps}")
    for evaluation in progress.evaluations:
        print(json.dumps(evaluation))
    return 0


def _bundled_start(args: argparse.Namespace, recipe: GoalAntRecipe) -> Path | None:
    """The goal-ant file a run without a folder goes on from: ``--bundled``, else the checkout's own
    when its settings are the recipe's."""
    if args.no_bundled:
        return None
    if args.bundled:
        return Path(args.bundled)
    default = bundled_goal_ant_path(recipe.seed)
    if not default.is_file():
        return None
    if not same_settings(bundled_recipe(default), recipe):
        print(f"{default} was trained with other settings: a run without a folder starts from scratch")
        return None
    return default


def _cmd_bundle_ant(args: argparse.Namespace) -> int:
    folder = (Path(args.work_dir) if args.work_dir else work_root()) / GoalAntRecipe(seed=args.seed).run_name()
    out = Path(args.out) if args.out else bundled_goal_ant_path(args.seed)
    path = bundle_goal_ant_run(folder, out)
    record, _ = read_goal_ant_file(path)
    print(f"wrote {path} ({path.stat().st_size / 1e6:.2f} MB): {record['gradient_steps']} gradient steps of {folder}")
    return 0


def _cmd_sample(args: argparse.Namespace) -> int:
    dataset_id = collect_sample_dataset(args.task, args.steps, seed=args.seed, dataset_id=args.dataset_id)
    print(f"wrote {dataset_id} to {datasets_root() / dataset_id}")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        if args.action == "list":
            return _cmd_list()
        if args.action == "info":
            return _cmd_info(args.name, args.json)
        if args.action == "generate":
            return _cmd_generate(args)
        if args.action == "train-ant":
            return _cmd_train_ant(args)
        if args.action == "bundle-ant":
            return _cmd_bundle_ant(args)
        return _cmd_sample(args)
    except (UnknownTaskError, FileNotFoundError, FileExistsError, ValueError, RuntimeError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted: nothing was written under the dataset id", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
