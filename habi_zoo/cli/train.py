"""``habi-zoo train --algo {dql,dv,hi} --env TASK``: YAML hyperparameters, run directories, resumable.

A run lives in ``<log-folder>/<algo>/<task>_<n>/``: ``config.yaml`` (everything resolved),
``command.txt``, ``checkpoints/step_<k>.zip`` with ``.state.safetensors`` beside each (optimizer
and RNG states), CSV and TensorBoard logs, and the final ``<algo>-<task>.zip``. ``--resume``
continues the newest run of that algo and task from its last checkpoint, with the same step count,
optimizers and EMA weights. ``--trained-agent CKPT`` (rl-zoo3's ``-i``) starts a new run from a
saved model's weights instead, with fresh optimizers, for ``-n`` more gradient steps.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from habi_zoo.algos import ALGORITHM_NAMES
from habi_zoo.algos.hyperparams import parse_overrides
from habi_zoo.common.ray_runtime import RayNotInstalledError
from habi_zoo.data.minari_io import DatasetCorruptError, DatasetNotFoundError
from habi_zoo.data.tasks import UnknownTaskError
from habi_zoo.registry import RegistryError
from habi_zoo.runs.train import TrainRequest, command_line, train

USER_ERRORS = (
    UnknownTaskError,
    DatasetNotFoundError,
    DatasetCorruptError,
    RegistryError,
    ValueError,
    FileNotFoundError,
    RayNotInstalledError,
)
"""What ``habi-zoo train`` reports as ``error: ...`` with exit status 2 instead of a traceback."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="habi-zoo train", description="Train DQL, DV or HI on a task.")
    parser.add_argument("--algo", required=True, choices=ALGORITHM_NAMES)
    parser.add_argument("--env", required=True, metavar="TASK", help="task name, e.g. maze2d-umaze")
    parser.add_argument(
        "--teacher",
        help="HI only: teacher checkpoint path or registry name (default: the newest finished local run "
        "of hi.yml's teacher algorithm, else that teacher's registry checkpoint)",
    )
    parser.add_argument("-n", "--n-timesteps", type=int, help="gradient steps (default: from the YAML profile)")
    parser.add_argument(
        "--hp",
        nargs="*",
        default=[],
        metavar="KEY=VALUE",
        help="hyperparameter overrides; with --resume only the budget keys a run may change (HI: visit_rounds)",
    )
    parser.add_argument("--profile", choices=["cpu", "paper"], default="cpu")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--device", default="auto")
    parser.add_argument("-f", "--log-folder", type=Path, default=Path("logs"))
    parser.add_argument("--save-freq", type=int, default=1000, help="checkpoint every K steps (0: only at the end)")
    parser.add_argument("--log-interval", type=int, default=100)
    parser.add_argument(
        "--resume",
        action="store_true",
        help="continue the newest run of this algo and task (with -n: to that many steps in all)",
    )
    parser.add_argument(
        "-i",
        "--trained-agent",
        metavar="CKPT",
        help="start a new run from this checkpoint's weights (path or registry name), with fresh "
        "optimizers, for -n more gradient steps (default: the YAML profile's count)",
    )
    parser.add_argument(
        "--label-workers", type=int, help="HI only: label the teacher's states on this many Ray workers first"
    )
    parser.add_argument("--address", help="HI only: label on the Ray cluster at this address (implies Ray)")
    parser.add_argument("--no-progress", action="store_true")
    return parser


def request_from(args: argparse.Namespace, argv: Sequence[str]) -> TrainRequest:
    """The :class:`~habi_zoo.runs.train.TrainRequest` of parsed ``habi-zoo train`` arguments."""
    return TrainRequest(
        algo=args.algo,
        task=args.env,
        log_folder=args.log_folder,
        n_timesteps=args.n_timesteps,
        hyperparameters=parse_overrides(args.hp),
        profile=args.profile,
        seed=args.seed,
        device=args.device,
        save_freq=args.save_freq,
        log_interval=args.log_interval,
        resume=args.resume,
        trained_agent=args.trained_agent,
        teacher=args.teacher,
        label_workers=args.label_workers,
        label_address=args.address,
        progress=not args.no_progress,
        command=command_line(list(argv)),
    )


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        train(request_from(args, list(sys.argv[1:] if argv is None else argv)))
    except USER_ERRORS as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
