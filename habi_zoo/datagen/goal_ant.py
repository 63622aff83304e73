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
- ``residual_scale``: when positive, the policy learns a correction to the published TRPO runner
  steered toward the goal (:mod:`habi_zoo.datagen.ant_steering`): the env plays
  ``clip(runner + residual_scale * action, -1, 1)``, so learning starts from a runner that
  already moves toward its goals instead of from uniform noise. The policy then needs the
  experts folder at every use.
"""

from __future__ import annotations

import dataclasses
import math
import time
import zipfile
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Protocol, SupportsFloat

import gymnasium as gym
import numpy as np
import torch
from gymnasium.envs.mujoco.ant_v4 import AntEnv
from stable_baselines3 import SAC
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.noise import NormalActionNoise

from habi_zoo.common.checkpoint import CONFIG_MEMBER, CheckpointError, load_state_strict
from habi_zoo.datagen.ant_route import MazeRoute
from habi_zoo.datagen.ant_state import UPRIGHT_MIN, body_yaw, upright
from habi_zoo.datagen.ant_steering import SteeredAnt, SteeringSettings
from habi_zoo.datagen.experts import default_experts_dir
from habi_zoo.datagen.goal_ant_file import read_goal_ant_file, write_goal_ant_file
from habi_zoo.datagen.sac_medium import BUFFER_FILE, MODEL_FILE, PROGRESS_FILE, RunProgress, save_checkpoint

GOAL_ANT_OBS_DIM = 29
"""The policy's input: the 27-d ant state, then the goal's (x, y) offset from the torso."""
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
    """Env steps of uniform noise before the first gradient step."""
    goal_threshold: float = 0.2
    forward_reward_scale: float = 10.0
    max_episode_steps: int = 1000
    terminate_on_fall: bool = True
    residual_scale: float = 0.0
    """0: plain SAC; otherwise the policy corrects the steered TRPO runner by this much at most."""
    eval_every: int = 25_000
    """Gradient steps between evaluations (and checkpoints)."""
    eval_episodes: int = 20

    def validate(self) -> None:
        for name in ("gradient_steps", "n_envs", "buffer_size", "max_episode_steps", "eval_every", "eval_episodes"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be a positive integer, got {getattr(self, name)}")
        if self.learning_starts < 0:
            raise ValueError(f"learning_starts must be >= 0, got {self.learning_starts}")
        if not 0.0 <= self.residual_scale <= 2.0:
            raise ValueError(f"residual_scale must lie in [0, 2], got {self.residual_scale}")

    def run_name(self) -> str:
        return f"goal-ant-seed{self.seed}"

    def make_env(self, runner: Callable[[np.ndarray], np.ndarray] | None = None) -> gym.Env:
        """The training env; ``runner`` (the TRPO agent, 27-d state -> action) when ``residual_scale``."""
        env: gym.Env = GoalReachAnt(
            goal_threshold=self.goal_threshold,
            forward_reward_scale=self.forward_reward_scale,
            terminate_on_fall=self.terminate_on_fall,
        )
        if self.residual_scale:
            if runner is None:
                raise ValueError("a residual recipe needs the runner (the experts folder's TRPO Ant agent)")
            env = RunnerResidual(env, runner, self.residual_scale)
        return gym.wrappers.TimeLimit(env, self.max_episode_steps)


@dataclass
class GoalAntProgress(RunProgress):
    """What a run has done: written last at each checkpoint."""

    recipe: dict[str, Any]
    gradient_steps: int = 0
    env_steps: int = 0
    train_seconds: float = 0.0
    """Wall-clock seconds of training (evaluations included) over every segment of the run."""
    evaluations: list[dict[str, Any]] = field(default_factory=list)
    """``{"gradient_steps", "env_steps", "train_seconds", **goal_reach_rate(...)}`` per evaluation."""
    bundle_starts: list[int] = field(default_factory=list)
    """Gradient steps at which the run went on from a bundled file, its replay buffer refilled."""


class GoalPolicy(Protocol):
    """A goal-reaching ant policy: (29,) observation -> (8,) action, with state per episode."""

    def reset(self, obs: np.ndarray) -> None: ...

    def __call__(self, obs: np.ndarray) -> np.ndarray: ...


class SacGoalPolicy:
    """The mean action of a SAC actor, tanh of its Gaussian's mean straight from its layers: the
    numbers of ``predict(..., deterministic=True)`` without its distribution objects."""

    def __init__(self, model: SAC) -> None:
        self.policy = model.policy

    def reset(self, obs: np.ndarray) -> None:
        pass

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        actor = self.policy.actor
        with torch.no_grad():
            features = actor.features_extractor(torch.as_tensor(obs, dtype=torch.float32)[None])
            action = torch.tanh(actor.mu(actor.latent_pi(features)))
        return np.asarray(action.numpy()[0], dtype=np.float32)


class RunnerGoalPolicy:
    """The steered TRPO runner heading for the goal, plus ``scale`` times a residual policy's action."""

    def __init__(
        self,
        runner: Callable[[np.ndarray], np.ndarray],
        residual: GoalPolicy | None = None,
        scale: float = 0.0,
        settings: SteeringSettings | None = None,
    ) -> None:
        self.steer = SteeredAnt(runner, settings or SteeringSettings())
        self.residual, self.scale = residual, scale

    def reset(self, obs: np.ndarray) -> None:
        """Turn the frame back to the body's yaw: a new episode starts from rest."""
        self.steer.heading = body_yaw(obs[:27])
        if self.residual is not None:
            self.residual.reset(obs)

    def base(self, obs: np.ndarray) -> np.ndarray:
        """The runner's own (8,) action toward the goal of ``obs``."""
        return self.steer(obs[:27], math.atan2(obs[28], obs[27]))

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        action = self.base(obs)
        if self.residual is not None:
            action = np.clip(action + self.scale * self.residual(obs), -1.0, 1.0).astype(np.float32)
        return action


class RunnerResidual(gym.Wrapper[np.ndarray, np.ndarray, np.ndarray, np.ndarray]):
    """A GoalReachAnt whose actions correct the steered runner: it plays ``clip(runner + scale * a)``."""

    def __init__(self, env: gym.Env, runner: Callable[[np.ndarray], np.ndarray], scale: float) -> None:
        super().__init__(env)
        self.runner = RunnerGoalPolicy(runner)
        self.scale = scale
        self._obs: np.ndarray | None = None

    def reset(self, **kwargs: Any) -> tuple[np.ndarray, dict[str, Any]]:
        obs, info = self.env.reset(**kwargs)
        self.runner.reset(obs)
        self._obs = obs
        return obs, info

    def step(self, action: np.ndarray) -> tuple[np.ndarray, SupportsFloat, bool, bool, dict[str, Any]]:
        assert self._obs is not None, "reset the env first"
        played = np.clip(self.runner.base(self._obs) + self.scale * np.asarray(action), -1.0, 1.0)
        obs, reward, terminated, truncated, info = self.env.step(played.astype(np.float32))
        self._obs = obs
        return obs, reward, terminated, truncated, info


def load_runner(experts_dir: Path | None) -> Callable[[np.ndarray], np.ndarray]:
    """The published TRPO Ant agent as a 27-d state -> action function."""
    from habi_zoo.datagen.ant_expert import AntExpert  # sb3-contrib's TRPO, only where a runner is used

    return AntExpert(experts_dir if experts_dir is not None else default_experts_dir())


def goal_policy(
    model: SAC, recipe: GoalAntRecipe, runner: Callable[[np.ndarray], np.ndarray] | None = None
) -> GoalPolicy:
    """What a run's SAC model does in an env: its mean action, or that correcting ``runner``."""
    if not recipe.residual_scale:
        return SacGoalPolicy(model)
    if runner is None:
        raise ValueError("a residual recipe's policy needs the runner (the experts folder's TRPO Ant agent)")
    return RunnerGoalPolicy(runner, SacGoalPolicy(model), recipe.residual_scale)


def load_goal_policy(path: Path, experts_dir: Path | None = None) -> GoalPolicy:
    """The policy of a run's snapshot (``<run>/snapshots/step-*.zip``) or of a bundled goal-ant file
    (:func:`bundle_goal_ant`), under its run's recipe."""
    if _is_bundled_file(path):
        record, tensors = read_goal_ant_file(path)
        recipe = recipe_of(record["recipe"])
        runner = load_runner(experts_dir) if recipe.residual_scale else None
        single = dataclasses.replace(recipe, n_envs=1, buffer_size=1)
        model = _model_with_weights(single, _vec_env(single, runner), tensors, str(path))
        return goal_policy(model, recipe, runner)
    recipe = recipe_of(GoalAntProgress.load(path.parent.parent).recipe)
    runner = load_runner(experts_dir) if recipe.residual_scale else None
    return goal_policy(SAC.load(path, device="cpu"), recipe, runner)


def _is_bundled_file(path: Path) -> bool:
    """A habi-zoo checkpoint zip (``config.json`` + safetensors), not a Stable-Baselines3 one."""
    try:
        with zipfile.ZipFile(path) as zf:
            return CONFIG_MEMBER in zf.namelist()
    except (zipfile.BadZipFile, OSError) as exc:
        raise CheckpointError(f"{path} is not a readable goal-ant snapshot or bundled file: {exc}") from exc


def bundle_goal_ant(model: SAC, progress: GoalAntProgress, path: Path) -> Path:
    """Write ``model``'s actor, critics and entropy coefficient with ``progress``'s record to ``path``."""
    tensors = {
        f"policy.{name}": value
        for name, value in model.policy.state_dict().items()
        if not name.startswith("critic_target.")
    }
    if model.log_ent_coef is not None:
        tensors["log_ent_coef"] = model.log_ent_coef.detach().clone()
    return write_goal_ant_file(path, asdict(progress), tensors)


def bundle_goal_ant_run(folder: Path, path: Path) -> Path:
    """:func:`bundle_goal_ant` of the last checkpoint of the run in ``folder``."""
    if not (folder / PROGRESS_FILE).is_file():
        raise FileNotFoundError(f"{folder} holds no goal-ant run ({PROGRESS_FILE} missing)")
    progress = GoalAntProgress.load(folder)
    return bundle_goal_ant(SAC.load(folder / MODEL_FILE, device="cpu"), progress, path)


def bundled_recipe(path: Path) -> GoalAntRecipe:
    """The recipe a bundled goal-ant file was trained under."""
    record, _ = read_goal_ant_file(path)
    return recipe_of(record["recipe"])


def same_settings(first: GoalAntRecipe, second: GoalAntRecipe) -> bool:
    """Whether two recipes train alike: everything but the cap (``gradient_steps``) equal."""
    return dataclasses.replace(first, gradient_steps=1) == dataclasses.replace(second, gradient_steps=1)


def _model_with_weights(recipe: GoalAntRecipe, env: Any, tensors: dict[str, torch.Tensor], source: str) -> SAC:
    """A new model of ``recipe`` holding a bundled file's weights; its target critics copy its critics."""
    model = _new_model(recipe, env)
    policy_tensors = {
        name.removeprefix("policy."): value for name, value in tensors.items() if name.startswith("policy.")
    }
    load_state_strict(model.policy, policy_tensors, source, omitted=("critic_target",))
    model.critic_target.load_state_dict(model.critic.state_dict())
    if model.log_ent_coef is not None:
        if "log_ent_coef" not in tensors:
            raise CheckpointError(f"{source}: a recipe with ent_coef={recipe.ent_coef!r} needs log_ent_coef")
        with torch.no_grad():
            model.log_ent_coef.copy_(tensors["log_ent_coef"])
    return model


def _refill_replay_buffer(model: SAC, env_steps: int) -> None:
    """Play the model's own noisy policy for ``env_steps`` env steps into its (empty) replay buffer.

    A run started from a bundled file has no replay buffer; uniform noise (a fresh run's warm-up)
    would fill it with data far from the policy it goes on training.
    """
    assert model.env is not None
    model._last_obs = model.env.reset()  # type: ignore[assignment]
    for _ in range(math.ceil(env_steps / model.n_envs)):
        action, buffer_action = model._sample_action(0, model.action_noise, model.n_envs)
        new_obs, rewards, dones, infos = model.env.step(action)
        model.num_timesteps += model.n_envs
        model._store_transition(model.replay_buffer, buffer_action, new_obs, rewards, dones, infos)  # type: ignore[arg-type]


def recipe_of(saved: dict[str, Any]) -> GoalAntRecipe:
    """The recipe recorded in a run's progress; fields added since it was written take their defaults."""
    unknown = set(saved) - set(GoalAntRecipe.__dataclass_fields__)
    if unknown:
        raise ValueError(f"the run's recipe has settings this version does not know: {sorted(unknown)}")
    return GoalAntRecipe(**{**saved, "net_arch": tuple(saved["net_arch"])})


def goal_reach_rate(policy: GoalPolicy, episodes: int, seed: int, max_steps: int = 500) -> dict[str, float | None]:
    """Single-goal episodes (goals at 2-8 m in evenly spread directions), ended at ``MAZE_SWITCH_RADIUS``.

    Returns the fraction that reached the goal within ``max_steps``, the fraction that fell, the
    mean steps of those that reached it (None if none did), and the mean metres by which the
    episodes closed their distance to the goal (a signal before any success).
    """
    if episodes < 1:
        raise ValueError(f"episodes must be a positive integer, got {episodes}")
    env = GoalReachAnt(goal_threshold=MAZE_SWITCH_RADIUS, continuing_task=False, terminate_on_fall=True)
    rng = np.random.default_rng(seed)
    reached, fell, steps, closed = 0, 0, [], []
    for episode in range(episodes):
        angle = 2 * math.pi * episode / episodes
        goal = rng.uniform(2.0, 8.0) * np.array([math.cos(angle), math.sin(angle)])
        obs, _ = env.reset(seed=seed + episode, options={"goal": goal})
        start_distance = float(np.linalg.norm(obs[27:]))
        policy.reset(obs)
        for step in range(max_steps):
            obs, _, terminated, _, info = env.step(policy(obs))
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
        "mean_steps": float(np.mean(steps)) if steps else None,
        "mean_closed_m": float(np.mean(closed)),
    }


def _evaluate_and_checkpoint(
    model: SAC, recipe: GoalAntRecipe, folder: Path, progress: GoalAntProgress, policy: GoalPolicy
) -> bool:
    """Evaluate the policy at its current gradient step, keep it as a snapshot, checkpoint; False
    (and nothing done) when that step was evaluated already."""
    progress.gradient_steps, progress.env_steps = model._n_updates, model.num_timesteps
    if progress.evaluations and progress.evaluations[-1]["gradient_steps"] >= model._n_updates:
        return False
    score = goal_reach_rate(policy, recipe.eval_episodes, seed=10_000)
    progress.evaluations.append(
        {
            "gradient_steps": model._n_updates,
            "env_steps": model.num_timesteps,
            "train_seconds": round(progress.train_seconds, 1),
            **score,
        }
    )
    (folder / SNAPSHOT_DIR).mkdir(exist_ok=True)
    model.save(folder / SNAPSHOT_DIR / f"step-{model._n_updates:08d}.zip")
    save_checkpoint(model, folder, progress)
    return True


class _EvaluateAndCheckpoint(BaseCallback):
    def __init__(
        self,
        recipe: GoalAntRecipe,
        folder: Path,
        progress: GoalAntProgress,
        policy: GoalPolicy,
        on_step: Callable[[int], None] | None,
    ):
        super().__init__()
        self.recipe, self.folder, self.progress, self.policy = recipe, folder, progress, policy
        self.on_step_hook = on_step
        self._clock = time.perf_counter()

    def tick(self) -> None:
        """Add the seconds since the last tick to the run's training time."""
        now = time.perf_counter()
        self.progress.train_seconds += now - self._clock
        self._clock = now

    def _on_step(self) -> bool:
        model = self.model
        assert isinstance(model, SAC)
        self.progress.gradient_steps, self.progress.env_steps = model._n_updates, model.num_timesteps
        if self.on_step_hook is not None:
            self.on_step_hook(model._n_updates)
        if model._n_updates and model._n_updates % self.recipe.eval_every == 0:
            self.tick()
            evaluated = _evaluate_and_checkpoint(model, self.recipe, self.folder, self.progress, self.policy)
            if evaluated and self.verbose:
                print(f"[{self.recipe.run_name()}] {self.progress.evaluations[-1]}", flush=True)
        return model._n_updates < self.recipe.gradient_steps


def _vec_env(recipe: GoalAntRecipe, runner: Callable[[np.ndarray], np.ndarray] | None) -> Any:
    return make_vec_env(lambda: recipe.make_env(runner), n_envs=recipe.n_envs, seed=recipe.seed)


def _new_model(recipe: GoalAntRecipe, env: Any) -> SAC:
    return SAC(
        "MlpPolicy",
        env,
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


def train_goal_ant(
    recipe: GoalAntRecipe,
    work_root: Path,
    experts_dir: Path | None = None,
    verbose: bool = True,
    on_step: Callable[[int], None] | None = None,
    bundled: Path | None = None,
) -> tuple[SAC, GoalAntProgress]:
    """Train (or resume) the goal-reaching ant of ``recipe`` under ``work_root``, to its cap.

    A run resumes from its folder under the same settings; only its cap (``gradient_steps``) may
    change. Without a folder, a ``bundled`` file of the same settings (:func:`bundle_goal_ant`)
    starts it where that file's run stopped: its weights and record, new optimizers and target
    critics, and a replay buffer refilled with ``learning_starts`` env steps of its own policy.

    ``on_step(n)`` is called after each env step with the gradient steps so far (tests use it to
    interrupt a run). A resumed run restarts its envs' episodes.
    """
    recipe.validate()
    folder = work_root / recipe.run_name()
    folder.mkdir(parents=True, exist_ok=True)
    runner = load_runner(experts_dir) if recipe.residual_scale else None
    if (folder / PROGRESS_FILE).is_file():
        progress = GoalAntProgress.load(folder)
        if not same_settings(recipe_of(progress.recipe), recipe):
            raise ValueError(
                f"the goal-ant run in {folder} was started with other settings ({progress.recipe}); "
                f"these are {asdict(recipe)}. Delete the folder or use the same settings to resume it."
            )
        progress.recipe = asdict(recipe)  # the cap may move: it decides when the run stops, not how it trains
        model = SAC.load(folder / MODEL_FILE, env=_vec_env(recipe, runner), device="cpu")
        model.load_replay_buffer(folder / BUFFER_FILE)
        model._last_obs = None  # saved with the model; None forces a fresh reset
        if verbose:
            print(
                f"[{recipe.run_name()}] resuming at {progress.gradient_steps} gradient steps from {folder}", flush=True
            )
    elif bundled is not None:
        record, tensors = read_goal_ant_file(bundled)
        if not same_settings(recipe_of(record["recipe"]), recipe):
            raise ValueError(
                f"the bundled goal-ant {bundled} was trained with other settings ({record['recipe']}); "
                f"these are {asdict(recipe)}. Use its settings, or start without it."
            )
        progress = GoalAntProgress(**{**record, "recipe": asdict(recipe)})
        progress.bundle_starts.append(progress.gradient_steps)
        model = _model_with_weights(recipe, _vec_env(recipe, runner), tensors, str(bundled))
        model._n_updates, model.num_timesteps = progress.gradient_steps, progress.env_steps
        started = time.perf_counter()
        _refill_replay_buffer(model, recipe.learning_starts)
        progress.train_seconds += time.perf_counter() - started
        if verbose:
            print(
                f"[{recipe.run_name()}] going on at {progress.gradient_steps} gradient steps from {bundled}", flush=True
            )
    else:
        progress = GoalAntProgress(recipe=asdict(recipe))
        model = _new_model(recipe, _vec_env(recipe, runner))
    policy = goal_policy(model, recipe, runner)
    callback = _EvaluateAndCheckpoint(recipe, folder, progress, policy, on_step)
    callback.verbose = int(verbose)
    remaining_env_steps = max(0, recipe.learning_starts - model.num_timesteps) + recipe.n_envs * (
        recipe.gradient_steps - model._n_updates
    )
    if model._n_updates < recipe.gradient_steps:
        model.learn(remaining_env_steps, callback=callback, reset_num_timesteps=False)
    callback.tick()
    _evaluate_and_checkpoint(model, recipe, folder, progress, policy)
    if verbose:
        print(f"[{recipe.run_name()}] done: {progress.evaluations[-1]}", flush=True)
    return model, progress


class GoalAntFollower:
    """Drives a goal-reaching ant policy along a :class:`MazeRoute` to an AntMaze observation's goal."""

    recoveries = 0

    def __init__(
        self, maze: Any, policy: GoalPolicy, switch_radius: float = MAZE_SWITCH_RADIUS, planner: str = "dfs"
    ) -> None:
        self.route = MazeRoute(maze, switch_radius, planner)
        self.policy = policy

    def _policy_input(self, obs: dict[str, np.ndarray]) -> np.ndarray:
        here = obs["achieved_goal"]
        return np.concatenate([obs["observation"], self.route.waypoint(here) - here])

    def reset(self, obs: dict[str, np.ndarray]) -> None:
        self.route.plan(obs["achieved_goal"], obs["desired_goal"])
        self.policy.reset(self._policy_input(obs))

    def __call__(self, obs: dict[str, np.ndarray]) -> np.ndarray:
        """The (8,) float32 action for one AntMaze observation dict."""
        if not self.route.is_for(obs["desired_goal"]):
            self.reset(obs)
        return self.policy(self._policy_input(obs))
