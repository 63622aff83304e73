from pathlib import Path

import gymnasium as gym
import minari
import numpy as np
import pytest

from habi_zoo.data.minari_io import is_local
from habi_zoo.data.tasks import POINTMAZE_EVAL_MAPS
from habi_zoo.datagen.pointmaze import PointMazeRecipe, WaypointController, cell_path, dfs_path, generate_pointmaze
from habi_zoo.datagen.staging import STAGING_DIRNAME, DatasetExistsError
from habi_zoo.envs import make_env

UMAZE = [[1, 1, 1, 1, 1], [1, 0, 0, 0, 1], [1, 1, 1, 0, 1], [1, 0, 0, 0, 1], [1, 1, 1, 1, 1]]


def test_dfs_path_walks_the_u() -> None:
    path = dfs_path(UMAZE, (3, 1), (1, 1))
    cell, walked = (3, 1), [(3, 1)]
    while cell != (1, 1):
        cell = path[cell]
        walked.append(cell)
    assert walked == [(3, 1), (3, 2), (3, 3), (2, 3), (1, 3), (1, 2), (1, 1)]
    assert dfs_path(UMAZE, (1, 1), (1, 1)) == {}


def test_the_shortest_planner_passes_the_fewest_cells_where_depth_first_wanders() -> None:
    open_room = [[1, 1, 1, 1, 1], [1, 0, 0, 0, 1], [1, 0, 0, 0, 1], [1, 0, 0, 0, 1], [1, 1, 1, 1, 1]]
    start, goal = (1, 1), (1, 3)
    assert len(cell_path(open_room, start, goal, "shortest")) == 2  # straight along the top row
    assert len(cell_path(open_room, start, goal, "dfs")) > 2
    assert cell_path(open_room, start, goal, "dfs") == dfs_path(open_room, start, goal)
    with pytest.raises(ValueError, match="planner must be one of"):
        cell_path(open_room, start, goal, "astar")


def test_dfs_path_rejects_unreachable_goals() -> None:
    walled = [[1, 1, 1], [1, 0, 1], [1, 1, 1], [1, 0, 1], [1, 1, 1]]
    with pytest.raises(ValueError, match="unreachable"):
        dfs_path(walled, (1, 1), (3, 1))


@pytest.mark.parametrize("task_name", ["maze2d-umaze", "maze2d-medium", "maze2d-large"])
def test_noiseless_controller_reaches_the_eval_goal(task_name: str) -> None:
    env = make_env(task_name)
    controller = WaypointController(env.unwrapped.maze, np.random.RandomState(0))
    obs, _ = env.reset(seed=3)
    rewards = []
    for _ in range(env.spec.max_episode_steps):
        obs, reward, terminated, truncated, _ = env.step(controller(obs))
        rewards.append(float(reward))
        if terminated or truncated:
            break
    env.close()
    first_hit = rewards.index(1.0)  # reaches the goal...
    assert np.mean(rewards[first_hit:]) > 0.9  # ...and stays on it


def test_small_regeneration_reproduces_minari_reference_scores(umaze_small: str) -> None:
    dataset = minari.load_dataset(umaze_small)
    meta = dataset.storage.metadata
    # Published for D4RL/pointmaze/umaze-v2: 13.49 / 218.70 (100 episodes); 20 here, so looser.
    assert meta["ref_max_score"] == pytest.approx(218.70, rel=0.05)
    assert 0 < meta["ref_min_score"] < 0.25 * meta["ref_max_score"]  # random policy, noisy over 20 episodes
    assert meta["habi_zoo_recipe"]["seed"] == 123 and meta["habi_zoo_recipe"]["noise_std"] == 0.5
    assert "not the official dataset" in meta["description"]
    eval_env = dataset.recover_environment(eval_env=True)
    assert eval_env.spec.max_episode_steps == 300
    assert eval_env.spec.kwargs["maze_map"] == POINTMAZE_EVAL_MAPS["umaze"]
    assert eval_env.spec.kwargs["reset_target"] is False
    eval_env.close()
    # ~72 steps per goal-reaching episode, like Minari's 13,210 episodes per 1M steps.
    assert 200 <= dataset.total_episodes <= 330
    episode = next(iter(dataset.iterate_episodes([0])))
    assert set(episode.infos) >= {"success", "qpos", "qvel", "goal"}
    assert episode.infos["success"][-1] and episode.truncations[-1]


def test_interrupted_generation_leaves_nothing(empty_root: Path) -> None:
    def interrupt(step: int) -> None:
        if step == 500:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        generate_pointmaze(
            "maze2d-medium", PointMazeRecipe(steps=2000, ref_episodes=2), progress=False, on_step=interrupt
        )
    assert not is_local("habi-zoo/pointmaze/medium-v2")
    assert not (empty_root / "habi-zoo").exists()
    assert not (empty_root / STAGING_DIRNAME).exists()


def test_existing_dataset_is_kept_unless_overwrite(empty_root: Path) -> None:
    recipe = PointMazeRecipe(steps=300, reset_every=100, ref_episodes=2)
    dataset_id = generate_pointmaze("maze2d-large", recipe, progress=False)
    first = minari.load_dataset(dataset_id)
    assert first.total_steps == 300
    with pytest.raises(DatasetExistsError, match="--overwrite"):
        generate_pointmaze("maze2d-large", recipe, progress=False)
    assert minari.load_dataset(dataset_id).total_steps == 300  # untouched
    generate_pointmaze("maze2d-large", PointMazeRecipe(steps=400, ref_episodes=2), progress=False, overwrite=True)
    assert minari.load_dataset(dataset_id).total_steps == 400
    assert not (empty_root / STAGING_DIRNAME).exists()


def test_recipe_rejects_non_positive_settings() -> None:
    with pytest.raises(ValueError, match="steps must be a positive integer"):
        generate_pointmaze("maze2d-umaze", PointMazeRecipe(steps=0))
    with pytest.raises(ValueError, match="not a maze2d task"):
        generate_pointmaze("hopper-medium", PointMazeRecipe(steps=10))


def test_controller_actions_follow_the_pd_law() -> None:
    env = gym.make("PointMaze_UMaze-v3", continuing_task=True, reset_target=True)
    obs, _ = env.reset(seed=0)
    controller = WaypointController(env.unwrapped.maze, np.random.RandomState(0))
    action = controller(obs)
    target = controller._target_xy
    np.testing.assert_allclose(action, 10 * (target - obs["achieved_goal"]) - obs["observation"][2:])
    env.close()
