"""Where the published experts are: a local copy of DLR-RM/rl-trained-agents (data, never vendored)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import gymnasium as gym

EXPERTS_ENV_VAR = "HABI_ZOO_EXPERTS_DIR"


def default_experts_dir() -> Path | None:
    """``$HABI_ZOO_EXPERTS_DIR``, else ``shared/data/rl-trained-agents`` beside the checkout."""
    env = os.environ.get(EXPERTS_ENV_VAR)
    if env:
        return Path(env)
    guess = Path(__file__).resolve().parents[3] / "shared" / "data" / "rl-trained-agents"
    return guess if guess.is_dir() else None


def require_experts_dir(experts_dir: Path | None) -> Path:
    """``experts_dir``, or a clear error naming how to provide one."""
    if experts_dir is None:
        raise FileNotFoundError(
            f"no experts folder: pass --experts-dir or set {EXPERTS_ENV_VAR} to a copy of "
            "DLR-RM/rl-trained-agents (the folder holding tqc/<Env>-v3_1/ and trpo/Ant-v3_1/)"
        )
    return Path(experts_dir)


def zoo_custom_objects(observation_space: gym.Space[Any], action_space: gym.Space[Any]) -> dict[str, Any]:
    """``custom_objects`` for loading an rl-baselines3-zoo agent: the zoo pickled ``-v3`` gym spaces and
    learning-rate schedules; these replace them rather than unpickle them."""
    return {
        "learning_rate": 0.0,
        "lr_schedule": lambda _: 0.0,
        "observation_space": observation_space,
        "action_space": action_space,
    }
