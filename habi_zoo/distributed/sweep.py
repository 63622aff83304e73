"""Multi-seed sweeps on Ray: one task per (task, seed) chain train -> (label -> habitize) -> evaluate.

Each job works in its own folder under the sweep's root::

    <root>/<algo>-<task>-seed<k>/job.json        the job's settings (a rerun with others is refused)
                                 attempts.jsonl  one line per attempt: pid, host, start time
                                 logs/           ordinary `habi-zoo train` run directories
                                 result.json     written last, atomically: the job is finished

A retried job (its worker died, or it raised) resumes its runs from their last checkpoints, and a
rerun of the sweep skips every job whose ``result.json`` exists.
"""

from __future__ import annotations

import json
import os
import socket
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch

from habi_zoo.algos import algorithm_class, load_model
from habi_zoo.algos.hi import HI
from habi_zoo.algos.hi.labeling import LabelingJob
from habi_zoo.algos.hi.sharded_labeling import label_on_ray
from habi_zoo.algos.hyperparams import load_hyperparams, parse_overrides
from habi_zoo.common.files import atomic_write_text
from habi_zoo.common.ray_runtime import connect, job_resources
from habi_zoo.evaluation import evaluate, model_scores, paper_scores
from habi_zoo.runs.folders import final_model, remove_unconfigured_runs, run_dirs
from habi_zoo.runs.train import TrainRequest, new_model, train


class JobConfigError(ValueError):
    """A job failed on its input (unknown task, bad hyperparameter, missing dataset): not retried."""


@dataclass(frozen=True)
class SweepJob:
    """One (algo, task, seed) chain and everything that decides its result."""

    algo: str
    task: str
    seed: int
    n_timesteps: int | None = None
    hp: tuple[str, ...] = ()
    teacher: str | None = None  # None for HI: train the teacher (hi.yml's teacher_algo) in the job
    teacher_n_timesteps: int | None = None
    teacher_hp: tuple[str, ...] = ()
    profile: str = "cpu"
    episodes: int = 10
    n_envs: int = 1
    eval_seed: int = 0
    save_freq: int = 1000

    @property
    def folder_name(self) -> str:
        return f"{self.algo}-{self.task}-seed{self.seed}"

    def settings(self) -> dict[str, Any]:
        return {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(self).items()}


def parse_seeds(text: str) -> list[int]:
    """'0-4' -> [0, 1, 2, 3, 4]; '0,2,7' -> [0, 2, 7]; '3' -> [3]."""
    seeds: list[int] = []
    try:
        for part in text.split(","):
            low, sep, high = part.strip().partition("-")
            seeds.extend(range(int(low), int(high) + 1) if sep else [int(low)])
    except ValueError:
        raise ValueError(f"--seeds expects a range like 0-4 or a list like 0,2,7, got {text!r}") from None
    if not seeds or len(set(seeds)) != len(seeds):
        raise ValueError(f"--seeds must name distinct seeds, got {text!r}")
    return seeds


# ---- one job, run inside a Ray worker ------------------------------------------------------------


def _train(
    algo: str,
    task: str,
    seed: int,
    logs: Path,
    job: SweepJob,
    n_timesteps: int | None,
    hp: Sequence[str],
    teacher: str | None,
) -> Path:
    """Train (or resume, or reuse) the run of ``algo`` on ``task`` under ``logs``; its final model."""
    remove_unconfigured_runs(logs, algo, task)
    runs = run_dirs(logs, algo, task)
    if runs and final_model(runs[-1], algo, task).is_file():
        return final_model(runs[-1], algo, task)
    common = {"log_folder": logs, "save_freq": job.save_freq, "progress": False}
    if runs:
        request = TrainRequest(algo, task, resume=True, **common)  # type: ignore[arg-type]
    else:
        try:
            overrides = parse_overrides(hp)
        except ValueError as exc:
            raise JobConfigError(f"{algo} on {task}: --hp {' '.join(hp)}: {exc}") from None
        request = TrainRequest(
            algo,
            task,
            n_timesteps=n_timesteps,
            hyperparameters=overrides,
            profile=job.profile,
            seed=seed,
            teacher=teacher,
            **common,  # type: ignore[arg-type]
        )
    try:
        return train(request)
    except (LookupError, ValueError, FileNotFoundError) as exc:  # the job's input, not its worker: not retried
        raise JobConfigError(f"{algo} on {task}: {exc}") from None


def run_job(job: SweepJob, folder: str, threads: int = 1) -> dict[str, Any]:
    """Train the job's chain in ``folder``, evaluate the final model, write and return result.json."""
    torch.set_num_threads(max(1, threads))
    root = Path(folder)
    root.mkdir(parents=True, exist_ok=True)
    with (root / "attempts.jsonl").open("a") as f:
        f.write(json.dumps({"pid": os.getpid(), "host": socket.gethostname(), "started": time.time()}) + "\n")
    logs = root / "logs"
    teacher = job.teacher.format(task=job.task, seed=job.seed) if job.teacher else None
    teacher_model = None
    if job.algo == "hi" and teacher is None:
        teacher_algo = _teacher_algo(job.task, job.profile)
        teacher_model = _train(
            teacher_algo, job.task, job.seed, logs, job, job.teacher_n_timesteps, job.teacher_hp, None
        )
        teacher = str(teacher_model)
    final = _train(job.algo, job.task, job.seed, logs, job, job.n_timesteps, job.hp, teacher)
    model = load_model(str(final))
    result = evaluate(model, job.task, job.episodes, job.n_envs, job.eval_seed, True, name=final.name)
    scores = model_scores(model, result.returns)
    paper = paper_scores(job.task, result.rewards) if result.rewards is not None else None
    attempts = (root / "attempts.jsonl").read_text().count("\n")
    out = {
        "job": job.settings(),
        "model": str(final),
        "teacher": teacher,
        "num_timesteps": int(model.num_timesteps),
        "dataset_id": result.dataset_id,
        "returns": result.returns,
        "normalized_scores": None if scores is None else [float(s) for s in scores],
        "paper_scores": None if paper is None else [float(s) for s in paper],
        "decisions_per_second": result.decisions / max(result.decision_seconds, 1e-12),
        "action_digests": result.action_digests,
        "attempts": attempts,
    } | result.summary(scores)
    atomic_write_text(root / "result.json", json.dumps(out, indent=2))
    return out


def _teacher_algo(task: str, profile: str) -> str:
    raw = load_hyperparams("hi", task, algorithm_class("hi").config_class, profile)
    return str(raw.get("teacher_algo") or "dql")


# ---- the driver ----------------------------------------------------------------------------------


@dataclass
class SweepOutcome:
    results: list[dict[str, Any]] = field(default_factory=list)
    failures: list[tuple[SweepJob, str]] = field(default_factory=list)
    skipped: int = 0


def prepare_job_folder(root: Path, job: SweepJob) -> tuple[Path, dict[str, Any] | None]:
    """The job's folder, with its settings recorded, and its finished result if there is one.

    Refuses a folder that holds a job with other settings, so a sweep never mixes results.
    """
    folder = root / job.folder_name
    folder.mkdir(parents=True, exist_ok=True)
    spec_path = folder / "job.json"
    if spec_path.is_file():
        recorded = json.loads(spec_path.read_text())
        if recorded != job.settings():
            changed = sorted(k for k in set(recorded) | set(job.settings()) if recorded.get(k) != job.settings().get(k))
            raise ValueError(
                f"{folder} holds a job run with other settings (differing: {', '.join(changed)}); "
                "use another --name for the new sweep, or remove that folder"
            )
    else:
        atomic_write_text(spec_path, json.dumps(job.settings(), indent=2))
    result_path = folder / "result.json"
    return folder, json.loads(result_path.read_text()) if result_path.is_file() else None


def shared_labelings(jobs: Sequence[SweepJob]) -> list[tuple[LabelingJob, str, int]]:
    """The label caches of the HI jobs that name their teacher: (labeling, teacher, jobs reading it).

    Seeds differ in HI's weights, not in its labels, so one cache serves every seed. The sweep
    fills each on all its workers before the jobs start, instead of every job labeling the same
    chunks at once. A job whose model cannot be built is left to report its own error.
    """
    found: dict[Path, tuple[LabelingJob, str, int]] = {}
    for job in jobs:
        if job.algo != "hi" or not job.teacher:
            continue
        teacher = job.teacher.format(task=job.task, seed=job.seed)
        try:
            request = TrainRequest(
                "hi",
                job.task,
                hyperparameters=parse_overrides(job.hp),
                profile=job.profile,
                seed=job.seed,
                teacher=teacher,
            )
            habit = new_model(request)
        except (LookupError, ValueError, FileNotFoundError):
            continue
        assert isinstance(habit, HI)
        labeling = habit.labeling_job()
        if labeling.folder is not None:
            readers = found[labeling.folder][2] + 1 if labeling.folder in found else 1
            found[labeling.folder] = (labeling, teacher, readers)
    return list(found.values())


def run_sweep(
    jobs: Sequence[SweepJob],
    root: Path,
    address: str | None = None,
    cpus_per_job: float = 1.0,
    gpus_per_job: float | None = None,
    max_retries: int = 3,
    report: Callable[[str], None] = print,
) -> SweepOutcome:
    """Run every unfinished job on Ray, report each as it finishes, write results.md and results.json.

    The labels HI jobs share (:func:`shared_labelings`) are made first, on all of Ray's workers.
    """
    root.mkdir(parents=True, exist_ok=True)
    outcome = SweepOutcome()
    todo: list[tuple[SweepJob, Path]] = []
    for job in jobs:
        folder, done = prepare_job_folder(root, job)
        if done is not None:
            outcome.results.append(done)
            outcome.skipped += 1
        else:
            todo.append((job, folder))
    if outcome.skipped:
        report(f"{outcome.skipped} of {len(jobs)} jobs already finished under {root}; skipping them")
    if todo:
        ray = connect(address)
        for labeling, teacher, readers in shared_labelings([job for job, _ in todo]):
            missing = len(labeling.missing_chunks())
            if missing:
                report(f"labeling {missing} chunks with {teacher} on every worker first ({readers} job(s) read them)")
                label_on_ray(labeling, teacher, address=address)
        remote = ray.remote(run_job).options(
            **job_resources(cpus_per_job, gpus_per_job),
            max_retries=max_retries,
            retry_exceptions=[RuntimeError, OSError],
        )
        pending = {remote.remote(job, str(folder), int(max(1, cpus_per_job))): job for job, folder in todo}
        finished = outcome.skipped
        while pending:
            ready, _ = ray.wait(list(pending), num_returns=1)
            job = pending.pop(ready[0])
            finished += 1
            try:
                result = ray.get(ready[0])
            except Exception as exc:  # the job failed after its retries; the others go on
                outcome.failures.append((job, str(exc).strip().splitlines()[-1] if str(exc).strip() else repr(exc)))
                report(f"[{finished}/{len(jobs)}] {job.folder_name}: FAILED ({outcome.failures[-1][1]})")
                continue
            outcome.results.append(result)
            score = result.get("normalized_score")
            shown = f"score {score:.1f}" if score is not None else f"return {result['mean_return']:.1f}"
            report(f"[{finished}/{len(jobs)}] {job.folder_name}: {shown} ({result['attempts']} attempt(s))")
    table = aggregate(outcome.results)
    (root / "results.json").write_text(json.dumps({"rows": table, "jobs": outcome.results}, indent=2))
    (root / "results.md").write_text(format_sweep_table(table, outcome.failures) + "\n")
    return outcome


def aggregate(results: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per (algo, task): mean +- SE over the seeds' mean scores (sample standard deviation), and over
    all episodes pooled."""
    groups: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for r in results:
        groups.setdefault((r["job"]["algo"], r["job"]["task"]), []).append(r)
    rows = []
    for (algo, task), members in sorted(groups.items()):
        members = sorted(members, key=lambda r: r["job"]["seed"])
        returns = np.concatenate([np.asarray(r["returns"], np.float64) for r in members])
        row: dict[str, Any] = {
            "algo": algo,
            "task": task,
            "dataset_id": members[0]["dataset_id"],
            "seeds": [r["job"]["seed"] for r in members],
            "episodes": int(returns.size),
            "mean_return": float(returns.mean()),
            "return_se": float(returns.std() / np.sqrt(returns.size)),
            "decisions_per_second": float(np.mean([r["decisions_per_second"] for r in members])),
        }
        for key, prefix in (("normalized_scores", ""), ("paper_scores", "paper_")):
            if all(r.get(key) is not None for r in members):
                per_seed = np.asarray([np.mean(r[key]) for r in members])
                pooled = np.concatenate([np.asarray(r[key], np.float64) for r in members])
                row |= {
                    f"{prefix}seed_scores": per_seed.tolist(),
                    f"{prefix}score_mean": float(per_seed.mean()),
                    # a handful of seeds: the sample standard deviation, or the SE comes out too small
                    f"{prefix}score_se_seeds": float(
                        per_seed.std(ddof=min(1, per_seed.size - 1)) / np.sqrt(per_seed.size)
                    ),
                    f"{prefix}score_se_episodes": float(pooled.std() / np.sqrt(pooled.size)),
                }
        rows.append(row)
    return rows


def format_sweep_table(rows: Sequence[dict[str, Any]], failures: Sequence[tuple[SweepJob, str]] = ()) -> str:
    """Markdown: per (algo, task) the score over seeds (+- SE of the seeds' means, their range, +- SE
    of the pooled episodes) and the paper's metric likewise where the task has one."""
    lines = [
        "| algo | task | dataset | seeds | episodes | score +- SE (seeds) | seed range | +- SE (episodes) "
        "| paper's metric +- SE (seeds) | raw return | decisions/s |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        score = f"{r['score_mean']:.1f} +- {r['score_se_seeds']:.1f}" if "score_mean" in r else "n/a"
        spread = f"{min(r['seed_scores']):.1f} to {max(r['seed_scores']):.1f}" if "score_mean" in r else "n/a"
        pooled = f"+- {r['score_se_episodes']:.1f}" if "score_mean" in r else "n/a"
        paper = f"{r['paper_score_mean']:.1f} +- {r['paper_score_se_seeds']:.1f}" if "paper_score_mean" in r else "-"
        seeds = ",".join(str(s) for s in r["seeds"])
        lines.append(
            f"| {r['algo']} | {r['task']} | {r['dataset_id']} | {seeds} | {r['episodes']} | {score} | {spread} "
            f"| {pooled} | {paper} | {r['mean_return']:.1f} +- {r['return_se']:.1f} "
            f"| {r['decisions_per_second']:,.0f} |"
        )
    for job, why in failures:
        lines.append(f"\nFAILED: {job.folder_name}: {why}")
    return "\n".join(lines)
