"""HI's fast decision path in one place: the prior's noise, the two kernels, and when to rebuild them.

- Float32 decisions run in ONNX Runtime (:class:`~habi_zoo.algos.hi.onnx_kernel.OnnxHabit`), with
  the observation normalization, action unscaling and clipping inside the graph.
- With ``precision="bfloat16"``, batches of :data:`BFLOAT16_MIN_BATCH` or more run in the bfloat16
  PyTorch kernel (:class:`~habi_zoo.algos.hi.inference.HabitKernel`).
- Both are snapshots of the policy's weights, rebuilt after any step of the policy's optimizers and
  any ``load_state_dict`` into the policy or a part of it (hooks count them; a step count would
  miss new weights loaded at the same step). Edit weights any other way, then call
  :meth:`HabitDecider.invalidate`.
- Without streams, small batches slice the model generator's noise from a pre-drawn block.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable, Iterable
from typing import Any

import numpy as np
import torch

from habi_zoo.algos.hi.config import BATCH_PRECISIONS
from habi_zoo.algos.hi.inference import HabitKernel
from habi_zoo.algos.hi.onnx_kernel import STATIC_MAX_BATCH, OnnxHabit
from habi_zoo.algos.hi.policies import HIPolicy
from habi_zoo.common.noise import NoiseSource, SharedStream

# ``precision="bfloat16"`` sends batches from this size on to the bfloat16 PyTorch kernel, where it
# overtook float32 ONNX Runtime on a CPU with AMX (benchmarks/hi_kernel_crossover.py,
# docs/benchmarks.md); the float32 PyTorch kernel is slower than ONNX Runtime at every size measured.
BFLOAT16_MIN_BATCH = 48
# Up to this many observations the model's own noise is sliced from a pre-drawn block (a slice is
# far cheaper than a torch.randn call inside a decision loop); larger batches draw theirs at once.
SMALL_BATCH = 8
NOISE_BLOCK = 256
PRECISIONS = dict(zip(BATCH_PRECISIONS, (torch.float32, torch.bfloat16), strict=True))

Scaling = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]
"""(obs mean, obs std, action low, action high), each (dim,) float32."""


class HabitDecider:
    """Raw observations (B, obs_dim) and the prior's noise (B, N, latent) -> actions (B, act_dim)."""

    def __init__(
        self,
        policy: HIPolicy,
        generator: torch.Generator,
        obs_dim: int,
        latent_dim: int,
        scaling: Scaling,
        to_action_units: Callable[[np.ndarray], np.ndarray],
    ) -> None:
        """``to_action_units``: (B, act_dim) in [-1, 1] -> action units, clipped (the model's)."""
        self.policy, self.generator, self.to_action_units = policy, generator, to_action_units
        self.scaling = scaling
        self._generation = 0
        for module in policy.modules():  # a load into the policy or any part of it
            module.register_load_state_dict_post_hook(_WeightsChanged(self))
        self.obs_dim, self.latent_dim = obs_dim, latent_dim
        self._kernel: HabitKernel | None = None
        self._kernel_key: tuple[Any, ...] = ()
        self._onnx: OnnxHabit | None = None
        self._onnx_key: tuple[Any, ...] = ()
        self._block = np.empty((0, 0, 0), np.float32)
        self._used = 0

    # ---- the weights' snapshots ------------------------------------------------------------

    def watch(self, optimizers: Iterable[torch.optim.Optimizer]) -> None:
        """Count the steps of the optimizers that train the policy as weight changes."""
        for optimizer in optimizers:
            optimizer.register_step_post_hook(_WeightsChanged(self))

    def set_scaling(self, scaling: Scaling) -> None:
        """New observation statistics or action bounds (the model's dataset changed)."""
        self.scaling = scaling
        self.invalidate()

    def invalidate(self) -> None:
        """Rebuild both kernels at their next use: for weights changed other than by a watched
        optimizer or ``load_state_dict`` (e.g. a parameter edited in place by hand)."""
        self._generation += 1

    def weights_version(self) -> int:
        """Grows with every optimizer step, ``load_state_dict`` and :meth:`invalidate`. Hooks keep
        it, not a scan of the parameters: walking them costs more than a fast habit's decision."""
        return self._generation

    def kernel(self, precision: str) -> HabitKernel:
        """The PyTorch kernel in ``precision``, rebuilt when the weights changed."""
        key = (self._generation, precision)
        if self._kernel is None or self._kernel_key != key:
            self._kernel = HabitKernel(self.policy, PRECISIONS[precision])
            self._kernel_key = key
        return self._kernel

    def onnx(self, use_critic: bool) -> OnnxHabit:
        """The float32 ONNX Runtime graph, re-exported when the weights, the scaling or
        ``use_critic`` changed."""
        key = (self._generation, use_critic)
        if self._onnx is None or self._onnx_key != key:
            self._onnx = OnnxHabit(self.policy, use_critic, self.obs_dim, self.latent_dim, self.scaling)
            self._onnx_key = key
        return self._onnx

    # ---- noise -------------------------------------------------------------------------------

    def latents(self, batch: int, n: int, source: NoiseSource | None) -> np.ndarray:
        """The prior's noise (B, N, latent) float32, from ``source``; None means the model's
        generator, whose noise for up to SMALL_BATCH rows is sliced from a block drawn NOISE_BLOCK
        decisions at a time."""
        shape = (n, self.latent_dim)
        if source is None and batch > SMALL_BATCH:
            source = SharedStream(self.generator, batch)
        if source is not None:
            return source.randn(*shape).numpy()
        if self._block.shape[1:] != shape or self._used + batch > self._block.shape[0]:
            rest = self._block[self._used :] if self._block.shape[1:] == shape else None
            fresh = torch.randn((NOISE_BLOCK, *shape), generator=self.generator).numpy()
            self._block, self._used = (fresh if rest is None else np.concatenate([rest, fresh])), 0
        block = self._block[self._used : self._used + batch]
        self._used += batch
        return block

    def drop_noise_block(self) -> None:
        """Forget pre-drawn noise (the generator was reseeded)."""
        self._block, self._used = np.empty((0, 0, 0), np.float32), 0

    # ---- deciding ----------------------------------------------------------------------------

    def decide(self, obs: np.ndarray, latents: np.ndarray, use_critic: bool, precision: str) -> np.ndarray:
        """Observations (B, obs_dim) in observation units -> actions (B, act_dim) in action units, clipped."""
        if precision == "float32" or obs.shape[0] < BFLOAT16_MIN_BATCH:
            return self.onnx(use_critic)(obs, latents)
        mean, std = self.scaling[:2]
        normalized = torch.from_numpy((obs - mean) / std)
        with torch.inference_mode():
            scaled = self.kernel(precision).decide_torch(normalized, torch.from_numpy(latents), use_critic)
        return self.to_action_units(scaled.numpy())

    def warm_up(self, max_batch: int, n: int, use_critic: bool, precision: str) -> None:
        """Export the graphs of batches of 1 to ``max_batch`` observations (and build the bfloat16
        kernel if chosen) now, not on the first decisions."""
        sizes = [*range(1, min(max_batch, STATIC_MAX_BATCH) + 1)]
        if max_batch > STATIC_MAX_BATCH:
            sizes.append(max_batch)  # the graph with a dynamic batch axis
        for size in sizes:
            if precision == "float32" or size < BFLOAT16_MIN_BATCH:
                zeros = np.zeros((size, self.obs_dim), np.float32)
                self.onnx(use_critic)(zeros, np.zeros((size, n, self.latent_dim), np.float32))
        if precision != "float32":
            self.kernel(precision)


class _WeightsChanged:
    """A ``load_state_dict`` or optimizer-step hook that tells its decider (held weakly). A copy of
    the policy or optimizer (the ONNX export deep-copies the policy) gets an inert hook: the copy's
    weights are not the decider's, and the decider and its model are not copied along."""

    def __init__(self, decider: HabitDecider | None = None) -> None:
        self._decider = weakref.ref(decider) if decider is not None else None

    def __call__(self, *_: Any) -> None:
        decider = self._decider() if self._decider is not None else None
        if decider is not None:
            decider.invalidate()

    def __deepcopy__(self, memo: dict[int, Any]) -> _WeightsChanged:
        return _WeightsChanged()

    def __reduce__(self) -> tuple[type, tuple[()]]:
        return (_WeightsChanged, ())
