import os
import pickle
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from sb3_contrib import TRPO
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from habi_zoo.datagen.ant_expert import ANT_V3_OBS_DIM, AntExpert, load_obs_normalizer, trpo_ant_dir


def _ant_v3_env() -> gym.Env:
    return gym.make("Ant-v4", use_contact_forces=True)


def _save_statistics(path: Path) -> VecNormalize:
    vec = VecNormalize(DummyVecEnv([_ant_v3_env]), clip_obs=7.0)
    vec.obs_rms.mean = np.linspace(-1.0, 1.0, ANT_V3_OBS_DIM)
    vec.obs_rms.var = np.linspace(0.5, 2.0, ANT_V3_OBS_DIM)
    path.parent.mkdir(parents=True, exist_ok=True)
    vec.save(str(path))
    return vec


def test_statistics_read_from_an_sb3_pickle_normalize_like_vecnormalize(tmp_path: Path) -> None:
    vec = _save_statistics(tmp_path / "vecnormalize.pkl")
    normalize = load_obs_normalizer(tmp_path / "vecnormalize.pkl")
    obs = np.random.default_rng(0).normal(size=(3, ANT_V3_OBS_DIM)) * 5
    np.testing.assert_allclose(normalize(obs), vec.normalize_obs(obs), rtol=1e-5, atol=1e-5)
    assert normalize.clip_obs == 7.0


class _Exploit:
    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self) -> tuple[object, tuple[str]]:
        return os.system, (f"touch {self.marker}",)


def test_statistics_loader_runs_no_code_from_the_pickle(tmp_path: Path) -> None:
    marker, path = tmp_path / "pwned", tmp_path / "evil.pkl"
    path.write_bytes(pickle.dumps(_Exploit(marker)))
    with pytest.raises(ValueError, match="not a VecNormalize statistics file"):
        load_obs_normalizer(path)
    assert not marker.exists()


def test_statistics_of_another_env_are_refused(tmp_path: Path) -> None:
    vec = VecNormalize(DummyVecEnv([lambda: gym.make("Hopper-v5")]))
    vec.save(str(tmp_path / "hopper.pkl"))
    with pytest.raises(ValueError, match="Ant-v3 statistics"):
        load_obs_normalizer(tmp_path / "hopper.pkl")


def test_expert_folder_is_checked(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match=r"no experts folder"):
        trpo_ant_dir(None)
    with pytest.raises(FileNotFoundError, match=r"Ant-v3\.zip"):
        trpo_ant_dir(tmp_path)


def test_a_zoo_layout_trpo_agent_acts_on_the_27d_ant_state(tmp_path: Path) -> None:
    folder = tmp_path / "trpo" / "Ant-v3_1"
    _save_statistics(folder / "Ant-v3" / "vecnormalize.pkl")
    TRPO("MlpPolicy", _ant_v3_env(), policy_kwargs={"net_arch": [8]}, seed=0, device="cpu").save(folder / "Ant-v3.zip")
    expert = AntExpert(tmp_path)
    action = expert(np.zeros(27))
    assert action.shape == (8,) and action.dtype == np.float32
    assert np.all(np.abs(action) <= 1.0)
    for state in np.random.default_rng(0).normal(size=(20, 27)):  # the very numbers of SB3's predict
        obs = np.zeros(ANT_V3_OBS_DIM)
        obs[:27] = state
        predicted, _ = expert.model.predict(expert.normalize(obs), deterministic=True)
        np.testing.assert_array_equal(expert(state), np.clip(predicted.astype(np.float32), -1.0, 1.0))
