"""Index arithmetic for transitions and DV's strided trajectory windows.

States are stored once per episode including its final observation (T + 1 rows for T
transitions), so transition ``i`` goes from state ``obs_index[i]`` to ``obs_index[i] + 1``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class TransitionBatch:
    """A batch of transitions; leading dim B everywhere."""

    observations: np.ndarray  # (B, obs_dim) float32
    actions: np.ndarray  # (B, act_dim) float32
    rewards: np.ndarray  # (B,) float32
    next_observations: np.ndarray  # (B, obs_dim) float32
    terminals: np.ndarray  # (B,) bool: the episode ended in a terminal state
    timeouts: np.ndarray  # (B,) bool: the episode was cut (time limit, success truncation)


@dataclass(frozen=True)
class TrajectoryWindows:
    """Windows of ``horizon`` states spaced ``stride`` env steps apart, one per start transition.

    ``first_state[j]`` is the state index of window j's first token, ``last_state[j]`` the last
    state of its episode; tokens past the episode end repeat that last state (``pad=True``) or,
    with ``pad=False``, such windows were never made.
    """

    horizon: int
    stride: int
    transition_index: np.ndarray  # (N,) transition at each window start (its action is a_t)
    first_state: np.ndarray  # (N,)
    last_state: np.ndarray  # (N,)

    def __len__(self) -> int:
        return int(self.transition_index.shape[0])

    def state_indices(self, rows: np.ndarray) -> np.ndarray:
        """State indices (len(rows), horizon) of the windows ``rows``."""
        offsets = np.arange(self.horizon, dtype=np.int64) * self.stride
        raw = self.first_state[rows, None] + offsets[None, :]
        return np.minimum(raw, self.last_state[rows, None])

    def valid_mask(self, rows: np.ndarray) -> np.ndarray:
        """(len(rows), horizon) bool: False where a token is padding past the episode end."""
        offsets = np.arange(self.horizon, dtype=np.int64) * self.stride
        return self.first_state[rows, None] + offsets[None, :] <= self.last_state[rows, None]


def make_windows(
    obs_index: np.ndarray,
    episode_state_starts: np.ndarray,
    episode_lengths: np.ndarray,
    horizon: int,
    stride: int,
    pad: bool = True,
) -> TrajectoryWindows:
    """Windows starting at every transition (``pad=True``) or only where all tokens are real.

    ``episode_state_starts`` (E,) are the state indices of each episode's first observation and
    ``episode_lengths`` (E,) its number of transitions.
    """
    if horizon < 1 or stride < 1:
        raise ValueError(f"horizon and stride must be >= 1, got horizon={horizon}, stride={stride}")
    last_state_per_episode = episode_state_starts + episode_lengths  # final observation row
    episode_of_transition = np.repeat(np.arange(len(episode_lengths)), episode_lengths)
    last_state = last_state_per_episode[episode_of_transition]
    transition_index = np.arange(len(obs_index), dtype=np.int64)
    first_state = obs_index.astype(np.int64)
    if not pad:
        keep = first_state + (horizon - 1) * stride <= last_state
        transition_index, first_state, last_state = (
            transition_index[keep],
            first_state[keep],
            last_state[keep],
        )
    return TrajectoryWindows(horizon, stride, transition_index, first_state, last_state.astype(np.int64))
