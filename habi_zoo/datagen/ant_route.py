"""Routes through an AntMaze: the planner's cell path as waypoints, and one episode of a follower.

A route is the cell path of the maze2d regeneration's planner (depth-first, Minari's; or
breadth-first, the fewest cells) from the ant's cell to the goal's: the centres of the cells
between, then the goal itself. A waypoint is passed once the ant is within the switch radius of it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

import gymnasium as gym
import numpy as np

from habi_zoo.data.tasks import get_task
from habi_zoo.datagen.ant_state import UPRIGHT_MIN, upright
from habi_zoo.datagen.pointmaze import PLANNERS, Cell, cell_path
from habi_zoo.envs import make_env as _registers_the_robotics_envs  # noqa: F401


class MazeRoute:
    """The waypoints, in (x, y) metres, from a start to a goal of gymnasium-robotics' ``Maze``."""

    def __init__(self, maze: Any, switch_radius: float, planner: str = "dfs") -> None:
        if switch_radius <= 0:
            raise ValueError(f"switch_radius must be positive, got {switch_radius}")
        if planner not in PLANNERS:
            raise ValueError(f"planner must be one of {PLANNERS}, got {planner!r}")
        self.maze = maze
        self.switch_radius = switch_radius
        self.planner = planner
        self.goal_xy: np.ndarray | None = None
        self.waypoints: list[np.ndarray] = []

    def _cell(self, xy: np.ndarray) -> Cell:
        row, col = self.maze.cell_xy_to_rowcol(xy)
        return int(row), int(col)

    def plan(self, here_xy: np.ndarray, goal_xy: np.ndarray) -> None:
        """Replace the waypoints by the cell path from ``here_xy`` to ``goal_xy`` (each (2,))."""
        here, goal = self._cell(here_xy), np.array(goal_xy, dtype=np.float64)
        path = cell_path(self.maze.maze_map, here, self._cell(goal), self.planner)
        cells, cell = [], here
        while cell in path:
            cell = path[cell]
            cells.append(cell)
        centres = [np.asarray(self.maze.cell_rowcol_to_xy(np.array(c)), dtype=np.float64) for c in cells[:-1]]
        self.goal_xy = goal
        self.waypoints = [*centres, goal]

    def is_for(self, goal_xy: np.ndarray) -> bool:
        """Whether the route was planned to ``goal_xy``."""
        return self.goal_xy is not None and float(np.linalg.norm(self.goal_xy - goal_xy)) <= 1e-3

    def waypoint(self, here_xy: np.ndarray) -> np.ndarray:
        """The (2,) waypoint to head for from ``here_xy``, after dropping those passed."""
        if not self.waypoints:
            raise RuntimeError("plan a route before asking for its waypoints")
        while len(self.waypoints) > 1 and np.linalg.norm(self.waypoints[0] - here_xy) <= self.switch_radius:
            self.waypoints.pop(0)
        return self.waypoints[0]


class MazeFollower(Protocol):
    """A controller that takes an AntMaze to the goal of its observation dict."""

    recoveries: int
    """Stalls shaken loose since construction (0 for followers that never stall)."""

    def reset(self, obs: dict[str, np.ndarray]) -> None: ...

    def __call__(self, obs: dict[str, np.ndarray]) -> np.ndarray: ...


@dataclass(frozen=True)
class GoalRun:
    """One AntMaze episode of a follower: where it got, and how."""

    success_step: int | None
    """The first step at which the env reported success; None when it never did."""
    fell: bool
    """The torso ended upside down (the ant cannot right itself)."""
    recoveries: int
    final_distance: float


def random_pairs_env(task_name: str) -> Any:
    """An antmaze task's data env: every reset draws a new (start, goal) pair (its eval env has one)."""
    task = get_task(task_name)
    return gym.make(task.eval_env_id, **task.data_env_kwargs)


def run_to_goal(env: Any, controller: MazeFollower, seed: int, max_steps: int = 1000) -> GoalRun:
    """Reset ``env`` (an AntMaze) with ``seed`` and run ``controller`` until success or ``max_steps``."""
    obs, _ = env.reset(seed=seed)
    controller.reset(obs)
    recoveries_before, success_step = controller.recoveries, None
    for step in range(max_steps):
        obs, _, terminated, truncated, info = env.step(controller(obs))
        if info.get("success", False):
            success_step = step + 1
            break
        if terminated or truncated:
            break
    distance = float(np.linalg.norm(obs["achieved_goal"] - obs["desired_goal"]))
    fell = upright(obs["observation"]) < UPRIGHT_MIN
    return GoalRun(success_step, fell, controller.recoveries - recoveries_before, distance)
