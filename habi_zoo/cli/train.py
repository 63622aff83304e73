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
import json
import shlex
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import yaml
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.logger import configure

from habi_zoo.common.base_class import OfflineAlgorithm
from habi_zoo.data.minari_io import DatasetCorruptError, DatasetNotFoundError
from habi_zoo.data.tasks import UnknownTaskError, get_task
from habi_zoo.distributed.runtime import RayNotInstalledError
from habi_zoo.registry import RegistryError

ALGO_NAMES = ("dql", "dv", "hi")


def parse_value(text: str) -> Any:
    """A --hp value: JSON (numbers, lists, true/false/null), else the plain string."""
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        return text


def parse_overrides(items: Sequence[str]) -> dict[str, Any]:
    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise ValueError(f"--hp expects key=value, got {item!r}")
        out[key] = parse_value(value)
    return out


def run_dirs(log_folder: Path, algo: str, task: str) -> list[Path]:
    """Existing runs of algo/task, oldest first."""
    root = log_folder / algo
    runs = [p for p in root.glob(f"{task}_*") if p.is_dir() and p.name.rsplit("_", 1)[-1].isdigit()]
    return sorted(runs, key=lambda p: int(p.name.rsplit("_", 1)[-1]))


def new_run_dir(log_folder: Path, algo: str, task: str) -> Path:
    existing = run_dirs(log_folder, algo, task)
    n = int(existing[-1].name.rsplit("_", 1)[-1]) + 1 if existing else 1
    path = log_folder / algo / f"{task}_{n}"
    path.mkdir(parents=True)
    return path


def latest_checkpoint(run_dir: Path) -> Path | None:
    checkpoints = sorted((run_dir / "checkpoints").glob("step_*.zip"), key=lambda p: int(p.stem.split("_")[1]))
    complete = [p for p in checkpoints if p.with_suffix(".state.safetensors").is_file()]
    return complete[-1] if complete else None


class ResumableCheckpoint(BaseCallback):
    """Every ``save_freq`` steps: the checkpoint and its training state, atomically each."""

    def __init__(self, folder: Path, save_freq: int) -> None:
        super().__init__()
        self.folder, self.save_freq = folder, save_freq

    def _on_step(self) -> bool:
        if self.save_freq > 0 and self.model.num_timesteps % self.save_freq == 0:
            save_resumable(self.model, self.folder)  # type: ignore[arg-type]
        return True


def save_resumable(model: OfflineAlgorithm, folder: Path) -> Path:
    """``step_<k>.zip`` and its training state; the state is written last and marks it complete."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"step_{model.num_timesteps}.zip"
    model.save(path)
    model.save_training_state(path.with_suffix(".state.safetensors"))
    return path


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="habi-zoo train", description="Train DQL, DV or HI on a task.")
    parser.add_argument("--algo", required=True, choices=ALGO_NAMES)
    parser.add_argument("--env", required=True, metavar="TASK", help="task name, e.g. maze2d-umaze")
    parser.add_argument(
        "--teacher",
        help="HI only: teacher checkpoint path or registry name "
        "(default: the newest local run of the teacher algorithm of hi.yml)",
    )
    parser.add_argument("-n", "--n-timesteps", type=int, help="gradient steps (default: from the YAML profile)")
    parser.add_argument("--hp", nargs="*", default=[], metavar="KEY=VALUE", help="hyperparameter overrides")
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


def _teacher_for(args: argparse.Namespace, teacher_algo: str | None) -> str:
    if args.teacher:
        return str(args.teacher)
    runs = run_dirs(args.log_folder, teacher_algo or "dv", args.env)
    for run in reversed(runs):
        final = run / f"{teacher_algo}-{args.env}.zip"
        if final.is_file():
            return str(final)
    return f"{teacher_algo}-{args.env}"  # a registry name


def _load_trained_agent(
    cls: type[OfflineAlgorithm], checkpoint: str, task: str, device: str, seed: int
) -> OfflineAlgorithm:
    """The ``--trained-agent`` model, set up to train on ``task``'s dataset (which its spec must match)."""
    model = cls.load(checkpoint, device=device)
    if model.task_name not in (None, task):
        raise ValueError(f"--trained-agent {checkpoint} was trained on {model.task_name}, not {task}")
    model.set_dataset(task)
    # a new minibatch stream: replaying the first run's draws would repeat its first batches
    model.set_random_seed(seed + model.num_timesteps)
    return model


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return _train(args, list(sys.argv[1:] if argv is None else argv))
    except (
        UnknownTaskError,
        DatasetNotFoundError,
        DatasetCorruptError,
        RegistryError,
        ValueError,
        FileNotFoundError,
        RayNotInstalledError,
    ) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


def _train(args: argparse.Namespace, argv: list[str]) -> int:
    from habi_zoo.algos import algorithms
    from habi_zoo.common.hyperparams import load_hyperparams, split_zoo_keys

    task = get_task(args.env)
    cls = algorithms()[args.algo]
    if args.trained_agent and (args.resume or args.hp):
        raise ValueError("--trained-agent takes its hyperparameters from the checkpoint: drop --resume and --hp")
    trained = None
    if args.resume:
        runs = run_dirs(args.log_folder, args.algo, task.name)
        if not runs:
            raise FileNotFoundError(f"--resume: no run of {args.algo} on {task.name} under {args.log_folder}")
        run_dir = runs[-1]
        config = yaml.safe_load((run_dir / "config.yaml").read_text())
        if args.n_timesteps and args.n_timesteps != config["n_timesteps"]:  # extend (or cut) the budget
            config["n_timesteps"] = int(args.n_timesteps)
            (run_dir / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
            with (run_dir / "command.txt").open("a") as f:
                f.write("habi-zoo train " + shlex.join(argv) + "\n")
    else:
        raw = load_hyperparams(args.algo, task.name, cls.config_class, args.profile)
        kwargs, zoo = split_zoo_keys(raw)
        kwargs.update(parse_overrides(args.hp))
        cls.config_class.from_kwargs(kwargs)  # unknown or invalid values fail before anything is written
        config = {
            "algo": args.algo,
            "task": task.name,
            "profile": args.profile,
            "seed": args.seed,
            "device": args.device,
            "n_timesteps": args.n_timesteps or int(zoo["n_timesteps"]),
            "hyperparameters": kwargs,
            "teacher": None,
        }
        if args.trained_agent:
            trained = _load_trained_agent(cls, args.trained_agent, task.name, args.device, args.seed)
        if args.algo == "hi":
            known = args.teacher or (trained.teacher_name if trained is not None else None)
            config["teacher"] = str(known) if known else _teacher_for(args, zoo.get("teacher_algo"))
        if trained is not None:
            config["hyperparameters"] = trained.config.to_dict()
            config["trained_agent"] = {"checkpoint": str(args.trained_agent), "num_timesteps": trained.num_timesteps}
            config["n_timesteps"] = trained.num_timesteps + (args.n_timesteps or int(zoo["n_timesteps"]))
        run_dir = new_run_dir(args.log_folder, args.algo, task.name)
        (run_dir / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
        (run_dir / "command.txt").write_text("habi-zoo train " + shlex.join(argv) + "\n")

    extra = {"teacher": config["teacher"], "teacher_name": Path(config["teacher"]).stem} if args.algo == "hi" else {}
    checkpoint = latest_checkpoint(run_dir) if args.resume else None
    if args.resume and checkpoint is None and config.get("trained_agent"):  # killed before its first checkpoint
        ref = config["trained_agent"]["checkpoint"]
        trained = _load_trained_agent(cls, ref, task.name, config["device"], int(config["seed"]))
    if checkpoint is not None:
        model = cls.load(checkpoint, device=config["device"])
        model.set_dataset(task.name)
        model.load_training_state(checkpoint.with_suffix(".state.safetensors"))
        print(f"resuming {run_dir} from step {model.num_timesteps}")
    elif trained is not None:
        model = trained
        print(f"continuing {config['trained_agent']['checkpoint']} from step {model.num_timesteps} in {run_dir}")
    else:
        model = cls(
            "MlpPolicy", task.name, seed=config["seed"], device=config["device"], **extra, **config["hyperparameters"]
        )
    if args.algo == "hi" and (checkpoint is not None or trained is not None):
        from habi_zoo.algos.hi.hi import load_teacher

        model.teacher = load_teacher(config["teacher"])
    remaining = int(config["n_timesteps"]) - model.num_timesteps
    segment = len(list(run_dir.glob("progress*.csv")))
    if segment and (run_dir / "progress.csv").exists():  # keep the log of the interrupted segment
        (run_dir / "progress.csv").rename(run_dir / f"progress.{segment}.csv")
    model.set_logger(
        configure(str(run_dir), ["stdout", "csv", "tensorboard"] if not args.no_progress else ["csv", "tensorboard"])
    )
    if args.algo == "hi" and (args.label_workers or args.address) and remaining > 0:
        model.label(progress=not args.no_progress, workers=args.label_workers, address=args.address)
    if remaining > 0:
        model.learn(
            remaining,
            callback=ResumableCheckpoint(run_dir / "checkpoints", args.save_freq),
            log_interval=args.log_interval,
            reset_num_timesteps=False,
            progress_bar=not args.no_progress,
        )
    final = run_dir / f"{args.algo}-{task.name}.zip"
    last = latest_checkpoint(run_dir)
    if last is None or last.stem != f"step_{model.num_timesteps}":
        save_resumable(model, run_dir / "checkpoints")  # so `--resume -n MORE` continues from here
    model.save(final)
    print(f"saved {final} after {model.num_timesteps} gradient steps")
    return 0


if __name__ == "__main__":
    sys.exit(main())
