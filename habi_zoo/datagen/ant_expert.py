"""rl-baselines3-zoo's published Ant-v3 TRPO agent, runnable on gymnasium's ants.

The agent saw Ant-v3's 111-d observation: ``qpos[2:]`` (13), ``qvel`` (14) and 84 contact-force
entries that were zeros under mujoco-py, normalized by VecNormalize statistics. Its statistics
file is an old-gym pickle; :func:`load_obs_normalizer` reads it without running any of its code.
"""

from __future__ import annotations

import io
import pickle
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import torch
from sb3_contrib import TRPO

from habi_zoo.datagen.ant_state import ANT_STATE_DIM
from habi_zoo.datagen.experts import require_experts_dir, zoo_custom_objects

ANT_V3_OBS_DIM = 111


@dataclass(frozen=True)
class ObsNormalizer:
    """VecNormalize's observation transform: ``clip((obs - mean) / sqrt(var + epsilon), +-clip_obs)``."""

    mean: np.ndarray
    var: np.ndarray
    clip_obs: float
    epsilon: float

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        """(..., 111) raw -> (..., 111) normalized, float32."""
        scaled = (obs - self.mean) / np.sqrt(self.var + self.epsilon)
        return np.clip(scaled, -self.clip_obs, self.clip_obs).astype(np.float32)


class _Record:
    """Stand-in for every class of the pickle other than NumPy's arrays: it keeps the state only."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        self.args = args

    def __setstate__(self, state: Any) -> None:
        self.state = state


_NUMPY_GLOBALS = {
    ("numpy", "ndarray"): np.ndarray,
    ("numpy", "dtype"): np.dtype,
    ("numpy.core.multiarray", "_reconstruct"): np._core.multiarray._reconstruct,  # type: ignore[attr-defined]
    ("numpy._core.multiarray", "_reconstruct"): np._core.multiarray._reconstruct,  # type: ignore[attr-defined]
    ("numpy.core.multiarray", "scalar"): np._core.multiarray.scalar,  # type: ignore[attr-defined]
    ("numpy._core.multiarray", "scalar"): np._core.multiarray.scalar,  # type: ignore[attr-defined]
}


class _StateOnlyUnpickler(pickle.Unpickler):
    """NumPy arrays are rebuilt; any other global becomes a :class:`_Record`, so nothing runs."""

    def find_class(self, module: str, name: str) -> Any:
        return _NUMPY_GLOBALS.get((module, name), _Record)


def _state(obj: Any, what: str) -> dict[str, Any]:
    state = getattr(obj, "state", None)
    if not isinstance(state, dict):
        raise ValueError(f"not a VecNormalize statistics file: {what} has no saved state")
    return state


def load_obs_normalizer(path: Path) -> ObsNormalizer:
    """The observation statistics of an SB3 ``vecnormalize.pkl`` (old gym or gymnasium)."""
    with open(path, "rb") as f:
        saved = _StateOnlyUnpickler(io.BytesIO(f.read())).load()
    state = _state(saved, str(path))
    try:
        rms = _state(state["obs_rms"], "obs_rms")
        mean, var = np.asarray(rms["mean"], np.float64), np.asarray(rms["var"], np.float64)
        clip_obs, epsilon = float(state["clip_obs"]), float(state["epsilon"])
    except KeyError as missing:
        raise ValueError(f"{path}: VecNormalize statistics without {missing}") from None
    if mean.shape != (ANT_V3_OBS_DIM,) or var.shape != (ANT_V3_OBS_DIM,):
        raise ValueError(f"{path}: expected Ant-v3 statistics of shape ({ANT_V3_OBS_DIM},), got {mean.shape}")
    return ObsNormalizer(mean, var, clip_obs, epsilon)


def trpo_ant_dir(experts_dir: Path | None) -> Path:
    """``<experts>/trpo/Ant-v3_1``, checked to hold the agent and its statistics."""
    folder = require_experts_dir(experts_dir) / "trpo" / "Ant-v3_1"
    for needed in (folder / "Ant-v3.zip", folder / "Ant-v3" / "vecnormalize.pkl"):
        if not needed.is_file():
            raise FileNotFoundError(f"TRPO Ant-v3 agent incomplete: expected {needed}")
    return folder


class AntExpert:
    """The TRPO Ant-v3 agent as a function of the 27-d ant state (contact forces zeroed)."""

    def __init__(self, experts_dir: Path | None) -> None:
        folder = trpo_ant_dir(experts_dir)
        self.path = folder / "Ant-v3.zip"
        self.normalize = load_obs_normalizer(folder / "Ant-v3" / "vecnormalize.pkl")
        obs_space = gym.spaces.Box(-np.inf, np.inf, (ANT_V3_OBS_DIM,), np.float64)
        act_space = gym.spaces.Box(-1.0, 1.0, (8,), np.float32)
        self.model = TRPO.load(self.path, custom_objects=zoo_custom_objects(obs_space, act_space), device="cpu")

    def __call__(self, state: np.ndarray) -> np.ndarray:
        """(27,) ant state -> (8,) deterministic action in [-1, 1], float32.

        The Gaussian's mean straight from the actor's layers: the same numbers as
        ``self.model.predict(..., deterministic=True)`` without its per-call checks and
        distribution objects, which cost more than the network.
        """
        obs = np.zeros(ANT_V3_OBS_DIM)
        obs[:ANT_STATE_DIM] = state
        policy = self.model.policy
        with torch.no_grad():
            x = torch.as_tensor(self.normalize(obs), dtype=torch.float32)[None]
            features = policy.pi_features_extractor(x)  # a Box: preprocessing is the float cast done here
            mean = policy.action_net(policy.mlp_extractor.forward_actor(features))
        return np.clip(mean.numpy()[0].astype(np.float32), -1.0, 1.0)
