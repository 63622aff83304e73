import json

import minari
import numpy as np
import pytest

from habi_zoo import HI
from habi_zoo.data.dataset import load_dataset
from habi_zoo.evaluation import evaluate, normalized_score, reference_scores
from habi_zoo.registry import resolve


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


def test_bundled_locomotion_habit_scores_as_recorded_and_replays_itself() -> None:
    """hi-halfcheetah-medium on episodes 0-9 in 10 envs scores as its recorded 100-episode
    evaluation (zoo/evals) and runs: D4RL's halfcheetah references are -280.2 and 12135.0, random
    actions return about -300 per episode, the data's episodes about 5,000. The very actions
    (digests) are reproducible on one machine; across CPUs with other GEMM kernels (AVX2 against
    AVX-512) float rounding differs and the chaotic dynamics amplify it, so the recorded returns
    are matched statistically."""
    name = "hi-halfcheetah-medium"
    path = resolve(name)
    recorded = json.loads((path.parent / "evals" / f"{name}.json").read_text())[0]
    assert recorded["episodes"] == 100 and recorded["n_envs"] == 10 and recorded["deterministic"]
    result = evaluate(HI.load(name), "halfcheetah-medium", episodes=10, n_envs=10)
    recorded_returns = np.asarray(recorded["returns"])
    se_of_ten = recorded_returns.std() / np.sqrt(10)
    assert abs(np.mean(result.returns) - recorded_returns.mean()) < 4 * se_of_ten
    assert min(result.returns) > 3000.0
    again = evaluate(HI.load(name), "halfcheetah-medium", episodes=10, n_envs=10)
    assert again.action_digests == result.action_digests and again.returns == result.returns
