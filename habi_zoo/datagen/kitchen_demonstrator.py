"""Scripted demonstrator for gymnasium-robotics' FrankaKitchen-v1.

:class:`KitchenDemonstrator` does a list of sub-tasks in the given order: for each it builds the
task's waypoint script (:mod:`habi_zoo.datagen.kitchen_scripts`) from the true simulator
state, tracks it with :class:`~habi_zoo.datagen.kitchen_controller.CartesianController`,
adds i.i.d. Gaussian action noise, and moves on when the env registers the task (or retries the
script when it ends or aborts without the env having registered it).

Privileged information: the demonstrator reads the true MuJoCo state through ``env.unwrapped``
(object poses, joint angles, the arm's true joint positions); the env's observation is only used
for its shape. A learner trained on its data sees the observations, not this state.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import gymnasium as gym
import gymnasium_robotics
import numpy as np
from gymnasium_robotics.envs.franka_kitchen.kitchen_env import BONUS_THRESH, OBS_ELEMENT_GOALS, OBS_ELEMENT_INDICES

from habi_zoo.datagen.kitchen_controller import ACTION_DIM, CartesianController, ControllerGains
from habi_zoo.datagen.kitchen_scripts import (
    TASKS,
    Pose,
    Scene,
    ScriptVariety,
    Waypoint,
    build_script,
    check_tasks,
)

__all__ = [
    "TASKS",
    "DemoSettings",
    "EpisodeResult",
    "KitchenDemonstrator",
    "criterion_met",
    "make_kitchen_env",
    "run_episode",
]


@dataclass(frozen=True)
class DemoSettings:
    """Settings of a :class:`KitchenDemonstrator`; :meth:`to_dict` is JSON-able for dataset metadata.

    ``noise_std``: std of the i.i.d. Gaussian noise added to each action dimension (actions are
    in [-1, 1], clipped after the noise); ``max_retries``: how often a task's script is rebuilt
    when it ends without the env having registered the task.
    """

    noise_std: float = 0.1
    max_retries: int = 2
    variety: ScriptVariety = field(default_factory=ScriptVariety)
    gains: ControllerGains = field(default_factory=ControllerGains)

    def __post_init__(self) -> None:
        if self.noise_std < 0.0:
            raise ValueError(f"noise_std must be >= 0, got {self.noise_std}")
        if self.max_retries < 0:
            raise ValueError(f"max_retries must be >= 0, got {self.max_retries}")

    def to_dict(self) -> dict[str, Any]:
        """The settings as a JSON-able dict."""
        return {
            "demonstrator": "habi_zoo.datagen.kitchen_demonstrator.KitchenDemonstrator",
            "noise_std": self.noise_std,
            "max_retries": self.max_retries,
            "variety": self.variety.to_dict(),
            "gains": self.gains.to_dict(),
            "privileged_state": True,
        }


def _as_generator(rng: np.random.Generator | int) -> np.random.Generator:
    if isinstance(rng, np.random.Generator):
        return rng
    if isinstance(rng, int | np.integer):
        return np.random.default_rng(int(rng))
    raise TypeError(f"rng must be a numpy.random.Generator or an int seed, got {type(rng).__name__}")


class KitchenDemonstrator:
    """Scripted policy for FrankaKitchen-v1: ``action = demo(obs, env)`` does ``tasks`` in order.

    Call :meth:`reset` after each ``env.reset``. ``rng`` (a generator or an int seed) draws all
    randomness: script variety and action noise, so the same seed and env seed give the same
    episode. Uses privileged simulator state through ``env.unwrapped`` (see the module docstring).
    """

    def __init__(
        self,
        tasks: Sequence[str],
        rng: np.random.Generator | int,
        settings: DemoSettings | None = None,
    ) -> None:
        self.tasks = check_tasks(tasks)
        if not self.tasks:
            raise ValueError(f"give at least one task; known tasks: {list(TASKS)}")
        self.seed = int(rng) if isinstance(rng, int | np.integer) else None
        self.rng = _as_generator(rng)
        self.settings = settings or DemoSettings()
        self._kitchen: Any = None
        self._controller: CartesianController | None = None
        self._scene: Scene | None = None
        self._script: list[Waypoint] = []
        self._waypoint = 0
        self._phase_steps = 0
        self._pause = 0
        self._hold: Pose | None = None
        self._task_index = 0
        self._tries = 0
        self.step_count = 0
        self.completions: dict[str, int] = {}
        self.failures: list[str] = []

    def describe(self) -> dict[str, Any]:
        """JSON-able description for dataset metadata: settings, tasks, and the seed if one was given."""
        return {**self.settings.to_dict(), "tasks": list(self.tasks), "seed": self.seed}

    @property
    def current_task(self) -> str | None:
        """The task being worked on, or None once every task was done or given up."""
        return self.tasks[self._task_index] if self._task_index < len(self.tasks) else None

    @property
    def waypoint_name(self) -> str:
        """Name of the current script phase (for logging)."""
        if self._pause > 0:
            return "pause"
        return self._script[self._waypoint].name if self._waypoint < len(self._script) else "idle"

    def reset(self, env: gym.Env) -> None:
        """Bind to ``env`` after its ``reset``; the next call starts the first task."""
        kitchen: Any = env.unwrapped
        if not hasattr(kitchen, "robot_env") or not hasattr(kitchen, "episode_task_completions"):
            raise TypeError(f"expected a FrankaKitchen-v1 env, got {type(kitchen).__name__}")
        if kitchen is not self._kitchen:
            self._kitchen = kitchen
            self._controller = CartesianController.from_env(env, self.settings.gains)
            self._scene = Scene(kitchen.model, kitchen.data, self._controller)
        self._script, self._waypoint, self._phase_steps, self._pause, self._hold = [], 0, 0, 0, None
        self._task_index, self._tries, self.step_count = 0, 0, 0
        self.completions, self.failures = {}, []

    def registered(self, task: str) -> bool:
        """Whether the env counts ``task`` as done (its own record, or its criterion for tasks it does not track)."""
        kitchen = self._kitchen
        if task in kitchen.goal:
            return task in kitchen.episode_task_completions
        return task in self.completions

    def __call__(self, obs: Any, env: gym.Env) -> np.ndarray:
        """Action (9,) in [-1, 1] for the current state of ``env`` (``obs`` is not needed)."""
        if env.unwrapped is not self._kitchen:
            self.reset(env)
        assert self._scene is not None
        self._record_completions()
        self._advance(self._scene)
        action = self._act(self._scene)
        self.step_count += 1
        if self.settings.noise_std > 0.0:
            action = action + self.rng.normal(0.0, self.settings.noise_std, ACTION_DIM)
        return np.clip(action, -1.0, 1.0)

    def _record_completions(self) -> None:
        kitchen = self._kitchen
        for task in self.tasks:
            if task in self.completions:
                continue
            if task in kitchen.goal:
                if task in kitchen.episode_task_completions:
                    self.completions[task] = self.step_count
            elif criterion_met(kitchen, task):
                self.completions[task] = self.step_count

    def _advance(self, scene: Scene) -> None:
        """Move through finished phases, scripts and tasks."""
        for _ in range(8):
            if self._pause > 0:
                return
            task = self.current_task
            if task is None:
                return
            if self._waypoint >= len(self._script):
                if self._script and self.registered(task):
                    self._next_task()
                    continue
                if self._script and self._tries > self.settings.max_retries:
                    self.failures.append(task)
                    self._next_task()
                    continue
                self._start_script(task, scene)
            point = self._script[self._waypoint]
            if point.abort is not None and point.abort(scene):
                self._waypoint = len(self._script)
                continue
            if self._phase_steps >= point.min_steps and point.reached(scene):
                self._next_waypoint(scene)
                continue
            if self._phase_steps >= point.timeout:
                if point.must_reach:
                    self._waypoint = len(self._script)
                else:
                    self._next_waypoint(scene)
                continue
            return

    def _next_task(self) -> None:
        self._task_index += 1
        self._script, self._waypoint, self._tries, self._hold = [], 0, 0, None

    def _start_script(self, task: str, scene: Scene) -> None:
        self._script = build_script(task, scene, self.rng, self.settings.variety)
        self._tries += 1
        self._waypoint = -1
        self._next_waypoint(scene)

    def _next_waypoint(self, scene: Scene) -> None:
        self._waypoint += 1
        while self._waypoint < len(self._script):
            skip = self._script[self._waypoint].skip
            if skip is None or not skip(scene):
                break
            self._waypoint += 1
        self._phase_steps = 0
        self._hold = None
        variety = self.settings.variety
        if self._waypoint > 0 and variety.pause_prob > 0.0 and self.rng.random() < variety.pause_prob:
            self._pause = int(self.rng.integers(variety.pause_steps[0], variety.pause_steps[1] + 1))
        if self._waypoint < len(self._script):
            point = self._script[self._waypoint]
            if point.start is not None:
                point.start(scene)

    def _act(self, scene: Scene) -> np.ndarray:
        """The noiseless action (9,) of the current phase (or of a pause, or of holding still when done)."""
        controller, data = scene.controller, scene.data
        if self._pause > 0 or self._waypoint >= len(self._script):
            # A pause, or every task done or given up: hold the pose (and the grip) of its start.
            self._pause = max(self._pause - 1, 0)
            if self._hold is None:
                self._hold = scene.ee()
            return controller.action(data, self._hold.pos, self._hold.rot, float(np.mean(scene.fingers)), 0.01, 0.05)
        point = self._script[self._waypoint]
        self._phase_steps += 1
        if point.joints is not None:
            return controller.joint_action(data, point.joints, point.finger, point.speed)
        target = point.target(scene)
        return controller.action(data, target.pos, target.rot, point.finger, point.speed, point.rot_speed)


def criterion_met(kitchen: Any, task: str) -> bool:
    """The env's completion test for ``task`` (distance to its goal below the env's threshold) on the true state.

    ``kitchen`` is the unwrapped env (``env.unwrapped``); works for tasks the env does not track.
    """
    qpos = kitchen.data.qpos[OBS_ELEMENT_INDICES[task]]
    return bool(np.linalg.norm(qpos - OBS_ELEMENT_GOALS[task]) < BONUS_THRESH)


def make_kitchen_env(tasks: Sequence[str], max_episode_steps: int = 280, **kwargs: Any) -> gym.Env:
    """``gym.make("FrankaKitchen-v1", tasks_to_complete=tasks, ...)`` with the robotics envs registered."""

    gym.register_envs(gymnasium_robotics)
    return gym.make(
        "FrankaKitchen-v1", tasks_to_complete=check_tasks(tasks), max_episode_steps=max_episode_steps, **kwargs
    )


@dataclass
class EpisodeResult:
    """Outcome of :func:`run_episode`.

    ``completion_steps``: for each attempted task, the env step (1-based) at which the env
    registered it, or None; ``actions``: (steps, 9) when recorded, else None.
    """

    tasks: list[str]
    completion_steps: dict[str, int | None]
    steps: int
    seconds: float
    actions: np.ndarray | None = None

    @property
    def success(self) -> bool:
        """Whether every task was registered."""
        return all(step is not None for step in self.completion_steps.values())

    @property
    def n_completed(self) -> int:
        """How many tasks were registered."""
        return sum(step is not None for step in self.completion_steps.values())


def run_episode(
    env: gym.Env,
    tasks: Sequence[str],
    rng: np.random.Generator | int,
    max_steps: int,
    settings: DemoSettings | None = None,
    seed: int | None = None,
    record_actions: bool = False,
) -> EpisodeResult:
    """Reset ``env`` (with ``seed``, or one drawn from ``rng``) and run the demonstrator for at most ``max_steps``.

    The episode stops early when every task is registered or the env terminates/truncates.
    """
    if max_steps < 1:
        raise ValueError(f"max_steps must be >= 1, got {max_steps}")
    generator = _as_generator(rng)
    demo = KitchenDemonstrator(tasks, generator, settings)
    env_seed = int(generator.integers(2**31 - 1)) if seed is None else seed
    obs, _ = env.reset(seed=env_seed)
    demo.reset(env)
    kitchen: Any = env.unwrapped
    completion: dict[str, int | None] = dict.fromkeys(demo.tasks)
    actions: list[np.ndarray] = []
    start = time.perf_counter()
    steps = 0
    while steps < max_steps:
        action = demo(obs, env)
        if record_actions:
            actions.append(action)
        obs, _, terminated, truncated, info = env.step(action)
        steps += 1
        for task in demo.tasks:
            if completion[task] is None and (
                task in info.get("episode_task_completions", ())
                or (task not in kitchen.goal and criterion_met(kitchen, task))
            ):
                completion[task] = steps
        if all(v is not None for v in completion.values()) or terminated or truncated:
            break
    return EpisodeResult(
        demo.tasks,
        completion,
        steps,
        time.perf_counter() - start,
        np.asarray(actions) if record_actions else None,
    )
