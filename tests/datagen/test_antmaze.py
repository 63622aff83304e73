import hashlib
from pathlib import Path

import minari
import numpy as np
import pytest

from habi_zoo.data.minari_io import is_local
from habi_zoo.data.tasks import ANTMAZE_EVAL_MAPS
from habi_zoo.datagen.antmaze import AntMazeRecipe, EpisodeAwareFollower, generate_antmaze
from habi_zoo.datagen.goal_ant import GoalAntFollower
from habi_zoo.datagen.staging import STAGING_DIRNAME
from habi_zoo.envs.make_env import make_env

TINY = AntMazeRecipe(steps=60, episode_steps=25, chunk_steps=40, ref_episodes=1)


@pytest.fixture()
def goal_ant(goal_ant_file: Path) -> Path:
    return goal_ant_file


def test_a_tiny_antmaze_dataset_loads_with_minari_and_recovers_its_envs(empty_root: Path, goal_ant: Path) -> None:
    dataset_id = generate_antmaze("antmaze-medium-diverse", TINY, goal_ant=goal_ant, progress=False)
    assert dataset_id == "habi-zoo/antmaze/medium-diverse-v0"
    dataset = minari.load_dataset(dataset_id)
    assert dataset.total_steps == 60
    # episodes end at the time limit (25), and at each write (40, Minari's checkpoint interval)
    episodes = list(dataset.iterate_episodes())
    assert [len(e.actions) for e in episodes] == [25, 15, 20]
    first = episodes[0]
    assert first.truncations[-1] and not first.terminations.any()
    assert set(first.observations) == {"observation", "achieved_goal", "desired_goal"}
    assert first.observations["observation"].shape == (26, 27) and first.actions.shape == (25, 8)
    assert np.all(np.abs(first.actions) <= 1.0)
    assert set(first.infos) == {"success", "qpos", "qvel", "goal"}
    np.testing.assert_array_equal(first.infos["qpos"][:, :2], first.observations["achieved_goal"])
    np.testing.assert_array_equal(first.infos["qvel"], first.observations["observation"][:, 13:])
    assert first.infos["qpos"].shape == (26, 15) and first.infos["qvel"].shape == (26, 14)
    assert set(np.unique(first.rewards)) <= {0.0, 1.0}  # the sparse reward
    meta = dataset.storage.metadata
    recipe = meta["habi_zoo_recipe"]
    assert recipe["generator"] == "antmaze" and recipe["action_noise"] == 0.2 and recipe["seed"] == 123
    assert recipe["goal_ant"]["sha256"] == hashlib.sha256(goal_ant.read_bytes()).hexdigest()
    assert recipe["goal_ant"]["gradient_steps"] == 10
    assert "not D4RL's data" in meta["description"]
    env = dataset.recover_environment()
    assert env.spec.id == "AntMaze_Medium_Diverse_GR-v4" and env.spec.kwargs["continuing_task"] is True
    eval_env = dataset.recover_environment(eval_env=True)
    assert eval_env.spec.kwargs["maze_map"] == ANTMAZE_EVAL_MAPS["medium"]
    env.close()
    eval_env.close()


def test_without_a_goal_ant_or_interrupted_nothing_is_written(empty_root: Path, goal_ant: Path) -> None:
    with pytest.raises(FileNotFoundError, match="habi-zoo datasets train-ant"):
        generate_antmaze("antmaze-large-play", TINY, goal_ant=empty_root / "none.zip", progress=False)

    def interrupt(step: int) -> None:
        if step == 50:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        generate_antmaze("antmaze-large-play", TINY, goal_ant=goal_ant, progress=False, on_step=interrupt)
    assert not is_local("habi-zoo/antmaze/large-play-v0")
    assert not (empty_root / STAGING_DIRNAME).exists()
    with pytest.raises(ValueError, match="not an antmaze task"):
        generate_antmaze("maze2d-large", TINY, goal_ant=goal_ant)
    with pytest.raises(ValueError, match="planner must be one of"):
        generate_antmaze("antmaze-large-play", AntMazeRecipe(planner="astar"), goal_ant=goal_ant)


def test_the_reference_follower_plans_again_after_a_reset() -> None:
    plans: list[np.ndarray] = []

    class Recording(GoalAntFollower):
        def reset(self, obs: dict[str, np.ndarray]) -> None:
            plans.append(obs["achieved_goal"].copy())
            super().reset(obs)

    class Still:
        def reset(self, obs: np.ndarray) -> None:
            pass

        def __call__(self, obs: np.ndarray) -> np.ndarray:
            return np.zeros(8, dtype=np.float32)

    env = make_env("antmaze-large-play")
    follower = EpisodeAwareFollower(Recording(env.unwrapped.maze, Still()))
    obs, _ = env.reset(seed=0)
    follower(obs)
    obs, *_ = env.step(follower(obs))
    assert len(plans) == 1  # a step is not a reset
    far = {**obs, "achieved_goal": obs["achieved_goal"] + 4.0}
    follower(far)
    assert len(plans) == 2
    env.close()
