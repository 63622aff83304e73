"""Kitchen datasets from habi-zoo's scripted demonstrator: ``habi-zoo/kitchen/<level>-scripted-v0``.

D4RL's kitchen data are human VR demonstrations and cannot be had offline. These datasets keep
D4RL's env, target sub-tasks, reward and Minari's observation structure, and replace the humans
with :class:`~habi_zoo.datagen.kitchen_demonstrator.KitchenDemonstrator`. The compositions
follow D4RL's definitions:

- ``complete``: every episode does the four target tasks in order (only successful episodes are
  kept, as in D4RL's complete set);
- ``partial``: a share of episodes does the four targets in order, the rest do other plans of 2-4
  sub-tasks in sampled orders, so only some episodes complete all four targets;
- ``mixed``: plans of 2-4 sub-tasks in sampled orders that never include all four targets.

Each episode draws everything (its plan, env seed, the demonstrator's variety and noise) from
``numpy.random.default_rng([seed, episode index])``, so episodes do not depend on one another:
generation writes shards of episodes to a work folder, an interrupted run resumes at the first
missing shard and produces the same dataset, and the final dataset is written atomically.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import minari
import numpy as np
from minari.data_collector import EpisodeBuffer
from tqdm.auto import tqdm

from habi_zoo.data.minari_io import datasets_root, is_local
from habi_zoo.data.tasks import TASK_METADATA_KEY, Task, get_task
from habi_zoo.datagen.kitchen_demonstrator import DemoSettings, KitchenDemonstrator, criterion_met
from habi_zoo.datagen.kitchen_scripts import TASKS as SUBTASKS
from habi_zoo.datagen.staging import WORK_DIRNAME, StagedDataset
from habi_zoo.envs.make_env import make_env  # also registers the gymnasium-robotics envs

LEVELS = ("complete", "partial", "mixed")
RECIPE_FILE = "recipe.json"


@dataclass(frozen=True)
class KitchenRecipe:
    """Settings of one kitchen dataset; recorded in its metadata."""

    level: str
    episodes: int | None = None
    """Episodes to write (default: 200 for complete, 600 for partial and mixed; D4RL has 19 / 621)."""
    seed: int = 0
    noise_std: float = 0.1
    max_episode_steps: int = 450
    """Cap of a data episode; the eval envs keep D4RL's horizons (280 complete, 450 otherwise)."""
    full_plan_share: float = 0.5
    """partial only: share of episodes whose plan is the four targets in order."""
    min_plan_tasks: int = 2
    max_plan_tasks: int = 4
    shard_size: int = 25

    def validate(self) -> None:
        if self.level not in LEVELS:
            raise ValueError(f"unknown kitchen level {self.level!r}; expected one of {', '.join(LEVELS)}")
        for name in ("max_episode_steps", "shard_size"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be a positive integer, got {getattr(self, name)}")
        if self.episodes is not None and self.episodes < 1:
            raise ValueError(f"episodes must be a positive integer, got {self.episodes}")
        if not 0.0 <= self.full_plan_share <= 1.0:
            raise ValueError(f"full_plan_share must lie in [0, 1], got {self.full_plan_share}")
        if not 1 <= self.min_plan_tasks <= self.max_plan_tasks <= len(SUBTASKS):
            raise ValueError(
                f"expected 1 <= min_plan_tasks <= max_plan_tasks <= {len(SUBTASKS)}, "
                f"got {self.min_plan_tasks} and {self.max_plan_tasks}"
            )

    @property
    def n_episodes(self) -> int:
        if self.episodes is not None:
            return self.episodes
        return 200 if self.level == "complete" else 600

    @property
    def task(self) -> Task:
        return get_task(f"kitchen-{self.level}-scripted")


def sample_plan(recipe: KitchenRecipe, rng: np.random.Generator) -> list[str]:
    """The sub-tasks one episode attempts, in order (see the module docstring)."""
    targets = list(recipe.task.eval_env_kwargs["tasks_to_complete"])
    if recipe.level == "complete" or (recipe.level == "partial" and rng.random() < recipe.full_plan_share):
        return targets
    while True:
        size = int(rng.integers(recipe.min_plan_tasks, recipe.max_plan_tasks + 1))
        plan = [str(t) for t in rng.permutation(list(SUBTASKS))[:size]]
        if not set(targets) <= set(plan):
            return plan


@dataclass
class EpisodeRecord:
    """One demonstrated episode: Minari's arrays plus what the demonstrator attempted and achieved."""

    observations: dict[str, Any]
    """``observation`` (T+1, 59); ``achieved_goal`` / ``desired_goal``: {task: (T+1, d)}."""
    actions: np.ndarray
    rewards: np.ndarray
    plan: list[str]
    completed: dict[str, int]
    """Sub-task -> env step (1-based) at which it was first done."""
    contact_points: dict[str, list[float]]
    """Sub-task -> end-effector position (3,) when it was done: the spread of where tasks are done."""
    env_seed: int


def _copy(obs: dict[str, Any]) -> dict[str, Any]:
    return {k: _copy(v) if isinstance(v, dict) else np.array(v, copy=True) for k, v in obs.items()}


def _stack(observations: list[dict[str, Any]]) -> dict[str, Any]:
    first = observations[0]
    out: dict[str, Any] = {}
    for key, value in first.items():
        if isinstance(value, dict):
            out[key] = {k: np.stack([o[key][k] for o in observations]) for k in value}
        else:
            out[key] = np.stack([o[key] for o in observations])
    return out


def demonstrate_episode(env: gym.Env, recipe: KitchenRecipe, index: int) -> EpisodeRecord:
    """Episode ``index`` of ``recipe`` in ``env`` (the data env), from its own random stream."""
    rng = np.random.default_rng([recipe.seed, index])
    plan = sample_plan(recipe, rng)
    env_seed = int(rng.integers(2**31 - 1))
    demo = KitchenDemonstrator(plan, rng, DemoSettings(noise_std=recipe.noise_std))
    obs, _ = env.reset(seed=env_seed)
    demo.reset(env)
    kitchen: Any = env.unwrapped  # the MuJoCo KitchenEnv: its true state gives completion and contact points
    observations, actions, rewards = [_copy(obs)], [], []
    completed: dict[str, int] = {}
    contacts: dict[str, list[float]] = {}
    for step in range(1, recipe.max_episode_steps + 1):
        action = demo(obs, env)
        obs, reward, _, _, _ = env.step(action)
        observations.append(_copy(obs))  # the env may hand out the same goal arrays every step
        actions.append(action)
        rewards.append(float(reward))
        for task in SUBTASKS:
            if task not in completed and criterion_met(kitchen, task):
                completed[task] = step
                contacts[task] = [float(x) for x in kitchen.data.site("end_effector").xpos]
        if demo.current_task is None:  # every planned task done or given up
            break
    return EpisodeRecord(
        observations=_stack(observations),
        actions=np.asarray(actions, dtype=np.float32),
        rewards=np.asarray(rewards, dtype=np.float64),
        plan=plan,
        completed=completed,
        contact_points=contacts,
        env_seed=env_seed,
    )


def accepted(recipe: KitchenRecipe, record: EpisodeRecord) -> bool:
    """complete keeps only episodes that did the four targets; partial and mixed keep all."""
    return recipe.level != "complete" or all(t in record.completed for t in record.plan)


# --- shards: episodes on disk while a dataset is being generated -----------------------------


def _flatten(prefix: str, value: Any, out: dict[str, np.ndarray]) -> None:
    if isinstance(value, dict):
        for key, item in value.items():
            _flatten(f"{prefix}/{key}", item, out)
    else:
        out[prefix] = np.asarray(value)


def _unflatten(arrays: dict[str, np.ndarray], prefix: str) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for name, array in arrays.items():
        if not name.startswith(prefix + "/"):
            continue
        node = out
        *parents, leaf = name[len(prefix) + 1 :].split("/")
        for parent in parents:
            node = node.setdefault(parent, {})
        node[leaf] = array
    return out


def save_shard(path: Path, records: list[tuple[int, EpisodeRecord]]) -> None:
    """Write episodes to ``path`` (.npz arrays plus a .json sidecar, no pickle), atomically."""
    arrays: dict[str, np.ndarray] = {}
    side = []
    for index, record in records:
        _flatten(f"{index}/observations", record.observations, arrays)
        arrays[f"{index}/actions"] = record.actions
        arrays[f"{index}/rewards"] = record.rewards
        side.append(
            {
                "index": index,
                "plan": record.plan,
                "completed": record.completed,
                "contact_points": record.contact_points,
                "env_seed": record.env_seed,
            }
        )
    tmp = path.with_name(path.name + ".tmp.npz")
    np.savez(tmp, allow_pickle=False, **arrays)
    tmp_json = path.with_suffix(".json.tmp")
    tmp_json.write_text(json.dumps(side))
    os.replace(tmp_json, path.with_suffix(".json"))
    os.replace(tmp, path)  # the .npz last: a shard exists only once both files are complete


def load_shard(path: Path) -> list[tuple[int, EpisodeRecord]]:
    side = json.loads(path.with_suffix(".json").read_text())
    with np.load(path, allow_pickle=False) as data:
        arrays = {name: data[name] for name in data.files}
    records = []
    for entry in side:
        index = entry["index"]
        records.append(
            (
                index,
                EpisodeRecord(
                    observations=_unflatten(arrays, f"{index}/observations"),
                    actions=arrays[f"{index}/actions"],
                    rewards=arrays[f"{index}/rewards"],
                    plan=entry["plan"],
                    completed=entry["completed"],
                    contact_points=entry["contact_points"],
                    env_seed=entry["env_seed"],
                ),
            )
        )
    return records


def data_env(recipe: KitchenRecipe) -> gym.Env:
    """The env episodes are demonstrated in: the task's targets and reward, capped at the recipe's length."""
    kwargs = {**recipe.task.data_env_kwargs, "max_episode_steps": recipe.max_episode_steps}
    return gym.make(recipe.task.eval_env_id, **kwargs)


def work_folder(recipe: KitchenRecipe) -> Path:
    return datasets_root() / WORK_DIRNAME / f"kitchen-{recipe.level}-scripted-seed{recipe.seed}"


def _open_work_folder(recipe: KitchenRecipe) -> Path:
    folder = work_folder(recipe)
    folder.mkdir(parents=True, exist_ok=True)
    recipe_file = folder / RECIPE_FILE
    if recipe_file.is_file():
        previous = json.loads(recipe_file.read_text())
        if previous != asdict(recipe):
            raise ValueError(
                f"the shards in {folder} were made with other settings ({previous}); these are "
                f"{asdict(recipe)}. Delete the folder or use the same settings to resume."
            )
    else:
        recipe_file.write_text(json.dumps(asdict(recipe)))
    return folder


def collect_shards(
    recipe: KitchenRecipe,
    progress: bool = True,
    on_episode: Callable[[int], None] | None = None,
) -> list[tuple[int, EpisodeRecord]]:
    """All accepted episodes of ``recipe``, demonstrating only those no finished shard holds.

    Shard k holds the accepted episodes among indices [k * shard_size, (k + 1) * shard_size);
    shards are made until ``recipe.n_episodes`` episodes are accepted.
    """
    folder = _open_work_folder(recipe)
    env = data_env(recipe)
    records: list[tuple[int, EpisodeRecord]] = []
    bar = tqdm(total=recipe.n_episodes, desc=f"kitchen-{recipe.level}-scripted", unit="ep", disable=not progress)
    try:
        shard = 0
        while len(records) < recipe.n_episodes:
            path = folder / f"shard-{shard:05d}.npz"
            if path.is_file():
                shard_records = load_shard(path)
            else:
                shard_records = []
                for index in range(shard * recipe.shard_size, (shard + 1) * recipe.shard_size):
                    record = demonstrate_episode(env, recipe, index)
                    if accepted(recipe, record):
                        shard_records.append((index, record))
                    if on_episode is not None:
                        on_episode(index)
                save_shard(path, shard_records)
            records.extend(shard_records)
            bar.update(len(shard_records))
            shard += 1
            if shard > 1000 and not records:
                raise RuntimeError(f"no episode of kitchen-{recipe.level}-scripted was accepted in {shard} shards")
    finally:
        bar.close()
        env.close()
    return records[: recipe.n_episodes]


# --- the dataset -------------------------------------------------------------------------------


def diversity(recipe: KitchenRecipe, records: list[tuple[int, EpisodeRecord]]) -> dict[str, Any]:
    """Measures of how varied the demonstrations are, for the metadata and docs/datasets.md."""
    targets = list(recipe.task.eval_env_kwargs["tasks_to_complete"])
    plans = [tuple(r.plan) for _, r in records]
    attempts = {t: sum(t in p for p in plans) for t in SUBTASKS}
    done = {t: sum(t in r.completed and t in r.plan for _, r in records) for t in SUBTASKS}
    spread = {}
    for task in SUBTASKS:
        points = np.array([r.contact_points[task] for _, r in records if task in r.contact_points])
        if len(points) > 1:
            spread[task] = round(float(np.linalg.norm(points.std(axis=0)) * 100), 2)
    lengths = np.array([len(r.actions) for _, r in records])
    all_targets = sum(all(t in r.completed for t in targets) for _, r in records)
    return {
        "distinct_plans": len(set(plans)),
        "distinct_task_orders_of_completion": len(
            {tuple(sorted(r.completed, key=lambda t: r.completed[t])) for _, r in records}
        ),
        "attempts_per_task": attempts,
        "planned_tasks_done_per_task": done,
        "episodes_with_all_four_targets": int(all_targets),
        "contact_point_spread_cm": spread,
        "episode_length": {"mean": float(lengths.mean()), "min": int(lengths.min()), "max": int(lengths.max())},
    }


def _buffer(position: int, record: EpisodeRecord) -> EpisodeBuffer:
    steps = len(record.actions)
    truncations = [False] * steps
    truncations[-1] = True  # an episode ends where its plan ends (or at the cap), never by termination
    return EpisodeBuffer(
        id=position,
        seed=record.env_seed,
        observations=record.observations,
        actions=record.actions,
        rewards=list(record.rewards),
        terminations=[False] * steps,
        truncations=truncations,
        infos={},
    )


def generate_kitchen(
    level: str,
    recipe: KitchenRecipe | None = None,
    progress: bool = True,
    overwrite: bool = False,
    on_episode: Callable[[int], None] | None = None,
) -> str:
    """Write ``habi-zoo/kitchen/<level>-scripted-v0``; returns its dataset id.

    ``on_episode(index)`` is called after each demonstrated episode (tests use it to interrupt).
    """
    recipe = recipe or KitchenRecipe(level=level)
    if recipe.level != level:
        raise ValueError(f"recipe is for {recipe.level!r}, not {level!r}")
    recipe.validate()
    task = recipe.task
    dataset_id = str(task.regenerated_id)
    if is_local(dataset_id) and not overwrite:
        raise FileExistsError(f"dataset {dataset_id!r} already exists; pass --overwrite to replace it")
    records = collect_shards(recipe, progress, on_episode)
    with StagedDataset(dataset_id, overwrite=overwrite) as staged:
        collection_env = data_env(recipe)
        eval_env = make_env(task.name)
        dataset = minari.create_dataset_from_buffers(
            dataset_id=dataset_id,
            buffer=[_buffer(i, r) for i, (_, r) in enumerate(records)],
            env=collection_env,
            eval_env=eval_env.spec,
            algorithm_name="habi-zoo scripted demonstrator (DLS Cartesian controller, waypoint scripts)",
            author="habi-zoo",
            code_permalink="habi_zoo/datagen/kitchen.py in the habi-zoo repository",
            ref_min_score=0.0,
            ref_max_score=4.0,
            description=(
                f"Scripted demonstrations for {task.name} (habi-zoo's own task): D4RL's FrankaKitchen-v1 env, "
                f"target sub-tasks and reward, Minari's observation structure. Not D4RL's kitchen-{level} "
                "data (human VR demonstrations); scores are not comparable with D4RL kitchen scores."
            ),
        )
        collection_env.close()
        eval_env.close()
        settings = DemoSettings(noise_std=recipe.noise_std)
        dataset.storage.update_metadata(
            {
                TASK_METADATA_KEY: task.name,
                "habi_zoo_recipe": {
                    "generator": "kitchen-scripted",
                    **asdict(recipe),
                    "demonstrator": settings.to_dict(),
                    "episode_indices": [index for index, _ in records],
                    "diversity": diversity(recipe, records),
                },
            }
        )
        staged.commit()
    return dataset_id
