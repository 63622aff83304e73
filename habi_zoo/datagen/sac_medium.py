"""Stage one of D4RL's locomotion recipe: train SAC online and stop it at the "medium" level.

D4RL's medium policy is a Soft Actor-Critic run stopped early, at about a third of the expert's
return; its replay buffer up to that point is the medium-replay dataset. This module trains
Stable-Baselines3's SAC on a ``-v5`` env, evaluates it every ``eval_every`` steps with sampled
(not greedy) actions, the way the datasets are later collected, and stops once the mean return
of the last ``stop_window`` evaluations reaches ``stop_return``. (A single evaluation is not
enough where episodes end in falls: walker2d's first 10-episode evaluation above 3,000 came
from a policy whose 1M-step rollouts average 2,424.) A policy snapshot is kept at each
evaluation; once stopped, the snapshots of the averaged evaluations are evaluated again over
``select_episodes`` episodes and the one nearest ``stop_return`` becomes the medium policy (a
curve that jumps, like hopper's from about 1,100 to 2,900 in 5,000 steps, would otherwise stop
past the level). medium-replay is the replay buffer up to that snapshot.

The run is resumable: every ``checkpoint_every`` steps the model, its replay buffer and the
evaluation history are written to a work folder (each file replaced atomically), and a later
call continues from there. A resumed run restarts its interrupted episode; the cut is recorded
so the replay buffer converts into episodes without a false join.
"""

from __future__ import annotations

import json
import os
import shutil
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Self, cast

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3 import SAC
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm

from habi_zoo.common.files import atomic_write_text

PROGRESS_FILE = "progress.json"
MODEL_FILE = "sac_model.zip"
BUFFER_FILE = "replay_buffer.pkl"
STOPPED_DIR = "stopped"
SNAPSHOT_DIR = "snapshots"


@dataclass(frozen=True)
class SacMediumRecipe:
    """Settings of one medium SAC run; recorded in the metadata of every dataset made from it."""

    env_id: str
    stop_return: float
    """Mean evaluation return (sampled actions) at which training stops."""
    stop_window: int = 3
    """How many of the latest evaluations the stop rule averages."""
    select_episodes: int = 30
    """Episodes per snapshot when choosing the medium policy; 0: the policy at the stopping step."""
    seed: int = 0
    max_steps: int = 1_000_000
    """Give up (with an error) if the stop return is not reached within this many env steps."""
    eval_every: int = 5_000
    eval_episodes: int = 10
    checkpoint_every: int = 25_000
    learning_starts: int = 10_000
    """rl-baselines3-zoo's SAC setting for the MuJoCo envs; the rest are SB3's SAC defaults."""
    max_episode_steps: int = 1000

    def validate(self) -> None:
        for name in (
            "max_steps",
            "eval_every",
            "eval_episodes",
            "checkpoint_every",
            "max_episode_steps",
            "stop_window",
        ):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be a positive integer, got {getattr(self, name)}")
        if self.select_episodes < 0:
            raise ValueError(f"select_episodes must be >= 0, got {self.select_episodes}")
        if self.learning_starts < 0:
            raise ValueError(f"learning_starts must be >= 0, got {self.learning_starts}")

    def run_name(self) -> str:
        return f"{self.env_id}-sac-seed{self.seed}"

    def first_stop(self, evaluations: list[dict[str, float]]) -> int | None:
        """Index of the first evaluation at which this rule stops, or None."""
        means = [e["mean_return"] for e in evaluations]
        for end in range(self.stop_window, len(means) + 1):
            if float(np.mean(means[end - self.stop_window : end])) >= self.stop_return:
                return end - 1
        return None


STOP_FIELDS = ("stop_return", "stop_window", "select_episodes", "max_steps")
"""Recipe fields that decide only when a run stops, not how it trains: a run may resume under new ones."""


class RunProgress:
    """A dataclass of what a run has done, kept as ``PROGRESS_FILE`` in the run's folder."""

    def save(self, folder: Path) -> None:
        atomic_write_text(folder / PROGRESS_FILE, json.dumps(asdict(cast(Any, self)), indent=2))

    @classmethod
    def load(cls, folder: Path) -> Self:
        return cls(**json.loads((folder / PROGRESS_FILE).read_text()))


@dataclass
class SacProgress(RunProgress):
    """What a run has done so far: written beside each checkpoint."""

    recipe: dict[str, Any]
    steps: int = 0
    evaluations: list[dict[str, float]] = field(default_factory=list)
    """One ``{"step", "mean_return", "std_return", "buffer_pos"}`` per evaluation."""
    resume_cuts: list[int] = field(default_factory=list)
    """Replay-buffer positions at which a resumed run restarted its episode."""
    stopped: bool = False
    stop_step: int | None = None
    stop_return: float | None = None
    """Mean return of the evaluations the stop rule averaged."""
    selection: list[dict[str, float]] = field(default_factory=list)
    """The snapshots evaluated again after the stop: ``{"step", "mean_return", "std_return"}``."""
    medium_step: int | None = None
    """Step of the snapshot chosen as the medium policy."""
    medium_buffer_pos: int | None = None
    """Replay-buffer transitions stored when that snapshot was taken (the medium-replay size)."""
    stop_rule_changes: list[dict[str, Any]] = field(default_factory=list)
    """``{"step", "from", "to"}`` each time the run was resumed under other stop settings."""


@dataclass(frozen=True)
class StoppedSac:
    """A finished medium run: the policy at the stopping point and its replay buffer."""

    folder: Path
    model: SAC
    progress: SacProgress


class SacDidNotReachTarget(RuntimeError):
    """The run used ``max_steps`` without an evaluation reaching ``stop_return``."""


def evaluate_sampled(
    act: Callable[[np.ndarray], np.ndarray], env: gym.Env, episodes: int, seed: int
) -> tuple[float, float]:
    """Mean and std of the return of ``episodes`` episodes of ``act`` in ``env`` (first reset seeded)."""
    returns = []
    obs, _ = env.reset(seed=seed)
    for _ in range(episodes):
        total, done = 0.0, False
        while not done:
            obs, reward, terminated, truncated, _ = env.step(act(obs))
            total += float(reward)
            done = terminated or truncated
        returns.append(total)
        obs, _ = env.reset()
    return float(np.mean(returns)), float(np.std(returns))


def sampling_actor(model: Any) -> Callable[[np.ndarray], np.ndarray]:
    """``obs (obs_dim,) -> action (act_dim,)`` with actions sampled from an SB3 SAC/TQC policy.

    Calls the policy network directly: ``model.predict`` costs more than the env step here.
    """
    policy = model.policy

    def act(obs: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            scaled = policy._predict(torch.as_tensor(obs, dtype=torch.float32)[None], deterministic=False)
        return np.asarray(policy.unscale_action(scaled.numpy()[0]), dtype=np.float32)

    return act


class _StopAndCheckpoint(BaseCallback):
    def __init__(
        self, recipe: SacMediumRecipe, folder: Path, progress: SacProgress, on_step: Callable[[int], None] | None
    ):
        super().__init__()
        self.recipe, self.folder, self.progress, self.on_step_hook = recipe, folder, progress, on_step
        self.eval_env = gym.make(recipe.env_id, max_episode_steps=recipe.max_episode_steps)

    def _on_step(self) -> bool:
        steps = self.num_timesteps
        self.progress.steps = steps
        if self.on_step_hook is not None:
            self.on_step_hook(steps)
        if steps % self.recipe.checkpoint_every == 0:
            save_checkpoint(cast(OffPolicyAlgorithm, self.model), self.folder, self.progress)
        if steps % self.recipe.eval_every != 0:
            return True
        mean, std = evaluate_sampled(
            sampling_actor(self.model), self.eval_env, self.recipe.eval_episodes, seed=self.recipe.seed + 10_000 + steps
        )
        model = cast(SAC, self.model)
        self.progress.evaluations.append(
            {"step": steps, "mean_return": mean, "std_return": std, "buffer_pos": replay_buffer_of(model).pos}
        )
        _keep_snapshot(model, self.folder, self.progress, self.recipe.stop_window)
        if self.verbose:
            print(f"[{self.recipe.run_name()}] step {steps}: sampled return {mean:.1f} +- {std:.1f}", flush=True)
        if self.recipe.first_stop(self.progress.evaluations) is not None:
            window = self.progress.evaluations[-self.recipe.stop_window :]
            self.progress.stopped, self.progress.stop_step = True, steps
            self.progress.stop_return = float(np.mean([e["mean_return"] for e in window]))
            return False
        return True

    def _on_training_end(self) -> None:
        self.eval_env.close()


def _snapshot_path(folder: Path, step: int) -> Path:
    return folder / SNAPSHOT_DIR / f"step-{step:08d}.zip"


def _keep_snapshot(model: SAC, folder: Path, progress: SacProgress, keep: int) -> None:
    """Save the policy of the latest evaluation; delete those the stop rule no longer averages."""
    (folder / SNAPSHOT_DIR).mkdir(exist_ok=True)
    model.save(_snapshot_path(folder, int(progress.evaluations[-1]["step"])))
    wanted = {_snapshot_path(folder, int(e["step"])) for e in progress.evaluations[-keep:]}
    for path in (folder / SNAPSHOT_DIR).glob("step-*.zip"):
        if path not in wanted:
            path.unlink()


def select_medium_policy(recipe: SacMediumRecipe, folder: Path, progress: SacProgress, final: SAC) -> SAC:
    """The snapshot, among those of the averaged evaluations, whose return is nearest the target.

    Each is evaluated again over ``select_episodes`` fresh episodes; runs stopped before
    snapshots existed have only their final policy to choose from.
    """
    window = progress.evaluations[-recipe.stop_window :]
    candidates: list[tuple[dict[str, float], SAC]] = [
        (e, SAC.load(_snapshot_path(folder, int(e["step"])), device="cpu"))
        for e in window
        if _snapshot_path(folder, int(e["step"])).is_file()
    ]
    if not candidates or recipe.select_episodes == 0:
        candidates = [(progress.evaluations[-1], final)]
    env = gym.make(recipe.env_id, max_episode_steps=recipe.max_episode_steps)
    progress.selection = []
    for evaluation, policy in candidates:
        step = int(evaluation["step"])
        if recipe.select_episodes:
            mean, std = evaluate_sampled(
                sampling_actor(policy), env, recipe.select_episodes, recipe.seed + 20_000 + step
            )
        else:
            mean, std = evaluation["mean_return"], evaluation["std_return"]
        progress.selection.append({"step": step, "mean_return": mean, "std_return": std})
    env.close()
    best = min(range(len(candidates)), key=lambda i: abs(progress.selection[i]["mean_return"] - recipe.stop_return))
    chosen_eval, chosen = candidates[best]
    progress.medium_step = int(chosen_eval["step"])
    buffer_pos = chosen_eval.get("buffer_pos")
    progress.medium_buffer_pos = None if buffer_pos is None else int(buffer_pos)
    chosen.replay_buffer = final.replay_buffer
    return chosen


def replay_buffer_of(model: SAC) -> ReplayBuffer:
    if model.replay_buffer is None:
        raise RuntimeError("the SAC model has no replay buffer loaded")
    return model.replay_buffer


def save_checkpoint(model: OffPolicyAlgorithm, folder: Path, progress: RunProgress) -> None:
    """Model, replay buffer, then progress: the progress file is written last, so it never
    points at a checkpoint that is not complete."""
    tmp_model = folder / ("tmp-" + MODEL_FILE)
    model.save(tmp_model)
    os.replace(tmp_model, folder / MODEL_FILE)
    tmp_buffer = folder / ("tmp-" + BUFFER_FILE)
    model.save_replay_buffer(tmp_buffer)
    os.replace(tmp_buffer, folder / BUFFER_FILE)
    progress.save(folder)


def _new_model(recipe: SacMediumRecipe) -> SAC:
    env = gym.make(recipe.env_id, max_episode_steps=recipe.max_episode_steps)
    return SAC(
        "MlpPolicy",
        env,
        buffer_size=recipe.max_steps,  # never wraps: the whole run is the medium-replay data
        learning_starts=recipe.learning_starts,
        seed=recipe.seed,
        device="cpu",
        verbose=0,
    )


def train_medium_sac(
    recipe: SacMediumRecipe,
    work_root: Path,
    verbose: bool = True,
    on_step: Callable[[int], None] | None = None,
) -> StoppedSac:
    """Train (or resume, or just load) the medium SAC run of ``recipe`` under ``work_root``.

    ``on_step(n)`` is called after each env step (tests use it to interrupt a run).
    Raises :class:`SacDidNotReachTarget` when ``max_steps`` pass without reaching the target.
    """
    recipe.validate()
    folder = work_root / recipe.run_name()
    stopped_folder = folder / STOPPED_DIR
    if (stopped_folder / PROGRESS_FILE).is_file():
        progress = SacProgress.load(stopped_folder)
        if _adopt_recipe(progress, recipe, folder):
            if progress.medium_step is None:  # stopped under other selection settings: choose again
                final = SAC.load(folder / MODEL_FILE, device="cpu")
                final.load_replay_buffer(folder / BUFFER_FILE)
                return _finish(recipe, folder, progress, final)
            return _load_stopped(stopped_folder, progress)
        # The new stop rule wants more training: continue from the main checkpoint, which was
        # written at the same step as the stopped copy.
        shutil.rmtree(stopped_folder)
        progress.save(folder)
    folder.mkdir(parents=True, exist_ok=True)
    if (folder / PROGRESS_FILE).is_file():
        progress = SacProgress.load(folder)
        if _adopt_recipe(progress, recipe, folder):
            raise RuntimeError(f"the SAC run in {folder} already meets its stop rule but has no stopped copy")
        model = SAC.load(folder / MODEL_FILE, device="cpu")
        model.set_env(gym.make(recipe.env_id, max_episode_steps=recipe.max_episode_steps))
        model.load_replay_buffer(folder / BUFFER_FILE)
        model._last_obs = None  # saved with the model; None forces a fresh reset
        progress.resume_cuts.append(int(replay_buffer_of(model).pos))
        if verbose:
            print(f"[{recipe.run_name()}] resuming at step {progress.steps} from {folder}", flush=True)
    else:
        progress = SacProgress(recipe=asdict(recipe))
        model = _new_model(recipe)
    callback = _StopAndCheckpoint(recipe, folder, progress, on_step)
    callback.verbose = int(verbose)
    remaining = recipe.max_steps - model.num_timesteps
    if remaining > 0:
        model.learn(total_timesteps=remaining, callback=callback, reset_num_timesteps=False)
    if not progress.stopped:
        save_checkpoint(model, folder, progress)
        best = max((e["mean_return"] for e in progress.evaluations), default=float("nan"))
        # the error names the best single evaluation; the rule averages stop_window of them
        raise SacDidNotReachTarget(
            f"SAC on {recipe.env_id} did not reach the stop return {recipe.stop_return} within "
            f"{recipe.max_steps} steps (best evaluation {best:.1f}); raise max_steps or lower the target"
        )
    save_checkpoint(model, folder, progress)
    return _finish(recipe, folder, progress, model)


def _finish(recipe: SacMediumRecipe, folder: Path, progress: SacProgress, final: SAC) -> StoppedSac:
    """Choose the medium policy and keep it, with the whole replay buffer, in ``stopped/``."""
    medium = select_medium_policy(recipe, folder, progress, final)
    stopped_folder = folder / STOPPED_DIR
    stopped_folder.mkdir(exist_ok=True)
    save_checkpoint(medium, stopped_folder, progress)
    progress.save(folder)
    return StoppedSac(stopped_folder, medium, progress)


def _adopt_recipe(progress: SacProgress, recipe: SacMediumRecipe, folder: Path) -> bool:
    """Check that ``recipe`` may continue the run of ``progress``; returns whether it is stopped.

    Training settings must match. Stop settings (:data:`STOP_FIELDS`) may change: the run then
    counts as stopped if the new rule is met at its latest evaluation, and as still training if
    the new rule is not met yet. A rule that would have stopped earlier cannot be honoured (the
    policy and buffer are already past that point) and is an error.
    """
    # Runs from before these settings existed stopped on one evaluation, at the stopping policy.
    saved = {"stop_window": 1, "select_episodes": 0, **progress.recipe}
    wanted = asdict(recipe)
    training = {k: v for k, v in wanted.items() if k not in STOP_FIELDS}
    if {k: saved.get(k) for k in training} != training:
        raise ValueError(
            f"the SAC run in {folder} was started with other settings ({progress.recipe}); "
            f"these are {wanted}. Delete the folder or use the same settings to resume it."
        )
    if saved == wanted:
        return progress.stopped
    stop_at = recipe.first_stop(progress.evaluations)
    last = len(progress.evaluations) - 1
    if stop_at is not None and stop_at < last:
        step = progress.evaluations[stop_at]["step"]
        raise ValueError(
            f"the SAC run in {folder} is at step {progress.steps}, but these stop settings would have "
            f"stopped it at step {step}; delete the folder to train it again under them"
        )
    progress.stop_rule_changes.append(
        {
            "step": progress.steps,
            "from": {k: saved.get(k) for k in STOP_FIELDS},
            "to": {k: wanted[k] for k in STOP_FIELDS},
        }
    )
    progress.recipe = wanted
    progress.stopped = stop_at is not None
    progress.selection, progress.medium_step, progress.medium_buffer_pos = [], None, None
    if not progress.stopped:
        progress.stop_step, progress.stop_return = None, None
    return progress.stopped


def _load_stopped(folder: Path, progress: SacProgress) -> StoppedSac:
    model = SAC.load(folder / MODEL_FILE, device="cpu")
    model.load_replay_buffer(folder / BUFFER_FILE)
    progress.save(folder)
    return StoppedSac(folder, model, progress)
