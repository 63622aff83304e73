import gymnasium as gym
import numpy as np
import pytest

from habi_zoo.data.tasks import TASKS, UnknownTaskError
from habi_zoo.envs import make_env


@pytest.mark.parametrize("task_name", list(TASKS))
def test_every_task_env_constructs_and_steps(task_name: str) -> None:
    task = TASKS[task_name]
    env = make_env(task_name, seed=0)
    try:
        assert env.spec is not None and env.spec.id == task.eval_env_id
        assert env.spec.max_episode_steps == task.horizon
        obs, _ = env.reset(seed=0)
        if task.obs_keys:
            assert all(key in obs for key in task.obs_keys)
        obs, reward, _terminated, _truncated, _ = env.step(env.action_space.sample())
        assert np.isfinite(float(reward))
    finally:
        env.close()


def test_vectorized_envs_are_seeded_per_copy() -> None:
    envs = make_env("hopper-medium", n_envs=2)
    first, _ = envs.reset(seed=5)
    again, _ = envs.reset(seed=5)
    envs.close()
    assert isinstance(envs, gym.vector.SyncVectorEnv) and first.shape == (2, 11)
    np.testing.assert_array_equal(first, again)
    assert not np.array_equal(first[0], first[1])


def test_kitchen_eval_env_pays_each_subtask_once() -> None:
    env = make_env("kitchen-complete")
    kwargs = env.spec.kwargs
    env.close()
    assert kwargs["tasks_to_complete"] == ["microwave", "kettle", "light switch", "slide cabinet"]
    assert kwargs.get("remove_task_when_completed", True)


def test_dataset_id_uses_its_own_eval_env_spec(umaze_small: str) -> None:
    env = make_env(umaze_small)
    assert env.spec.max_episode_steps == 300 and env.spec.kwargs["reset_target"] is False
    env.close()


def test_bad_arguments() -> None:
    with pytest.raises(UnknownTaskError, match="hopper-medium"):
        make_env("hoper-medium")
    with pytest.raises(ValueError, match="n_envs must be >= 1"):
        make_env("hopper-medium", n_envs=0)
