import numpy as np
import pytest

from habi_zoo.analysis import (
    energy_distance,
    goal_reach_rate,
    label_disagreement,
    nearest_dataset_actions,
    nearest_states,
    pca_projection,
)
from tests.algos.dql.helpers import bandit_dataset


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
