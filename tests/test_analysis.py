import numpy as np
import pytest

from habi_zoo.analysis import energy_distance, nearest_dataset_actions, pca_projection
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
