import minari
import numpy as np
import pytest

from habi_zoo.data.dataset import load_dataset
from habi_zoo.evaluation import normalized_score, reference_scores


def test_normalized_score_is_100_times_minaris(umaze_small: str) -> None:
    raw = minari.load_dataset(umaze_small)
    returns = np.array([0.0, 50.0, 200.0])
    expected = 100 * minari.get_normalized_score(raw, returns)
    np.testing.assert_allclose(normalized_score("maze2d-umaze", returns), expected, rtol=1e-6)
    np.testing.assert_allclose(normalized_score(load_dataset(umaze_small), returns), expected, rtol=1e-6)
    np.testing.assert_allclose(normalized_score(raw, returns), expected, rtol=1e-6)


def test_reference_scores_bound_the_scale(umaze_small: str) -> None:
    lo, hi = reference_scores(umaze_small)
    assert normalized_score(umaze_small, lo) == pytest.approx(0.0)
    assert normalized_score(umaze_small, hi) == pytest.approx(100.0)
