import json
import os
import signal
import threading
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from habi_zoo import DQL
from habi_zoo.algos import load_model
from habi_zoo.distributed.sweep import SweepJob, aggregate, run_sweep, shared_labelings
from habi_zoo.evaluation import evaluate, normalized_score
from tests.algos.dql.helpers import TINY

TINY_HP = ("hidden_sizes=[16,16]", "critic_hidden_sizes=[16,16]", "batch_size=32", "ema_start=10", "n_candidates=4")


def tiny_job(task: str, seed: int, **overrides: Any) -> SweepJob:
    settings: dict[str, Any] = {"n_timesteps": 40, "hp": TINY_HP, "episodes": 2, "save_freq": 20} | overrides
    return SweepJob(algo="dql", task=task, seed=seed, **settings)


def test_sweep_of_two_tasks_and_two_seeds_matches_its_runs(local_ray: Any, tmp_path: Path) -> None:
    jobs = [tiny_job(task, seed) for task in ("maze2d-umaze", "maze2d-medium") for seed in (0, 1)]
    lines: list[str] = []
    outcome = run_sweep(jobs, tmp_path, report=lines.append)
    assert not outcome.failures and len(outcome.results) == 4
    assert sum(line.startswith("[") for line in lines) == 4  # one progress line per finished job

    table = json.loads((tmp_path / "results.json").read_text())["rows"]
    assert [(r["algo"], r["task"], r["seeds"]) for r in table] == [
        ("dql", "maze2d-medium", [0, 1]),
        ("dql", "maze2d-umaze", [0, 1]),
    ]
    assert "| dql | maze2d-umaze |" in (tmp_path / "results.md").read_text()
    for row in table:
        per_run = [json.loads((tmp_path / f"dql-{row['task']}-seed{s}" / "result.json").read_text()) for s in (0, 1)]
        seed_means = [np.mean(normalized_score(row["task"], r["returns"])) for r in per_run]
        assert row["score_mean"] == pytest.approx(np.mean(seed_means))
        assert row["score_se_seeds"] == pytest.approx(np.std(seed_means, ddof=1) / np.sqrt(2))
        assert row["episodes"] == 4 and row["mean_return"] == pytest.approx(np.mean([r["returns"] for r in per_run]))
        paper_means = [np.mean(r["paper_scores"]) for r in per_run]  # maze2d: the paper's metric beside ours
        assert row["paper_score_mean"] == pytest.approx(np.mean(paper_means)) and len(row["paper_seed_scores"]) == 2

    # a job's numbers are its run's: the saved model, evaluated here, plays the same episodes
    result = json.loads((tmp_path / "dql-maze2d-umaze-seed1" / "result.json").read_text())
    model = load_model(result["model"])
    assert model.num_timesteps == 40 and model.seed == 1
    again = evaluate(model, "maze2d-umaze", episodes=2, n_envs=1, seed=0)
    assert again.returns == result["returns"] and again.action_digests == result["action_digests"]

    # a rerun skips every finished job; other settings in the same folder are refused
    rerun = run_sweep(jobs, tmp_path, report=lines.append)
    assert rerun.skipped == 4 and aggregate(rerun.results) == table
    assert (tmp_path / "dql-maze2d-umaze-seed0" / "attempts.jsonl").read_text().count("\n") == 1
    with pytest.raises(ValueError, match="other settings"):
        run_sweep([tiny_job("maze2d-umaze", 0, n_timesteps=50)], tmp_path)


def test_a_killed_worker_is_retried_and_resumes_its_run(local_ray: Any, tmp_path: Path) -> None:
    job = tiny_job("maze2d-umaze", 3, n_timesteps=1000, save_freq=100)
    folder = tmp_path / job.folder_name
    outcome: list[Any] = []
    thread = threading.Thread(target=lambda: outcome.append(run_sweep([job], tmp_path, report=lambda _: None)))
    thread.start()
    deadline = time.monotonic() + 900
    run = folder / "logs" / "dql" / "maze2d-umaze_1"
    while not list((run / "checkpoints").glob("step_*.state.safetensors")):
        assert time.monotonic() < deadline and thread.is_alive(), "the job never wrote a checkpoint"
        time.sleep(0.1)
    first_pid = json.loads((folder / "attempts.jsonl").read_text().splitlines()[0])["pid"]
    assert not (folder / "result.json").exists()
    os.kill(first_pid, signal.SIGKILL)  # the worker dies mid-training
    thread.join(timeout=1800)  # a hang guard only: on a loaded 2-core machine the retry can take minutes

    assert outcome and not outcome[0].failures
    attempts = [json.loads(line) for line in (folder / "attempts.jsonl").read_text().splitlines()]
    assert len(attempts) == 2 and attempts[1]["pid"] != first_pid
    result = json.loads((folder / "result.json").read_text())
    assert result["attempts"] == 2 and result["num_timesteps"] == 1000
    assert (run / "progress.1.csv").is_file()  # the retry resumed the run instead of starting over
    assert [p.name for p in (folder / "logs" / "dql").iterdir()] == ["maze2d-umaze_1"]


def test_a_job_with_bad_input_fails_once_and_the_others_finish(local_ray: Any, tmp_path: Path) -> None:
    good, bad = tiny_job("maze2d-umaze", 0), tiny_job("maze2d-umaze", 1, hp=(*TINY_HP, "no_such_key=1"))
    outcome = run_sweep([good, bad], tmp_path, report=lambda _: None)
    assert len(outcome.results) == 1 and len(outcome.failures) == 1
    assert "no_such_key" in outcome.failures[0][1]
    assert (tmp_path / bad.folder_name / "attempts.jsonl").read_text().count("\n") == 1  # not retried
    assert "FAILED: dql-maze2d-umaze-seed1" in (tmp_path / "results.md").read_text()


def test_hi_seeds_sharing_a_teacher_label_once_on_every_worker_before_they_train(
    local_ray: Any, tmp_path: Path
) -> None:
    teacher = DQL("MlpPolicy", "maze2d-umaze", seed=0, **TINY).learn(20, log_interval=0)
    teacher.save(tmp_path / "dql-maze2d-umaze")
    hp = ("latent_dim=8", "hidden_size=16", "batch_size=32", "label_candidates=4", "label_stored=2")
    hp += ("max_states=96", "label_batch_size=16")
    settings: dict[str, Any] = {"n_timesteps": 20, "hp": hp, "episodes": 1, "save_freq": 10}
    jobs = [
        SweepJob(algo="hi", task="maze2d-umaze", seed=s, teacher=str(tmp_path / "dql-{task}.zip"), **settings)
        for s in (0, 1)
    ]
    [(labeling, _, readers)] = shared_labelings(jobs)  # one cache for both seeds
    assert readers == 2 and labeling.folder is not None and len(labeling.missing_chunks()) == 6
    lines: list[str] = []
    outcome = run_sweep(jobs, tmp_path / "sweep", report=lines.append)
    assert not outcome.failures and len(outcome.results) == 2
    assert [line for line in lines if line.startswith("labeling")] == [
        f"labeling 6 chunks with {tmp_path / 'dql-maze2d-umaze.zip'} on every worker first (2 job(s) read them)"
    ]
    chunks = sorted(labeling.folder.glob("chunk_*.safetensors"))
    assert len(chunks) == 6 and labeling.missing_chunks() == []
    started = min(
        json.loads(line)["started"]
        for job in jobs
        for line in (tmp_path / "sweep" / job.folder_name / "attempts.jsonl").read_text().splitlines()
    )
    assert max(chunk.stat().st_mtime for chunk in chunks) <= started  # no job labeled a chunk again
    assert shared_labelings([tiny_job("maze2d-umaze", 0)]) == []  # only HI jobs that name their teacher
