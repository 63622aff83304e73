"""A goal-reaching ant of habi-zoo's own: SAC on Minari's ``GoalReachAnt`` task, resumable.

Minari's antmaze data were driven through the maze by a SAC policy that sees the 27-d ant state
and the offset to the next waypoint. That policy is not published; its recipe is (Minari's
``train_ant.py``): Ant-v4 with a goal drawn within 10 m of the origin, a reward for the velocity
toward the goal (x10) plus Ant's control cost and survival bonus, a new goal whenever the ant is
within 0.2 m, SAC with 4x256 ReLU nets, gamma 0.991, tau 0.03, ``ent_coef="auto_0.1"``, action
noise N(0, 0.3), 16 envs and one gradient step per step of all 16, for 30M env steps.

Two departures, both recorded in the recipe:

- ``terminate_on_fall``: the episode ends when the torso leaves Ant's healthy height or turns over.
  Minari's wrapper never terminates, and Ant-v4 then pays its survival bonus to a flipped ant.
- ``demo_steps``: the first env steps are played by the published TRPO runner steered toward the
  goal (:mod:`habi_zoo.datagen.ant_steering`) instead of by uniform noise; the actor is then
  behaviour-cloned on them, and the critic learns ``critic_warmup_steps`` gradient steps alone
  before the actor follows it.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import torch
from gymnasium.envs.mujoco.ant_v4 import AntEnv
from stable_baselines3 import SAC
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.noise import NormalActionNoise

from habi_zoo.common.files import atomic_write_text
from habi_zoo.datagen.ant_route import MazeRoute
from habi_zoo.datagen.ant_state import UPRIGHT_MIN, body_yaw, upright
from habi_zoo.datagen.ant_steering import SteeredAnt, SteeringSettings
from habi_zoo.datagen.experts import default_experts_dir
from habi_zoo.datagen.sac_medium import BUFFER_FILE, MODEL_FILE, replay_buffer_of, save_checkpoint

GOAL_ANT_OBS_DIM = 29
"""The policy's input: the 27-d ant state, then the goal's (x, y) offset from the torso."""
PROGRESS_FILE = "progress.json"
SNAPSHOT_DIR = "snapshots"
MAZE_SWITCH_RADIUS = 0.45
"""Minari's antmaze waypoint switch radius, also AntMaze's success radius (metres)."""


class GoalReachAnt(gym.Env[np.ndarray, np.ndarray]):
    """Ant-v4 with a goal: observations (29,) = (27-d state, goal - torso xy); actions (8,) in [-1, 1].

    ``info["success"]`` says the torso came within ``goal_threshold`` of the goal; a continuing task
    then draws the next goal, otherwise the episode ends there.
    """

    def __init__(
        self,
        goal_radius: float = 10.0,
        goal_threshold: float = 0.2,
        forward_reward_scale: float = 10.0,
        continuing_task: bool = True,
        terminate_on_fall: bool = True,
    ) -> None:
        self.ant = AntEnv(exclude_current_positions_from_observation=False, reset_noise_scale=0.15)
        self.goal_radius, self.goal_threshold = goal_radius, goal_threshold
        self.forward_reward_scale = forward_reward_scale
        self.continuing_task, self.terminate_on_fall = continuing_task, terminate_on_fall
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (GOAL_ANT_OBS_DIM,), np.float32)
        self.action_space = self.ant.action_space
        self.goal = np.zeros(2)

    def _draw_goal(self) -> np.ndarray:
        # Minari's draw: the radius is uniform, so goals crowd toward the origin.
        angle = 2 * math.pi * self.np_random.uniform()
        return self.goal_radius * self.np_random.uniform() * np.array([math.cos(angle), math.sin(angle)])

    def _observe(self, ant_obs: np.ndarray) -> np.ndarray:
        return np.concatenate([ant_obs[2:], self.goal - ant_obs[:2]]).astype(np.float32)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict]:
        super().reset(seed=seed)
        ant_obs, info = self.ant.reset(seed=seed)
        self.goal = self._draw_goal() if options is None or "goal" not in options else np.asarray(options["goal"])
        return self._observe(ant_obs), info

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict]:
        ant_obs, _, _, _, info = self.ant.step(action)
        offset = self.goal - ant_obs[:2]
        distance = float(np.linalg.norm(offset))
        toward = np.dot([info["x_velocity"], info["y_velocity"]], offset) / max(distance, 1e-8)
        reward = self.forward_reward_scale * toward + info["reward_ctrl"] + info["reward_survive"]
        fell = not self.ant.is_healthy or upright(ant_obs[2:]) < UPRIGHT_MIN
        info["success"], info["fell"] = distance <= self.goal_threshold, fell
        terminated = self.terminate_on_fall and fell
        if info["success"]:
            if self.continuing_task:
                self.goal = self._draw_goal()
            else:
                terminated = True
        return self._observe(ant_obs), float(reward), terminated, False, info

    def close(self) -> None:
        self.ant.close()


@dataclass(frozen=True)
class GoalAntRecipe:
    """Settings of one goal-reaching ant run; Minari's where it names them."""

    seed: int = 0
    gradient_steps: int = 1_000_000
    """The run's cap; each gradient step follows one step of all ``n_envs`` envs."""
    n_envs: int = 16
    net_arch: tuple[int, ...] = (256, 256, 256, 256)
    gamma: float = 0.991
    tau: float = 0.03
    ent_coef: str = "auto_0.1"
    action_noise: float = 0.3
    buffer_size: int = 1_000_000
    learning_starts: int = 10_000
    """Env steps played before the first gradient step: uniform noise, or the demonstrator."""
    goal_threshold: float = 0.2
    forward_reward_scale: float = 10.0
    max_episode_steps: int = 1000
    terminate_on_fall: bool = True
    demo_steps: bool = False
    """Whether the steered TRPO runner plays the ``learning_starts`` steps (needs the experts folder)."""
    demo_noise: float = 0.2
    bc_steps: int = 0
    """Behaviour-cloning gradient steps of the actor on the demonstrations."""
    critic_warmup_steps: int = 0
    """SAC gradient steps, after cloning, during which only the critic (and entropy) learn."""
    eval_every: int = 25_000
    """Gradient steps between evaluations (and checkpoints)."""
    eval_episodes: int = 20

    def validate(self) -> None:
        for name in ("gradient_steps", "n_envs", "buffer_size", "max_episode_steps", "eval_every", "eval_episodes"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be a positive integer, got {getattr(self, name)}")
        for name in ("learning_starts", "bc_steps", "critic_warmup_steps"):
            if getattr(self, name) < 0:
                raise ValueError(f"{name} must be >= 0, got {getattr(self, name)}")
        if (self.bc_steps or self.critic_warmup_steps) and not self.demo_steps:
            raise ValueError("bc_steps and critic_warmup_steps need demo_steps=True (demonstrations to learn from)")

    def run_name(self) -> str:
        return f"goal-ant-seed{self.seed}"

    def make_env(self, continuing_task: bool = True) -> gym.Env:
        env = GoalReachAnt(
            goal_threshold=self.goal_threshold,
            forward_reward_scale=self.forward_reward_scale,
            continuing_task=continuing_task,
            terminate_on_fall=self.terminate_on_fall,
        )
        return gym.wrappers.TimeLimit(env, self.max_episode_steps)


@dataclass
class GoalAntProgress:
    """What a run has done: written last at each checkpoint."""

    recipe: dict[str, Any]
    gradient_steps: int = 0
    env_steps: int = 0
    cloned: bool = False
    evaluations: list[dict[str, float]] = field(default_factory=list)
    """``{"gradient_steps", "env_steps", "success", "fell", "mean_steps"}`` per evaluation."""

    def save(self, folder: Path) -> None:
        atomic_write_text(folder / PROGRESS_FILE, json.dumps(asdict(self), indent=2))

    @classmethod
    def load(cls, folder: Path) -> GoalAntProgress:
        return cls(**json.loads((folder / PROGRESS_FILE).read_text()))


class SteeredDemonstrator:
    """The steered TRPO runner for a batch of GoalReachAnt envs: (n, 29) observations -> (n, 8) actions.

    Each env keeps its own frame heading, turned back to the body's yaw when its episode restarts.
    """

    def __init__(self, expert: Callable[[np.ndarray], np.ndarray], n_envs: int, settings: SteeringSettings) -> None:
        self.steers = [SteeredAnt(expert, settings) for _ in range(n_envs)]
        self.started = np.ones(n_envs, dtype=bool)

    def restart(self, episode_starts: np.ndarray) -> None:
        self.started |= np.asarray(episode_starts, dtype=bool)

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        actions = []
        for i, (steer, row) in enumerate(zip(self.steers, obs, strict=True)):
            if self.started[i]:
                steer.heading = body_yaw(row[:27])
                self.started[i] = False
            actions.append(steer(row[:27], math.atan2(row[28], row[27])))
        return np.stack(actions)


class _DemonstratedSAC(SAC):
    """SAC whose ``learning_starts`` steps are played by a demonstrator instead of uniform noise."""

    demonstrator: SteeredDemonstrator | None = None
    demo_noise: float = 0.0

    def _sample_action(self, learning_starts: int, action_noise: Any = None, n_envs: int = 1) -> Any:
        if self.demonstrator is None or self.num_timesteps >= learning_starts:
            return super()._sample_action(learning_starts, action_noise, n_envs)
        assert self._last_obs is not None
        action = self.demonstrator(np.asarray(self._last_obs))
        action = action + self.demo_noise * np.random.standard_normal(action.shape)
        action = np.clip(action, -1.0, 1.0).astype(np.float32)
        return action, self.policy.scale_action(action)

    def _store_transition(
        self, replay_buffer: Any, buffer_action: Any, new_obs: Any, reward: Any, dones: Any, infos: Any
    ) -> None:
        super()._store_transition(replay_buffer, buffer_action, new_obs, reward, dones, infos)
        if self.demonstrator is not None:
            self.demonstrator.restart(dones)

    def _excluded_save_params(self) -> list[str]:
        return [*super()._excluded_save_params(), "demonstrator", "demo_noise"]


def behaviour_clone(model: SAC, steps: int, std: float, batch_size: int = 256) -> float:
    """``steps`` Adam steps of the actor toward the buffer's actions; returns the last loss.

    The squashed mean regresses on the actions, and the log standard deviation on ``log(std)``,
    the noise the demonstrations were played with. (A likelihood fit would shrink the deviation
    to its floor before the mean fits, and leave SAC a policy with no exploration.)
    """
    actor, buffer = model.actor, replay_buffer_of(model)
    loss = torch.zeros(())
    for _ in range(steps):
        batch = buffer.sample(batch_size)
        mean, log_std, _ = actor.get_action_dist_params(batch.observations)
        loss = torch.nn.functional.mse_loss(torch.tanh(mean), batch.actions) + torch.nn.functional.mse_loss(
            log_std, torch.full_like(log_std, math.log(std))
        )
        actor.optimizer.zero_grad()
        loss.backward()
        actor.optimizer.step()
    return float(loss.detach())


def deterministic_actor(model: SAC) -> Callable[[np.ndarray], np.ndarray]:
    """``obs (29,) -> action (8,)``: the policy's mean action, calling the network directly."""
    policy = model.policy

    def act(obs: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            action = policy._predict(torch.as_tensor(obs, dtype=torch.float32)[None], deterministic=True)
        return np.asarray(action.numpy()[0], dtype=np.float32)

    return act


def goal_reach_rate(
    act: Callable[[np.ndarray], np.ndarray],
    episodes: int,
    seed: int,
    max_steps: int = 500,
    new_episode: Callable[[], None] | None = None,
) -> dict[str, float]:
    """Single-goal episodes (goals at 2-8 m in evenly spread directions), ended at ``MAZE_SWITCH_RADIUS``.

    ``act`` maps a (29,) observation to an (8,) action; ``new_episode`` is called before each
    episode (for policies with state). Returns the fraction that reached the goal within
    ``max_steps``, the fraction that fell, the mean steps of those that reached it, and the mean
    metres by which the episodes closed their distance to the goal (a signal before any success).
    """
    env = GoalReachAnt(goal_threshold=MAZE_SWITCH_RADIUS, continuing_task=False, terminate_on_fall=True)
    rng = np.random.default_rng(seed)
    reached, fell, steps, closed = 0, 0, [], []
    for episode in range(episodes):
        angle = 2 * math.pi * episode / episodes
        goal = rng.uniform(2.0, 8.0) * np.array([math.cos(angle), math.sin(angle)])
        obs, _ = env.reset(seed=seed + episode, options={"goal": goal})
        start_distance = float(np.linalg.norm(obs[27:]))
        if new_episode is not None:
            new_episode()
        for step in range(max_steps):
            obs, _, terminated, _, info = env.step(act(obs))
            if terminated:
                reached += int(info["success"])
                fell += int(info["fell"] and not info["success"])
                if info["success"]:
                    steps.append(step + 1)
                break
        closed.append(start_distance - float(np.linalg.norm(obs[27:])))
    env.close()
    return {
        "success": reached / episodes,
        "fell": fell / episodes,
        "mean_steps": float(np.mean(steps)) if steps else float("nan"),
        "mean_closed_m": float(np.mean(closed)),
    }


def _evaluate_and_checkpoint(model: SAC, recipe: GoalAntRecipe, folder: Path, progress: GoalAntProgress) -> None:
    """Evaluate the policy at its current gradient step (once), keep it as a snapshot, checkpoint."""
    progress.gradient_steps, progress.env_steps = model._n_updates, model.num_timesteps
    if progress.evaluations and progress.evaluations[-1]["gradient_steps"] >= model._n_updates:
        return
    score = goal_reach_rate(deterministic_actor(model), recipe.eval_episodes, seed=10_000)
    progress.evaluations.append({"gradient_steps": model._n_updates, "env_steps": model.num_timesteps, **score})
    (folder / SNAPSHOT_DIR).mkdir(exist_ok=True)
    model.save(folder / SNAPSHOT_DIR / f"step-{model._n_updates:08d}.zip")
    save_checkpoint(model, folder, progress)


class _EvaluateAndCheckpoint(BaseCallback):
    def __init__(
        self, recipe: GoalAntRecipe, folder: Path, progress: GoalAntProgress, on_step: Callable[[int], None] | None
    ):
        super().__init__()
        self.recipe, self.folder, self.progress, self.on_step_hook = recipe, folder, progress, on_step

    def _on_step(self) -> bool:
        model = self.model
        assert isinstance(model, SAC)
        self.progress.gradient_steps, self.progress.env_steps = model._n_updates, model.num_timesteps
        if self.on_step_hook is not None:
            self.on_step_hook(model._n_updates)
        if model._n_updates >= self.recipe.critic_warmup_steps and not _actor_learns(model):
            model.actor.requires_grad_(True)
        if model._n_updates and model._n_updates % self.recipe.eval_every == 0:
            _evaluate_and_checkpoint(model, self.recipe, self.folder, self.progress)
            if self.verbose:
                print(f"[{self.recipe.run_name()}] {self.progress.evaluations[-1]}", flush=True)
        return model._n_updates < self.recipe.gradient_steps


def _actor_learns(model: SAC) -> bool:
    return all(p.requires_grad for p in model.actor.parameters())


def _vec_env(recipe: GoalAntRecipe) -> Any:
    return make_vec_env(lambda: recipe.make_env(), n_envs=recipe.n_envs, seed=recipe.seed)


def _new_model(recipe: GoalAntRecipe) -> _DemonstratedSAC:
    return _DemonstratedSAC(
        "MlpPolicy",
        _vec_env(recipe),
        learning_rate=3e-4,
        buffer_size=recipe.buffer_size,
        learning_starts=recipe.learning_starts,
        batch_size=256,
        tau=recipe.tau,
        gamma=recipe.gamma,
        ent_coef=recipe.ent_coef,
        action_noise=NormalActionNoise(np.zeros(8), recipe.action_noise * np.ones(8)),
        policy_kwargs={"net_arch": list(recipe.net_arch), "activation_fn": torch.nn.ReLU},
        seed=recipe.seed,
        device="cpu",
        verbose=0,
    )


def _attach_demonstrator(model: _DemonstratedSAC, recipe: GoalAntRecipe, experts_dir: Path | None) -> None:
    from habi_zoo.datagen.ant_expert import AntExpert  # sb3-contrib's TRPO, only for demonstrations

    expert = AntExpert(experts_dir if experts_dir is not None else default_experts_dir())
    model.demonstrator = SteeredDemonstrator(expert, recipe.n_envs, SteeringSettings())
    model.demo_noise = recipe.demo_noise


def train_goal_ant(
    recipe: GoalAntRecipe,
    work_root: Path,
    experts_dir: Path | None = None,
    verbose: bool = True,
    on_step: Callable[[int], None] | None = None,
) -> tuple[SAC, GoalAntProgress]:
    """Train (or resume) the goal-reaching ant of ``recipe`` under ``work_root``, to its cap.

    A run resumes under the same settings; only its cap (``gradient_steps``) may change.

    ``on_step(n)`` is called after each env step with the gradient steps so far (tests use it to
    interrupt a run). A resumed run restarts its envs' episodes.
    """
    recipe.validate()
    folder = work_root / recipe.run_name()
    folder.mkdir(parents=True, exist_ok=True)
    if (folder / PROGRESS_FILE).is_file():
        progress = GoalAntProgress.load(folder)
        saved = {**progress.recipe, "net_arch": tuple(progress.recipe["net_arch"])}
        wanted = asdict(recipe)
        if {k: v for k, v in saved.items() if k != "gradient_steps"} != {
            k: v for k, v in wanted.items() if k != "gradient_steps"
        }:
            raise ValueError(
                f"the goal-ant run in {folder} was started with other settings ({progress.recipe}); "
                f"these are {asdict(recipe)}. Delete the folder or use the same settings to resume it."
            )
        progress.recipe = wanted  # the cap may move: it decides when the run stops, not how it trains
        model = _DemonstratedSAC.load(folder / MODEL_FILE, env=_vec_env(recipe), device="cpu")
        model.load_replay_buffer(folder / BUFFER_FILE)
        model._last_obs = None  # saved with the model; None forces a fresh reset
        if verbose:
            print(
                f"[{recipe.run_name()}] resuming at {progress.gradient_steps} gradient steps from {folder}", flush=True
            )
    else:
        progress = GoalAntProgress(recipe=asdict(recipe))
        model = _new_model(recipe)
    callback = _EvaluateAndCheckpoint(recipe, folder, progress, on_step)
    callback.verbose = int(verbose)
    if model.num_timesteps < recipe.learning_starts:
        if recipe.demo_steps:
            _attach_demonstrator(model, recipe, experts_dir)
        model.learn(recipe.learning_starts - model.num_timesteps, callback=callback, reset_num_timesteps=False)
        progress.env_steps = model.num_timesteps
        save_checkpoint(model, folder, progress)
    if recipe.bc_steps and not progress.cloned:
        loss = behaviour_clone(model, recipe.bc_steps, recipe.demo_noise)
        progress.cloned = True
        save_checkpoint(model, folder, progress)
        if verbose:
            print(f"[{recipe.run_name()}] behaviour-cloned {recipe.bc_steps} steps, loss {loss:.3f}", flush=True)
    model.demonstrator = None
    if model._n_updates < recipe.critic_warmup_steps:
        model.actor.requires_grad_(False)
    remaining = recipe.gradient_steps - model._n_updates
    if remaining > 0:
        model.learn(remaining * recipe.n_envs, callback=callback, reset_num_timesteps=False)
    _evaluate_and_checkpoint(model, recipe, folder, progress)
    if verbose:
        print(f"[{recipe.run_name()}] done: {progress.evaluations[-1]}", flush=True)
    return model, progress


class GoalAntFollower:
    """Drives a goal-reaching ant policy along a :class:`MazeRoute` to an AntMaze observation's goal."""

    recoveries = 0

    def __init__(self, maze: Any, act: Callable[[np.ndarray], np.ndarray], switch_radius: float = MAZE_SWITCH_RADIUS):
        self.route = MazeRoute(maze, switch_radius)
        self.act = act

    def reset(self, obs: dict[str, np.ndarray]) -> None:
        self.route.plan(obs["achieved_goal"], obs["desired_goal"])

    def __call__(self, obs: dict[str, np.ndarray]) -> np.ndarray:
        """The (8,) float32 action for one AntMaze observation dict."""
        if not self.route.is_for(obs["desired_goal"]):
            self.reset(obs)
        here = obs["achieved_goal"]
        return self.act(np.concatenate([obs["observation"], self.route.waypoint(here) - here]))
