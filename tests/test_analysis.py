from typing import Any

import numpy as np
import pytest

from habi_zoo import DQL, HI
from habi_zoo.analysis import (
    after_steps,
    after_subtasks,
    best_candidates,
    energy_distance,
    goal_approach_episodes,
    goal_reach_rate,
    handoff_episodes,
    label_disagreement,
    nearest_dataset_actions,
    nearest_states,
    pca_projection,
    rollout_gaps,
)
from habi_zoo.common.noise import NoiseStreams
from tests.algos.dql.helpers import bandit_dataset
from tests.algos.hi.test_hi import TINY_HI

TINY_DQL = {"hidden_sizes": [16, 16], "critic_hidden_sizes": [16, 16], "batch_size": 32}


def test_energy_distance_separates_shifted_samples_and_not_equal_ones() -> None:
    rng = np.random.default_rng(0)
    a, b = rng.normal(size=(300, 2)), rng.normal(size=(300, 2))
    shifted = rng.normal(size=(300, 2)) + np.array([1.5, 0.0])
    same = energy_distance(a, b)
    assert 0 <= same < 0.05
    assert energy_distance(a, shifted) > 20 * same
    assert energy_distance(a, a) == pytest.approx(0.0, abs=1e-12)
    with pytest.raises(ValueError, match="same dimension"):
        energy_distance(a, rng.normal(size=(5, 3)))


def test_nearest_dataset_actions_come_from_the_nearest_states() -> None:
    data = bandit_dataset(500)
    obs = data.observations[data.obs_index[7]]
    actions = nearest_dataset_actions(data, obs, k=1)
    assert actions.shape == (1, data.actions.shape[1])
    np.testing.assert_array_equal(actions[0], data.actions[7])
    with pytest.raises(ValueError, match="dimensions"):
        nearest_dataset_actions(data, np.zeros(3), k=2)


def test_pca_projection_keeps_the_main_axis() -> None:
    rng = np.random.default_rng(1)
    line = np.outer(rng.normal(size=200), [1.0, 2.0, 2.0]) / 3 + 0.01 * rng.normal(size=(200, 3))
    (projected,) = pca_projection(line, dims=1)
    assert projected.shape == (200, 1)
    assert np.var(projected) > 0.99 * np.var(line - line.mean(0), axis=0).sum()


def test_nearest_states_skip_the_query_and_come_in_order() -> None:
    states = np.array([[0.0, 0.0], [1.0, 0.0], [3.0, 0.0], [0.0, 10.0]])
    # standardized coordinates: y spreads 3.5x wider than x, so 10 in y is nearer than 3 in x
    np.testing.assert_array_equal(nearest_states(states, states[:1], k=2), [[1, 3]])
    np.testing.assert_array_equal(nearest_states(states, np.array([[2.9, 0.0]]), k=1), [[2]])


def test_label_disagreement_is_low_for_agreeing_neighbours_and_not_for_random_ones() -> None:
    rng = np.random.default_rng(0)
    centres = rng.uniform(-1, 1, size=(50, 2))
    actions = np.repeat(centres, 4, axis=0) + rng.normal(scale=0.01, size=(200, 2))
    groups = np.arange(200).reshape(50, 4)
    within, between = label_disagreement(actions, groups, rng)
    assert within < 0.05 < 0.5 < between
    shuffled, _ = label_disagreement(actions, rng.permutation(200).reshape(50, 4), rng)
    assert shuffled > 10 * within


def test_goal_reach_rate_counts_plans_passing_near_their_goal() -> None:
    plans = np.zeros((2, 3, 4))
    plans[0, 2, :2] = [1.0, 1.0]  # the first plan ends on its goal
    plans[1, :, :2] = [[0.0, 0.0], [0.2, 0.0], [0.4, 0.0]]
    goals = np.array([[1.0, 1.2], [3.0, 3.0]])
    assert goal_reach_rate(plans, goals, slice(0, 2), radius=0.5) == 0.5
    assert goal_reach_rate(plans, goals, slice(0, 2), radius=0.1) == 0.0


def test_best_candidates_keeps_the_highest_valued_candidate_of_a_teacher_and_of_a_habit(umaze_small: str) -> None:
    teacher = DQL("MlpPolicy", "maze2d-umaze", seed=0, **TINY_DQL).learn(10, log_interval=0)
    habit = HI("MlpPolicy", "maze2d-umaze", teacher=teacher, seed=0, **{**TINY_HI, "max_states": 32}).learn(
        5, log_interval=0
    )
    states = teacher.dataset.observations[teacher.dataset.obs_index][:7].astype(np.float32)
    for model, sample in ((teacher, teacher.propose), (habit, habit.sample_actions)):
        model.set_random_seed(3)
        actions, values = sample(states, 6)
        model.set_random_seed(3)
        best = best_candidates(model, states, 6)
        assert best.shape == (7, actions.shape[2])
        np.testing.assert_array_equal(best, actions[np.arange(7), values.argmax(axis=1)])
        assert not np.array_equal(best, actions[:, 0])  # the ranking chose, not the first draw


def test_rollout_gaps_play_reproducible_episodes_and_measure_every_step(umaze_small: str) -> None:
    actor = DQL("MlpPolicy", "maze2d-umaze", seed=0, **TINY_DQL).learn(10, log_interval=0)
    other = DQL("MlpPolicy", "maze2d-umaze", seed=1, **TINY_DQL).learn(10, log_interval=0)
    first = rollout_gaps(actor, other, "maze2d-umaze", episodes=2, seed=5, max_steps=25)
    again = rollout_gaps(actor, other, "maze2d-umaze", episodes=2, seed=5, max_steps=25)
    assert len(first) == 2
    for gap, repeat in zip(first, again, strict=True):
        assert gap.episode_return == repeat.episode_return
        np.testing.assert_array_equal(gap.to_other, repeat.to_other)
        assert gap.to_other.shape == gap.to_itself.shape == (25,)  # maze2d-umaze runs 300 steps: cut at 25
        assert (gap.to_itself >= 0).all() and gap.to_itself.max() > 0  # the actor samples: a second draw differs
    assert not np.array_equal(first[0].to_other, first[1].to_other)  # seeds 5 and 6


class NoiseDrawingPolicy:
    """Acts with its episode's noise: records each draw and which policy made it."""

    def __init__(self, name: str, log: list[tuple[str, float]]) -> None:
        self.name, self.log = name, log

    def predict(self, obs: Any, noise: NoiseStreams) -> tuple[np.ndarray, None]:
        draw = noise.randn(2)[0].numpy()
        self.log.append((self.name, float(draw[0])))
        return np.clip(draw, -1.0, 1.0), None


def test_a_handoff_switches_once_and_the_episode_keeps_one_noise_stream() -> None:
    log: list[tuple[str, float]] = []
    habit, teacher = NoiseDrawingPolicy("habit", log), NoiseDrawingPolicy("teacher", log)
    handoffs = handoff_episodes(habit, teacher, "maze2d-umaze", episodes=2, switch=after_steps(40), seed=3)
    assert [h.switched_at for h in handoffs] == [40, 40]
    steps = len(log) // 2  # maze2d-umaze's time limit, the same for both episodes
    for episode in range(2):
        turns = log[episode * steps : (episode + 1) * steps]
        assert [name for name, _ in turns] == ["habit"] * 40 + ["teacher"] * (steps - 40)
        stream = NoiseStreams.for_episodes([3 + episode])  # what eval gives the episode
        expected = [float(stream.randn(2)[0, 0]) for _ in range(steps)]
        np.testing.assert_allclose([draw for _, draw in turns], expected, rtol=0, atol=0)
    never = handoff_episodes(habit, teacher, "maze2d-umaze", episodes=1, switch=after_steps(10**6))
    assert never[0].switched_at is None and never[0].return_before == never[0].episode_return


def test_after_subtasks_reads_the_kitchen_completions() -> None:
    rule = after_subtasks(2)
    assert not rule(0, {})
    assert not rule(5, {"episode_task_completions": ["microwave"]})
    assert rule(5, {"episode_task_completions": ["microwave", "kettle"]})


class ConstantPolicy:
    def __init__(self, action: np.ndarray) -> None:
        self.action = action

    def predict(self, obs: Any, deterministic: bool, noise: NoiseStreams) -> tuple[np.ndarray, None]:
        return self.action, None


def test_goal_approach_follows_the_point_and_measures_its_path() -> None:
    approach = goal_approach_episodes(ConstantPolicy(np.array([1.0, 0.0])), "maze2d-umaze", episodes=2, max_steps=60)
    for episode in approach:
        moved = np.linalg.norm(episode.end - episode.start)
        assert 0.1 < moved <= episode.path_length + 1e-9
        assert episode.min_distance <= np.linalg.norm(episode.start - episode.goal)
        assert episode.min_distance <= np.linalg.norm(episode.end - episode.goal) + 1e-9
        assert episode.fell_at is None  # the point mass has no torso
    assert not np.allclose(approach[0].start, approach[1].start)  # each episode its own reset seed


def test_a_resting_ant_stays_upright_where_it_started() -> None:
    (episode,) = goal_approach_episodes(ConstantPolicy(np.zeros(8)), "antmaze-medium-diverse", episodes=1, max_steps=30)
    assert episode.fell_at is None
    assert episode.path_length < 0.5 and np.linalg.norm(episode.end - episode.start) < 0.5
    assert episode.episode_return == 0.0
