import json
from typing import Any

import gymnasium as gym
import minari
import numpy as np
import pytest

from habi_zoo import HI
from habi_zoo.data.dataset import load_dataset
from habi_zoo.data.tasks import get_task
from habi_zoo.evaluation import evaluate, normalized_score, paper_return, paper_scores, reference_scores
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


@pytest.fixture(scope="module")
def tiny_maze_models(umaze_small: str) -> dict[str, Any]:
    """Barely trained maze2d models of each algorithm: their decisions depend on the noise."""
    from habi_zoo import DQL, DV
    from tests.algos.dql.helpers import TINY
    from tests.algos.dv.test_dv import TINY_DV
    from tests.algos.hi.test_hi import TINY_HI

    return {
        "DQL": DQL("MlpPolicy", umaze_small, seed=0, **TINY, n_candidates=8).learn(30, log_interval=0),
        "DV": DV("MlpPolicy", umaze_small, seed=0, **TINY_DV).learn(20, log_interval=0),
        "HI": HI("MlpPolicy", umaze_small, seed=0, label_cache=None, **TINY_HI),
    }


@pytest.mark.parametrize(("algo", "episodes"), [("DQL", 10), ("DV", 4), ("HI", 10)])
def test_an_episode_is_the_same_in_any_number_of_envs(
    tiny_maze_models: dict[str, Any], algo: str, episodes: int
) -> None:
    model = tiny_maze_models[algo]
    alone = evaluate(model, "maze2d-umaze", episodes=episodes, n_envs=1, seed=3)
    together = evaluate(model, "maze2d-umaze", episodes=episodes, n_envs=episodes, seed=3)
    assert together.action_digests == alone.action_digests
    assert together.returns == alone.returns
    later = evaluate(model, "maze2d-umaze", episodes=2, n_envs=2, seed=4)  # episodes 1 and 2 of the above
    assert later.action_digests == alone.action_digests[1:3]  # type: ignore[index]


class _SameStart(gym.Wrapper):  # type: ignore[type-arg]
    """Every reset starts from the state of seed 0, whatever seed it is given."""

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> Any:
        return self.env.reset(seed=0, options=options)


def test_episodes_from_the_same_state_draw_different_noise(
    tiny_maze_models: dict[str, Any], monkeypatch: pytest.MonkeyPatch
) -> None:
    """The flaw this guards against: noise restarted from the model's seed at every call, so the
    episodes an env plays one after another repeat each other when their start states agree."""
    import habi_zoo.envs

    real_make_env = habi_zoo.envs.make_env
    monkeypatch.setattr(habi_zoo.envs, "make_env", lambda task, **kw: _SameStart(real_make_env(task, **kw)))
    result = evaluate(tiny_maze_models["DQL"], "maze2d-umaze", episodes=6, n_envs=2, seed=0)
    assert result.action_digests is not None and len(set(result.action_digests)) == 6
    again = evaluate(tiny_maze_models["DQL"], "maze2d-umaze", episodes=6, n_envs=3, seed=0)
    assert again.action_digests == result.action_digests


def _stream(length: int, at_goal: range) -> np.ndarray:
    rewards = np.zeros(length)
    rewards[list(at_goal)] = 1.0
    return rewards


def test_the_papers_maze2d_metric_counts_the_steps_after_the_first_arrival() -> None:
    stays = _stream(300, range(100, 300))
    passes_through = _stream(300, range(100, 110))
    never = _stream(300, range(0))
    scoring = get_task("maze2d-umaze").paper_scoring
    assert scoring is not None and (scoring.ref_min, scoring.ref_max) == (23.85, 161.86)
    assert [paper_return(scoring, r) for r in (stays, passes_through, never)] == [200.0, 200.0, 0.0]
    scores = paper_scores("maze2d-umaze", [stays, passes_through, never])
    assert scores is not None
    np.testing.assert_allclose(scores, 100 * (np.array([200.0, 200.0, 0.0]) - 23.85) / (161.86 - 23.85))
    large = paper_scores("maze2d-large", [_stream(800, range(799, 800))])
    np.testing.assert_allclose(large, [100 * (1 - 6.7) / (273.99 - 6.7)])  # type: ignore[arg-type]


def test_the_papers_kitchen_and_locomotion_scores_are_the_normalized_return() -> None:
    kitchen = paper_scores("kitchen-mixed-scripted", [_stream(450, range(3)), _stream(450, range(5))])
    np.testing.assert_allclose(kitchen, [75.0, 100.0])  # type: ignore[arg-type]  # sub-tasks done x 25, at most 4
    rewards = np.full(1000, 3.0)
    hopper = paper_scores("hopper-medium", [rewards])
    np.testing.assert_allclose(hopper, [100 * (3000.0 + 20.272305) / (3234.3 + 20.272305)])  # type: ignore[arg-type]


def test_a_maze2d_evaluation_reports_the_papers_metric_beside_ours(tiny_maze_models: dict[str, Any]) -> None:
    from habi_zoo.cli.evaluate import format_table

    result = evaluate(tiny_maze_models["HI"], "maze2d-umaze", episodes=3, n_envs=3, seed=0)
    assert result.rewards is not None and [len(r) for r in result.rewards] == [300, 300, 300]
    assert [float(r.sum()) for r in result.rewards] == result.returns
    summary = result.summary(None)
    expected = paper_scores("maze2d-umaze", result.rewards)
    assert expected is not None and summary["paper_score"] == pytest.approx(float(expected.mean()))
    assert "D4RL maze2d-umaze-v1" in summary["paper_metric"]
    row = summary | {"algo": "HI", "normalized_score": 1.0, "normalized_score_se": 0.5}
    table = format_table([row])
    assert (
        "paper's metric*" in table
        and f"{summary['paper_score']:.1f}" in table
        and "Neither column is a D4RL result unless" in table
    )


def test_a_resumable_evaluation_continues_its_blocks_and_equals_one_run(tmp_path: Any) -> None:
    from habi_zoo.evaluation import evaluate_resumable

    model = HI.load("hi-maze2d-umaze")
    whole = evaluate(model, "maze2d-umaze", 7, 3, 5, True)
    settings = {"model": "hi-maze2d-umaze", "sampler": model._sampler_settings()}
    folder = tmp_path / "blocks"
    first = evaluate_resumable(model, "maze2d-umaze", 7, 3, 5, folder, settings, block_size=3)
    assert sorted(p.name for p in folder.glob("episodes-*.json")) == [
        "episodes-0-3.json",
        "episodes-3-2.json",
        "episodes-5-2.json",
    ]
    assert first.action_digests == whole.action_digests and first.returns == whole.returns
    kept = (folder / "episodes-0-3.json").stat().st_mtime_ns
    (folder / "episodes-5-2.json").unlink()  # interrupted before its last block
    again = evaluate_resumable(model, "maze2d-umaze", 7, 3, 5, folder, settings, block_size=3)
    assert again.action_digests == whole.action_digests and again.decisions == whole.decisions
    assert (folder / "episodes-0-3.json").stat().st_mtime_ns == kept  # a finished block is not replayed
    with pytest.raises(ValueError, match="other settings"):
        evaluate_resumable(model, "maze2d-umaze", 7, 3, 5, folder, settings | {"sampler": {}}, block_size=3)
