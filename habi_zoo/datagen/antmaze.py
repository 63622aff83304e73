"""AntMaze datasets of habi-zoo's own: Minari's antmaze recipe, driven by habi-zoo's goal-reaching ant.

The recipe (Farama's ``create_antmaze_dataset.py``, the published v1 datasets):

- data envs ``AntMaze_Medium-v4`` (medium-play), ``AntMaze_Medium_Diverse_GR-v4``,
  ``AntMaze_Large-v4`` and ``AntMaze_Large_Diverse_GR-v4``, with ``continuing_task=True,
  reset_target=False`` and T=1000: 1M steps in 1,000 episodes that end only at the time limit,
  the first reset with seed 123 and each next one with the seed + 1;
- a waypoint planner over maze cells (switch radius 0.45; the fewest cells, as the Q-iteration
  solver of Minari's current script, where its v1 datasets used depth-first search) steering a
  goal-reaching ant that sees the 27-d ant state and the offset to its next waypoint; noise
  N(0, 0.2) per action dimension from one legacy NumPy stream seeded 123, clipped to [-1, 1];
- infos ``success``, ``qpos`` (15), ``qvel`` (14) and ``goal``; the env's sparse reward;
- eval env: the single start/goal map of the task (``ANTMAZE_EVAL_MAPS``); ref_min from a random
  policy and ref_max from the noiseless follower (Minari computes both).

The departure: Farama's goal-reaching SAC (``GoalReachAnt_model.zip``) is not published, so the
ant is habi-zoo's own (:mod:`habi_zoo.datagen.goal_ant`), read from a goal-ant file whose sha256,
steps and recipe the dataset's metadata records. The datasets are habi-zoo's, never D4RL's.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import minari
import numpy as np
from tqdm.auto import tqdm

from habi_zoo.data.tasks import TASK_METADATA_KEY, Task, get_task
from habi_zoo.datagen.goal_ant import MAZE_SWITCH_RADIUS, GoalAntFollower, GoalPolicy, load_goal_policy
from habi_zoo.datagen.goal_ant_file import bundled_goal_ant_path, read_goal_ant_file
from habi_zoo.datagen.pointmaze import PLANNERS, maze_of
from habi_zoo.datagen.staging import StagedDataset
from habi_zoo.envs.make_env import make_env  # also registers the gymnasium-robotics envs

ANT_QPOS_FROM_OBSERVATION = 13
"""``qpos`` is the torso's (x, y) then ``observation[:13]``; ``qvel`` is ``observation[13:]``."""
RESET_JUMP_M = 1.0
"""A step that moves the torso this far is a reset: the ant covers about 0.2 m a step."""


@dataclass(frozen=True)
class AntMazeRecipe:
    """Settings of one antmaze dataset; recorded in its metadata."""

    steps: int = 1_000_000
    episode_steps: int = 1000
    seed: int = 123
    action_noise: float = 0.2
    switch_radius: float = MAZE_SWITCH_RADIUS
    planner: str = "shortest"
    """The route's cell planner: the fewest cells (Minari's current script's Q-iteration routes), or
    ``dfs`` (its v1 datasets' depth-first search), which sends the ant on detours."""
    chunk_steps: int = 200_000
    """Steps collected between writes to the dataset (Minari's checkpoint interval)."""
    ref_episodes: int = 100

    def validate(self) -> None:
        for name in ("steps", "episode_steps", "chunk_steps", "ref_episodes"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be a positive integer, got {getattr(self, name)}")
        if self.action_noise < 0:
            raise ValueError(f"action_noise must be >= 0, got {self.action_noise}")
        if self.planner not in PLANNERS:
            raise ValueError(f"planner must be one of {PLANNERS}, got {self.planner!r}")


class AntMazeStepData(minari.StepDataCallback):
    """Keeps ``success`` of the env's infos and adds the simulator state and the goal."""

    def __call__(
        self,
        env: gym.Env,
        obs: dict[str, np.ndarray],
        info: dict[str, Any],
        action: Any = None,
        rew: Any = None,
        terminated: Any = None,
        truncated: Any = None,
    ) -> dict[str, Any]:
        step_data: dict[str, Any] = super().__call__(env, obs, info, action, rew, terminated, truncated)
        step_data["info"] = {
            "success": bool(info.get("success", False)),
            "qpos": np.concatenate([obs["achieved_goal"], obs["observation"][:ANT_QPOS_FROM_OBSERVATION]]),
            "qvel": obs["observation"][ANT_QPOS_FROM_OBSERVATION:],
            "goal": obs["desired_goal"],
        }
        return step_data


class EpisodeAwareFollower:
    """A :class:`GoalAntFollower` as a plain ``obs -> action`` callable that starts its route again
    when the env was reset (Minari's reference-score loop calls the policy without telling it)."""

    def __init__(self, follower: GoalAntFollower) -> None:
        self.follower = follower
        self._last_xy: np.ndarray | None = None

    def __call__(self, obs: dict[str, np.ndarray]) -> np.ndarray:
        here = np.asarray(obs["achieved_goal"], dtype=np.float64)
        if self._last_xy is None or float(np.linalg.norm(here - self._last_xy)) > RESET_JUMP_M:
            self.follower.reset(obs)
        self._last_xy = here
        return self.follower(obs)


def goal_ant_provenance(path: Path) -> dict[str, Any]:
    """What a dataset records of the goal-ant file that drove it."""
    record, _ = read_goal_ant_file(path)
    return {
        "file": path.name,
        "sha256": hashlib.sha256(path.read_bytes()).hexdigest(),
        "gradient_steps": record["gradient_steps"],
        "recipe": record["recipe"],
    }


def generate_antmaze(
    task_name: str,
    recipe: AntMazeRecipe | None = None,
    goal_ant: Path | None = None,
    experts_dir: Path | None = None,
    progress: bool = True,
    on_step: Callable[[int], None] | None = None,
    overwrite: bool = False,
) -> str:
    """Write ``habi-zoo/antmaze/<level>-v0`` for an antmaze task; returns the dataset id.

    ``goal_ant`` is the goal-ant file (default: the checkout's bundled one). Atomic: everything is
    written to a staging folder and moved into place only when complete. ``on_step(n)`` is called
    after each step (tests use it to interrupt a run).
    """
    recipe = recipe or AntMazeRecipe()
    recipe.validate()
    task = get_task(task_name)
    if task.family != "antmaze" or task.regenerated_id is None:
        raise ValueError(f"task {task_name!r} is not an antmaze task")
    goal_ant = goal_ant or bundled_goal_ant_path(seed=0)
    if not goal_ant.is_file():
        raise FileNotFoundError(
            f"antmaze data are driven by habi-zoo's goal-reaching ant, and {goal_ant} does not exist: train one "
            "with `habi-zoo datasets train-ant` and write it with `habi-zoo datasets bundle-ant` (docs/datasets.md)"
        )
    policy = load_goal_policy(goal_ant, experts_dir)
    provenance = goal_ant_provenance(goal_ant)
    dataset_id = task.regenerated_id
    with StagedDataset(dataset_id, overwrite=overwrite) as staged:
        _collect(task, dataset_id, recipe, policy, provenance, progress, on_step)
        staged.commit()
    return dataset_id


def _collect(
    task: Task,
    dataset_id: str,
    recipe: AntMazeRecipe,
    policy: GoalPolicy,
    provenance: dict[str, Any],
    progress: bool,
    on_step: Callable[[int], None] | None,
) -> None:
    rng = np.random.RandomState(recipe.seed)
    env = gym.make(task.eval_env_id, **{**task.data_env_kwargs, "max_episode_steps": recipe.episode_steps})
    collector = minari.DataCollector(env, step_data_callback=AntMazeStepData, record_infos=True)
    follower = GoalAntFollower(maze_of(env), policy, recipe.switch_radius, recipe.planner)
    seed = recipe.seed
    obs, _ = collector.reset(seed=seed)
    follower.reset(obs)
    dataset = None
    bar = tqdm(total=recipe.steps, desc=f"generating {dataset_id}", unit="step", disable=not progress, mininterval=1.0)
    try:
        for n_step in range(recipe.steps):
            action = follower(obs) + recipe.action_noise * rng.randn(8)
            obs, _, terminated, truncated, _ = collector.step(np.clip(action, -1.0, 1.0).astype(np.float32))
            bar.update(1)
            if on_step is not None:
                on_step(n_step + 1)
            done = n_step + 1 == recipe.steps
            chunk_end = (n_step + 1) % recipe.chunk_steps == 0 or done
            if chunk_end:
                if dataset is None:
                    dataset = _create(collector, task, dataset_id, recipe, policy, provenance)
                else:
                    collector.add_to_dataset(dataset)
            if (terminated or truncated or chunk_end) and not done:
                seed += 1
                obs, _ = collector.reset(seed=seed)
                follower.reset(obs)
    finally:
        bar.close()
        collector.close()


def _create(
    collector: minari.DataCollector,
    task: Task,
    dataset_id: str,
    recipe: AntMazeRecipe,
    policy: GoalPolicy,
    provenance: dict[str, Any],
) -> Any:
    eval_env = make_env(task.name)
    expert = EpisodeAwareFollower(GoalAntFollower(maze_of(eval_env), policy, recipe.switch_radius, recipe.planner))
    dataset = collector.create_dataset(
        dataset_id=dataset_id,
        eval_env=eval_env,
        expert_policy=expert,
        num_episodes_average_score=recipe.ref_episodes,
        algorithm_name=f"{recipe.planner} waypoints + habi-zoo's goal-reaching SAC ant (Minari antmaze v1 recipe)",
        author="habi-zoo",
        code_permalink="habi_zoo/datagen/antmaze.py in the habi-zoo repository",
        description=(
            f"Generated by habi-zoo with Minari's antmaze recipe for {task.official_id}, but driven by habi-zoo's own "
            "goal-reaching ant (SAC correcting the published TRPO Ant-v3 agent) instead of Farama's unpublished one: "
            "not D4RL's data, and scores on it are not comparable with D4RL's antmaze."
        ),
    )
    eval_env.close()
    dataset.storage.update_metadata(
        {
            TASK_METADATA_KEY: task.name,
            "habi_zoo_recipe": {"generator": "antmaze", **asdict(recipe), "goal_ant": provenance},
        }
    )
    return dataset
