"""Run folders: ``<log-folder>/<algo>/<task>_<n>/``, their resumable checkpoints and final models.

A run holds ``config.yaml`` (everything resolved), ``command.txt``, ``checkpoints/step_<k>.zip``
with ``.state.safetensors`` beside each (optimizer and RNG states; written last, it marks the
checkpoint complete), CSV and TensorBoard logs, and the final ``<algo>-<task>.zip``.
"""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path

from stable_baselines3.common.callbacks import BaseCallback

from habi_zoo.algos.base import OfflineAlgorithm

STATE_SUFFIX = ".state.safetensors"


def run_dirs(log_folder: Path, algo: str, task: str) -> list[Path]:
    """Existing runs of algo/task, oldest first."""
    root = Path(log_folder) / algo
    runs = [p for p in root.glob(f"{task}_*") if p.is_dir() and p.name.rsplit("_", 1)[-1].isdigit()]
    return sorted(runs, key=lambda p: int(p.name.rsplit("_", 1)[-1]))


def new_run_dir(log_folder: Path, algo: str, task: str) -> Path:
    """A fresh ``<task>_<n+1>`` folder after the newest run."""
    existing = run_dirs(log_folder, algo, task)
    n = int(existing[-1].name.rsplit("_", 1)[-1]) + 1 if existing else 1
    path = Path(log_folder) / algo / f"{task}_{n}"
    path.mkdir(parents=True)
    return path


def final_model(run_dir: Path, algo: str, task: str) -> Path:
    """Where a run saves its final model (it may not exist yet)."""
    return run_dir / f"{algo}-{task}.zip"


def newest_finished_model(log_folder: Path, algo: str, task: str) -> Path:
    """The final model of the newest run of algo/task that finished; FileNotFoundError if none did."""
    for run in reversed(run_dirs(log_folder, algo, task)):
        final = final_model(run, algo, task)
        if final.is_file():
            return final
    raise FileNotFoundError(f"no finished {algo} run on {task} under {log_folder}")


def remove_unconfigured_runs(log_folder: Path, algo: str, task: str) -> None:
    """Delete runs killed before they wrote ``config.yaml`` (they hold nothing to resume)."""
    for run in run_dirs(log_folder, algo, task):
        if not (run / "config.yaml").is_file():
            shutil.rmtree(run)


def checkpoint_step(checkpoint: Path) -> int:
    """The step ``k`` of a ``step_<k>.zip`` name."""
    return int(checkpoint.stem.split("_")[1])


def latest_checkpoint(run_dir: Path) -> Path | None:
    """The newest complete ``checkpoints/step_<k>.zip`` of a run (its training state beside it)."""
    checkpoints = sorted((run_dir / "checkpoints").glob("step_*.zip"), key=checkpoint_step)
    complete = [p for p in checkpoints if p.with_suffix(STATE_SUFFIX).is_file()]
    return complete[-1] if complete else None


def drop_checkpoints(run_dir: Path, keep: Callable[[int], bool]) -> list[Path]:
    """Delete the run's ``checkpoints/step_<k>.zip`` (and training states) whose step ``keep``
    refuses, the newest complete one excepted: it is where the run resumes. The deleted zips."""
    newest = latest_checkpoint(run_dir)
    dropped = []
    for path in sorted((run_dir / "checkpoints").glob("step_*.zip")):
        if path != newest and not keep(checkpoint_step(path)):
            path.with_suffix(STATE_SUFFIX).unlink(missing_ok=True)  # first: a zip without it is incomplete
            path.unlink()
            dropped.append(path)
    return dropped


def save_resumable(model: OfflineAlgorithm, folder: Path) -> Path:
    """``step_<k>.zip`` and its training state; the state is written last and marks it complete."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"step_{model.num_timesteps}.zip"
    model.save(path)
    model.save_training_state(path.with_suffix(STATE_SUFFIX))
    return path


def load_resumable(cls: type[OfflineAlgorithm], checkpoint: Path, task: str, device: str) -> OfflineAlgorithm:
    """A model at the step of ``checkpoint``, with its optimizers and RNG states, ready to train on ``task``."""
    model = cls.load(checkpoint, device=device)
    model.set_dataset(task)
    model.load_training_state(checkpoint.with_suffix(STATE_SUFFIX))
    return model


class ResumableCheckpoint(BaseCallback):
    """Every ``save_freq`` steps: the checkpoint and its training state, atomically each."""

    def __init__(self, folder: Path, save_freq: int) -> None:
        super().__init__()
        self.folder, self.save_freq = folder, save_freq

    def _on_step(self) -> bool:
        if self.save_freq > 0 and self.model.num_timesteps % self.save_freq == 0:
            save_resumable(self.model, self.folder)  # type: ignore[arg-type]
        return True
