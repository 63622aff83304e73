import numpy as np
import pytest
from gymnasium import spaces

from habi_zoo.data.dataset import OfflineDataset


def _two_episode_dataset() -> OfflineDataset:
    """Episode 0: states 0..5 (5 transitions); episode 1: states 100..103 (3 transitions)."""
    ep0 = np.arange(6, dtype=np.float32)[:, None]
    ep1 = np.arange(100, 104, dtype=np.float32)[:, None]
    acts = [np.full((5, 1), 0.5, np.float32), np.full((3, 1), -0.5, np.float32)]
    return OfflineDataset.from_episode_arrays(
        [ep0, ep1],
        acts,
        [np.ones(5), np.zeros(3)],
        [np.zeros(5, bool), np.r_[0, 0, 1].astype(bool)],
        [np.r_[0, 0, 0, 0, 1].astype(bool), np.zeros(3, bool)],
        observation_space=spaces.Box(-np.inf, np.inf, (1,)),
        action_space=spaces.Box(-1, 1, (1,)),
        obs_keys=None,
        dataset_id="test/two-episodes-v0",
    )


def test_transitions_pair_each_state_with_its_successor() -> None:
    data = _two_episode_dataset()
    batch = data.transitions()
    assert data.n_transitions == 8 and data.n_episodes == 2
    np.testing.assert_array_equal(batch.observations[:, 0], [0, 1, 2, 3, 4, 100, 101, 102])
    np.testing.assert_array_equal(batch.next_observations[:, 0], [1, 2, 3, 4, 5, 101, 102, 103])
    np.testing.assert_array_equal(batch.terminals, [0, 0, 0, 0, 0, 0, 0, 1])
    np.testing.assert_array_equal(batch.timeouts, [0, 0, 0, 0, 1, 0, 0, 0])
    np.testing.assert_array_equal(batch.actions[:, 0], [0.5] * 5 + [-0.5] * 3)


def test_windows_with_stride_stop_at_episode_boundaries() -> None:
    data = _two_episode_dataset()
    windows = data.windows(horizon=3, stride=2, pad=True)
    assert len(windows) == data.n_transitions
    states = data.window_states(windows, np.arange(len(windows)))[..., 0]
    # Tokens past the episode end repeat its last state; they never reach into the next episode.
    np.testing.assert_array_equal(states[0], [0, 2, 4])
    np.testing.assert_array_equal(states[2], [2, 4, 5])
    np.testing.assert_array_equal(states[4], [4, 5, 5])
    np.testing.assert_array_equal(states[5], [100, 102, 103])
    np.testing.assert_array_equal(states[7], [102, 103, 103])
    mask = windows.valid_mask(np.arange(len(windows)))
    np.testing.assert_array_equal(mask[2], [True, True, False])
    np.testing.assert_array_equal(mask[0], [True, True, True])


def test_unpadded_windows_keep_only_complete_ones() -> None:
    data = _two_episode_dataset()
    windows = data.windows(horizon=3, stride=2, pad=False)
    states = data.window_states(windows, np.arange(len(windows)))[..., 0]
    np.testing.assert_array_equal(states, [[0, 2, 4], [1, 3, 5]])  # episode 1 is too short
    np.testing.assert_array_equal(data.actions[windows.transition_index, 0], [0.5, 0.5])


def test_window_arguments_are_checked() -> None:
    with pytest.raises(ValueError, match="horizon and stride must be >= 1"):
        _two_episode_dataset().windows(horizon=0, stride=1)


def _one_episode(n_observations: int, dataset_id: str) -> OfflineDataset:
    """One episode of 2 zero actions with ``n_observations`` zero observations (3 is consistent)."""
    return OfflineDataset.from_episode_arrays(
        [np.zeros((n_observations, 1), np.float32)],
        [np.zeros((2, 1))],
        [np.zeros(2)],
        [np.zeros(2, bool)],
        [np.zeros(2, bool)],
        observation_space=spaces.Box(-1, 1, (1,)),
        action_space=spaces.Box(-1, 1, (1,)),
        obs_keys=None,
        dataset_id=dataset_id,
    )


def test_episode_arrays_must_have_one_more_observation_than_actions() -> None:
    with pytest.raises(ValueError, match="expected 3 observations for 2 actions"):
        _one_episode(2, "test/bad-v0")


def test_in_memory_checksum_tracks_content() -> None:
    a, b = _two_episode_dataset(), _two_episode_dataset()
    assert a.checksum == b.checksum
    assert _one_episode(3, "test/other-v0").checksum != a.checksum
