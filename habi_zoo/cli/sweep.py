"""``habi-zoo sweep --algo A --env TASK... --seeds 0-4``: multi-seed train -> evaluate chains on Ray.

Without ``--address`` a local Ray is started in this process; with it the jobs run on that cluster
(every worker must see the datasets and the sweep folder, e.g. on a shared filesystem).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from habi_zoo.algos import ALGORITHM_NAMES
from habi_zoo.common.ray_runtime import RayNotInstalledError, require_ray
from habi_zoo.data.tasks import UnknownTaskError, get_task
from habi_zoo.distributed.sweep import SweepJob, aggregate, format_sweep_table, parse_seeds, run_sweep


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="habi-zoo sweep", description="Train and evaluate every (task, seed) as a Ray job."
    )
    parser.add_argument("--algo", required=True, choices=ALGORITHM_NAMES)
    parser.add_argument("--env", required=True, nargs="+", metavar="TASK")
    parser.add_argument("--seeds", default="0-4", help="a range (0-4) or a list (0,2,7); default 0-4")
    parser.add_argument(
        "--teacher",
        help="HI only: teacher path or registry name, {task} and {seed} filled in "
        "(default: train hi.yml's teacher algorithm with the same seed inside each job)",
    )
    parser.add_argument("-n", "--n-timesteps", type=int, help="gradient steps (default: the YAML profile)")
    parser.add_argument("--hp", nargs="*", default=[], metavar="KEY=VALUE")
    parser.add_argument("--teacher-n-timesteps", type=int, help="gradient steps of a teacher trained in the job")
    parser.add_argument("--teacher-hp", nargs="*", default=[], metavar="KEY=VALUE")
    parser.add_argument("--profile", choices=["cpu", "paper"], default="cpu")
    parser.add_argument("--episodes", type=int, default=10, help="evaluation episodes per job")
    parser.add_argument("--n-envs", type=int, default=1, help="evaluation envs per job")
    parser.add_argument("--eval-seed", type=int, default=0, help="episode i starts with eval-seed + i")
    parser.add_argument("--save-freq", type=int, default=1000, help="checkpoint every K steps (resume point)")
    parser.add_argument("--address", help="Ray cluster address (default: a local Ray in this process)")
    parser.add_argument("--cpus-per-job", type=float, default=1.0)
    parser.add_argument("--gpus-per-job", type=float, help="default: 1 when the cluster has GPUs, else 0")
    parser.add_argument("--max-retries", type=int, default=3, help="retries of a job whose worker died or failed")
    parser.add_argument("-f", "--log-folder", type=Path, default=Path("logs"))
    parser.add_argument("--name", help="sweep folder under <log-folder>/sweeps/ (default: the algo)")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.teacher and args.algo != "hi":
        parser.error("--teacher is for --algo hi")
    if args.episodes < 1 or args.n_envs < 1:
        parser.error("--episodes and --n-envs must be >= 1")
    try:
        require_ray()  # before anything is written
        seeds = parse_seeds(args.seeds)
        tasks = [get_task(name).name for name in args.env]
        jobs = [
            SweepJob(
                algo=args.algo,
                task=task,
                seed=seed,
                n_timesteps=args.n_timesteps,
                hp=tuple(args.hp),
                teacher=args.teacher,
                teacher_n_timesteps=args.teacher_n_timesteps,
                teacher_hp=tuple(args.teacher_hp),
                profile=args.profile,
                episodes=args.episodes,
                n_envs=args.n_envs,
                eval_seed=args.eval_seed,
                save_freq=args.save_freq,
            )
            for task in tasks
            for seed in seeds
        ]
        root = args.log_folder / "sweeps" / (args.name or args.algo)
        outcome = run_sweep(jobs, root, args.address, args.cpus_per_job, args.gpus_per_job, args.max_retries)
    except (UnknownTaskError, ValueError, RayNotInstalledError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2

    print(format_sweep_table(aggregate(outcome.results), outcome.failures))
    print(f"written: {root / 'results.md'} and {root / 'results.json'}")
    return 1 if outcome.failures else 0


if __name__ == "__main__":
    sys.exit(main())
