"""States the habit visits in its own task, labeled by the teacher (DAgger, not in the Habi paper).

A habit trained on dataset states alone drifts, on its own episodes, into states the dataset
rarely covers, where its errors compound. A round plays the current habit for a few episodes,
asks the teacher about every state it decided in, and adds those labels to the training set.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import torch

from habi_zoo.algos.hi.labeling import Labels
from habi_zoo.common.noise import NoiseStreams

LABEL_FIELDS = ("state_index", "best_actions", "best_values", "actions", "values")


@dataclass(frozen=True)
class Visits:
    """The visited states (V, obs_dim), flat, in observation units; their teacher labels, whose
    ``state_index`` are rows of ``states``; and how many rounds produced them."""

    states: np.ndarray
    labels: Labels
    rounds: int

    def __len__(self) -> int:
        return int(self.states.shape[0])

    def extended(self, states: np.ndarray, labels: Labels) -> Visits:
        """These visits and one more round's ``states`` (n, obs_dim) with their ``labels`` (rows 0..n-1)."""
        merged = {name: np.concatenate([getattr(self.labels, name), getattr(labels, name)]) for name in LABEL_FIELDS}
        merged["state_index"] = np.concatenate([self.labels.state_index, labels.state_index + len(self)])
        return Visits(np.concatenate([self.states, states]), Labels(**merged), self.rounds + 1)

    @classmethod
    def empty(cls, obs_dim: int, act_dim: int, stored: int) -> Visits:
        labels = Labels(
            np.zeros(0, np.int64),
            np.zeros((0, act_dim), np.float32),
            np.zeros(0, np.float32),
            np.zeros((0, stored, act_dim), np.float32),
            np.zeros((0, stored), np.float32),
        )
        return cls(np.zeros((0, obs_dim), np.float32), labels, 0)

    def to_tensors(self) -> dict[str, torch.Tensor]:
        """The visits as named tensors (for the training state), ``rounds`` as a 0-d tensor."""
        arrays = {name: getattr(self.labels, name) for name in LABEL_FIELDS}
        tensors = {f"visits/{name}": torch.from_numpy(np.ascontiguousarray(a)) for name, a in arrays.items()}
        tensors["visits/states"] = torch.from_numpy(np.ascontiguousarray(self.states))
        tensors["visits/rounds"] = torch.tensor(self.rounds)
        return tensors

    @classmethod
    def from_tensors(cls, tensors: dict[str, torch.Tensor]) -> Visits:
        labels = Labels(**{name: tensors[f"visits/{name}"].numpy() for name in LABEL_FIELDS})
        return cls(tensors["visits/states"].numpy(), labels, int(tensors["visits/rounds"]))


def visited_states(model: Any, env: Any, episode_seeds: list[int], max_steps: int | None = None) -> np.ndarray:
    """Play one episode of ``model.predict`` per seed (reset with it, the decisions' noise from
    :meth:`NoiseStreams.for_episodes`, so the model's own generator is untouched); the flat states
    (V, obs_dim) it decided in, at most ``max_steps`` per episode."""
    states = []
    for seed in episode_seeds:
        obs, _ = env.reset(seed=seed)
        noise = NoiseStreams.for_episodes([seed])
        steps, done = 0, False
        while not done:
            states.append(model.adapter.to_batch(obs)[0])
            action = model.predict(obs, noise=noise)[0]
            obs, _, terminated, truncated, _ = env.step(action)
            steps += 1
            done = terminated or truncated or steps == max_steps
    return np.concatenate(states).astype(np.float32)
