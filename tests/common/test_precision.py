"""precision: fp32 | bf16 for all three algorithms, on tiny nets (bf16 may be emulated here)."""

import json
import warnings
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import torch

from habi_zoo import DQL, DV, HI
from habi_zoo.algos.base import OfflineAlgorithm
from habi_zoo.algos.hyperparams import load_hyperparams
from habi_zoo.common.precision import native_bf16
from tests.algos.dql.helpers import TINY, dict_dataset
from tests.algos.dv.test_dv import TINY_DV
from tests.algos.hi.test_hi import TINY_HI

OBS = {"observation": np.zeros((4, 3), np.float32), "desired_goal": np.ones((4, 2), np.float32)}


class _Teacher:
    """A fixed teacher: candidates a = tanh(w s) + k/n, valued by -|a|."""

    def propose(self, obs_batch: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
        base = np.tanh(obs_batch[:, :2])[:, None, :]
        actions = np.clip(base + np.linspace(-1, 1, n)[None, :, None], -2, 2).astype(np.float32)
        return actions, -np.abs(actions).sum(-1)


def make(algo: str, precision: str, seed: int = 0) -> OfflineAlgorithm:
    data = dict_dataset()
    if algo == "dql":
        return DQL("MlpPolicy", data, seed=seed, precision=precision, **TINY)
    if algo == "dv":
        return DV("MlpPolicy", data, seed=seed, precision=precision, **TINY_DV)
    return HI("MlpPolicy", data, teacher=_Teacher(), label_cache=None, seed=seed, precision=precision, **TINY_HI)


def learn(model: OfflineAlgorithm, steps: int, **kwargs: Any) -> OfflineAlgorithm:
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", "precision='bf16'", UserWarning)
        return model.learn(steps, log_interval=0, **kwargs)


ALGOS = ["dql", "dv", "hi"]


@pytest.mark.parametrize("algo", ALGOS)
def test_a_bf16_step_moves_the_weights_like_an_fp32_step(algo: str) -> None:
    start = make(algo, "fp32")
    fp32, bf16 = make(algo, "fp32"), make(algo, "bf16")
    with bf16._autocast():  # the step below really computes in bfloat16
        assert torch.nn.functional.linear(torch.ones(2, 2), torch.ones(2, 2)).dtype == torch.bfloat16
    learn(fp32, 1)
    learn(bf16, 1)
    moved = agreeing = 0
    for name, before in start.policy.state_dict().items():
        a, b = fp32.policy.state_dict()[name], bf16.policy.state_dict()[name]
        assert b.dtype == torch.float32, name  # master weights stay float32
        step = (a - before).abs()
        if step.max() == 0:
            continue
        # Adam's first step is lr * sign(grad): bf16 must move each weight as fp32 does, except
        # where the gradient is ~0 and its sign is rounding noise (e.g. attention's key bias)
        agree = ((b - before) - (a - before)).abs() <= 0.1 * step.max() + 1e-7
        moved, agreeing = moved + agree.numel(), agreeing + int(agree.sum())
    assert moved > 0 and agreeing >= 0.99 * moved


@pytest.mark.parametrize("algo", ALGOS)
def test_a_bf16_trained_model_saves_fp32_and_reloads_with_identical_actions(algo: str, tmp_path: Path) -> None:
    model = learn(make(algo, "bf16"), 12)
    path = tmp_path / "model.zip"
    model.save(path)
    with zipfile.ZipFile(path) as archive:
        config = json.loads(archive.read("config.json"))
        weights = archive.read("model.safetensors")
    header = json.loads(weights[8 : 8 + int.from_bytes(weights[:8], "little")])
    assert {v["dtype"] for k, v in header.items() if k != "__metadata__"} == {"F32"}
    assert config["hyperparameters"]["precision"] == "bf16"
    assert not {"bf16", "bf16_training"} & set(config["hyperparameters"])
    loaded = type(model).load(path)
    np.testing.assert_array_equal(loaded.predict(OBS, deterministic=True)[0], model.predict(OBS, deterministic=True)[0])


@pytest.mark.parametrize("algo", ALGOS)
def test_resuming_a_bf16_run_is_exact(algo: str, tmp_path: Path) -> None:
    straight = learn(make(algo, "bf16"), 10)
    first = learn(make(algo, "bf16"), 6)
    first.save(tmp_path / "part.zip")
    first.save_training_state(tmp_path / "part.state")
    resumed = type(first).load(tmp_path / "part.zip")
    resumed.set_dataset(dict_dataset())
    if isinstance(resumed, HI):
        resumed.teacher, resumed.label_cache = _Teacher(), None
    resumed.load_training_state(tmp_path / "part.state")
    learn(resumed, 4, reset_num_timesteps=False)
    assert resumed.num_timesteps == straight.num_timesteps == 10
    for (name, a), b in zip(straight.policy.state_dict().items(), resumed.policy.state_dict().values(), strict=True):
        assert torch.equal(a, b), name


@pytest.mark.parametrize(("cls", "legacy"), [(DQL, "bf16"), (DV, "bf16_training")])
def test_the_old_precision_keys_still_load(cls: type[OfflineAlgorithm], legacy: str) -> None:
    assert cls.config_class.from_kwargs({legacy: True}).precision == "bf16"
    assert cls.config_class.from_kwargs({legacy: False}).precision == "fp32"
    assert cls.config_class.from_kwargs({legacy: True, "precision": "bf16"}).precision == "bf16"
    assert "precision" in cls.config_class.from_kwargs({legacy: True}).to_dict()
    assert legacy not in cls.config_class.from_kwargs({legacy: True}).to_dict()
    with pytest.raises(ValueError, match="disagree"):
        cls.config_class.from_kwargs({legacy: True, "precision": "fp32"})
    with pytest.raises(ValueError, match="true or false"):
        cls.config_class.from_kwargs({legacy: "yes"})


def test_a_checkpoint_written_with_the_old_key_loads(tmp_path: Path) -> None:
    model = DQL("MlpPolicy", dict_dataset(), seed=0, **TINY)
    path = tmp_path / "old.zip"
    model.save(path)
    with zipfile.ZipFile(path) as archive:
        files = {name: archive.read(name) for name in archive.namelist()}
    config = json.loads(files["config.json"])
    del config["hyperparameters"]["precision"]
    config["hyperparameters"]["bf16"] = True  # as releases before `precision` wrote it
    files["config.json"] = json.dumps(config).encode()
    with zipfile.ZipFile(path, "w") as archive:
        for name, data in files.items():
            archive.writestr(name, data)
    assert DQL.load(path).config.precision == "bf16"


def test_bad_precision_names_the_choices() -> None:
    for cls in (DQL, DV, HI):
        with pytest.raises(ValueError, match="precision must be one of fp32, bf16"):
            cls.config_class.from_kwargs({"precision": "fp16"})


def test_yaml_profiles_accept_precision_and_the_old_keys(tmp_path: Path) -> None:
    (tmp_path / "dql.yml").write_text(
        "default: {n_timesteps: 10, precision: bf16}\nmaze2d-umaze: {cpu: {bf16: false}}\n"
    )
    paper = load_hyperparams("dql", "maze2d-umaze", DQL.config_class, "paper", tmp_path)
    cpu = load_hyperparams("dql", "maze2d-umaze", DQL.config_class, "cpu", tmp_path)
    assert DQL.config_class.from_kwargs({k: v for k, v in paper.items() if k != "n_timesteps"}).precision == "bf16"
    with pytest.raises(ValueError, match="disagree"):
        DQL.config_class.from_kwargs({k: v for k, v in cpu.items() if k != "n_timesteps"})


def test_emulated_bf16_warns_and_fp32_does_not() -> None:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        make("dql", "fp32").learn(1, log_interval=0)
        make("dql", "bf16").learn(1, log_interval=0)
    emulated = [w for w in caught if "precision='bf16'" in str(w.message)]
    assert len(emulated) == (0 if native_bf16(torch.device("cpu")) else 1)
