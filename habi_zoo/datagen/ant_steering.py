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

from habi_zoo.datagen.ant_route import MazeRoute
from habi_zoo.datagen.ant_state import LINEAR_VELOCITY_XY, body_yaw, rotate_frame, wrap_angle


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
        error = wrap_angle(bearing - self.heading)
        self.heading = wrap_angle(self.heading + max(-rate, min(rate, error)))
        remaining = min(abs(wrap_angle(bearing - self.heading)), math.pi / 2) / (math.pi / 2)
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
        self.route = MazeRoute(maze, settings.switch_radius)
        self.steer = SteeredAnt(expert, settings)
        self.settings = settings
        self.rng = rng
        self._speeds: list[float] = []
        self._recovering = 0
        self.recoveries = 0
        """Stalls shaken loose since construction."""

    def reset(self, obs: dict[str, np.ndarray]) -> None:
        """Plan from the ant's cell to the goal, and turn the frame toward the first waypoint.

        The frame starts at most ``start_offset_deg`` off the body: a larger offset stalls the ant,
        a smaller one walks it forward, often into the wall it was placed against.
        """
        self.route.plan(obs["achieved_goal"], obs["desired_goal"])
        self._speeds.clear()
        self._recovering = 0
        yaw = body_yaw(obs["observation"])
        limit = math.radians(self.settings.start_offset_deg)
        self.steer.heading = wrap_angle(yaw + max(-limit, min(limit, wrap_angle(self._bearing(obs) - yaw))))

    def _bearing(self, obs: dict[str, np.ndarray]) -> float:
        here = obs["achieved_goal"]
        d_x, d_y = self.route.waypoint(here) - here
        return math.atan2(d_y, d_x)

    def __call__(self, obs: dict[str, np.ndarray]) -> np.ndarray:
        """The (8,) float32 action for one AntMaze observation dict."""
        if not self.route.is_for(obs["desired_goal"]):
            self.reset(obs)
        state = obs["observation"]
        if self._recovering:
            self._recovering -= 1
            if not self._recovering:
                self.reset(obs)
            return self.rng.uniform(-1.0, 1.0, size=8).astype(np.float32)
        self._speeds.append(float(np.linalg.norm(state[LINEAR_VELOCITY_XY])))
        window = self.settings.stall_window
        if len(self._speeds) >= window and float(np.mean(self._speeds[-window:])) < self.settings.stall_speed:
            self._speeds.clear()
            self._recovering = self.settings.recovery_steps
            self.recoveries += 1
        return self.steer(state, self._bearing(obs))
