"""Regeneration of Minari's D4RL pointmaze datasets with Minari's own recipe.

The recipe (Farama's ``create_pointmaze_dataset.py``, v2 datasets):

- data env ``PointMaze_*-v3`` with ``continuing_task=True, reset_target=True``: a reached goal
  is replaced by a new random goal, and the step-data callback ends the episode there;
- a waypoint controller over a depth-first-search path between maze cells (the script's
  default solver is DFS, although its metadata says QIteration), PD gains 10 / -1, intermediate
  waypoints at cell centres minus U(0, 1) * 0.2, noise N(0, 0.5) per action dim, clip to [-1, 1];
- one legacy NumPy stream seeded 123 for waypoint jitter and noise, env ``reset(seed=123)``,
  then a reset with ``seed + 1`` every 200k steps;
- eval env: the single-goal map, ``reset_target=False``; ref_min from a random policy and
  ref_max from the noiseless controller, 100 episodes each (Minari computes both).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass
from typing import Any

import gymnasium as gym
import minari
import numpy as np
from tqdm.auto import tqdm

from habi_zoo.data.tasks import TASK_METADATA_KEY, Task, get_task
from habi_zoo.datagen.staging import StagedDataset
from habi_zoo.envs.make_env import make_env

# Cell moves in the order Farama's DFS pushes them; popping from the end explores the last first.
_DFS_MOVES: tuple[tuple[int, int], ...] = ((0, 1), (0, -1), (-1, 0), (1, 0))
Cell = tuple[int, int]


PLANNERS = ("dfs", "shortest")
"""Cell planners: Farama's depth-first search (Minari's maze recipes), or breadth-first (fewest cells)."""


def dfs_path(maze_map: list[list[Any]], start: Cell, goal: Cell) -> dict[Cell, Cell]:
    """Depth-first search from ``start`` to ``goal`` over free cells.

    Returns the path as ``{cell: next cell}``; empty when ``start == goal``.
    """
    return cell_path(maze_map, start, goal, "dfs")


def cell_path(maze_map: list[list[Any]], start: Cell, goal: Cell, planner: str) -> dict[Cell, Cell]:
    """The ``planner``'s (one of :data:`PLANNERS`) path from ``start`` to ``goal`` over free cells,
    as ``{cell: next cell}``; empty when ``start == goal``. ``shortest`` passes the fewest cells."""
    if planner not in PLANNERS:
        raise ValueError(f"planner must be one of {PLANNERS}, got {planner!r}")

    def free(cell: Cell) -> bool:
        row, col = cell
        return 0 <= row < len(maze_map) and 0 <= col < len(maze_map[0]) and maze_map[row][col] != 1

    frontier, explored, parent = [start], {start}, {}
    while frontier:
        cell = frontier.pop() if planner == "dfs" else frontier.pop(0)
        if cell == goal:
            break
        for d_row, d_col in _DFS_MOVES:
            nxt = (cell[0] + d_row, cell[1] + d_col)
            if free(nxt) and nxt not in explored:
                explored.add(nxt)
                frontier.append(nxt)
                parent[nxt] = cell
    if goal != start and goal not in parent:
        raise ValueError(f"goal cell {goal} is unreachable from {start}")
    forward: dict[Cell, Cell] = {}
    cell = goal
    while cell != start:
        forward[parent[cell]] = cell
        cell = parent[cell]
    return forward


class WaypointController:
    """PD controller that follows a DFS cell path to the observation's ``desired_goal``.

    ``rng`` draws the waypoint jitter; sharing it with the action noise reproduces the
    original script's single global stream.
    """

    def __init__(
        self,
        maze: Any,
        rng: np.random.RandomState,
        p_gain: float = 10.0,
        d_gain: float = -1.0,
        waypoint_threshold: float = 0.1,
    ) -> None:
        self.maze = maze
        self.rng = rng
        self.p_gain, self.d_gain = p_gain, d_gain
        self.waypoint_threshold = waypoint_threshold
        self._goal_xy: np.ndarray | None = None
        self._goal_cell: Cell = (-1, -1)
        self._path: dict[Cell, Cell] = {}
        self._target_cell: Cell = (-1, -1)
        self._target_xy = np.zeros(2)

    def _cell(self, xy: np.ndarray) -> Cell:
        row, col = self.maze.cell_xy_to_rowcol(xy)
        return int(row), int(col)

    def _replan(self, obs: dict[str, np.ndarray]) -> None:
        here = self._cell(obs["achieved_goal"])
        goal_xy = np.array(obs["desired_goal"], dtype=np.float64)
        self._goal_xy = goal_xy
        self._goal_cell = self._cell(goal_xy)
        self._path = dfs_path(self.maze.maze_map, here, self._goal_cell)
        if self._path:
            # The first waypoint is the next cell's centre without jitter, even when that cell is
            # the goal cell (then the controller aims at its centre, as the original one does).
            self._target_cell = self._path[here]
            self._target_xy = np.asarray(self.maze.cell_rowcol_to_xy(np.array(self._target_cell)), dtype=np.float64)
        else:  # already in the goal cell: head for the goal itself
            self._target_cell = self._goal_cell
            self._target_xy = goal_xy

    def __call__(self, obs: dict[str, np.ndarray]) -> np.ndarray:
        """The PD action (2,) float64, not clipped, for one pointmaze observation dict."""
        if self._goal_xy is None or np.linalg.norm(self._goal_xy - obs["desired_goal"]) > 1e-3:
            self._replan(obs)
        dist = np.linalg.norm(self._target_xy - obs["achieved_goal"])
        if dist <= self.waypoint_threshold and self._target_cell != self._goal_cell:
            self._target_cell = self._path[self._target_cell]
            if self._target_cell == self._goal_cell:
                self._target_xy = np.array(obs["desired_goal"], dtype=np.float64)
            else:
                centre = np.asarray(self.maze.cell_rowcol_to_xy(np.array(self._target_cell)), dtype=np.float64)
                self._target_xy = centre - self.rng.uniform(size=(2,)) * 0.2
        velocity = obs["observation"][2:]
        return self.p_gain * (self._target_xy - obs["achieved_goal"]) + self.d_gain * velocity


def maze_of(env: Any) -> Any:
    """The ``Maze`` of a (wrapped) pointmaze or antmaze env."""
    return env.unwrapped.maze


class PointMazeStepData(minari.StepDataCallback):
    """Ends an episode at every reached goal and records qpos, qvel and goal in the infos."""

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
        if step_data["info"].get("success", False):
            step_data["truncated"] = True
        step_data["info"]["qpos"] = obs["observation"][:2]
        step_data["info"]["qvel"] = obs["observation"][2:]
        step_data["info"]["goal"] = obs["desired_goal"]
        return step_data


@dataclass(frozen=True)
class PointMazeRecipe:
    """Settings of one regeneration; recorded in the dataset metadata."""

    steps: int = 1_000_000
    seed: int = 123
    reset_every: int = 200_000
    noise_std: float = 0.5
    p_gain: float = 10.0
    d_gain: float = -1.0
    waypoint_threshold: float = 0.1
    ref_episodes: int = 100

    def validate(self) -> None:
        for name in ("steps", "reset_every", "ref_episodes"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be a positive integer, got {getattr(self, name)}")


def generate_pointmaze(
    task_name: str,
    recipe: PointMazeRecipe | None = None,
    progress: bool = True,
    on_step: Callable[[int], None] | None = None,
    overwrite: bool = False,
) -> str:
    """Write ``habi-zoo/pointmaze/<maze>-v2`` for a maze2d task; returns the dataset id.

    Atomic: everything is written to a staging folder and moved into place only when complete.
    ``on_step(n)`` is called after each step (tests use it to interrupt a run).
    """
    recipe = recipe or PointMazeRecipe()
    recipe.validate()
    task = get_task(task_name)
    if task.family != "maze2d" or task.regenerated_id is None:
        raise ValueError(f"task {task_name!r} is not a maze2d task")
    dataset_id = task.regenerated_id
    with StagedDataset(dataset_id, overwrite=overwrite) as staged:
        _collect(task, dataset_id, recipe, progress, on_step)
        staged.commit()
    return dataset_id


def _collect(
    task: Task,
    dataset_id: str,
    recipe: PointMazeRecipe,
    progress: bool,
    on_step: Callable[[int], None] | None,
) -> None:
    rng = np.random.RandomState(recipe.seed)
    env = gym.make(task.eval_env_id, **task.data_env_kwargs)
    collector = minari.DataCollector(env, step_data_callback=PointMazeStepData, record_infos=True)
    controller = WaypointController(maze_of(env), rng, recipe.p_gain, recipe.d_gain, recipe.waypoint_threshold)
    seed = recipe.seed
    obs, _ = collector.reset(seed=seed)
    dataset = None
    bar = tqdm(
        total=recipe.steps,
        desc=f"generating {dataset_id}",
        unit="step",
        disable=not progress,
        mininterval=1.0,
    )
    try:
        for n_step in range(recipe.steps):
            action = controller(obs) + rng.randn(2) * recipe.noise_std
            action = np.clip(action, -1.0, 1.0).astype(np.float32)
            obs, *_ = collector.step(action)
            bar.update(1)
            if on_step is not None:
                on_step(n_step + 1)
            done = n_step + 1 == recipe.steps
            if (n_step + 1) % recipe.reset_every == 0 or done:
                if dataset is None:
                    dataset = _create(collector, task, dataset_id, recipe, rng)
                else:
                    collector.add_to_dataset(dataset)
                if not done:
                    seed += 1
                    obs, _ = collector.reset(seed=seed)
    finally:
        bar.close()
        collector.close()


def _create(
    collector: minari.DataCollector,
    task: Task,
    dataset_id: str,
    recipe: PointMazeRecipe,
    rng: np.random.RandomState,
) -> Any:
    eval_env = make_env(task.name)
    expert = WaypointController(maze_of(eval_env), rng, recipe.p_gain, recipe.d_gain, recipe.waypoint_threshold)
    dataset = collector.create_dataset(
        dataset_id=dataset_id,
        eval_env=eval_env,
        expert_policy=expert,
        num_episodes_average_score=recipe.ref_episodes,
        algorithm_name="DFS waypoint controller (Minari pointmaze v2 recipe)",
        author="habi-zoo",
        code_permalink="habi_zoo/datagen/pointmaze.py in the habi-zoo repository",
        description=(
            f"Regenerated by habi-zoo with Minari's recipe for {task.official_id}; not the official dataset. "
            "Noisy DFS waypoint controller in a continuing task whose goal is resampled on success; "
            "episodes end at each reached goal."
        ),
    )
    eval_env.close()
    dataset.storage.update_metadata(
        {TASK_METADATA_KEY: task.name, "habi_zoo_recipe": {"generator": "pointmaze", **asdict(recipe)}}
    )
    return dataset
