"""A steerable ant: the forward-running Ant-v3 expert shown a rotated world, and a maze waypoint
follower built on it.

The expert runs along +x of the frame it is shown, whatever its body yaw. Rotating the torso
quaternion and the root's world-frame velocity by ``-h`` therefore makes it run toward heading
``h``. Moving ``h`` toward the next waypoint's bearing by a few degrees a step steers it through a
maze; the free joint's angular velocity is in the body frame and is left alone.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from habi_zoo.datagen.pointmaze import Cell, dfs_path

_QUAT = slice(1, 5)
"""(w, x, y, z) of the torso in the 27-d ant state (``qpos[3:7]``)."""
_LINEAR_VELOCITY_XY = slice(13, 15)
"""The root's world-frame x and y velocity (``qvel[0:2]``)."""
UPRIGHT_MIN = 0.0
"""The torso counts as fallen when its z axis points below the horizon."""


def _wrap(angle: float) -> float:
    """``angle`` in (-pi, pi]."""
    return math.atan2(math.sin(angle), math.cos(angle))


def rotate_frame(state: np.ndarray, heading: float) -> np.ndarray:
    """The (27,) ant state seen from a frame turned by ``heading`` about z (radians)."""
    out = np.array(state, dtype=np.float64, copy=True)
    half = -heading / 2.0
    rw, rz = math.cos(half), math.sin(half)
    w, x, y, z = out[_QUAT]
    # (rw, 0, 0, rz) * (w, x, y, z): a rotation about the world z axis applied on the left.
    out[_QUAT] = (rw * w - rz * z, rw * x - rz * y, rw * y + rz * x, rw * z + rz * w)
    c, s = math.cos(-heading), math.sin(-heading)
    vx, vy = out[_LINEAR_VELOCITY_XY]
    out[_LINEAR_VELOCITY_XY] = (c * vx - s * vy, s * vx + c * vy)
    return out


def body_yaw(state: np.ndarray) -> float:
    """The torso's yaw (radians) from the quaternion of a (27,) ant state."""
    w, x, y, z = state[_QUAT]
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def upright(state: np.ndarray) -> float:
    """The world-z component of the torso's z axis: 1 standing, below 0 on its back."""
    _, x, y, _ = state[_QUAT]
    return float(1.0 - 2.0 * (x * x + y * y))


@dataclass(frozen=True)
class SteeringSettings:
    """How the frame heading follows the target bearing, and how hard the ant runs."""

    heading_rate_deg: float = 3.0
    """The most the frame heading turns per env step."""
    action_scale: float = 0.8
    """The expert's action is scaled by this on straight stretches."""
    turn_action_scale: float = 0.5
    """... and by this when the heading is a right angle or more off the target bearing."""
    switch_radius: float = 1.5
    """A waypoint is passed once the ant is this close (metres)."""
    start_offset_deg: float = 90.0
    """The most the frame may start off the body's yaw."""
    stall_speed: float = 0.5
    """Mean planar speed (m/s) over ``stall_window`` steps below which the ant counts as stalled."""
    stall_window: int = 20
    recovery_steps: int = 10
    """Steps of uniform random actions that shake a stalled ant loose."""

    def validate(self) -> None:
        if self.heading_rate_deg <= 0:
            raise ValueError(f"heading_rate_deg must be positive, got {self.heading_rate_deg}")
        for name in ("action_scale", "turn_action_scale"):
            if not 0 < getattr(self, name) <= 1:
                raise ValueError(f"{name} must lie in (0, 1], got {getattr(self, name)}")
        if self.switch_radius <= 0:
            raise ValueError(f"switch_radius must be positive, got {self.switch_radius}")


class SteeredAnt:
    """Runs an ant toward a bearing: ``expert`` maps a (27,) state to an (8,) action in [-1, 1]."""

    def __init__(
        self, expert: Callable[[np.ndarray], np.ndarray], settings: SteeringSettings, heading: float = 0.0
    ) -> None:
        settings.validate()
        self.expert = expert
        self.settings = settings
        self.heading = heading

    def __call__(self, state: np.ndarray, bearing: float) -> np.ndarray:
        """One (8,) float32 action that turns the frame toward ``bearing`` (radians) and runs."""
        rate = math.radians(self.settings.heading_rate_deg)
        error = _wrap(bearing - self.heading)
        self.heading = _wrap(self.heading + max(-rate, min(rate, error)))
        remaining = min(abs(_wrap(bearing - self.heading)), math.pi / 2) / (math.pi / 2)
        scale = self.settings.action_scale + remaining * (self.settings.turn_action_scale - self.settings.action_scale)
        return (scale * self.expert(rotate_frame(state, self.heading))).astype(np.float32)


class AntWaypointController:
    """Follows a depth-first-search cell path to the observation's ``desired_goal`` in an AntMaze.

    ``maze`` is gymnasium-robotics' ``Maze`` of the env; observations are AntMaze's dicts.
    """

    def __init__(
        self,
        maze: Any,
        expert: Callable[[np.ndarray], np.ndarray],
        settings: SteeringSettings,
        rng: np.random.Generator,
    ) -> None:
        self.maze = maze
        self.steer = SteeredAnt(expert, settings)
        self.settings = settings
        self.rng = rng
        self._goal_xy: np.ndarray | None = None
        self._waypoints: list[np.ndarray] = []
        self._speeds: list[float] = []
        self._recovering = 0
        self.recoveries = 0
        """Stalls shaken loose since construction."""

    def _cell(self, xy: np.ndarray) -> Cell:
        row, col = self.maze.cell_xy_to_rowcol(xy)
        return int(row), int(col)

    def reset(self, obs: dict[str, np.ndarray]) -> None:
        """Plan from the ant's cell to the goal, and turn the frame toward the first waypoint.

        The frame starts at most ``start_offset_deg`` off the body: a larger offset stalls the ant,
        a smaller one walks it forward, often into the wall it was placed against.
        """
        self._plan(obs)
        self._speeds.clear()
        self._recovering = 0
        yaw = body_yaw(obs["observation"])
        limit = math.radians(self.settings.start_offset_deg)
        self.steer.heading = _wrap(yaw + max(-limit, min(limit, _wrap(self._bearing(obs) - yaw))))

    def _plan(self, obs: dict[str, np.ndarray]) -> None:
        here, goal_xy = self._cell(obs["achieved_goal"]), np.array(obs["desired_goal"], dtype=np.float64)
        path = dfs_path(self.maze.maze_map, here, self._cell(goal_xy))
        cells, cell = [], here
        while cell in path:
            cell = path[cell]
            cells.append(cell)
        centres = [np.asarray(self.maze.cell_rowcol_to_xy(np.array(c)), dtype=np.float64) for c in cells[:-1]]
        self._goal_xy = goal_xy
        self._waypoints = [*centres, goal_xy]

    def _bearing(self, obs: dict[str, np.ndarray]) -> float:
        here = obs["achieved_goal"]
        while len(self._waypoints) > 1 and np.linalg.norm(self._waypoints[0] - here) <= self.settings.switch_radius:
            self._waypoints.pop(0)
        d_x, d_y = self._waypoints[0] - here
        return math.atan2(d_y, d_x)

    def __call__(self, obs: dict[str, np.ndarray]) -> np.ndarray:
        """The (8,) float32 action for one AntMaze observation dict."""
        if self._goal_xy is None or np.linalg.norm(self._goal_xy - obs["desired_goal"]) > 1e-3:
            self.reset(obs)
        state = obs["observation"]
        if self._recovering:
            self._recovering -= 1
            if not self._recovering:
                self.reset(obs)
            return self.rng.uniform(-1.0, 1.0, size=8).astype(np.float32)
        self._speeds.append(float(np.linalg.norm(state[_LINEAR_VELOCITY_XY])))
        window = self.settings.stall_window
        if len(self._speeds) >= window and float(np.mean(self._speeds[-window:])) < self.settings.stall_speed:
            self._speeds.clear()
            self._recovering = self.settings.recovery_steps
            self.recoveries += 1
        return self.steer(state, self._bearing(obs))


@dataclass(frozen=True)
class GoalRun:
    """One AntMaze episode of the waypoint controller: where it got, and how."""

    success_step: int | None
    """The first step at which the env reported success; None when it never did."""
    fell: bool
    """The torso ended upside down (the ant cannot right itself)."""
    recoveries: int
    final_distance: float


def run_to_goal(env: Any, controller: AntWaypointController, seed: int, max_steps: int = 1000) -> GoalRun:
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
