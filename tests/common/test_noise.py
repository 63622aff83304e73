import numpy as np
import pytest
import torch

from habi_zoo import DQL, DV, HI
from habi_zoo.common.noise import FIXED_MEMO, FixedStream, NoiseStreams, SharedStream
from tests.algos.dql.helpers import TINY, dict_dataset
from tests.algos.dv.test_dv import TINY_DV
from tests.algos.hi.test_hi import TINY_HI


def test_a_rows_numbers_do_not_depend_on_the_batch() -> None:
    alone = NoiseStreams.seeded([7]).randn(5, 3)[0]
    fixed = FixedStream(7).restart(4).randn(5, 3)
    shared = SharedStream(torch.Generator().manual_seed(7), 1).randn(5, 3)[0]
    streams = NoiseStreams.seeded([1, 7, 2])
    torch.testing.assert_close(streams.randn(5, 3)[1], alone, rtol=0, atol=0)
    for row in fixed:
        torch.testing.assert_close(row, alone, rtol=0, atol=0)
    torch.testing.assert_close(shared, alone, rtol=0, atol=0)


def test_streams_advance_per_row_and_subsets_share_the_generators() -> None:
    streams = NoiseStreams.seeded([3, 4])
    first = streams.rand(6)
    second = streams.rows([1]).rand(6)  # only row 1's stream moves on
    reference = NoiseStreams.seeded([4])
    torch.testing.assert_close(first[1], reference.rand(6)[0], rtol=0, atol=0)
    torch.testing.assert_close(second[0], reference.rand(6)[0], rtol=0, atol=0)
    torch.testing.assert_close(streams.rand(6)[0], NoiseStreams.seeded([3]).rand(12)[0, 6:], rtol=0, atol=0)
    assert not torch.equal(first[0], first[1])


def test_a_fixed_stream_repeats_itself_and_keeps_its_numbers_safe() -> None:
    stream = FixedStream(11)
    a = stream.restart(2).randn(4)
    b = stream.rand(3)
    a.mul_(0.0)  # a caller scaling its noise in place
    again = stream.restart(1)
    torch.testing.assert_close(again.randn(4)[0], NoiseStreams.seeded([11]).randn(4)[0], rtol=0, atol=0)
    torch.testing.assert_close(again.rand(3), b[:1], rtol=0, atol=0)
    for size in range(FIXED_MEMO + 3):  # more sequences than are kept: the oldest are drawn again
        stream.restart(1).randn(size + 1)
    torch.testing.assert_close(stream.restart(1).randn(4)[0], NoiseStreams.seeded([11]).randn(4)[0], rtol=0, atol=0)


def test_categorical_draws_follow_the_probabilities() -> None:
    probs = torch.tensor([[0.1, 0.6, 0.0, 0.3]]).repeat(20_000, 1)
    picks = SharedStream(torch.Generator().manual_seed(0), 20_000).categorical(probs)
    freq = np.bincount(picks.numpy(), minlength=4) / 20_000
    np.testing.assert_allclose(freq, [0.1, 0.6, 0.0, 0.3], atol=0.015)
    unnormalized = SharedStream(torch.Generator().manual_seed(0), 20_000).categorical(probs * 5.0)
    assert torch.equal(unnormalized, picks)
    with pytest.raises(ValueError, match="probs must have shape"):
        NoiseStreams.seeded([0]).categorical(probs)


def test_bad_streams_are_refused() -> None:
    with pytest.raises(ValueError, match="at least one"):
        NoiseStreams([])


def _models() -> list[object]:
    data = dict_dataset()
    return [
        # one candidate: an untrained critic would pick the same corner of the action box for every state
        DQL("MlpPolicy", data, seed=0, **TINY, n_candidates=1).learn(50, log_interval=0),
        DV("MlpPolicy", data, seed=0, **TINY_DV).learn(20, log_interval=0),
        HI("MlpPolicy", data, seed=0, label_cache=None, **TINY_HI),
    ]


@pytest.fixture(scope="module", params=["DQL", "DV", "HI"])
def model(request: pytest.FixtureRequest) -> object:
    return {type(m).__name__: m for m in _models()}[request.param]


def _batch(n: int, seed: int = 0) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    return {"observation": rng.normal(size=(n, 3)), "desired_goal": rng.normal(size=(n, 2))}


def _row(batch: dict[str, np.ndarray], i: int) -> dict[str, np.ndarray]:
    return {k: v[i] for k, v in batch.items()}


def test_deterministic_actions_are_a_function_of_the_observation(model: object) -> None:
    obs = _batch(5)
    obs["observation"][3], obs["desired_goal"][3] = obs["observation"][0], obs["desired_goal"][0]
    batch, _ = model.predict(obs, deterministic=True)  # type: ignore[attr-defined]
    alone, _ = model.predict(_row(obs, 0), deterministic=True)  # type: ignore[attr-defined]
    np.testing.assert_array_equal(batch[0], alone)
    np.testing.assert_array_equal(batch[3], alone)
    assert not np.array_equal(batch[0], batch[1])


def test_episode_streams_decide_each_row_alone(model: object) -> None:
    obs = _batch(3, seed=1)
    streams = NoiseStreams.seeded([10, 11, 12])
    first, _ = model.predict(obs, noise=streams)  # type: ignore[attr-defined]
    second, _ = model.predict(obs, noise=streams)  # type: ignore[attr-defined]
    for i in range(3):
        own = NoiseStreams.seeded([10 + i])
        np.testing.assert_array_equal(model.predict(_row(obs, i), noise=own)[0], first[i])  # type: ignore[attr-defined]
        np.testing.assert_array_equal(model.predict(_row(obs, i), noise=own)[0], second[i])  # type: ignore[attr-defined]
    assert not np.array_equal(first, second)  # the streams moved on
    same_state = {k: np.repeat(v[:1], 2, axis=0) for k, v in obs.items()}
    two_seeds, _ = model.predict(same_state, noise=NoiseStreams.seeded([1, 2]))  # type: ignore[attr-defined]
    assert not np.array_equal(two_seeds[0], two_seeds[1])


def test_streams_must_fit_the_batch(model: object) -> None:
    with pytest.raises(ValueError, match="2 streams for a batch of 3"):
        model.predict(_batch(3), noise=NoiseStreams.seeded([0, 1]))  # type: ignore[attr-defined]
    with pytest.raises(TypeError, match="NoiseStreams"):
        model.predict(_batch(1), noise=torch.Generator())  # type: ignore[attr-defined]
