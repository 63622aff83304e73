"""Registry and Hub: the real huggingface_hub client against the loopback stand-in in tests/fake_hub.py."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
import yaml

from habi_zoo import DQL, HI
from habi_zoo.algos import algorithms
from habi_zoo.data.tasks import TASKS
from habi_zoo.registry import RegistryError, load_registry, resolve, sha256_file
from habi_zoo.resources import checkpoints_file
from tests.algos.dql.helpers import TINY, dict_dataset
from tests.fake_hub import FakeHub

NAME, REPO = "dql-maze2d-umaze", "habi-test/dql-maze2d-umaze"


@pytest.fixture()
def hub(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[FakeHub]:
    server = FakeHub().start()
    registry = tmp_path / "checkpoints.yaml"
    shutil.copy(checkpoints_file(), registry)
    monkeypatch.setenv("HABI_ZOO_REGISTRY", str(registry))
    monkeypatch.setenv("HF_ENDPOINT", server.endpoint)
    monkeypatch.setenv("HF_HUB_CACHE", str(tmp_path / "hf-cache"))
    monkeypatch.setenv("HF_TOKEN", "hf_loopback_test_token")
    monkeypatch.delenv("HF_HUB_OFFLINE", raising=False)
    yield server
    server.stop()


@pytest.fixture()
def uploaded(hub: FakeHub, tmp_path: Path) -> tuple[DQL, Path]:
    model = DQL("MlpPolicy", dict_dataset(), seed=0, **TINY).learn(5, log_interval=0)
    model.save(tmp_path / "model.zip")
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "habi_zoo.cli.main",
            "upload",
            NAME,
            "--repo-id",
            REPO,
            "--file",
            str(tmp_path / "model.zip"),
        ],
        env=dict(os.environ),
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 0, result.stderr
    return model, tmp_path / "model.zip"


def _obs() -> dict[str, np.ndarray]:
    return {"observation": np.zeros((3, 3)), "desired_goal": np.ones((3, 2))}


def test_shipped_registry_has_every_algo_and_task() -> None:
    entries = load_registry(checkpoints_file())
    assert {f"{a}-{t}" for a in ("dql", "dv", "hi") for t in TASKS} <= set(entries)
    extra = sorted(n for n in entries if n.startswith("hi-dql-"))
    kitchens = [f"hi-dql-kitchen-{k}-scripted" for k in ("mixed", "partial")]  # campaigns/planners.yml
    assert extra == [*kitchens, *(f"hi-dql-maze2d-{m}" for m in ("large", "medium", "umaze"))]
    assert entries["hi-maze2d-umaze"].teacher == "dv-maze2d-umaze"
    assert entries["hi-hopper-medium"].teacher == "dql-hopper-medium"


def test_upload_then_load_by_name_from_an_empty_cache(uploaded: tuple[DQL, Path], hub: FakeHub) -> None:
    model, file = uploaded
    entry = load_registry()[NAME]
    # a new file for a bundled name: the registry now points at the hub, not at the stale bundled copy
    assert entry.status == "hub" and entry.repo_id == REPO and len(entry.revision or "") == 40
    assert entry.bundled_path is None and entry.results is None and entry.budget is None
    assert entry.sha256 == sha256_file(file) and entry.file == f"{NAME}.zip"
    _, files = hub.repos[REPO].commits[-1]
    card = files["README.md"].decode()
    assert "library_name: habi-zoo" in card and "offline-rl" in card and "habi-zoo/pointmaze/umaze-v2" in card
    assert not Path(os.environ["HF_HUB_CACHE"]).exists()  # nothing cached yet
    loaded = DQL.load(NAME)
    np.testing.assert_array_equal(
        loaded.predict(_obs(), deterministic=True)[0], model.predict(_obs(), deterministic=True)[0]
    )
    # a newer commit on the hub does not change what the pinned name loads
    hub.repos[REPO].commits.append(("f" * 40, {f"{NAME}.zip": b"not a checkpoint"}))
    assert resolve(NAME) == resolve(NAME) and sha256_file(resolve(NAME)) == entry.sha256


def test_uploading_the_bundled_file_keeps_it_bundled(hub: FakeHub) -> None:
    from habi_zoo.hub import upload

    before = load_registry()[NAME]
    assert before.status == "bundled" and before.results
    after = upload(NAME, REPO)  # no --file: the registered (bundled) file itself
    assert after.status == "bundled" and after.bundled_path == before.bundled_path
    assert after.sha256 == before.sha256 and after.results == before.results and after.repo_id == REPO
    assert load_registry()[NAME].revision == after.revision


def test_tampered_file_is_refused_and_not_kept(uploaded: tuple[DQL, Path], hub: FakeHub) -> None:
    hub.tamper(REPO, f"{NAME}.zip")
    with pytest.raises(RegistryError, match="sha256 mismatch"):
        DQL.load(NAME)
    cache = Path(os.environ["HF_HUB_CACHE"])
    leftovers = [p for p in cache.rglob("*") if p.is_file() and p.suffix == "" and p.stat().st_size > 1000]
    assert leftovers == []  # no corrupt blob or snapshot stays


def test_cut_download_leaves_nothing_corrupt_and_retry_succeeds(uploaded: tuple[DQL, Path], hub: FakeHub) -> None:
    hub.cut_next_download = True
    try:
        path = resolve(NAME)
    except RegistryError:
        cache = Path(os.environ["HF_HUB_CACHE"])
        complete = [p for p in cache.rglob(f"{NAME}.zip")]
        assert complete == []  # only an .incomplete part may remain
        path = resolve(NAME)
    assert sha256_file(path) == load_registry()[NAME].sha256
    assert hub.downloads >= 2


def test_offline_with_warm_and_cold_cache(
    uploaded: tuple[DQL, Path], monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    resolve(NAME)  # warm the cache online
    monkeypatch.setenv("HF_HUB_OFFLINE", "1")
    monkeypatch.setenv("HF_ENDPOINT", "http://127.0.0.1:9")  # anything that would reach out fails
    assert DQL.load(NAME).predict(_obs())[0].shape == (3, 2)
    monkeypatch.setenv("HF_HUB_CACHE", str(tmp_path / "cold"))
    with pytest.raises(RegistryError, match=r"not in the local Hugging Face cache .* HF_HUB_OFFLINE"):
        DQL.load(NAME)


@pytest.mark.parametrize(
    "name", sorted(n for n, e in load_registry(checkpoints_file()).items() if e.status == "bundled")
)
def test_every_bundled_checkpoint_verifies_loads_and_acts_on_its_task(name: str) -> None:
    entry = load_registry(checkpoints_file())[name]
    path = resolve(name)  # checks the sha256 recorded in checkpoints.yaml
    assert path.is_file() and sha256_file(path) == entry.sha256
    model = algorithms()[entry.algo].load(name)
    assert model.task_name == entry.task and model.dataset_id == entry.dataset_id
    if entry.algo == "hi":
        assert model.teacher_name == entry.teacher
    model.observation_space.seed(0)
    action, _ = model.predict(model.observation_space.sample(), deterministic=True)
    assert model.action_space.contains(action.astype(model.action_space.dtype))


def test_untrained_entry_explains_why_and_how() -> None:
    with pytest.raises(RegistryError) as info:
        HI.load("hi-kitchen-partial")
    message = str(info.value)
    assert "nothing has been trained on D4RL/kitchen/partial-v2" in message
    assert "human VR demonstrations cannot be obtained offline" in message
    assert "instead: hi-kitchen-partial-scripted" in message  # the project's own kitchen checkpoint
    assert "HI.zoo_hyperparams('kitchen-partial')" in message and ".save('hi-kitchen-partial')" in message


def test_wrong_algorithm_and_unknown_names(hub: FakeHub) -> None:
    with pytest.raises(RegistryError, match=r"is a DQL checkpoint; load it with DQL.load"):
        HI.load("dql-maze2d-umaze")
    with pytest.raises(RegistryError, match="Did you mean: hi-maze2d-umaze"):
        HI.load("hi-maze2d-umze")


def test_registry_validation(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    registry = tmp_path / "checkpoints.yaml"
    monkeypatch.setenv("HABI_ZOO_REGISTRY", str(registry))
    base = {"algo": "dql", "task": "maze2d-umaze", "status": "not_trained", "reason": "x"}
    for entry, message in [
        ({**base, "sha265": "ab"}, r"unknown key 'sha265'. Did you mean: sha256"),
        ({**base, "status": "done"}, "status 'done'"),
        ({**base, "task": "maze3d"}, "task 'maze3d'"),
        ({**base, "status": "hub"}, "is hub but has no file and sha256"),
    ]:
        registry.write_text(yaml.safe_dump({"format_version": 1, "checkpoints": {"dql-maze2d-umaze": entry}}))
        with pytest.raises(RegistryError, match=message):
            load_registry()


def test_list_command_shows_availability(hub: FakeHub) -> None:
    result = subprocess.run(
        [sys.executable, "-m", "habi_zoo.cli.main", "list", "--algo", "hi"],
        env=dict(os.environ),
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert result.returncode == 0
    assert "hi-kitchen-partial" in result.stdout and "cannot be obtained offline" in result.stdout


def test_bundle_records_file_budget_and_results_and_refuses_mismatches(
    umaze_small: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from habi_zoo.cli.zoo import eval_results
    from habi_zoo.registry import bundle, sha256_file

    registry = tmp_path / "checkpoints.yaml"
    shutil.copy(checkpoints_file(), registry)
    model = DQL("MlpPolicy", "maze2d-umaze", seed=0, **TINY).learn(5, log_interval=0)
    model.save(tmp_path / "run.zip")
    rows = [
        {
            "name": "run.zip",
            "normalized_score": 12.34567,
            "normalized_score_se": 1.0,
            "mean_return": 40.0,
            "return_se": 2.0,
            "success_rate": 0.5,
            "episodes": 100,
            "decisions_per_second": 1234.56,
            "n_envs": 10,
        }
    ]
    (tmp_path / "eval.json").write_text(json.dumps(rows))
    results = eval_results(tmp_path / "eval.json", "run.zip")
    assert results["normalized_score"] == 12.346 and results["n_envs"] == 10

    entry = bundle(NAME, tmp_path / "run.zip", results, {"gradient_steps": 5}, registry, tmp_path / "zoo")
    saved = load_registry(registry)[NAME]
    assert saved.status == "bundled" and saved.results == results and saved.budget == {"gradient_steps": 5}
    assert saved.sha256 == sha256_file(tmp_path / "zoo" / f"{NAME}.zip") == entry.sha256

    before = registry.read_text()
    with pytest.raises(RegistryError, match="the entry 'dv-maze2d-umaze' is dv"):
        bundle("dv-maze2d-umaze", tmp_path / "run.zip", None, None, registry, tmp_path / "zoo")
    with pytest.raises(RegistryError, match="not in"):
        bundle("dql-maze2d-umase", tmp_path / "run.zip", None, None, registry, tmp_path / "zoo")
    assert registry.read_text() == before  # nothing recorded by a refused bundle

    from habi_zoo.registry import record_results

    bundle(
        NAME,
        tmp_path / "run.zip",
        results | {"note": "how it was trained"},
        {"gradient_steps": 5},
        registry,
        tmp_path / "zoo",
    )
    again = record_results(NAME, {"normalized_score": 20.0, "episodes": 100}, registry)  # a re-evaluation
    saved = load_registry(registry)[NAME]
    assert saved.results == {"normalized_score": 20.0, "episodes": 100, "note": "how it was trained"}
    assert saved.sha256 == entry.sha256 and saved.budget == {"gradient_steps": 5} and again.results == saved.results
    with pytest.raises(RegistryError, match="not bundled"):
        record_results("hi-kitchen-partial", {"normalized_score": 1.0}, registry)


def test_every_registry_entry_names_a_known_algorithm_and_task() -> None:
    from habi_zoo.algos import ALGORITHM_NAMES, algorithm_class

    for name, entry in load_registry().items():
        assert entry.algo in ALGORITHM_NAMES, name
        assert name.startswith(f"{entry.algo}-") and entry.task in TASKS, name
        assert algorithm_class(entry.algo).algorithm_name.lower() == entry.algo


def test_list_prints_a_table_and_json(hub: FakeHub) -> None:
    table = subprocess.run(
        [sys.executable, "-m", "habi_zoo", "list"], env=dict(os.environ), capture_output=True, text=True, timeout=120
    )
    assert table.returncode == 0, table.stderr
    header, rule, *rows = table.stdout.splitlines()
    assert header.split() == ["name", "status", "task", "dataset", "score", "decisions/s", "file"]
    assert set(rule.replace(" ", "")) == {"-"}
    umaze = next(line for line in rows if line.startswith("hi-maze2d-umaze "))
    recorded = load_registry()["hi-maze2d-umaze"].results or {}
    assert f"{recorded['normalized_score']:.1f}" in umaze and "bundled" in umaze
    as_json = subprocess.run(
        [sys.executable, "-m", "habi_zoo", "list", "--json", "--algo", "dv"],
        env=dict(os.environ),
        capture_output=True,
        text=True,
        timeout=120,
    )
    parsed = json.loads(as_json.stdout)
    assert parsed and {r["algo"] for r in parsed} == {"dv"}
    assert {r["name"] for r in parsed} == {n for n, e in load_registry().items() if e.algo == "dv"}


def test_the_bundle_command_records_its_evaluations_beside_the_bundled_file(
    umaze_small: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from habi_zoo.cli.zoo import bundle_main
    from habi_zoo.registry import read_eval_record

    registry = tmp_path / "checkpoints.yaml"
    shutil.copy(checkpoints_file(), registry)
    monkeypatch.setenv("HABI_ZOO_REGISTRY", str(registry))
    DQL("MlpPolicy", "maze2d-umaze", seed=0, **TINY).learn(5, log_interval=0).save(tmp_path / "run.zip")
    for file, score in (("eval.json", 12.5), ("n1.json", 9.5)):
        row = {
            "name": str(tmp_path / "run.zip"),
            "normalized_score": score,
            "mean_return": 2.5,
            "episodes": 4,
            "decisions_per_second": 100.0,
            "returns": [1, 2, 3, 4],
        }
        (tmp_path / file).write_text(json.dumps([row]))
    argv = [NAME, str(tmp_path / "run.zip"), "--eval", str(tmp_path / "eval.json")]
    assert bundle_main([*argv, "--extra-eval", f"n1={tmp_path / 'n1.json'}"]) == 0
    main, n1 = read_eval_record(NAME), read_eval_record(NAME, "-n1")
    assert main is not None and (main["name"], main["normalized_score"], main["returns"]) == (NAME, 12.5, [1, 2, 3, 4])
    assert n1 is not None and n1["normalized_score"] == 9.5
    assert (tmp_path / "zoo" / "evals" / f"{NAME}.json").is_file()  # beside the registry in use
    results = load_registry(registry)[NAME].results
    assert results is not None and results["normalized_score"] == 12.5 and results["n1"]["normalized_score"] == 9.5


def test_the_bundle_command_saves_a_decision_rule_as_the_file_s_own(
    umaze_small: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    from habi_zoo.cli.zoo import bundle_main

    registry = tmp_path / "checkpoints.yaml"
    shutil.copy(checkpoints_file(), registry)
    monkeypatch.setenv("HABI_ZOO_REGISTRY", str(registry))
    DQL("MlpPolicy", "maze2d-umaze", seed=0, **TINY).learn(5, log_interval=0).save(tmp_path / "run.zip")
    assert bundle_main([NAME, str(tmp_path / "run.zip"), "--sampler", "n_candidates=1", "inference_actor=ema"]) == 0
    bundled = DQL.load(tmp_path / "zoo" / f"{NAME}.zip")
    assert (bundled.n_candidates, bundled.inference_actor) == (1, "ema")  # predict() decides by the rule
    assert bundle_main([NAME, str(tmp_path / "run.zip"), "--sampler", "n_candidate=1"]) == 2
    assert "n_candidates" in capsys.readouterr().err  # the error names the valid keys
