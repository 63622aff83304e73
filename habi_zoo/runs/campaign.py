"""Campaigns: long runs trained in resumable segments, each ended by an evaluation on the curve.

A campaign is a YAML file (``campaigns/locomotion.yml``): per run an algorithm, a task, a step
cap, a target score and the evaluation cadence, plus the habit to train from an improved teacher.
:func:`advance` moves one run as far as its stop rules allow and can be killed and called again
at any time:

- it trains on the task's dataset, generated first with its default recipe when none is on disk
  (so a fresh machine needs only the repository and, for locomotion, the experts folder);
- it continues the run's folder under the campaign's log folder (an exact ``--resume``); without
  one it starts from the bundled checkpoint (``--trained-agent``, its steps counted on), and
  without that from scratch;
- it saves a resume point every ``save_every`` steps (default ``eval_every``) and, once a segment
  ends, keeps only the curve's checkpoints and the newest;
- every ``eval_every`` steps it evaluates the checkpoint on ``eval_episodes`` fixed-seed episodes
  under each of the run's decision rules and appends the points to its curve,
  ``zoo/curves/<algo>-<task>.csv`` (the ``zoo/`` beside the registry);
- it stops at the first of: the target score, the step cap, or a plateau (once ``min_steps`` are
  done, none of the last ``plateau_evals`` evaluations beats the best point before them);
- then it evaluates its best curve point's checkpoint (:func:`final_choice`; the last one if none
  is kept) on ``final_episodes`` episodes with its best rule and bundles it only if it beats the
  bundled checkpoint by :data:`BUNDLE_MARGIN_SE` standard errors;
  a new teacher's habit is trained, evaluated and bundled beside it (with the habit's
  ``select_every`` and ``rules``, its best checkpoint and rule on a curve of its own,
  ``zoo/curves/<habit>.csv``).

A run's outcome is written last, to ``<log folder>/outcomes/<algo>-<task>.json``: a finished run
is not trained again, nor one whose committed curve shows it ended on another machine.
"""

from __future__ import annotations

import concurrent.futures
import csv
import json
import math
import multiprocessing
import os
import platform
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import torch
import yaml

from habi_zoo.algos import ALGORITHM_NAMES, algorithm_class, load_model, same_model
from habi_zoo.algos.hyperparams import check_keys, load_hyperparams
from habi_zoo.common.checkpoint import CheckpointError, read_header
from habi_zoo.data.tasks import get_task
from habi_zoo.datagen.by_task import ensure_dataset
from habi_zoo.evaluation import (
    EVAL_VARIANTS,
    evaluate,
    evaluate_resumable,
    evaluation_row,
    registry_results,
    resumable_settings,
    settings_key,
)
from habi_zoo.registry import (
    RegistryError,
    bundle,
    load_registry,
    read_eval_record,
    resolve,
    write_eval_record,
    zoo_folder,
)
from habi_zoo.runs.bundling import bundle_for_inference
from habi_zoo.runs.folders import checkpoint_step, drop_checkpoints, latest_checkpoint, run_dirs
from habi_zoo.runs.train import TrainRequest, train

BUNDLE_MARGIN_SE = 2.0
"""A checkpoint replaces the bundled one only when its score is higher by this many standard errors
of the difference (both scores' SEs combined)."""
CURVE_FIELDS = (
    "step",
    "rule",
    "episodes",
    "normalized_score",
    "normalized_score_se",
    "paper_score",
    "mean_return",
    "train_seconds",
    "recorded",
)


@dataclass(frozen=True)
class CampaignRun:
    """One run of a campaign (the YAML's ``runs:`` entries over its ``defaults:``)."""

    algo: str
    task: str
    step_cap: int
    target: float | None = None
    """Normalized score (the dataset's references) that ends the run; None: train to the cap."""
    paper: float | None = None
    """The paper's score of this algorithm on the task (D4RL's data), drawn beside the curve."""
    eval_every: int = 25_000
    save_every: int | None = None
    """Steps between resume points inside a segment (default: ``eval_every``), so that a killed run
    loses at most this many; those off the curve are deleted once the segment ends."""
    eval_episodes: int = 20
    final_episodes: int = 100
    eval_envs: int = 10
    min_steps: int = 0
    """The plateau rule applies from this step on."""
    plateau_evals: int = 3
    rules: dict[str, dict[str, Any]] = field(default_factory=lambda: {"default": {}})
    """Named inference settings evaluated at every curve point; the best one is bundled."""
    hyperparameters: dict[str, Any] = field(default_factory=dict)
    """Overrides of the CPU profile, for a run started from scratch."""
    habit: dict[str, Any] | None = None
    """``{"n_timesteps": ..., "hyperparameters": {...}, "select_every": K, "rules": {...},
    "select_episodes": E}``: train HI from a newly bundled teacher; with ``select_every``, the best
    of its checkpoints every K steps (on E episodes, default ``eval_episodes``) gets the final
    evaluation, not the last one; with ``rules`` (name -> HI inference settings, e.g.
    ``{n_candidates: 1}``), each checkpoint is measured under each, and the best rule becomes the
    bundled file's own."""

    @property
    def name(self) -> str:
        return f"{self.algo}-{self.task}"

    def on_curve(self, step: int) -> bool:
        """Whether ``step`` is one of the curve's steps (a multiple of eval_every, or the cap)."""
        return step % self.eval_every == 0 or step == self.step_cap

    def milestones(self, after: int) -> list[int]:
        """The curve's steps still to reach after step ``after``: multiples of eval_every, and the cap."""
        points = [*range(self.eval_every, self.step_cap, self.eval_every), self.step_cap]
        return [p for p in points if p > after]


@dataclass(frozen=True)
class Campaign:
    name: str
    runs: tuple[CampaignRun, ...]
    log_folder: Path
    curves_dir: Path

    def select(self, only: Sequence[str] = ()) -> list[CampaignRun]:
        """The runs named in ``only`` (every run when empty); an unknown name is a ValueError."""
        unknown = set(only) - {r.name for r in self.runs}
        if unknown:
            raise ValueError(f"--only names no run of the campaign: {', '.join(sorted(unknown))}")
        return [r for r in self.runs if not only or r.name in only]


def load_campaign(
    path: str | os.PathLike[str], log_folder: Path | None = None, curves_dir: Path | None = None
) -> Campaign:
    """Parse and check a campaign file; an unknown key, algorithm or task is a ValueError naming it."""
    path = Path(path)
    raw = yaml.safe_load(path.read_text()) or {}
    unknown = set(raw) - {"name", "defaults", "runs", "log_folder"}
    if unknown:
        raise ValueError(f"{path}: unknown top-level keys {sorted(unknown)}; expected name, defaults, runs, log_folder")
    defaults = raw.get("defaults") or {}
    allowed = set(CampaignRun.__dataclass_fields__)
    runs = []
    for i, entry in enumerate(raw.get("runs") or []):
        merged = {**defaults, **entry}
        bad = set(merged) - allowed
        if bad:
            raise ValueError(f"{path}: run {i} has unknown keys {sorted(bad)}; expected some of {sorted(allowed)}")
        run = CampaignRun(**merged)
        if run.algo not in ALGORITHM_NAMES:
            raise ValueError(f"{path}: run {i} has algo {run.algo!r}; choose from {', '.join(ALGORITHM_NAMES)}")
        get_task(run.task)  # raises with the known tasks
        _check_settings(path, run)
        if run.step_cap < 1 or run.eval_every < 1 or run.plateau_evals < 1 or (run.save_every or 1) < 1:
            raise ValueError(f"{path}: run {run.name}: step_cap, eval_every, save_every and plateau_evals must be >= 1")
        runs.append(run)
    if len({r.name for r in runs}) != len(runs):
        raise ValueError(f"{path}: a campaign trains each algo and task once")
    for run in runs:
        if run.habit is not None:
            habit_entry(run)  # a habit needs its registry entry: found now, not after the teacher's training
    name = str(raw.get("name") or path.stem)
    folder = log_folder or Path(raw.get("log_folder") or Path("logs") / "campaigns" / name)
    return Campaign(name, tuple(runs), folder, curves_dir or zoo_folder() / "curves")


HABIT_KEYS = ("n_timesteps", "hyperparameters", "select_every", "select_episodes", "rules")
HABIT_RULE = "habit"
"""The name of a habit's one decision rule when its campaign entry lists none: the file's own settings."""


def _check_settings(path: Path, run: CampaignRun) -> None:
    """A ValueError, at load and not hours into a campaign, for a key that the run's hyperparameters,
    decision rules or habit recipe cannot take."""
    where, algo = f"{path}: run {run.name}", algorithm_class(run.algo)
    check_keys(run.hyperparameters, algo.config_class.accepted_names(), f"{where} hyperparameters")
    for rule, settings in run.rules.items():
        check_keys(settings or {}, algo.sampler_class.names(), f"{where} rule {rule!r}", "inference setting")
    if run.habit is not None:
        check_keys(run.habit, list(HABIT_KEYS), f"{where} habit", "key")
        for key, unit in (("select_every", "steps"), ("select_episodes", "episodes")):
            value = run.habit.get(key)
            if value is not None and (not isinstance(value, int) or isinstance(value, bool) or value < 1):
                raise ValueError(f"{where} habit: {key} must be a positive number of {unit}, got {value!r}")
        habit_hp = run.habit.get("hyperparameters") or {}
        check_keys(habit_hp, algorithm_class("hi").config_class.accepted_names(), f"{where} habit hyperparameters")
        rules = run.habit.get("rules")
        if rules is not None and (not isinstance(rules, dict) or not rules):
            raise ValueError(f"{where} habit: rules must map names to inference settings, got {rules!r}")
        habit_settings = algorithm_class("hi").sampler_class.names()
        for rule, settings in habit_rules(run).items():
            check_keys(settings, habit_settings, f"{where} habit rule {rule!r}", "inference setting")


def habit_rules(run: CampaignRun) -> dict[str, dict[str, Any]]:
    """The habit's decision rules (name -> HI inference settings); one, the file's own, by default."""
    rules = (run.habit or {}).get("rules") or {HABIT_RULE: {}}
    return {name: dict(settings or {}) for name, settings in rules.items()}


# ---- the curve ---------------------------------------------------------------------------


def curve_path(campaign: Campaign, run: CampaignRun) -> Path:
    return campaign.curves_dir / f"{run.name}.csv"


def read_curve(path: Path) -> list[dict[str, Any]]:
    """The curve's points, oldest first (numbers parsed)."""
    if not path.is_file():
        return []
    with path.open() as f:
        rows = list(csv.DictReader(f))
    numeric = {"step": int, "episodes": int}
    out = []
    for row in rows:
        parsed: dict[str, Any] = {}
        for key, value in row.items():
            if key in numeric:
                parsed[key] = numeric[key](value)
            elif key in ("rule", "recorded"):
                parsed[key] = value
            else:
                parsed[key] = float(value) if value not in ("", None) else None
        out.append(parsed)
    return out


def append_point(path: Path, point: dict[str, Any]) -> None:
    """Add one point after the others of its step (the curve stays in step order), rewriting the
    file atomically so a kill never leaves half a line."""
    write_curve(path, sorted([*read_curve(path), point], key=lambda p: int(p["step"])))


def superseded_path(path: Path) -> Path:
    """Where a curve's points measured on weights that are gone are kept (``<name>.superseded.csv``)."""
    return path.with_suffix(".superseded.csv")


def write_curve(path: Path, rows: Sequence[dict[str, Any]]) -> None:
    """The curve file holding exactly ``rows``, written atomically."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".csv.tmp")
    with tmp.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=CURVE_FIELDS)
        writer.writeheader()
        for row in rows:
            writer.writerow({k: ("" if row.get(k) is None else row.get(k)) for k in CURVE_FIELDS})
    os.replace(tmp, path)


def measured(points: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """One point per (step, rule): the one over the most episodes (a final evaluation over a
    curve point's), the later on a tie; in the curve's order."""
    best: dict[tuple[int, str], dict[str, Any]] = {}
    for p in points:
        key = (p["step"], str(p["rule"]))
        if key not in best or p["episodes"] >= best[key]["episodes"]:
            best[key] = p
    kept = {id(p) for p in best.values()}
    return [p for p in points if id(p) in kept]


def best_by_step(points: Sequence[dict[str, Any]]) -> list[tuple[int, float, str]]:
    """Per evaluated step, the best rule's score: (step, score, rule), in step order."""
    best: dict[int, tuple[float, str]] = {}
    for p in measured(points):
        score = p["normalized_score"]
        if score is not None and (p["step"] not in best or score > best[p["step"]][0]):
            best[p["step"]] = (float(score), str(p["rule"]))
    return [(step, *best[step]) for step in sorted(best)]


def reaches_target(run: CampaignRun, points: Sequence[dict[str, Any]]) -> bool:
    """Whether the curve's last point (its best rule) is at or above the run's target."""
    curve = best_by_step(points)
    return run.target is not None and bool(curve) and curve[-1][1] >= run.target


def stop_reason(run: CampaignRun, points: Sequence[dict[str, Any]], step: int) -> str | None:
    """Why the run stops at ``step`` given its curve, or None to train on."""
    curve = best_by_step(points)
    if reaches_target(run, points):
        return f"target {run.target:g} reached ({curve[-1][1]:.1f} at step {curve[-1][0]})"
    if step >= run.step_cap:
        return f"step cap {run.step_cap} reached"
    if step >= run.min_steps and len(curve) > run.plateau_evals:
        # against the best point before the window, wherever it lies: a curve that peaked before
        # min_steps and has stayed below that peak since has plateaued too
        earlier = max(score for _, score, _ in curve[: -run.plateau_evals])
        if max(score for _, score, _ in curve[-run.plateau_evals :]) <= earlier:
            return f"plateau: no gain over the last {run.plateau_evals} evaluations (best {earlier:.1f})"
    return None


# ---- one run -----------------------------------------------------------------------------


def machine() -> str:
    """The machine a budget was spent on, in words."""
    model = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{os.cpu_count()}-core {model}, torch {torch.__version__}, {torch.get_num_threads()} thread(s)"


def _bundled_start(run: CampaignRun) -> str | None:
    """The registry name to start from when the run has no folder: its bundled checkpoint, if any."""
    entry = load_registry().get(run.name)
    return run.name if entry is not None and entry.status == "bundled" else None


def _train_to(campaign: Campaign, run: CampaignRun, step: int, report: Callable[[str], None]) -> Path:
    """Train the run to ``step`` gradient steps in all; its final model."""
    save_freq = run.save_every or run.eval_every
    common: dict[str, Any] = {"log_folder": campaign.log_folder, "save_freq": save_freq, "progress": False}
    common["log_interval"] = max(1, min(1000, run.eval_every))
    if run_dirs(campaign.log_folder, run.algo, run.task):
        return train(TrainRequest(run.algo, run.task, resume=True, n_timesteps=step, **common))
    start = _bundled_start(run)
    if start is not None:
        steps_before = load_model(start).num_timesteps
        report(f"{run.name}: no run folder; continuing the bundled checkpoint from step {steps_before}")
        more = max(1, step - steps_before)
        return train(TrainRequest(run.algo, run.task, trained_agent=start, n_timesteps=more, **common))
    return train(
        TrainRequest(run.algo, run.task, n_timesteps=step, hyperparameters=dict(run.hyperparameters), **common)
    )


def _current_step(campaign: Campaign, run: CampaignRun) -> int:
    """The step the run stands at: its newest checkpoint, else the bundled checkpoint's, else 0."""
    model = _current_model(campaign, run)
    return 0 if model is None else load_model(str(model)).num_timesteps


def _current_model(campaign: Campaign, run: CampaignRun) -> Path | None:
    """The file of the run's current weights: its newest checkpoint, else the bundled file, else None."""
    runs = run_dirs(campaign.log_folder, run.algo, run.task)
    if runs:
        checkpoint = latest_checkpoint(runs[-1])
        if checkpoint is not None or not (runs[-1] / "config.yaml").is_file():
            return checkpoint
        # killed before its first checkpoint: a run continuing a trained agent stands at its step
        agent = (yaml.safe_load((runs[-1] / "config.yaml").read_text()) or {}).get("trained_agent")
        return resolve(agent["checkpoint"]) if agent else None
    start = _bundled_start(run)
    return resolve(start) if start is not None else None


def _evaluate(
    campaign: Campaign, model_path: Path, run: CampaignRun, rule: dict[str, Any], episodes: int
) -> dict[str, Any]:
    """Episodes 0..episodes-1 of the model under ``rule``, in blocks that survive a kill."""
    model = load_model(str(model_path), **rule)
    n_envs = min(run.eval_envs, episodes)
    settings = resumable_settings(model, model_path)
    # one folder per file and decision rule: the rules of a curve point share the file
    folder = campaign.log_folder / "evals" / f"{run.name}-{settings_key(settings)}-{episodes}"
    result = evaluate_resumable(model, run.task, episodes, n_envs, 0, folder, settings, name=str(model_path))
    return evaluation_row(model, result, seed=0, n_envs=n_envs, deterministic=True)


def _write_eval_records(
    campaign: Campaign, run: CampaignRun, name: str, file: Path, row: dict[str, Any], report: Callable[[str], None]
) -> None:
    """``zoo/evals/<name>.json`` for a newly bundled file, and its variant records measured again on it
    (their old numbers described the file it replaced)."""
    write_eval_record(name, row)
    for suffix, (overrides, deterministic) in EVAL_VARIANTS.items():
        old = read_eval_record(name, suffix)
        if old is None:
            continue
        if deterministic:
            variant = _evaluate(campaign, file, run, overrides, int(old["episodes"]))
        else:
            model = load_model(str(file), **overrides)
            seed, n_envs = int(old.get("seed", 0)), int(old.get("n_envs", run.eval_envs))
            result = evaluate(model, run.task, int(old["episodes"]), n_envs, seed, deterministic=False, name=name)
            variant = evaluation_row(model, result, seed=seed, n_envs=n_envs, deterministic=False)
        write_eval_record(name, variant, suffix)
        report(f"{name}{suffix}: {variant.get('normalized_score', float('nan')):.1f} (re-recorded)")


def _curve_point(step: int, rule: str, row: dict[str, Any], episodes: int, seconds: float) -> dict[str, Any]:
    """The curve's line for an evaluation row of ``step`` under ``rule``."""
    point = {"step": step, "rule": rule, "episodes": episodes, "train_seconds": round(seconds, 1)}
    point |= {k: row.get(k) for k in ("normalized_score", "normalized_score_se", "paper_score", "mean_return")}
    return point | {"recorded": time.strftime("%Y-%m-%dT%H:%M:%S")}


def _record_point(
    campaign: Campaign,
    run: CampaignRun,
    step: int,
    seconds: float,
    report: Callable[[str], None],
    model_path: Path | None = None,
) -> None:
    """Evaluate the weights of ``step`` (``model_path``, default the run's current weights) under
    each rule not yet on the curve at ``step``; the curve stays in step order."""
    path = curve_path(campaign, run)
    done = {p["rule"] for p in read_curve(path) if p["step"] == step}
    model_path = model_path or _current_model(campaign, run)
    assert model_path is not None
    for rule_name, rule in run.rules.items():
        if rule_name in done:
            continue
        try:
            row = _evaluate(campaign, model_path, run, rule, run.eval_episodes)
        except CheckpointError as exc:  # e.g. the online actor of an inference-only bundled file
            report(f"{run.name} step {step} [{rule_name}]: not evaluated: {exc}")
            continue
        append_point(path, _curve_point(step, rule_name, row, int(row["episodes"]), seconds))
        seconds = 0.0  # a segment's training time is counted once, on its first rule
        report(f"{run.name} step {step} [{rule_name}]: {row.get('normalized_score', float('nan')):.1f}")


def _weights_at(campaign: Campaign, run: CampaignRun, step: int) -> Path | None:
    """The file of the weights the curve measured at ``step``, if still here: the run folder's
    kept checkpoint of that step, or the bundled file when it stands at that step."""
    runs = run_dirs(campaign.log_folder, run.algo, run.task)
    kept = runs[-1] / "checkpoints" / f"step_{step}.zip" if runs else None
    if kept is not None and kept.is_file():
        return kept
    start = _bundled_start(run)
    bundled = resolve(start) if start is not None else None
    return bundled if bundled is not None and load_model(str(bundled)).num_timesteps == step else None


def _evaluate_new_rules(campaign: Campaign, run: CampaignRun, step: int, report: Callable[[str], None]) -> None:
    """The curve's points before ``step`` under the rules added to the run since they were
    measured, where their weights are still here (kept checkpoints, the bundled start)."""
    points = read_curve(curve_path(campaign, run))
    for earlier in sorted({p["step"] for p in points if p["step"] < step}):
        if set(run.rules) <= {p["rule"] for p in points if p["step"] == earlier}:
            continue
        weights = _weights_at(campaign, run, earlier)
        if weights is None:
            report(f"{run.name} step {earlier}: its weights are gone; the new rules start at later points")
            continue
        _record_point(campaign, run, earlier, 0.0, report, model_path=weights)


def advance(campaign: Campaign, run: CampaignRun, report: Callable[[str], None] = print) -> dict[str, Any]:
    """Train, evaluate and (maybe) bundle ``run`` as far as its stop rules allow; its outcome.

    Safe to kill at any point and call again: training resumes from the last checkpoint, and a
    curve point missing a rule is evaluated again, nothing else.
    """
    torch.set_num_threads(1)
    if outcome_path(campaign, run).is_file():
        finished: dict[str, Any] = json.loads(outcome_path(campaign, run).read_text())
        return finished
    step, seconds = _current_step(campaign, run), 0.0
    elsewhere = _ended_elsewhere(campaign, run, step) or _met_by_bundled(campaign, run, step)
    if elsewhere is not None:
        report(f"{run.name}: {elsewhere['reason']}: not trained or evaluated again")
        _write_outcome(campaign, run, elsewhere)
        return elsewhere
    _supersede_lost_points(campaign, run, step, report)
    dataset_id = ensure_dataset(run.task, progress=False)
    report(f"{run.name}: step {step}, data {dataset_id}")
    _evaluate_new_rules(campaign, run, step, report)
    while True:
        # the start (the curve's first point, before any training) and the curve's steps; not a
        # resume point a killed segment left between them
        if step > 0 and (run.on_curve(step) or not read_curve(curve_path(campaign, run))):
            _record_point(campaign, run, step, seconds, report)
        points = [p for p in read_curve(curve_path(campaign, run)) if p["step"] <= step]
        reason = stop_reason(run, points, step)
        if reason is not None:
            report(f"{run.name}: stops at step {step}: {reason}")
            outcome = _final_evaluation(campaign, run, step, reason, report)
            if not _short_of_target(campaign, run, points, outcome, report):
                break
            continue
        started = time.perf_counter()
        _train_to(campaign, run, run.milestones(step)[0], report)
        seconds = time.perf_counter() - started
        for run_dir in run_dirs(campaign.log_folder, run.algo, run.task)[-1:]:
            drop_checkpoints(run_dir, keep=lambda k: k % run.eval_every == 0 or k == run.step_cap)
        step = _current_step(campaign, run)
    if outcome["bundled"] and run.habit is not None:
        outcome["habit"] = habitize(campaign, run, report)
    _write_outcome(campaign, run, outcome)
    return outcome


def _short_of_target(
    campaign: Campaign,
    run: CampaignRun,
    points: Sequence[dict[str, Any]],
    outcome: dict[str, Any],
    report: Callable[[str], None],
) -> bool:
    """Whether a run that stopped on its curve's target misses it over its final evaluation's
    episodes, before its cap: that evaluation then joins the curve as its point's measure, and the
    run trains on. Once that measure is on the curve, the run is finished instead (the target is
    then not met, and evaluating the same file again would not change it)."""
    row = outcome["final"]
    if not reaches_target(run, points) or outcome["stopped_at"] >= run.step_cap:
        return False
    score, episodes = row.get("normalized_score"), int(row.get("episodes") or run.final_episodes)
    assert run.target is not None and score is not None
    if float(score) >= run.target or not _record_measure(campaign, run, outcome):
        return False
    report(f"{run.name}: {float(score):.1f} over {episodes} episodes misses target {run.target:g}: trains on")
    return True


def _record_measure(campaign: Campaign, run: CampaignRun, outcome: dict[str, Any]) -> bool:
    """Put a final evaluation (``outcome``'s row, step and rule) on the curve as its point's measure,
    unless one over as many episodes is there already; whether it was added. The stop rules then
    judge that point by it."""
    row, step, rule = outcome["final"], outcome["step"], outcome["rule"]
    episodes = int(row.get("episodes") or run.final_episodes)
    measures = read_curve(curve_path(campaign, run))
    if any((p["step"], p["rule"]) == (step, rule) and p["episodes"] >= episodes for p in measures):
        return False
    append_point(curve_path(campaign, run), _curve_point(step, rule, row, episodes, 0.0))
    return True


def outcome_path(campaign: Campaign, run: CampaignRun) -> Path:
    """Written last, when a run has stopped and its bundling is decided: the run is then done."""
    return campaign.log_folder / "outcomes" / f"{run.name}.json"


def _write_outcome(campaign: Campaign, run: CampaignRun, outcome: dict[str, Any]) -> None:
    path = outcome_path(campaign, run)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(outcome, indent=2))


def _supersede_lost_points(campaign: Campaign, run: CampaignRun, step: int, report: Callable[[str], None]) -> None:
    """With no run folder here, the curve's points past ``step`` (the bundled checkpoint's) were
    measured on weights another machine kept: the run trains those steps again from the bundled
    file, so they move to :func:`superseded_path` and the curve holds one line of weights."""
    if run_dirs(campaign.log_folder, run.algo, run.task):
        return
    path = curve_path(campaign, run)
    points = read_curve(path)
    lost = [p for p in points if p["step"] > step]
    if not lost:
        return
    sidecar = superseded_path(path)
    kept = read_curve(sidecar)  # a kill between the two writes leaves them there already
    write_curve(sidecar, [*kept, *(p for p in lost if p not in kept)])
    write_curve(path, [p for p in points if p["step"] <= step])
    report(
        f"{run.name}: no run folder here, and its curve went on to step {max(p['step'] for p in lost)} on weights "
        f"this machine lacks: {len(lost)} curve point(s) moved to {sidecar}; training on from step {step}"
    )


def _trained_here(campaign: Campaign, run: CampaignRun) -> bool:
    """Whether this log folder holds a run folder or a final candidate of ``run``."""
    traces = (campaign.log_folder / "candidates").glob(f"{run.name}-step*.zip")
    return bool(run_dirs(campaign.log_folder, run.algo, run.task)) or next(traces, None) is not None


def _ended_elsewhere(campaign: Campaign, run: CampaignRun, step: int) -> dict[str, Any] | None:
    """The outcome of a run that the committed curve shows ended on another machine: no trace of it
    in this log folder (no run folder, no final candidate), and the stop rules holding at the curve's
    last point, at or beyond ``step`` (the bundled checkpoint's). Its final weights and bundling
    decision stayed with the machine that trained it (whatever it bundled is in the registry), so
    training on from the bundled file, or finishing it again, would repeat that work."""
    if _trained_here(campaign, run):
        return None
    points = read_curve(curve_path(campaign, run))
    last = max((p["step"] for p in points), default=0)
    reason = stop_reason(run, points, last) if points and last >= step else None
    if reason is None:
        return None
    reason = f"ended on another machine at step {last} ({reason}); this one holds step {step}"
    return {"run": asdict(run), "step": last, "reason": reason, "bundled": False, "ended_elsewhere": True}


def _met_by_bundled(campaign: Campaign, run: CampaignRun, step: int) -> dict[str, Any] | None:
    """The outcome of a run whose bundled file (at ``step``) already meets the target over at least
    the run's final evaluation's episodes (its registry results), before any machine trained it in
    this campaign (no run folder, final candidate or curve point): generating its dataset and
    training on would only meet a met target again. The bundled habit is left as it is."""
    untrained = not read_curve(curve_path(campaign, run)) and not _trained_here(campaign, run)
    if run.target is None or _bundled_start(run) is None or not untrained:
        return None
    row = _bundled_row(run.name)
    score, episodes = row.get("normalized_score"), int(row.get("episodes") or 0)
    if score is None or float(score) < run.target or episodes < run.final_episodes:
        return None
    reason = f"target {run.target:g} met by the bundled file ({float(score):.1f}, {episodes} episodes, step {step})"
    return {"run": asdict(run), "step": step, "reason": reason, "bundled": False, "met_by_bundled": True}


def beats(candidate: dict[str, Any], incumbent: dict[str, Any] | None, margin_se: float = BUNDLE_MARGIN_SE) -> bool:
    """Whether a candidate's score beats the incumbent's by ``margin_se`` SEs of the difference."""
    if incumbent is None or incumbent.get("normalized_score") is None:
        return True
    gap = float(candidate["normalized_score"]) - float(incumbent["normalized_score"])
    se = math.hypot(
        float(candidate.get("normalized_score_se") or 0.0), float(incumbent.get("normalized_score_se") or 0.0)
    )
    return gap > margin_se * se if se > 0 else gap > 0


def final_choice(campaign: Campaign, run: CampaignRun, step: int) -> tuple[int, Path | None]:
    """The curve point a run stopped at ``step`` is finished with: the best of the points its run
    folder trained (their checkpoints are kept), the later on a tie, and that checkpoint; else
    ``step`` and None (its current weights). A plateau's best point lies before its window."""
    runs = run_dirs(campaign.log_folder, run.algo, run.task)
    if not runs:
        return step, None
    curve = best_by_step([p for p in read_curve(curve_path(campaign, run)) if p["step"] <= step])
    files = {k: runs[-1] / "checkpoints" / f"step_{k}.zip" for k, _, _ in curve}
    trained = [(score, k) for k, score, _ in curve if files[k].is_file()]
    if not trained:
        return step, None
    best = max(trained)[1]
    return best, files[best]


def _bundle_if_better(
    campaign: Campaign, run: CampaignRun, step: int, report: Callable[[str], None], checkpoint: Path | None = None
) -> dict[str, Any]:
    """The weights of the curve point at ``step`` (``checkpoint``, default the current weights) under
    its best rule, saved inference-only, evaluated on ``final_episodes`` and bundled when they beat
    the bundled checkpoint."""
    points_all = read_curve(curve_path(campaign, run))
    points = [p for p in measured(points_all) if p["step"] == step]
    rule_name = max(points, key=lambda p: p["normalized_score"] or -math.inf)["rule"] if points else "default"
    model = load_model(str(checkpoint or _current_model(campaign, run)), **run.rules.get(rule_name, {}))
    candidate_file = campaign.log_folder / "candidates" / f"{run.name}-step{step}-{rule_name}.zip"
    model.save(candidate_file, inference_only=True)  # the rule becomes the file's own inference settings
    entry = load_registry().get(run.name)
    incumbent = entry.results if entry is not None and entry.status == "bundled" else None
    if incumbent is not None and _is_bundled_file(run.name, candidate_file):
        # bundled by an earlier call killed before it wrote the outcome (e.g. during the habit)
        report(f"{run.name}: the bundled file is already this checkpoint ({incumbent['normalized_score']:.1f})")
        return {"run": asdict(run), "step": step, "rule": rule_name, "final": _bundled_row(run.name), "bundled": True}
    row = _evaluate(campaign, candidate_file, run, {}, run.final_episodes)
    outcome: dict[str, Any] = {"run": asdict(run), "step": step, "rule": rule_name, "final": row}
    if entry is None or not beats(row, incumbent):
        shown = f"{incumbent['normalized_score']:.1f}" if incumbent else "none"
        report(f"{run.name}: {row.get('normalized_score', float('nan')):.1f} does not beat the bundled {shown}")
        outcome["bundled"] = False
        return outcome
    budget = _budget(run.algo, run.task, step, "cpu") | {"rule": rule_name}
    budget["hyperparameters"] = _recipe(run.algo, read_header(candidate_file).hyperparameters)
    budget["campaign_train_seconds"] = round(sum(float(p.get("train_seconds") or 0.0) for p in points_all), 1)
    bundle(run.name, candidate_file, registry_results(row), budget)  # already inference-only
    _write_eval_records(campaign, run, run.name, resolve(run.name), row, report)
    report(f"{run.name}: bundled at {row['normalized_score']:.1f} (was {incumbent and incumbent['normalized_score']})")
    outcome["bundled"] = True
    return outcome


def _is_bundled_file(name: str, path: Path) -> bool:
    """Whether the registry entry ``name`` is bundled with the same header and weights as ``path``."""
    entry = load_registry().get(name)
    return entry is not None and entry.status == "bundled" and same_model(path, resolve(name))


def _bundled_candidate(campaign: Campaign, run: CampaignRun) -> Path | None:
    """The run's final candidate that is the bundled file now (bundled by a call that has not
    written its outcome yet, e.g. one training the habit), else None."""
    candidates = sorted((campaign.log_folder / "candidates").glob(f"{run.name}-step*.zip"))
    return next((c for c in candidates if _is_bundled_file(run.name, c)), None)


def _bundled_row(name: str) -> dict[str, Any]:
    """The evaluation row recorded for the bundled file of ``name`` (zoo/evals), else its registry results."""
    return read_eval_record(name) or dict(load_registry()[name].results or {})


def bundle_latest(
    campaign: Campaign, run: CampaignRun, report: Callable[[str], None] = print, with_habit: bool = False
) -> dict[str, Any]:
    """Bundle a run that is still training at its latest curve point, when that beats the bundled file.

    The run's folder is untouched, so the campaign goes on from it. The final evaluation joins the
    curve as its point's measure: a point that meets the target over it stops the run when the
    campaign goes on. The habit is retrained when the run finishes, or now with ``with_habit`` if
    the teacher was bundled.
    """
    if with_habit and run.habit is None:
        raise ValueError(f"{run.name} has no habit in the campaign file (its 'habit' key is null)")
    points = read_curve(curve_path(campaign, run))
    step = _current_step(campaign, run)
    if not any(p["step"] == step for p in points):
        raise ValueError(f"{run.name} has no curve point at its current step {step}: run the campaign first")
    outcome = _bundle_if_better(campaign, run, step, report)
    _record_measure(campaign, run, outcome)
    if outcome["bundled"] and with_habit:
        outcome["habit"] = habitize(campaign, run, report)
    return outcome


def _final_evaluation(
    campaign: Campaign, run: CampaignRun, step: int, reason: str, report: Callable[[str], None]
) -> dict[str, Any]:
    """The final evaluation of the run's best curve point under its best rule, bundling when it
    beats the bundled checkpoint."""
    final_step, checkpoint = final_choice(campaign, run, step)
    if final_step != step:
        report(f"{run.name}: its best curve point is step {final_step}: the final evaluation takes that checkpoint")
    return {"reason": reason, "stopped_at": step, **_bundle_if_better(campaign, run, final_step, report, checkpoint)}


def _budget(algo: str, task: str, steps: int, profile: str) -> dict[str, Any]:
    """What a bundled checkpoint cost: its gradient steps beside the paper profile's, and where."""
    paper = load_hyperparams(algo, task, algorithm_class(algo).config_class, profile="paper").get("n_timesteps")
    return {"gradient_steps": steps, "paper_gradient_steps": paper, "profile": profile, "machine": machine()}


def _recipe(algo: str, hyperparameters: dict[str, Any]) -> dict[str, Any]:
    """The hyperparameters of a trained model that differ from its algorithm's defaults: what its
    profile and overrides chose (hi.yml's task recipe, the campaign's habit settings)."""
    defaults = asdict(algorithm_class(algo).config_class())
    return {k: v for k, v in hyperparameters.items() if k not in defaults or defaults[k] != v}


def habit_entry(run: CampaignRun) -> str:
    """The registry name of the habit of ``run``'s teacher (``hi-hopper-medium``, ``hi-dql-maze2d-umaze``)."""
    names = [n for n, e in load_registry().items() if e.algo == "hi" and e.task == run.task and e.teacher == run.name]
    if len(names) != 1:
        raise RegistryError(f"the registry has {len(names)} HI entries with teacher {run.name!r}; it needs one")
    return names[0]


def habitize(campaign: Campaign, run: CampaignRun, report: Callable[[str], None] = print) -> dict[str, Any]:
    """Train HI (the campaign's habit recipe) from ``run``'s bundled teacher; bundle it, under its
    best rule, when it beats the bundled habit. Returns ``{"final": eval row, "rule": name, "bundled": bool}``."""
    if run.habit is None:
        raise ValueError(f"{run.name} has no habit in the campaign file (its 'habit' key is null)")
    entry = load_registry().get(run.name)
    if entry is None or entry.status != "bundled":
        raise ValueError(f"{run.name} has no bundled teacher to habitize: bundle one first")
    habit = dict(run.habit)
    teacher = str(resolve(run.name))
    every = habit.get("select_every")
    rules = habit_rules(run)
    name = habit_entry(run)
    report(f"{name}: labels on {ensure_dataset(run.task, progress=False)}")  # a fresh machine generates it
    started = time.perf_counter()
    final = train(
        TrainRequest(
            "hi",
            run.task,
            log_folder=campaign.log_folder,
            n_timesteps=habit.get("n_timesteps"),
            hyperparameters=dict(habit.get("hyperparameters") or {}),
            teacher=teacher,
            save_freq=every or TrainRequest.save_freq,
            progress=False,
        )
    )
    seconds = time.perf_counter() - started
    if every or len(rules) > 1:
        chosen, rule_name = _select_habit(campaign, run, final, every, rules, report)
    else:
        chosen, rule_name = final, next(iter(rules))
    row = _evaluate(campaign, chosen, run, rules[rule_name], run.final_episodes)
    entry = load_registry()[name]
    bundled = beats(row, entry.results if entry.status == "bundled" else None)
    if bundled:
        header = read_header(chosen)
        budget = _budget("hi", run.task, header.num_timesteps, "cpu") | {"teacher": run.name, "rule": rule_name}
        budget["hyperparameters"] = _recipe("hi", header.hyperparameters)
        budget["train_wall_time_s"] = round(seconds, 1)  # labeling included
        bundle_for_inference(name, chosen, registry_results(row), budget, settings=rules[rule_name])
        _write_eval_records(campaign, run, name, resolve(name), row, report)
    shown = f"{row.get('normalized_score', float('nan')):.1f} [{rule_name}]"
    report(f"{name}: {shown} ({'bundled' if bundled else 'not bundled'})")
    return {"final": row, "rule": rule_name, "bundled": bundled}


def _score(point: dict[str, Any]) -> float:
    score = point.get("normalized_score")
    return -math.inf if score is None else float(score)


def habit_curve_path(campaign: Campaign, run: CampaignRun) -> Path:
    """The curve of the habit last trained from ``run``'s teacher: ``zoo/curves/<habit>.csv``."""
    return campaign.curves_dir / f"{habit_entry(run)}.csv"


def _select_habit(
    campaign: Campaign,
    run: CampaignRun,
    final: Path,
    every: int | None,
    rules: dict[str, dict[str, Any]],
    report: Callable[[str], None],
) -> tuple[Path, str]:
    """The habit's checkpoint and rule for the final evaluation: its checkpoints every ``every``
    steps (None: the final model alone) and its final model, each evaluated under each rule on the
    habit's ``select_episodes`` (default ``eval_episodes``), and the best pair (the later step on a
    tie). A habit's score moves a lot from checkpoint to checkpoint, so the last one is a poor
    default; and a habit's latent critic chooses as well as its teacher's critic does, so N=1 may
    beat it. Their points replace the habit's curve (that of the teacher habitized before)."""
    files = {checkpoint_step(p): p for p in (final.parent / "checkpoints").glob("step_*.zip")}
    files = {step: path for step, path in files.items() if every and step % every == 0}
    files[read_header(final).num_timesteps] = final
    episodes = (run.habit or {}).get("select_episodes") or run.eval_episodes
    points = []
    for step in sorted(files):
        for rule_name, rule in rules.items():
            row = _evaluate(campaign, files[step], run, rule, episodes)
            points.append(_curve_point(step, rule_name, row, int(row["episodes"]), 0.0))
            report(f"{habit_entry(run)} step {step} [{rule_name}]: {row.get('normalized_score', float('nan')):.1f}")
    write_curve(habit_curve_path(campaign, run), points)
    best = max(points, key=lambda p: (_score(p), p["step"]))
    return files[best["step"]], str(best["rule"])


# ---- many runs ---------------------------------------------------------------------------


def run_status(campaign: Campaign, run: CampaignRun) -> dict[str, Any]:
    """Steps, last and best curve points, target, paper's score, the curve's training hours (segments
    trained by this campaign, one core each) and state of one run, without training anything."""
    runs = run_dirs(campaign.log_folder, run.algo, run.task)
    done = outcome_path(campaign, run).is_file()
    outcome = json.loads(outcome_path(campaign, run).read_text()) if done else None
    points = read_curve(curve_path(campaign, run))
    curve = best_by_step(points)
    steps = _current_step(campaign, run)
    train_seconds = sum(float(p.get("train_seconds") or 0.0) for p in points)
    reason = stop_reason(run, [p for p in points if p["step"] <= steps], steps) if curve else None
    if outcome is None:
        outcome = _ended_elsewhere(campaign, run, steps) or _met_by_bundled(campaign, run, steps)
        steps = outcome["step"] if outcome is not None else steps
    if outcome is not None:
        state = f"done: {outcome['reason']}" + (" (bundled)" if outcome.get("bundled") else "")
    elif reason is not None and _bundled_candidate(campaign, run) is not None:
        state = f"to finish (teacher bundled, its habit next): {reason}"
    elif reason is not None:  # stopped here, killed before its outcome: the next run only finishes it
        state = f"to finish (its final evaluation): {reason}"
    else:
        state = "in progress (its run folder resumes)" if runs else "not started"
    return {
        "run": run.name,
        "steps": steps,
        "step_cap": run.step_cap,
        "last_score": curve[-1][1] if curve else None,
        "last_rule": curve[-1][2] if curve else None,
        "best_score": max(c[1] for c in curve) if curve else None,
        "target": run.target,
        "paper": run.paper,
        "train_hours": train_seconds / 3600.0,
        "state": state,
    }


class CampaignFailed(RuntimeError):
    """Some runs failed (their errors are in the message); the others went on to their end."""


def run_campaign(
    campaign: Campaign, jobs: int = 2, only: Sequence[str] = (), report: Callable[[str], None] = print
) -> list[dict[str, Any]]:
    """Advance every run (or those named in ``only``), ``jobs`` at a time in worker processes.

    A run that fails (e.g. its dataset is not on disk) is reported and the others go on; then
    :class:`CampaignFailed` names every failure.
    """
    selected = campaign.select(only)
    outcomes, failures = [], []

    def done(run: CampaignRun, outcome: Callable[[], dict[str, Any]]) -> None:
        try:
            result = outcome()
        except Exception as exc:  # one run's failure must not stop the others
            failures.append(f"{run.name}: {type(exc).__name__}: {exc}")
            report(f"{run.name}: FAILED: {exc}")
            return
        report(f"{run.name}: done at step {result['step']} ({result['reason']})")
        outcomes.append(result)

    if jobs <= 1:
        for run in selected:
            done(run, lambda run=run: advance(campaign, run, report))  # type: ignore[misc]
    else:
        context = multiprocessing.get_context("spawn")  # torch and MuJoCo do not survive fork well
        with concurrent.futures.ProcessPoolExecutor(max_workers=jobs, mp_context=context) as pool:
            futures = {pool.submit(advance, campaign, run): run for run in selected}
            for future in concurrent.futures.as_completed(futures):
                done(futures[future], future.result)
    if failures:
        raise CampaignFailed("; ".join(failures))
    return outcomes


def plot_curves(campaign: Campaign, out: Path) -> list[Path]:
    """One PNG per run with a curve: score against gradient steps per rule, the target and the
    paper's score as lines."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # after choosing the headless backend

    out.mkdir(parents=True, exist_ok=True)
    written = []
    for run in campaign.runs:
        points = read_curve(curve_path(campaign, run))
        if not points:
            continue
        fig, ax = plt.subplots(figsize=(5, 3.2))
        for rule in run.rules:
            mine = [p for p in measured(points) if p["rule"] == rule and p["normalized_score"] is not None]
            if mine:
                steps = [p["step"] for p in mine]
                scores = [p["normalized_score"] for p in mine]
                errors = [p["normalized_score_se"] or 0.0 for p in mine]
                ax.errorbar(steps, scores, yerr=errors, marker="o", capsize=2, label=f"{run.algo.upper()} ({rule})")
        if run.paper is not None:
            ax.axhline(run.paper, color="gray", linestyle="--", label=f"paper {run.paper:g} (D4RL data)")
        if run.target is not None:
            ax.axhline(run.target, color="green", linestyle=":", label=f"target {run.target:g}")
        ax.set_xlabel("gradient steps")
        ax.set_ylabel("normalized score")
        longer = sorted({p["episodes"] for p in measured(points)} - {run.eval_episodes})
        also = f"; {', '.join(map(str, longer))} at final evaluations" if longer else ""
        ax.set_title(f"{run.name}\n({run.eval_episodes} episodes a point{also})", fontsize=9)
        ax.legend(fontsize=7)
        fig.tight_layout()
        path = out / f"curve-{run.name}.png"
        fig.savefig(path, dpi=120)
        plt.close(fig)
        written.append(path)
    return written
