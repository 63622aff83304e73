"""OfflineAlgorithm's constructor contract shared by DQL, DV and HI."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import torch
from torch import nn

from habi_zoo.algos import ALGORITHM_NAMES, algorithm_class, algorithm_key


@pytest.mark.parametrize("algo", ALGORITHM_NAMES)
def test_a_policy_other_than_mlppolicy_is_refused_not_ignored(algo: str) -> None:
    cls = algorithm_class(algo)
    for wrong in ("CnnPolicy", nn.Linear):
        with pytest.raises(ValueError, match="MlpPolicy"):
            cls(wrong, None)


def test_algorithm_names_resolve_in_either_case_and_unknown_ones_list_the_known() -> None:
    assert algorithm_key("HI") == algorithm_key("hi") == "hi"
    assert algorithm_class("DQL").algorithm_name == "DQL"
    with pytest.raises(ValueError, match="dql, dv, hi"):
        algorithm_key("ppo")


def test_inference_settings_are_saved_once_and_validated(tmp_path: Path) -> None:
    from habi_zoo.algos.hi import HI
    from habi_zoo.common.checkpoint import read_header
    from tests.algos.dql.helpers import dict_dataset

    habit = HI("MlpPolicy", dict_dataset(), seed=0, latent_dim=8, hidden_size=16, n_candidates=5)
    assert habit.sampler.n_candidates == habit.n_candidates == 5
    habit.n_candidates = 1
    habit.save(tmp_path / "habit.zip")
    header = read_header(tmp_path / "habit.zip")
    assert header.sampler == {"n_candidates": 1, "batch_precision": "float32"}
    assert "n_candidates" not in header.hyperparameters  # one value in the file, not two
    assert HI.load(tmp_path / "habit.zip").n_candidates == 1
    assert HI.load(tmp_path / "habit.zip", n_candidates=3).n_candidates == 3
    for key, value, message in [
        ("n_candidates", 0, "must be like"),
        ("batch_precision", "fp16", "must be one of float32, bfloat16"),
    ]:
        with pytest.raises(ValueError, match=message):
            setattr(habit, key, value)
    with pytest.raises(ValueError, match="Did you mean: n_candidates"):
        HI.load(tmp_path / "habit.zip", n_candidatez=3)
    assert habit.n_candidates == 1  # a refused change leaves the settings as they were


@pytest.mark.parametrize("algo", ["dql", "dv"])
def test_an_inference_only_file_acts_the_same_and_trains_on(algo: str, tmp_path: Path) -> None:
    from habi_zoo.common.checkpoint import read_header
    from tests.algos.dql.helpers import TINY, dict_dataset
    from tests.algos.dv.test_dv import TINY_DV

    cls = algorithm_class(algo)
    model = cls("MlpPolicy", dict_dataset(), seed=0, **(TINY if algo == "dql" else TINY_DV)).learn(30, log_interval=0)
    model.save(tmp_path / "full.zip")
    model.save(tmp_path / "lean.zip", inference_only=True)
    omitted = {"dql": ("actor", "critic"), "dv": ("invdyn", "planner")}[algo]
    assert read_header(tmp_path / "lean.zip").omitted == omitted
    assert (tmp_path / "lean.zip").stat().st_size < 0.8 * (tmp_path / "full.zip").stat().st_size
    obs = {"observation": np.zeros((4, 3), np.float32), "desired_goal": np.ones((4, 2), np.float32)}
    lean = cls.load(tmp_path / "lean.zip")
    np.testing.assert_array_equal(lean.predict(obs, deterministic=True)[0], model.predict(obs, deterministic=True)[0])
    for part in omitted:  # rebuilt from the kept twin, so --trained-agent trains on from there
        kept = getattr(lean.policy, {"actor": "actor_ema", "critic": "critic_target"}.get(part, f"{part}_ema"))
        for rebuilt, twin in zip(getattr(lean.policy, part).parameters(), kept.parameters(), strict=True):
            assert torch.equal(rebuilt, twin)
    lean.set_dataset(dict_dataset())
    lean.learn(5, reset_num_timesteps=False, log_interval=0)
    assert lean.num_timesteps == 35


def test_dql_keeps_the_online_actor_when_it_acts_with_it(tmp_path: Path) -> None:
    from habi_zoo.algos.dql import DQL
    from habi_zoo.common.checkpoint import read_header
    from tests.algos.dql.helpers import TINY, dict_dataset

    model = DQL("MlpPolicy", dict_dataset(), seed=0, inference_actor="online", **TINY).learn(20, log_interval=0)
    model.save(tmp_path / "lean.zip", inference_only=True)
    assert read_header(tmp_path / "lean.zip").omitted == ("actor_ema", "critic")


def test_an_inference_only_file_refuses_settings_that_need_what_it_left_out(tmp_path: Path) -> None:
    from habi_zoo.algos.dql import DQL
    from habi_zoo.common.checkpoint import CheckpointError
    from tests.algos.dql.helpers import TINY, dict_dataset

    DQL("MlpPolicy", dict_dataset(), seed=0, **TINY).save(tmp_path / "lean.zip", inference_only=True)
    with pytest.raises(CheckpointError, match="act with actor, which this inference-only checkpoint left out"):
        DQL.load(tmp_path / "lean.zip", inference_actor="online")
    lean = DQL.load(tmp_path / "lean.zip")
    with pytest.raises(CheckpointError, match="left out"):
        lean.inference_actor = "online"
    assert lean.inference_actor == "ema"
    lean.set_dataset(dict_dataset())
    lean.learn(2, log_interval=0)  # trained on, the rebuilt actor is the model's own
    lean.inference_actor = "online"


def test_same_model_reads_an_older_header_with_the_defaults_of_newer_keys(tmp_path: Path) -> None:
    import json
    import zipfile

    from habi_zoo.algos import same_model
    from habi_zoo.common.checkpoint import CONFIG_MEMBER
    from tests.algos.dql.helpers import TINY, dict_dataset

    cls = algorithm_class("dql")
    model = cls("MlpPolicy", dict_dataset(), seed=0, **TINY).learn(5, log_interval=0)
    model.save(tmp_path / "new.zip", inference_only=True)

    def rewritten(name: str, change: Callable[[dict[str, Any]], None]) -> Path:
        with zipfile.ZipFile(tmp_path / "new.zip") as zf:
            members = {member: zf.read(member) for member in zf.namelist()}
        config = json.loads(members[CONFIG_MEMBER])
        change(config)
        members[CONFIG_MEMBER] = json.dumps(config).encode()
        with zipfile.ZipFile(tmp_path / name, "w") as zf:
            for member, data in members.items():
                zf.writestr(member, data)
        return tmp_path / name

    def older(config: dict[str, Any]) -> None:  # written before the key existed, at its default
        del config["hyperparameters"]["lr_decay_steps"]
        config["library_versions"] = {"torch": "0.0"}

    assert same_model(tmp_path / "new.zip", rewritten("old.zip", older))
    assert not same_model(tmp_path / "new.zip", rewritten("eta.zip", lambda c: c["hyperparameters"].update(eta=0.5)))
    assert not same_model(tmp_path / "new.zip", rewritten("seed.zip", lambda c: c.update(seed=1)))
    model.learn(1, reset_num_timesteps=False, log_interval=0)
    model.save(tmp_path / "trained.zip", inference_only=True)
    assert not same_model(tmp_path / "new.zip", tmp_path / "trained.zip")
