"""Where a decision's random numbers come from, row by row.

A sampler draws every random number of a decision through a :class:`NoiseSource` as a (B, ...)
tensor, row b for observation b. Three sources cover the ways ``predict`` is called:

- :class:`SharedStream`: one generator draws the whole batch in one call. ``predict()`` without
  streams, training and teacher labeling use the model's own generator this way.
- :class:`NoiseStreams`: one generator per row. An evaluation gives every episode its own stream,
  seeded from the episode's seed, so an episode's actions depend on its seed alone: not on the
  other episodes, on ``n_envs`` or on how the episodes are split over processes.
- :class:`FixedStream`: every row draws what a generator freshly seeded with one seed draws, at
  every call. ``predict(deterministic=True)`` uses it: the same observation gets the same action,
  wherever it sits in a batch.

A row's numbers never depend on the batch size: ``NoiseStreams.seeded([s] * B)`` and
``FixedStream(s)`` draw the same rows.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence

import numpy as np
import torch

# Draw sequences whose numbers a FixedStream keeps (a decision makes one to three draws).
FIXED_MEMO = 16


class NoiseSource(ABC):
    """Random draws for a batch of ``batch`` rows."""

    batch: int

    @abstractmethod
    def _draw(self, kind: str, shape: tuple[int, ...]) -> torch.Tensor:
        """(batch, *shape) float32 on the CPU: ``kind`` "normal" or "uniform" (in [0, 1))."""

    def randn(self, *shape: int, device: torch.device | str = "cpu") -> torch.Tensor:
        """Standard normal noise (batch, *shape)."""
        return self._draw("normal", tuple(shape)).to(device)

    def rand(self, *shape: int, device: torch.device | str = "cpu") -> torch.Tensor:
        """Uniform noise in [0, 1) (batch, *shape)."""
        return self._draw("uniform", tuple(shape)).to(device)

    def categorical(self, probs: torch.Tensor) -> torch.Tensor:
        """One index per row of ``probs`` (batch, n), drawn with probability proportional to it.

        One uniform number per row, inverted through the cumulative distribution, so the pick is
        as reproducible as the stream.
        """
        if probs.dim() != 2 or probs.shape[0] != self.batch:
            raise ValueError(f"probs must have shape ({self.batch}, n), got {tuple(probs.shape)}")
        cdf = probs.float().cumsum(dim=1)
        u = self.rand(1, device=probs.device) * cdf[:, -1:]
        return (cdf <= u).sum(dim=1).clamp_(max=probs.shape[1] - 1)


def _generate(generator: torch.Generator, kind: str, shape: tuple[int, ...]) -> torch.Tensor:
    if kind == "normal":
        return torch.randn(shape, generator=generator, device=generator.device)
    if kind == "uniform":
        return torch.rand(shape, generator=generator, device=generator.device)
    raise ValueError(f"kind must be 'normal' or 'uniform', got {kind!r}")


class SharedStream(NoiseSource):
    """The whole batch from one generator, in one call per draw."""

    def __init__(self, generator: torch.Generator, batch: int) -> None:
        self.generator = generator
        self.batch = batch

    def _draw(self, kind: str, shape: tuple[int, ...]) -> torch.Tensor:
        return _generate(self.generator, kind, (self.batch, *shape))


class NoiseStreams(NoiseSource):
    """One random stream per batch row: row b of every draw comes from ``generators[b]``.

    Keep one object per set of episodes and pass it to every ``predict`` call; each call advances
    the streams. ``rows(indices)`` makes the batch of a subset, sharing the same generators.

    >>> streams = NoiseStreams.for_episodes([100, 101])       # two episodes
    >>> action, _ = model.predict(obs_pair, noise=streams)     # doctest: +SKIP
    """

    def __init__(self, generators: Sequence[torch.Generator]) -> None:
        if not generators:
            raise ValueError("NoiseStreams needs at least one generator")
        self.generators = list(generators)
        self.batch = len(self.generators)

    @classmethod
    def seeded(cls, seeds: Sequence[int]) -> NoiseStreams:
        """Fresh CPU streams, row b seeded with ``seeds[b]``."""
        return cls([torch.Generator().manual_seed(int(seed)) for seed in seeds])

    @classmethod
    def for_episodes(cls, episode_seeds: Sequence[int]) -> NoiseStreams:
        """The streams of episodes reset with ``episode_seeds``: each seeded from (seed, "episode")
        through NumPy's SeedSequence, so an episode's noise never coincides with the draws of a
        model generator seeded with the same number (``set_random_seed``)."""
        return cls.seeded([_episode_stream_seed(int(seed)) for seed in episode_seeds])

    def rows(self, indices: Sequence[int]) -> NoiseStreams:
        """The streams of ``indices``, in that order (the same generator objects)."""
        return NoiseStreams([self.generators[i] for i in indices])

    def __len__(self) -> int:
        return self.batch

    def _draw(self, kind: str, shape: tuple[int, ...]) -> torch.Tensor:
        return torch.stack([_generate(g, kind, shape).cpu() for g in self.generators])


def _episode_stream_seed(seed: int) -> int:
    return int(np.random.SeedSequence([seed, EPISODE_TAG]).generate_state(1, np.uint64)[0] >> 1)


EPISODE_TAG = 0x65706973  # "epis": keeps episode streams apart from model generators


class FixedStream(NoiseSource):
    """Each row draws what ``torch.Generator().manual_seed(seed)`` draws, from the start, at every
    :meth:`restart`. The numbers of the last FIXED_MEMO draw sequences are kept, so a repeated
    decision does not draw them again."""

    def __init__(self, seed: int) -> None:
        self.seed = int(seed)
        self.batch = 1
        self._sequence: tuple[tuple[str, tuple[int, ...]], ...] = ()
        self._memo: dict[tuple[tuple[str, tuple[int, ...]], ...], torch.Tensor] = {}

    def restart(self, batch: int) -> FixedStream:
        """Begin a decision for ``batch`` rows: the next draw is the stream's first again."""
        self.batch = batch
        self._sequence = ()
        return self

    def _draw(self, kind: str, shape: tuple[int, ...]) -> torch.Tensor:
        self._sequence = (*self._sequence, (kind, shape))
        row = self._memo.get(self._sequence)
        if row is None:
            generator = torch.Generator().manual_seed(self.seed)
            for earlier_kind, earlier_shape in self._sequence:
                row = _generate(generator, earlier_kind, (1, *earlier_shape))
            assert row is not None
            if len(self._memo) >= FIXED_MEMO:
                del self._memo[next(iter(self._memo))]  # the oldest
            self._memo[self._sequence] = row
        return row.expand(self.batch, *shape).clone()  # callers may scale their noise in place
