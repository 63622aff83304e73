"""Run folders: which checkpoints a long run keeps."""

from __future__ import annotations

from pathlib import Path

from habi_zoo.runs.folders import STATE_SUFFIX, drop_checkpoints, latest_checkpoint


def _checkpoint(run_dir: Path, step: int, complete: bool = True) -> Path:
    folder = run_dir / "checkpoints"
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"step_{step}.zip"
    path.write_bytes(b"weights")
    if complete:
        path.with_suffix(STATE_SUFFIX).write_bytes(b"training state")
    return path


def test_drop_checkpoints_keeps_the_chosen_steps_and_the_newest_complete_one(tmp_path: Path) -> None:
    for step in (10, 20, 30, 40, 50):
        _checkpoint(tmp_path, step)
    _checkpoint(tmp_path, 70, complete=False)  # killed while saving: not a resume point
    dropped = drop_checkpoints(tmp_path, keep=lambda step: step % 20 == 0)
    assert sorted(p.name for p in dropped) == ["step_10.zip", "step_30.zip", "step_70.zip"]
    left = sorted(p.name for p in (tmp_path / "checkpoints").iterdir())
    assert left == [f"step_{k}{suffix}" for k in (20, 40, 50) for suffix in (STATE_SUFFIX, ".zip")]
    assert latest_checkpoint(tmp_path) == tmp_path / "checkpoints" / "step_50.zip"  # still where it resumes


def test_latest_checkpoint_orders_steps_as_numbers_and_skips_incomplete_ones(tmp_path: Path) -> None:
    for step in (9_000, 10_000):
        _checkpoint(tmp_path, step)
    _checkpoint(tmp_path, 12_000, complete=False)
    assert latest_checkpoint(tmp_path) == tmp_path / "checkpoints" / "step_10000.zip"  # not step_9000 by name
    assert latest_checkpoint(tmp_path / "empty") is None
