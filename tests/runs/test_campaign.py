"""Campaigns: killed and restarted, resumed from the bundled checkpoint, and bundling conservatively."""

from __future__ import annotations

import dataclasses
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest
import yaml

from habi_zoo import DQL
from habi_zoo.algos import load_model
from habi_zoo.registry import load_registry, save_registry, sha256_file
from habi_zoo.resources import checkpoints_file
from habi_zoo.runs.campaign import Campaign, CampaignRun, beats, load_campaign, read_curve, stop_reason

BUNDLED_STEPS = 20000  # dql-maze2d-umaze, the bundled checkpoint the runs continue


def _spec(tmp_path: Path, **run: object) -> Path:
    entry = {"task": "maze2d-umaze", "step_cap": BUNDLED_STEPS + 60, "eval_every": 20} | run
    spec = {
        "name": "tiny",
        "log_folder": str(tmp_path / "logs"),
        "defaults": {"algo": "dql", "eval_episodes": 2, "final_episodes": 4, "eval_envs": 2, "habit": None},
        "runs": [entry],
    }
    path = tmp_path / "tiny.yml"
    path.write_text(yaml.safe_dump(spec))
    return path


def _registry(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, bundled_score: float) -> Path:
    """A copy of the registry whose dql-maze2d-umaze records ``bundled_score`` (its file stays the
    packaged one); bundling writes beside the copy, never into the package's zoo/."""
    registry = tmp_path / "checkpoints.yaml"
    shutil.copy(checkpoints_file(), registry)
    monkeypatch.setenv("HABI_ZOO_REGISTRY", str(registry))
    entries = load_registry(registry)
    entries["dql-maze2d-umaze"].results = {"normalized_score": bundled_score, "normalized_score_se": 1.0}
    save_registry(entries, registry)
    return registry


def _unbundling_run(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, **run: object) -> tuple[Campaign, CampaignRun]:
    """A tiny campaign's one run, against a registry copy whose bundled file nothing beats."""
    _registry(tmp_path, monkeypatch, bundled_score=1000.0)
    campaign = load_campaign(_spec(tmp_path, **run), curves_dir=tmp_path / "zoo" / "curves")
    [only] = campaign.runs
    return campaign, only


def _habit_run(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, habit: dict[str, Any]
) -> tuple[Path, Campaign, CampaignRun]:
    """A tiny campaign's one run with ``habit``, against a registry copy whose bundled teacher is
    the packaged file and whose bundled habit any habit beats."""
    registry = _registry(tmp_path, monkeypatch, bundled_score=0.0)
    entries = load_registry(registry)
    entries["hi-dql-maze2d-umaze"].results = {"normalized_score": -1000.0, "normalized_score_se": 1.0}
    save_registry(entries, registry)
    monkeypatch.setenv("HABI_ZOO_CACHE", str(tmp_path / "cache"))
    campaign = load_campaign(_spec(tmp_path, habit=habit), curves_dir=tmp_path / "zoo" / "curves")
    [run] = campaign.runs
    return registry, campaign, run


def _campaign(tmp_path: Path, spec: Path) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-m", "habi_zoo", "campaign", "run", str(spec), "--jobs", "1"],
        cwd=tmp_path,
        env={**os.environ, "HABI_ZOO_CACHE": str(tmp_path / "cache"), "PYTHONUNBUFFERED": "1"},
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )


def _curve(tmp_path: Path, spec: Path) -> list[tuple[int, str]]:
    campaign = load_campaign(spec, curves_dir=tmp_path / "zoo" / "curves")
    return [(p["step"], p["rule"]) for p in read_curve(campaign.curves_dir / "dql-maze2d-umaze.csv")]


def test_a_killed_campaign_restarts_where_it_stopped_and_bundles_a_better_checkpoint(
    umaze_small: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    registry = _registry(tmp_path, monkeypatch, bundled_score=-1000.0)  # any new checkpoint beats it
    evals = tmp_path / "zoo" / "evals"
    evals.mkdir(parents=True)
    stale = {"name": "dql-maze2d-umaze", "episodes": 2, "seed": 0, "n_envs": 2, "normalized_score": -999.0}
    (evals / "dql-maze2d-umaze-n1.json").write_text(json.dumps([stale]))  # the old file's one-candidate record
    spec = _spec(tmp_path, save_every=10)
    first = _campaign(tmp_path, spec)
    deadline = time.time() + 600
    resume_point = (
        tmp_path / "logs" / "dql" / "maze2d-umaze_1" / "checkpoints" / f"step_{BUNDLED_STEPS + 30}.state.safetensors"
    )
    while not resume_point.is_file() and time.time() < deadline:
        time.sleep(0.02)  # the bundled start and the first trained point are on the curve, and a resume point beyond
    first.send_signal(signal.SIGKILL)
    first.wait(timeout=30)
    assert _curve(tmp_path, spec)[:2] == [(BUNDLED_STEPS, "default"), (BUNDLED_STEPS + 20, "default")]

    second = _campaign(tmp_path, spec)
    out, _ = second.communicate(timeout=900)
    assert second.returncode == 0, out
    assert "resuming" in out and "continuing the bundled checkpoint" not in out  # from the run folder
    steps = [BUNDLED_STEPS + k for k in (0, 20, 40, 60)]
    assert _curve(tmp_path, spec) == [(s, "default") for s in steps]  # each point once, none at the resume point
    run = tmp_path / "logs" / "dql" / "maze2d-umaze_1"
    assert DQL.load(run / "dql-maze2d-umaze.zip").num_timesteps == BUNDLED_STEPS + 60
    kept = sorted(p.name for p in (run / "checkpoints").glob("*.zip"))
    assert kept == [f"step_{s}.zip" for s in steps[1:]]  # the resume points every 10 steps are gone
    entry = load_registry(registry)["dql-maze2d-umaze"]
    assert entry.sha256 == sha256_file(tmp_path / "zoo" / "dql-maze2d-umaze.zip")  # bundled beside the copy
    campaign = load_campaign(spec, curves_dir=tmp_path / "zoo" / "curves")
    trained = [(p["normalized_score"], p["step"]) for p in read_curve(campaign.curves_dir / "dql-maze2d-umaze.csv")]
    best = max(trained[1:])[1]  # the run's best point (the start is the bundled file's)
    assert entry.budget is not None and entry.budget["gradient_steps"] == best
    assert entry.budget["paper_gradient_steps"] == 1_000_000 and entry.budget["campaign_train_seconds"] > 0
    assert entry.budget["hyperparameters"]["hidden_sizes"] == [128, 128, 128]  # the maze CPU profile, recorded
    assert entry.results is not None and entry.results["episodes"] == 4
    [main] = json.loads((evals / "dql-maze2d-umaze.json").read_text())
    assert (main["name"], main["episodes"]) == ("dql-maze2d-umaze", 4)
    assert main["normalized_score"] == pytest.approx(entry.results["normalized_score"], abs=1e-3)
    [one] = json.loads((evals / "dql-maze2d-umaze-n1.json").read_text())
    assert one["episodes"] == 2 and one["sampler"]["n_candidates"] == 1 and one["normalized_score"] != -999.0
    # a finished campaign does nothing more
    third = _campaign(tmp_path, spec)
    out, _ = third.communicate(timeout=300)
    assert third.returncode == 0 and "resuming" not in out and len(_curve(tmp_path, spec)) == 4
    status = subprocess.run(
        [sys.executable, "-m", "habi_zoo", "campaign", "status", str(spec)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert "| dql-maze2d-umaze | 20,060 / 20,060 |" in status.stdout and "done: step cap" in status.stdout


def test_without_its_run_folder_a_run_continues_the_bundled_checkpoint_and_keeps_a_better_bundle(
    umaze_small: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    registry = _registry(tmp_path, monkeypatch, bundled_score=1000.0)  # nothing beats it
    before = registry.read_text()
    spec = _spec(tmp_path, step_cap=BUNDLED_STEPS + 20)
    first = _campaign(tmp_path, spec)
    run = tmp_path / "logs" / "dql" / "maze2d-umaze_1"
    deadline = time.time() + 600
    while not (run / "config.yaml").is_file() and time.time() < deadline:
        time.sleep(0.2)
    first.send_signal(signal.SIGKILL)
    first.wait(timeout=30)
    from habi_zoo.runs.campaign import run_status

    campaign = load_campaign(spec, curves_dir=tmp_path / "zoo" / "curves")
    assert run_status(campaign, campaign.runs[0])["state"] == "in progress (its run folder resumes)"
    shutil.rmtree(tmp_path / "logs" / "dql")  # a fresh machine: the run folder is gone
    second = _campaign(tmp_path, spec)
    out, _ = second.communicate(timeout=900)
    assert second.returncode == 0, out
    assert f"continuing the bundled checkpoint from step {BUNDLED_STEPS}" in out
    assert DQL.load(run / "dql-maze2d-umaze.zip").num_timesteps == BUNDLED_STEPS + 20
    assert "does not beat the bundled 1000.0" in out
    assert registry.read_text() == before and not (tmp_path / "zoo" / "dql-maze2d-umaze.zip").exists()
    assert not (tmp_path / "zoo" / "evals").exists()  # nothing bundled, no record written


def test_a_run_still_training_bundles_its_latest_point_and_trains_on(
    umaze_small: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    registry = _registry(tmp_path, monkeypatch, bundled_score=-1000.0)
    spec = _spec(tmp_path)
    curves = tmp_path / "zoo" / "curves" / "dql-maze2d-umaze.csv"
    first = _campaign(tmp_path, spec)
    deadline = time.time() + 600
    while (not curves.is_file() or len(curves.read_text().splitlines()) < 3) and time.time() < deadline:
        time.sleep(0.2)
    first.send_signal(signal.SIGKILL)
    first.wait(timeout=30)
    run_folder = tmp_path / "logs" / "dql" / "maze2d-umaze_1"
    trained = DQL.load(run_folder / "dql-maze2d-umaze.zip").num_timesteps

    def bundle() -> subprocess.CompletedProcess[str]:
        return subprocess.run(
            [sys.executable, "-m", "habi_zoo", "campaign", "bundle", str(spec), "--only", "dql-maze2d-umaze"],
            cwd=tmp_path,
            env={**os.environ, "HABI_ZOO_CACHE": str(tmp_path / "cache")},
            capture_output=True,
            text=True,
            timeout=600,
        )

    if (trained, "default") not in _curve(tmp_path, spec):  # killed between a checkpoint and its point
        refused = bundle()
        assert refused.returncode == 2 and "no curve point at its current step" in refused.stderr
        return
    first_bundle = bundle()
    assert first_bundle.returncode == 0, first_bundle.stderr
    assert "bundled at" in first_bundle.stdout
    entry = load_registry(registry)["dql-maze2d-umaze"]
    assert entry.budget is not None and entry.budget["gradient_steps"] == trained
    assert entry.sha256 == sha256_file(tmp_path / "zoo" / "dql-maze2d-umaze.zip")
    assert not (tmp_path / "logs" / "outcomes").exists()  # the run is not finished
    campaign = load_campaign(spec, curves_dir=tmp_path / "zoo" / "curves")
    final_episodes = campaign.runs[0].final_episodes
    measures = [p for p in read_curve(curves) if p["step"] == trained and p["episodes"] == final_episodes]
    assert len(measures) == 1  # the final evaluation is its point's measure now
    again = bundle()  # the same file again: recognised, not evaluated again
    assert again.returncode == 0 and "the bundled file is already this checkpoint" in again.stdout
    assert load_registry(registry)["dql-maze2d-umaze"].sha256 == entry.sha256
    again_measures = [p for p in read_curve(curves) if p["step"] == trained and p["episodes"] == final_episodes]
    assert again_measures == measures  # not recorded twice


def test_a_run_killed_after_bundling_its_teacher_restarts_at_its_habit_without_evaluating_again(
    umaze_small: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from habi_zoo.runs.campaign import advance, outcome_path, run_status

    registry = _registry(tmp_path, monkeypatch, bundled_score=-1000.0)
    campaign = load_campaign(_spec(tmp_path, step_cap=BUNDLED_STEPS), curves_dir=tmp_path / "zoo" / "curves")
    [run] = campaign.runs
    first = advance(campaign, run, print)  # stops at its cap at once: the final evaluation bundles it
    assert first["bundled"] and first["final"]["episodes"] == 4
    bundled = load_registry(registry)["dql-maze2d-umaze"].sha256
    outcome_path(campaign, run).unlink()  # killed before the outcome was written, e.g. in the habit
    assert run_status(campaign, run)["state"].startswith("to finish (teacher bundled, its habit next)")
    evaluations = sorted((campaign.log_folder / "evals").iterdir())
    reports: list[str] = []
    again = advance(campaign, run, reports.append)
    assert again["bundled"], reports  # so the habit of the bundled teacher follows
    assert any("already this checkpoint" in line for line in reports)
    assert again["final"]["normalized_score"] == pytest.approx(first["final"]["normalized_score"], abs=1e-3)
    assert sorted((campaign.log_folder / "evals").iterdir()) == evaluations  # no episode played again
    assert load_registry(registry)["dql-maze2d-umaze"].sha256 == bundled


def test_a_run_its_committed_curve_shows_ended_elsewhere_is_not_trained_or_finished_again(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from habi_zoo.runs import campaign as campaigns

    registry = _registry(tmp_path, monkeypatch, bundled_score=-1000.0)  # a new final evaluation would bundle
    before = registry.read_text()

    def no_dataset(task: str, progress: bool = False) -> str:
        raise AssertionError(f"the run needed its dataset ({task}): it was about to train or evaluate")

    monkeypatch.setattr(campaigns, "ensure_dataset", no_dataset)
    for cap, last, state in (
        (BUNDLED_STEPS + 40, BUNDLED_STEPS + 40, "step cap"),
        (BUNDLED_STEPS, BUNDLED_STEPS, "cap"),
    ):
        folder = tmp_path / f"cap{cap}"
        folder.mkdir()
        campaign = load_campaign(_spec(folder, step_cap=cap), curves_dir=folder / "zoo" / "curves")
        [run] = campaign.runs
        for step in range(BUNDLED_STEPS, last + 1, 20):  # the curve another machine trained and committed
            point = {"step": step, "rule": "default", "episodes": 2, "normalized_score": 1.0}
            campaigns.append_point(campaigns.curve_path(campaign, run), point)
        status = campaigns.run_status(campaign, run)
        assert (
            status["state"].startswith(f"done: ended on another machine at step {last} (") and state in status["state"]
        )
        assert status["steps"] == last
        reports: list[str] = []
        outcome = campaigns.advance(campaign, run, reports.append)
        assert outcome["ended_elsewhere"] and outcome["step"] == last and not outcome["bundled"], reports
        assert campaigns.outcome_path(campaign, run).is_file()
        assert not (campaign.log_folder / "dql").exists() and not (campaign.log_folder / "evals").exists()
        assert len(read_curve(campaigns.curve_path(campaign, run))) == (last - BUNDLED_STEPS) // 20 + 1
    assert registry.read_text() == before


def test_a_run_whose_bundled_file_meets_its_target_is_done_without_its_dataset(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from habi_zoo.runs import campaign as campaigns

    registry = _registry(tmp_path, monkeypatch, bundled_score=50.0)
    entries = load_registry(registry)
    entries["dql-maze2d-umaze"].results = {"normalized_score": 50.0, "normalized_score_se": 1.0, "episodes": 4}
    save_registry(entries, registry)

    def no_dataset(task: str, progress: bool = False) -> str:
        raise AssertionError(f"the run needed its dataset ({task}): it was about to train or evaluate")

    monkeypatch.setattr(campaigns, "ensure_dataset", no_dataset)
    campaign = load_campaign(_spec(tmp_path, target=40), curves_dir=tmp_path / "zoo" / "curves")
    [run] = campaign.runs
    status = campaigns.run_status(campaign, run)
    assert status["state"] == f"done: target 40 met by the bundled file (50.0, 4 episodes, step {BUNDLED_STEPS})"
    outcome = campaigns.advance(campaign, run, [].append)
    assert outcome["met_by_bundled"] and outcome["step"] == BUNDLED_STEPS and not outcome["bundled"]
    assert not (campaign.log_folder / "dql").exists() and not read_curve(campaigns.curve_path(campaign, run))

    for unmet in ({"target": 60}, {"target": 40, "final_episodes": 10}):  # above the score; more episodes asked
        folder = tmp_path / f"unmet{len(unmet)}"
        folder.mkdir()
        campaign = load_campaign(_spec(folder, **unmet), curves_dir=folder / "zoo" / "curves")
        with pytest.raises(AssertionError, match="needed its dataset"):
            campaigns.advance(campaign, campaign.runs[0], [].append)


def test_curve_points_of_weights_this_machine_lacks_are_superseded_when_the_run_trains_them_again(
    umaze_small: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from habi_zoo.runs import campaign as campaigns

    campaign, run = _unbundling_run(tmp_path, monkeypatch, step_cap=BUNDLED_STEPS + 40)
    path = campaigns.curve_path(campaign, run)
    lost = {"step": BUNDLED_STEPS + 20, "rule": "default", "episodes": 2, "normalized_score": 99.0}
    for point in ({**lost, "step": BUNDLED_STEPS, "normalized_score": 1.0}, lost):  # another machine's, unfinished
        campaigns.append_point(path, point)
    reports: list[str] = []
    outcome = campaigns.advance(campaign, run, reports.append)
    assert "ended_elsewhere" not in outcome and outcome["stopped_at"] == BUNDLED_STEPS + 40
    assert any("1 curve point(s) moved to" in line for line in reports), reports
    curve = read_curve(path)
    assert [p["step"] for p in curve] == [BUNDLED_STEPS, BUNDLED_STEPS + 20, BUNDLED_STEPS + 40]
    assert curve[1]["normalized_score"] != 99.0  # measured again, on this machine's weights
    [moved] = read_curve(campaigns.superseded_path(path))
    assert (moved["step"], moved["normalized_score"]) == (BUNDLED_STEPS + 20, 99.0)


class _Killed(Exception):
    """The process ending mid-run, in-process."""


def test_a_rule_added_to_a_run_is_evaluated_on_its_earlier_points_from_their_kept_weights(
    umaze_small: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from habi_zoo.runs import campaign as campaigns

    campaign, run = _unbundling_run(tmp_path, monkeypatch, step_cap=BUNDLED_STEPS + 40)
    train_to = campaigns._train_to
    segments: list[int] = []

    def killed_in_the_second_segment(*args: Any) -> Path:
        segments.append(args[2])
        if len(segments) == 2:
            raise _Killed
        return train_to(*args)

    monkeypatch.setattr(campaigns, "_train_to", killed_in_the_second_segment)
    with pytest.raises(_Killed):
        campaigns.advance(campaign, run, [].append)
    monkeypatch.setattr(campaigns, "_train_to", train_to)
    path = campaigns.curve_path(campaign, run)
    assert [(p["step"], p["rule"]) for p in read_curve(path)] == [
        (BUNDLED_STEPS, "default"),
        (BUNDLED_STEPS + 20, "default"),
    ]

    widened = dataclasses.replace(run, rules={"default": {}, "one": {"n_candidates": 1}})
    reports: list[str] = []
    campaigns.advance(campaign, widened, reports.append)
    steps = [BUNDLED_STEPS, BUNDLED_STEPS + 20, BUNDLED_STEPS + 40]
    # the bundled start and the kept checkpoint measured under the new rule, in step order
    assert [(p["step"], p["rule"]) for p in read_curve(path)] == [(s, r) for s in steps for r in ("default", "one")]
    assert not any("weights are gone" in line for line in reports), reports


def test_a_target_its_final_evaluation_misses_joins_the_curve_and_the_run_trains_on(
    umaze_small: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from habi_zoo.runs import campaign as campaigns

    campaign, run = _unbundling_run(tmp_path, monkeypatch, step_cap=BUNDLED_STEPS + 40, target=80)
    finals = [50.0, 85.0]  # the final evaluations: short of the target, then above it

    def scored(campaign: Any, model_path: Path, run: CampaignRun, rule: Any, episodes: int) -> dict[str, Any]:
        score = finals.pop(0) if episodes == run.final_episodes else 90.0  # every curve point "reaches" 80
        return {"episodes": episodes, "normalized_score": score, "normalized_score_se": 1.0, "mean_return": score}

    monkeypatch.setattr(campaigns, "_evaluate", scored)
    reports: list[str] = []
    outcome = campaigns.advance(campaign, run, reports.append)
    assert any("50.0 over 4 episodes misses target 80: trains on" in line for line in reports), reports
    curve = [(p["step"], p["episodes"], p["normalized_score"]) for p in read_curve(campaigns.curve_path(campaign, run))]
    assert curve == [(BUNDLED_STEPS, 2, 90.0), (BUNDLED_STEPS, 4, 50.0), (BUNDLED_STEPS + 20, 2, 90.0)]
    assert campaigns.best_by_step(read_curve(campaigns.curve_path(campaign, run)))[0][1] == 50.0  # the longer measure
    assert outcome["stopped_at"] == BUNDLED_STEPS + 20 and outcome["final"]["normalized_score"] == 85.0
    assert outcome["reason"].startswith("target 80 reached") and not finals


def test_habit_trains_from_the_bundled_teacher_and_bundles_a_better_habit(
    umaze_small: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from habi_zoo import HI
    from habi_zoo.runs.campaign import habitize

    habit = {"n_timesteps": 20, "hyperparameters": {"max_states": 64, "batch_size": 32}}
    registry, campaign, run = _habit_run(tmp_path, monkeypatch, habit)
    reports: list[str] = []
    outcome = habitize(campaign, run, reports.append)
    assert outcome["bundled"] and outcome["final"]["episodes"] == 4, reports
    entry = load_registry(registry)["hi-dql-maze2d-umaze"]
    assert entry.sha256 == sha256_file(tmp_path / "zoo" / "hi-dql-maze2d-umaze.zip")  # beside the copy
    assert entry.budget is not None and entry.budget["teacher"] == "dql-maze2d-umaze"
    recipe = entry.budget["hyperparameters"]  # beside the file: the campaign's settings over hi.yml's profile
    assert habit["hyperparameters"].items() <= recipe.items() and recipe["beta_learning_rate"] == 0.02
    assert HI.load(tmp_path / "zoo" / "hi-dql-maze2d-umaze.zip").num_timesteps == 20
    [main] = json.loads((tmp_path / "zoo" / "evals" / "hi-dql-maze2d-umaze.json").read_text())
    assert main["normalized_score"] == pytest.approx(entry.results["normalized_score"], abs=1e-3)
    again = habitize(campaign, run, reports.append)  # a habit of the same recipe is no clear gain
    assert not again["bundled"] and load_registry(registry)["hi-dql-maze2d-umaze"].sha256 == entry.sha256

    without = _spec(tmp_path)  # habit: null
    refused = subprocess.run(
        [
            sys.executable,
            "-m",
            "habi_zoo",
            "campaign",
            "habit",
            str(without),
            "--only",
            "dql-maze2d-umaze",
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert refused.returncode == 2 and "has no habit in the campaign file" in refused.stderr


def test_a_habit_with_select_every_bundles_its_best_checkpoint_and_writes_its_curve(
    umaze_small: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from habi_zoo import HI
    from habi_zoo.common.checkpoint import read_header
    from habi_zoo.runs import campaign as campaigns

    habit = {"n_timesteps": 30, "select_every": 10, "hyperparameters": {"max_states": 64, "batch_size": 32}}
    registry, campaign, run = _habit_run(tmp_path, monkeypatch, habit)
    curve_scores = {10: 4.0, 20: 9.0, 30: 2.0}  # the middle checkpoint is the best, not the last
    finals: list[int] = []
    evaluate = campaigns._evaluate

    def scored(campaign: Any, model_path: Path, run: CampaignRun, rule: Any, episodes: int) -> dict[str, Any]:
        step = read_header(model_path).num_timesteps
        if episodes == run.final_episodes:  # the final evaluation is real
            finals.append(step)
            return evaluate(campaign, model_path, run, rule, episodes)
        score = curve_scores[step]
        return {"episodes": episodes, "normalized_score": score, "normalized_score_se": 1.0, "mean_return": score}

    monkeypatch.setattr(campaigns, "_evaluate", scored)
    reports: list[str] = []
    outcome = campaigns.habitize(campaign, run, reports.append)
    assert outcome["bundled"] and finals == [20], reports  # one final evaluation, of the best checkpoint
    assert HI.load(tmp_path / "zoo" / "hi-dql-maze2d-umaze.zip").num_timesteps == 20
    assert load_registry(registry)["hi-dql-maze2d-umaze"].budget["gradient_steps"] == 20  # type: ignore[index]
    curve = read_curve(tmp_path / "zoo" / "curves" / "hi-dql-maze2d-umaze.csv")
    assert [(p["step"], p["rule"], p["episodes"], p["normalized_score"]) for p in curve] == [
        (10, "habit", 2, 4.0),
        (20, "habit", 2, 9.0),
        (30, "habit", 2, 2.0),
    ]


def test_a_habit_with_rules_bundles_its_best_rule_as_the_file_s_own(
    umaze_small: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from habi_zoo import HI
    from habi_zoo.runs import campaign as campaigns

    rules = {"critic": {}, "prior": {"n_candidates": 1}}
    tiny = {"max_states": 64, "batch_size": 32}
    habit = {"n_timesteps": 20, "rules": rules, "select_episodes": 3, "hyperparameters": tiny}
    registry, campaign, run = _habit_run(tmp_path, monkeypatch, habit)
    finals: list[int] = []
    evaluate = campaigns._evaluate

    def scored(campaign: Any, model_path: Path, run: CampaignRun, rule: Any, episodes: int) -> dict[str, Any]:
        if episodes == run.final_episodes:  # the final evaluation is real
            finals.append(load_model(str(model_path), **rule).n_candidates)
            return evaluate(campaign, model_path, run, rule, episodes)
        score = 7.0 if rule == rules["prior"] else 3.0  # the habit's critic chooses worse than its prior
        return {"episodes": episodes, "normalized_score": score, "normalized_score_se": 1.0, "mean_return": score}

    monkeypatch.setattr(campaigns, "_evaluate", scored)
    ensured: list[str] = []  # a fresh machine generates the data the habit's labels need
    ensure = campaigns.ensure_dataset

    def ensure_and_record(task: str, progress: bool) -> str:
        ensured.append(task)
        return ensure(task, progress)

    monkeypatch.setattr(campaigns, "ensure_dataset", ensure_and_record)
    reports: list[str] = []
    outcome = campaigns.habitize(campaign, run, reports.append)
    assert outcome["bundled"] and outcome["rule"] == "prior" and finals == [1] and ensured == [run.task], reports
    assert HI.load(tmp_path / "zoo" / "hi-dql-maze2d-umaze.zip").n_candidates == 1  # predict() decides by it
    assert load_registry(registry)["hi-dql-maze2d-umaze"].budget["rule"] == "prior"  # type: ignore[index]
    curve = read_curve(tmp_path / "zoo" / "curves" / "hi-dql-maze2d-umaze.csv")
    assert [(p["step"], p["rule"], p["episodes"], p["normalized_score"]) for p in curve] == [
        (20, "critic", 3, 3.0),  # select_episodes, not the curve's eval_episodes (2)
        (20, "prior", 3, 7.0),
    ]


def test_stop_rules_and_the_bundle_margin() -> None:
    run = CampaignRun("dql", "hopper-medium", step_cap=100, target=80.0, eval_every=10, min_steps=30)

    def curve(*scores: float) -> list[dict[str, object]]:
        return [{"step": 10 * (i + 1), "rule": "r", "normalized_score": s} for i, s in enumerate(scores)]

    assert stop_reason(run, curve(10, 20), 20) is None
    assert "target 80 reached" in str(stop_reason(run, curve(10, 85), 20))
    assert "step cap" in str(stop_reason(run, curve(10, 20), 100))
    # no gain over 3 evaluations once 30 steps are done: 50 at step 30, then 49, 50, 48
    assert "plateau" in str(stop_reason(run, curve(10, 20, 50, 49, 50, 48), 60))
    assert stop_reason(run, curve(10, 20, 50, 49, 50, 51), 60) is None
    # a peak before min_steps counts: 60 at step 20, then three evaluations below it
    assert "best 60.0" in str(stop_reason(run, curve(10, 60, 50, 55, 58), 50))
    assert stop_reason(run, curve(10, 60, 50, 55), 40) is None  # not three evaluations since the peak
    later = CampaignRun("dql", "hopper-medium", step_cap=100, target=80.0, eval_every=10, min_steps=50)
    assert stop_reason(later, curve(60, 10, 20, 30), 40) is None  # min_steps not done yet
    assert run.milestones(0) == list(range(10, 101, 10)) and run.milestones(95) == [100]
    capped = dataclasses.replace(run, step_cap=95)
    assert [k for k in (10, 15, 90, 92, 95) if capped.on_curve(k)] == [10, 90, 95]  # not the resume points
    # 2 standard errors of the difference: 55 +- 2 against 50 +- 1 is 5 > 2 * 2.24
    assert beats({"normalized_score": 55, "normalized_score_se": 2}, {"normalized_score": 50, "normalized_score_se": 1})
    assert not beats(
        {"normalized_score": 54, "normalized_score_se": 2}, {"normalized_score": 50, "normalized_score_se": 1}
    )
    assert beats({"normalized_score": 1.0, "normalized_score_se": 0.5}, None)


def test_a_stopped_run_is_finished_with_its_best_kept_curve_point(tmp_path: Path) -> None:
    from habi_zoo.runs.campaign import append_point, curve_path, final_choice

    campaign = load_campaign(_spec(tmp_path, step_cap=BUNDLED_STEPS + 80), curves_dir=tmp_path / "curves")
    [run] = campaign.runs
    assert final_choice(campaign, run, BUNDLED_STEPS + 80) == (BUNDLED_STEPS + 80, None)  # no run folder: its weights
    checkpoints = tmp_path / "logs" / "dql" / "maze2d-umaze_1" / "checkpoints"
    checkpoints.mkdir(parents=True)
    scores = {0: 50.0, 20: 30.0, 40: 42.0, 60: 41.0, 80: 35.0}  # a plateau after step 20,040; the start scores best
    for offset, score in scores.items():
        for rule, delta in (("a", 0.0), ("b", -5.0)):
            point = {"step": BUNDLED_STEPS + offset, "rule": rule, "episodes": 2, "normalized_score": score + delta}
            append_point(curve_path(campaign, run), point)
        if offset:
            (checkpoints / f"step_{BUNDLED_STEPS + offset}.zip").write_bytes(b"")
    step, checkpoint = final_choice(campaign, run, BUNDLED_STEPS + 80)
    assert step == BUNDLED_STEPS + 40 and checkpoint == checkpoints / f"step_{BUNDLED_STEPS + 40}.zip"
    (checkpoints / f"step_{BUNDLED_STEPS + 40}.zip").unlink()  # not kept: the next best that is
    assert final_choice(campaign, run, BUNDLED_STEPS + 80)[0] == BUNDLED_STEPS + 60
    assert final_choice(campaign, run, BUNDLED_STEPS + 20)[0] == BUNDLED_STEPS + 20  # points after the stop are not its


def test_a_campaign_file_with_a_typo_is_refused(tmp_path: Path) -> None:
    spec = tmp_path / "bad.yml"
    spec.write_text(yaml.safe_dump({"runs": [{"algo": "dql", "task": "maze2d-umaze", "step_cap": 10, "eval_evry": 5}]}))
    with pytest.raises(ValueError, match="unknown keys \\['eval_evry'\\]"):
        load_campaign(spec)
    spec.write_text(yaml.safe_dump({"runs": [{"algo": "ppo", "task": "maze2d-umaze", "step_cap": 10}]}))
    with pytest.raises(ValueError, match="choose from dql, dv, hi"):
        load_campaign(spec)


@pytest.mark.parametrize(
    ("setting", "message"),
    [
        ({"hyperparameters": {"etaa": 1.0}}, "run dql-maze2d-umaze hyperparameters: unknown hyperparameter 'etaa'"),
        ({"rules": {"fast": {"n_candidate": 5}}}, "rule 'fast': unknown inference setting 'n_candidate'.*n_candidates"),
        ({"habit": {"n_steps": 10}}, "habit: unknown key 'n_steps'.*n_timesteps"),
        ({"habit": {"hyperparameters": {"latnt_dim": 8}}}, "habit hyperparameters: .*'latnt_dim'.*latent_dim"),
        ({"habit": {"select_every": 0}}, "habit: select_every must be a positive number of steps, got 0"),
        ({"habit": {"rules": {"one": {"n_candidate": 1}}}}, "habit rule 'one': unknown inference setting"),
        ({"habit": {"rules": []}}, "habit: rules must map names to inference settings"),
        ({"habit": {"select_episodes": 0}}, "habit: select_episodes must be a positive number of episodes, got 0"),
    ],
)
def test_a_setting_the_run_cannot_take_is_refused_when_the_campaign_loads(
    tmp_path: Path, setting: dict[str, Any], message: str
) -> None:
    spec = tmp_path / "bad.yml"
    spec.write_text(yaml.safe_dump({"runs": [{"algo": "dql", "task": "maze2d-umaze", "step_cap": 10, **setting}]}))
    with pytest.raises(ValueError, match=message):
        load_campaign(spec)


@pytest.mark.parametrize("name", ["locomotion", "planners"])
def test_the_shipped_campaigns_load_with_a_registry_entry_for_every_habit(name: str) -> None:
    from habi_zoo.runs.campaign import habit_entry

    campaign = load_campaign(Path(__file__).parents[2] / "campaigns" / f"{name}.yml")
    assert campaign.runs and all(run.target is not None for run in campaign.runs)
    habits = [habit_entry(run) for run in campaign.runs if run.habit is not None]
    assert len(habits) == len(campaign.runs) and all(h.startswith("hi-") for h in habits)


def test_plot_draws_one_curve_per_run_with_points(tmp_path: Path) -> None:
    from habi_zoo.runs.campaign import append_point, curve_path, plot_curves

    spec = _spec(tmp_path)
    spec_data = yaml.safe_load(spec.read_text())
    spec_data["runs"].append({"task": "maze2d-medium", "step_cap": 100, "eval_every": 50})
    spec.write_text(yaml.safe_dump(spec_data))
    campaign = load_campaign(spec, curves_dir=tmp_path / "curves")
    with_points = campaign.runs[0]
    for step, score, seconds in ((20000, 10.0, 0.0), (20020, 12.5, 5400.0), (20040, 11.0, 1800.0)):
        append_point(
            curve_path(campaign, with_points),
            {"step": step, "rule": "default", "episodes": 2, "normalized_score": score, "train_seconds": seconds},
        )
    assert [p["normalized_score"] for p in read_curve(curve_path(campaign, with_points))] == [10.0, 12.5, 11.0]
    [png] = plot_curves(campaign, tmp_path / "figures")
    assert png.name == "curve-dql-maze2d-umaze.png" and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"

    from habi_zoo.cli.campaign import format_status
    from habi_zoo.runs.campaign import run_status

    status = run_status(campaign, with_points)
    assert (status["last_score"], status["best_score"], status["train_hours"]) == (11.0, 12.5, 2.0)
    table = format_status([status, run_status(campaign, campaign.runs[1])])
    assert "| 11.0 (default) | 12.5 |" in table and "| 2.0 |" in table
    assert status["state"] == "not started"
    # the curve, committed from another machine, says the run ended there: nothing is left to do here
    met = run_status(campaign, dataclasses.replace(with_points, target=10.0))
    assert met["state"] == (
        "done: ended on another machine at step 20040 (target 10 reached (11.0 at step 20040)); "
        "this one holds step 20000"
    )


def test_a_failing_run_is_reported_and_the_others_go_on(empty_root: Path, tmp_path: Path) -> None:

    from habi_zoo.runs.campaign import CampaignFailed, outcome_path, run_campaign

    spec = tmp_path / "c.yml"
    runs = [
        {"algo": "dql", "task": "kitchen-complete", "step_cap": 10, "eval_every": 5},  # no data to generate
        {"algo": "dql", "task": "maze2d-umaze", "step_cap": 10, "eval_every": 5},
    ]
    spec.write_text(yaml.safe_dump({"log_folder": str(tmp_path / "logs"), "runs": runs}))
    campaign = load_campaign(spec, curves_dir=tmp_path / "curves")
    finished = outcome_path(campaign, campaign.runs[1])
    finished.parent.mkdir(parents=True)
    finished.write_text(json.dumps({"step": 10, "reason": "step cap 10 reached"}))
    reports: list[str] = []
    with pytest.raises(CampaignFailed, match="dql-kitchen-complete: CannotGenerate: cannot generate"):
        run_campaign(campaign, jobs=1, report=reports.append)
    assert "dql-maze2d-umaze: done at step 10 (step cap 10 reached)" in reports
    with pytest.raises(ValueError, match="--only names no run"):
        run_campaign(campaign, jobs=1, only=["dql-hopper-medium"])


def test_the_rules_of_one_curve_point_are_evaluated_apart(tmp_path: Path) -> None:
    from habi_zoo.runs.campaign import _record_point, curve_path

    rules = {"argmax": {"selection": "argmax"}, "softmax": {"selection": "softmax"}}
    campaign = load_campaign(_spec(tmp_path, rules=rules), curves_dir=tmp_path / "curves")
    [run] = campaign.runs
    reports: list[str] = []
    _record_point(campaign, run, BUNDLED_STEPS, 0.0, reports.append)  # the bundled file, both rules
    points = read_curve(curve_path(campaign, run))
    assert [(p["step"], p["rule"]) for p in points] == [(BUNDLED_STEPS, "argmax"), (BUNDLED_STEPS, "softmax")]
    assert len(list((campaign.log_folder / "evals").iterdir())) == 2


@pytest.mark.parametrize(
    "spec", sorted((Path(__file__).parents[2] / "campaigns").glob("*.yml")), ids=lambda path: path.name
)
def test_every_campaign_of_the_repository_is_a_valid_spec(spec: Path, tmp_path: Path) -> None:
    campaign = load_campaign(spec, log_folder=tmp_path)
    assert campaign.name == spec.stem and campaign.runs
    assert all(run.target is not None for run in campaign.runs)
