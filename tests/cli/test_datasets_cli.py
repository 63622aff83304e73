"""The datasets commands, run as a user runs them: in a subprocess."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from habi_zoo.datagen.staging import STAGING_DIRNAME


def run_cli(root: Path, *args: str, timeout: float = 300) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "MINARI_DATASETS_PATH": str(root)}
    return subprocess.run(
        [sys.executable, "-m", "habi_zoo.cli.main", *args],
        env=env,
        capture_output=True,
        text=True,
        timeout=timeout,
    )


def test_generate_then_info_and_list(tmp_path: Path) -> None:
    result = run_cli(
        tmp_path,
        "datasets",
        "generate",
        "maze2d-umaze",
        "--steps",
        "1500",
        "--ref-episodes",
        "2",
        "--no-progress",
    )
    assert result.returncode == 0, result.stderr
    assert "wrote habi-zoo/pointmaze/umaze-v2" in result.stdout
    info = run_cli(tmp_path, "datasets", "info", "maze2d-umaze", "--json")
    assert info.returncode == 0, info.stderr
    summary = json.loads(info.stdout)
    assert summary["transitions"] == 1500 and summary["task"] == "maze2d-umaze"
    assert summary["obs_keys"] == ["observation", "desired_goal"]
    listing = run_cli(tmp_path, "datasets", "list")
    assert listing.returncode == 0
    line = next(row for row in listing.stdout.splitlines() if row.startswith("maze2d-umaze "))
    assert "habi-zoo/pointmaze/umaze-v2 [on disk]" in line and "D4RL/pointmaze/umaze-v2 [absent]" in line
    again = run_cli(tmp_path, "datasets", "generate", "maze2d-umaze", "--steps", "10", "--no-progress")
    assert again.returncode == 2 and "already exists" in again.stderr and "--overwrite" in again.stderr
    # python -m habi_zoo datasets is the same command
    module = subprocess.run(
        [sys.executable, "-m", "habi_zoo", "datasets", "info", "maze2d-umaze", "--json"],
        env={**os.environ, "MINARI_DATASETS_PATH": str(tmp_path)},
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert module.returncode == 0 and json.loads(module.stdout)["transitions"] == 1500


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("datasets", "generate", "maze2d-umaze", "--steps", "0"), "expected a positive integer, got '0'"),
        (("datasets", "generate", "maze2d-umaz"), "Did you mean: maze2d-umaze"),
        (("datasets", "info", "maze2d-large"), "habi-zoo datasets generate maze2d-large"),
        (("datasets", "info", "maze2d-large"), "minari download D4RL/pointmaze/large-v2"),
        (("datasets", "generate", "kitchen-partial"), "human VR demonstrations"),
        (("nonsense",), "unknown command 'nonsense'"),
        (("datasets", "train-ant", "--residual-scale", "3"), "residual_scale must lie in [0, 2]"),
    ],
)
def test_bad_input_is_a_clear_error(tmp_path: Path, args: tuple[str, ...], message: str) -> None:
    result = run_cli(tmp_path, *args, timeout=120)
    assert result.returncode == 2
    assert message in result.stderr
    assert "Traceback" not in result.stderr
    assert not (tmp_path / "habi-zoo").exists()


def test_corrupt_dataset_is_reported(tmp_path: Path) -> None:
    assert (
        run_cli(
            tmp_path,
            "datasets",
            "generate",
            "maze2d-umaze",
            "--steps",
            "300",
            "--ref-episodes",
            "1",
            "--no-progress",
        ).returncode
        == 0
    )
    data_file = tmp_path / "habi-zoo/pointmaze/umaze-v2/data/main_data.hdf5"
    data_file.write_bytes(b"\x00" * 100)
    result = run_cli(tmp_path, "datasets", "info", "maze2d-umaze")
    assert result.returncode == 2 and "cannot be read" in result.stderr and "Traceback" not in result.stderr


@pytest.mark.slow
def test_killed_generation_leaves_nothing_under_the_final_id(tmp_path: Path) -> None:
    env = {**os.environ, "MINARI_DATASETS_PATH": str(tmp_path)}
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "habi_zoo.cli.main",
            "datasets",
            "generate",
            "maze2d-medium",
            "--steps",
            "1000000",
        ],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    staging = tmp_path / STAGING_DIRNAME
    deadline = time.time() + 120
    while not any(staging.rglob("*.hdf5")) and not any(staging.rglob("tmp*")) and time.time() < deadline:
        time.sleep(0.5)
    time.sleep(2.0)
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    assert not (tmp_path / "habi-zoo" / "pointmaze" / "medium-v2").exists()
    # The next run clears the dead process's staging folder and still refuses nothing.
    result = run_cli(
        tmp_path,
        "datasets",
        "generate",
        "maze2d-medium",
        "--steps",
        "200",
        "--ref-episodes",
        "1",
        "--no-progress",
    )
    assert result.returncode == 0, result.stderr
    assert not staging.exists()


def test_train_ant_trains_then_resumes_its_run_to_a_higher_cap(tmp_path: Path) -> None:
    tiny = ("--n-envs", "2", "--net-arch", "16", "16", "--learning-starts", "64", "--eval-every", "10")
    first = run_cli(tmp_path, "datasets", "train-ant", "--gradient-steps", "10", *tiny, "--work-dir", str(tmp_path))
    assert first.returncode == 0, first.stderr
    assert "goal-ant-seed0" in first.stdout and "10 gradient steps" in first.stdout
    again = run_cli(tmp_path, "datasets", "train-ant", "--gradient-steps", "20", *tiny, "--work-dir", str(tmp_path))
    assert again.returncode == 0, again.stderr
    assert "resuming at 10 gradient steps" in again.stdout and "20 gradient steps" in again.stdout
    assert [json.loads(line)["gradient_steps"] for line in again.stdout.splitlines() if line.startswith("{")] == [
        10,
        20,
    ]
    other = run_cli(tmp_path, "datasets", "train-ant", "--seed", "0", "--n-envs", "3", "--work-dir", str(tmp_path))
    assert other.returncode == 2 and "other settings" in other.stderr


def test_a_bundled_train_ant_run_goes_on_in_a_new_folder(tmp_path: Path) -> None:
    tiny = ("--n-envs", "2", "--net-arch", "16", "16", "--learning-starts", "64", "--eval-every", "10")
    first_dir, second_dir, bundled = tmp_path / "first", tmp_path / "second", tmp_path / "goal-ant.zip"
    trained = run_cli(tmp_path, "datasets", "train-ant", "--gradient-steps", "10", *tiny, "--work-dir", str(first_dir))
    assert trained.returncode == 0, trained.stderr
    written = run_cli(tmp_path, "datasets", "bundle-ant", "--work-dir", str(first_dir), "--out", str(bundled))
    assert written.returncode == 0, written.stderr
    assert "10 gradient steps" in written.stdout and bundled.is_file()
    again = run_cli(
        tmp_path, "datasets", "train-ant", "--gradient-steps", "20", *tiny, "--work-dir", str(second_dir),
        "--bundled", str(bundled),
    )  # fmt: skip
    assert again.returncode == 0, again.stderr
    assert "going on at 10 gradient steps" in again.stdout and "20 gradient steps" in again.stdout
    missing = run_cli(tmp_path, "datasets", "bundle-ant", "--work-dir", str(tmp_path / "none"))
    assert missing.returncode != 0 and "holds no goal-ant run" in missing.stderr
