"""Evaluation environments for tasks and datasets."""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any

import gymnasium as gym
import gymnasium_robotics

from habi_zoo.data.minari_io import open_minari
from habi_zoo.data.tasks import TASKS, get_task

gym.register_envs(gymnasium_robotics)


def _env_factory(task_or_id: str, render_mode: str | None, overrides: dict[str, Any]) -> Callable[[], gym.Env]:
    if task_or_id in TASKS or "/" not in task_or_id:
        task = get_task(task_or_id)
        kwargs = {**task.eval_env_kwargs, **overrides}
        if render_mode is not None:
            kwargs["render_mode"] = render_mode
        return lambda: gym.make(task.eval_env_id, **kwargs)

    dataset = open_minari(task_or_id)
    extra = dict(overrides, **({"render_mode": render_mode} if render_mode else {}))
    return lambda: dataset.recover_environment(eval_env=True, **extra)


def make_env(
    task_or_id: str,
    seed: int | None = None,
    render_mode: str | None = None,
    n_envs: int | None = None,
    **overrides: Any,
) -> gym.Env | gym.vector.VectorEnv:
    """The evaluation env of a task (from the task table) or of a dataset id (its eval_env_spec).

    With ``n_envs`` a ``SyncVectorEnv`` of that many copies; ``seed`` seeds the first reset
    (copy i gets ``seed + i``) and the action space(s). ``overrides`` replace env kwargs.
    """
    if render_mode is not None and render_mode != "human":
        os.environ.setdefault("MUJOCO_GL", "egl")  # headless rendering
    factory = _env_factory(task_or_id, render_mode, overrides)
    env: gym.Env | gym.vector.VectorEnv
    if n_envs is None:
        env = factory()
    else:
        if n_envs < 1:
            raise ValueError(f"n_envs must be >= 1, got {n_envs}")
        env = gym.vector.SyncVectorEnv([factory for _ in range(n_envs)])
    if seed is not None:
        env.reset(seed=seed)
        env.action_space.seed(seed)
    return env
