"""Comparing action distributions: teacher candidates, habit samples and the dataset's actions.

Used by the notebooks (the Habi paper's Figure 5): for a state, many teacher candidates against
many habit prior samples, their energy distance, and a baseline of the dataset's actions taken
in the nearest dataset states. Also what makes a teacher's labels hard to habitize: how often its
chosen plans reach the goal, how much the labels of neighbouring states disagree, how far a
habit's decisions lie from its teacher's on the states each of them visits, and whether the teacher
can finish from where the habit has brought an episode (a handoff). And, on goal-reaching tasks
where a teacher scores nothing yet, how near its episodes get to the goal and whether the ant falls.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from habi_zoo.common.noise import NoiseStreams
from habi_zoo.data.dataset import OfflineDataset
from habi_zoo.datagen.ant_state import ANT_STATE_DIM, UPRIGHT_MIN, upright
from habi_zoo.envs.make_env import make_env

SwitchRule = Callable[[int, dict[str, Any]], bool]
"""(steps taken, the last step's info) -> whether the second model takes over now."""


def energy_distance(x: np.ndarray, y: np.ndarray) -> float:
    """Energy distance between samples x (n, d) and y (m, d): 2 E|X-Y| - E|X-X'| - E|Y-Y'| (>= 0).

    Zero when the two distributions are equal; V-statistic form (pairs with themselves included).
    """
    x, y = np.atleast_2d(np.asarray(x, np.float64)), np.atleast_2d(np.asarray(y, np.float64))
    if x.shape[1] != y.shape[1]:
        raise ValueError(f"samples must have the same dimension, got {x.shape} and {y.shape}")

    def mean_distance(a: np.ndarray, b: np.ndarray) -> float:
        return float(np.linalg.norm(a[:, None, :] - b[None, :, :], axis=-1).mean())

    return 2.0 * mean_distance(x, y) - mean_distance(x, x) - mean_distance(y, y)


def nearest_dataset_actions(dataset: OfflineDataset, obs: np.ndarray, k: int) -> np.ndarray:
    """The actions (k, act_dim) the dataset took in the k states nearest to ``obs`` (obs_dim,).

    Distances are Euclidean in normalized state space, so no coordinate dominates by its units.
    """
    states = dataset.observations[dataset.obs_index]
    mean, std = states.mean(axis=0), states.std(axis=0) + 1e-6
    query = (np.asarray(obs, np.float64).reshape(1, -1) - mean) / std
    if query.shape[1] != states.shape[1]:
        raise ValueError(f"obs has {query.shape[1]} dimensions, the dataset's states have {states.shape[1]}")
    distances = np.linalg.norm((states - mean) / std - query, axis=1)
    nearest = np.argpartition(distances, min(k, len(distances) - 1))[:k]
    return dataset.actions[nearest]


def pca_projection(*samples: np.ndarray, dims: int = 2) -> list[np.ndarray]:
    """Project every (n_i, d) array onto the top ``dims`` principal axes of all of them together."""
    stacked = np.concatenate([np.asarray(s, np.float64) for s in samples])
    centre = stacked.mean(axis=0)
    _, _, vt = np.linalg.svd(stacked - centre, full_matrices=False)
    axes = vt[:dims].T
    return [(np.asarray(s, np.float64) - centre) @ axes for s in samples]


def nearest_states(states: np.ndarray, queries: np.ndarray, k: int) -> np.ndarray:
    """Rows (Q, k) of the ``k`` states (M, d) nearest to each query (Q, d), the query's own row
    excluded when it is one of the states; Euclidean in the states' standardized coordinates."""
    states, queries = np.asarray(states, np.float64), np.asarray(queries, np.float64)
    mean, std = states.mean(axis=0), states.std(axis=0) + 1e-6
    scaled, scaled_queries = (states - mean) / std, (queries - mean) / std
    rows = np.empty((len(queries), k), dtype=np.int64)
    for i, query in enumerate(scaled_queries):
        distances = np.linalg.norm(scaled - query, axis=1)
        distances[distances == 0.0] = np.inf  # the query itself
        nearest = np.argpartition(distances, k)[:k]
        rows[i] = nearest[np.argsort(distances[nearest])]
    return rows


def label_disagreement(actions: np.ndarray, groups: np.ndarray, rng: np.random.Generator) -> tuple[float, float]:
    """Mean distance between the labels (N, act_dim) of states in the same group (G, m) of row indices,
    and between random pairs of labels: near 0 against the baseline when neighbours agree."""
    actions = np.asarray(actions, np.float64)
    within = [
        np.linalg.norm(actions[g[i]] - actions[g[j]])
        for g in groups
        for i in range(len(g))
        for j in range(i + 1, len(g))
    ]
    left, right = rng.integers(0, len(actions), size=(2, max(len(within), 1)))
    return float(np.mean(within)), float(np.linalg.norm(actions[left] - actions[right], axis=1).mean())


def goal_reach_rate(plans: np.ndarray, goals: np.ndarray, xy: slice, radius: float) -> float:
    """Fraction of plans (B, H, obs_dim) with a token whose ``xy`` coordinates come within ``radius``
    of their goal (B, 2)."""
    distances = np.linalg.norm(np.asarray(plans)[:, :, xy] - np.asarray(goals)[:, None, :], axis=-1)
    return float((distances.min(axis=1) <= radius).mean())


def best_candidates(model: Any, states: np.ndarray, n: int, batch: int = 64) -> np.ndarray:
    """Each state's best of ``n`` candidates (S, act_dim), in action units, for flat states (S, obs_dim):
    a teacher's ``propose`` ranked by its values (what HI's labeling keeps), or a habit's
    ``sample_actions`` ranked by its latent critic (what its ``predict`` keeps)."""
    sample = model.propose if hasattr(model, "propose") else model.sample_actions
    out = []
    for start in range(0, len(states), batch):
        actions, values = sample(states[start : start + batch], n)
        out.append(actions[np.arange(len(actions)), values.argmax(axis=1)])
    return np.concatenate(out)


@dataclass
class RolloutGap:
    """One episode of an actor, and at every step how far another model's decision lay from the
    actor's, against the actor's own second decision (fresh noise): the floor of the gap."""

    episode_return: float
    to_other: np.ndarray
    """(T,) L2 distance, in action units, between the actor's action and the other model's."""
    to_itself: np.ndarray
    """(T,) the same between the actor's action and a second draw of the actor."""


def rollout_gaps(
    actor: Any, other: Any, task: str, episodes: int, seed: int = 0, max_steps: int | None = None
) -> list[RolloutGap]:
    """Play ``episodes`` episodes of ``actor.predict`` (episode i reset with ``seed + i``, the
    models' generators seeded once with ``seed``; at most ``max_steps`` steps each, else the task's
    own limit) and ask ``other`` for its decision at each state."""
    env = make_env(task)
    for model in (actor, other):
        model.set_random_seed(seed)
    gaps = []
    for episode in range(episodes):
        obs, _ = env.reset(seed=seed + episode)
        total, to_other, to_itself = 0.0, [], []
        done = False
        while not done:
            action = actor.predict(obs, deterministic=False)[0]
            to_itself.append(np.linalg.norm(action - actor.predict(obs, deterministic=False)[0]))
            to_other.append(np.linalg.norm(action - other.predict(obs, deterministic=False)[0]))
            obs, reward, terminated, truncated, _ = env.step(action)
            total += float(reward)
            done = terminated or truncated or len(to_other) == max_steps
        gaps.append(RolloutGap(total, np.asarray(to_other), np.asarray(to_itself)))
    env.close()
    return gaps


@dataclass
class Handoff:
    """One episode that a first model began and a second one finished."""

    episode_return: float
    """The whole episode's summed reward, both models' steps."""
    switched_at: int | None
    """The step at which the second model took over; None if the switch rule never held."""
    return_before: float
    """The reward summed over the first model's steps."""


def after_steps(steps: int) -> SwitchRule:
    """Switch after the first model has taken ``steps`` steps."""
    return lambda taken, info: taken >= steps


def after_subtasks(count: int) -> SwitchRule:
    """Kitchen: switch once ``count`` sub-tasks are done (the env's ``episode_task_completions``)."""
    return lambda taken, info: len(info.get("episode_task_completions", ())) >= count


def handoff_episodes(
    first: Any, second: Any, task: str, episodes: int, switch: SwitchRule, seed: int = 0
) -> list[Handoff]:
    """Play ``episodes`` episodes (episode i reset with ``seed + i`` and given its own noise stream,
    as ``habi-zoo eval`` does) in which ``first`` decides until ``switch`` holds, then ``second`` to
    the end. E.g. a habit then its teacher: where the teacher still finishes, the habit brought
    the episode to states the teacher can finish from, and its own later decisions are what fails."""
    env = make_env(task)
    handoffs = []
    for episode in range(episodes):
        obs, info = env.reset(seed=seed + episode)
        noise = NoiseStreams.for_episodes([seed + episode])  # one stream: one model draws at a time
        total, before, switched_at, taken, done = 0.0, 0.0, None, 0, False
        while not done:
            if switched_at is None and switch(taken, info):
                switched_at, before = taken, total
            model = first if switched_at is None else second
            action = model.predict(obs, noise=noise)[0]
            obs, reward, terminated, truncated, info = env.step(action)
            total += float(reward)
            taken += 1
            done = terminated or truncated
        handoffs.append(Handoff(total, switched_at, total if switched_at is None else before))
    env.close()
    return handoffs


@dataclass
class GoalApproach:
    """One episode of a goal-reaching task (a dict observation with ``achieved_goal`` and
    ``desired_goal``): where it started and ended, and how near it came to its goal."""

    start: np.ndarray
    """(2,) the achieved goal (x, y) after reset."""
    goal: np.ndarray
    """(2,) the desired goal after reset."""
    end: np.ndarray
    """(2,) the achieved goal at the last step."""
    min_distance: float
    """The least distance to the goal over the episode's steps (metres)."""
    path_length: float
    """The summed distance moved between steps (metres)."""
    fell_at: int | None
    """Antmaze: the first step after which the torso pointed below the horizon; None if never,
    and always None on tasks whose observation is not the ant's."""
    episode_return: float


def goal_approach_episodes(
    model: Any, task: str, episodes: int, seed: int = 0, deterministic: bool = True, max_steps: int | None = None
) -> list[GoalApproach]:
    """Play ``episodes`` episodes of ``model.predict`` (episode i reset with ``seed + i`` and given
    its own noise stream, as ``habi-zoo eval`` does; at most ``max_steps`` steps each, else the
    task's own limit) and record how each approached its goal."""
    env = make_env(task)
    out = []
    for episode in range(episodes):
        obs, _ = env.reset(seed=seed + episode)
        noise = NoiseStreams.for_episodes([seed + episode])
        start, goal = np.array(obs["achieved_goal"], dtype=float), np.array(obs["desired_goal"], dtype=float)
        position, path, nearest, total = start, 0.0, float(np.linalg.norm(start - goal)), 0.0
        fell_at, taken, done = None, 0, False
        while not done:
            action = model.predict(obs, deterministic=deterministic, noise=noise)[0]
            obs, reward, terminated, truncated, _ = env.step(action)
            taken += 1
            total += float(reward)
            moved_to = np.array(obs["achieved_goal"], dtype=float)
            path += float(np.linalg.norm(moved_to - position))
            position = moved_to
            nearest = min(nearest, float(np.linalg.norm(position - goal)))
            state = np.asarray(obs["observation"])
            if fell_at is None and state.shape == (ANT_STATE_DIM,) and upright(state) < UPRIGHT_MIN:
                fell_at = taken
            done = terminated or truncated or taken == max_steps
        out.append(GoalApproach(start, goal, position, nearest, path, fell_at, total))
    env.close()
    return out
