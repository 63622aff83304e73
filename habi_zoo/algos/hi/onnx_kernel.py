"""HI's single-observation decision kernel: the decision graph exported to ONNX Runtime.

Measured on this CPU for one observation (latent 256, N=5, one thread): ONNX Runtime 96-104 us,
NumPy 149-163 us, lean PyTorch ops 170 us; for a batch of 100 the lean PyTorch kernel wins (3.1 ms
against 4.5 ms). The graph is traced from the training modules themselves, as
:func:`~habi_zoo.algos.hi.inference.reference_decide` uses them, so it computes what the PyTorch
model does (a test keeps them equal to 1e-5). It is exported again only when the weights change.
"""

from __future__ import annotations

import copy
import io
import warnings

import numpy as np
import onnxruntime as ort
import torch
from torch import nn

from habi_zoo.algos.hi.inference import reference_decide
from habi_zoo.algos.hi.policies import HIPolicy

Scaling = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]


class _DecisionGraph(nn.Module):
    """Raw observations -> decide -> action units, so one ``run()`` is the whole decision.

    :func:`reference_decide` itself, which works on the N samples flattened to (B * N, latent), so
    ONNX Runtime fuses every MatMul + Add into one Gemm. The observation normalization is folded
    into the prior's first layer and the action unscaling is one multiply-add: four graph nodes
    fewer, about 5 us per decision (outputs within 1e-6).
    ``policy`` must be a copy: its first prior layer is rewritten.
    """

    def __init__(self, policy: HIPolicy, use_critic: bool, scaling: Scaling) -> None:
        super().__init__()
        self.policy, self.use_critic = policy, use_critic
        mean, std, low, high = (torch.as_tensor(np.asarray(value, np.float32)) for value in scaling)
        first = policy.prior.net[0]
        if not isinstance(first, nn.Linear):
            raise TypeError(f"the prior should start with a Linear layer, got {type(first).__name__}")
        with torch.no_grad():  # W ((x - mean) / std) + b = (W / std) x + (b - (W / std) mean)
            weight = first.weight / std
            first.bias.sub_(weight @ mean)
            first.weight.copy_(weight)
        # plain tensors: traced as constants of the graph
        self.act_half_range, self.act_mid, self.act_low, self.act_high = (
            0.5 * (high - low),
            0.5 * (high + low),
            low,
            high,
        )

    def forward(self, obs: torch.Tensor, noise: torch.Tensor) -> torch.Tensor:
        scaled = reference_decide(self.policy, obs, noise, self.use_critic)  # obs normalized by the folded layer
        actions = scaled * self.act_half_range + self.act_mid
        return torch.minimum(torch.maximum(actions, self.act_low), self.act_high)


class OnnxHabit:
    """Raw flat obs (B, obs_dim) float32 and noise (B, N, latent) float32 -> actions in action units (B, act_dim).

    ``scaling`` = (obs mean, obs std, action low, action high), each a 1-d array. One graph per
    (B, N), exported on first use (about 0.5 s): with static shapes ONNX Runtime folds every
    shape computation away (48 nodes instead of 63, about 8 us less per decision than one graph
    with dynamic axes; 44 with the folds of ``_DecisionGraph``). The bound arrays are reused, so
    one instance must not decide from several threads at once.
    """

    def __init__(self, policy: HIPolicy, use_critic: bool, obs_dim: int, latent_dim: int, scaling: Scaling) -> None:
        self.graph = _DecisionGraph(copy.deepcopy(policy).cpu(), use_critic, scaling).eval()
        self.obs_dim, self.latent_dim = obs_dim, latent_dim
        self.act_dim = int(np.asarray(scaling[2]).shape[0])
        self._bound: dict[tuple[int, int], _BoundGraph] = {}

    def _session(self, batch: int, n: int) -> ort.InferenceSession:
        buffer = io.BytesIO()
        example = (torch.zeros(batch, self.obs_dim), torch.zeros(batch, n, self.latent_dim))
        with warnings.catch_warnings(), torch.no_grad():
            warnings.simplefilter("ignore")  # tracer notes about shape-dependent branches
            torch.onnx.export(
                self.graph,
                example,
                buffer,  # type: ignore[arg-type]
                input_names=["obs", "noise"],
                output_names=["action"],
                opset_version=18,
                dynamo=False,
            )
        options = ort.SessionOptions()
        options.intra_op_num_threads = max(torch.get_num_threads(), 1)
        options.inter_op_num_threads = 1
        options.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        return ort.InferenceSession(buffer.getvalue(), options, providers=["CPUExecutionProvider"])

    def __call__(self, obs: np.ndarray, noise: np.ndarray) -> np.ndarray:
        # Per shape, inputs and output bound once to preallocated arrays: copying into them costs
        # about 5 us less per decision than binding fresh arrays, and 8 us less than session.run.
        shape = (obs.shape[0], noise.shape[1])
        if shape not in self._bound:
            batch, n = shape
            session = self._session(batch, n)
            self._bound[shape] = _BoundGraph(session, (batch, self.obs_dim), (batch, n, self.latent_dim), self.act_dim)
        graph = self._bound[shape]
        graph.obs[...] = obs
        graph.noise[...] = noise
        graph.session.run_with_iobinding(graph.binding)
        return graph.action.copy()


class _BoundGraph:
    """A session for one (B, N) and the float32 arrays its inputs and output are bound to."""

    def __init__(
        self, session: ort.InferenceSession, obs_shape: tuple[int, ...], noise_shape: tuple[int, ...], act_dim: int
    ) -> None:
        self.session, self.binding = session, session.io_binding()
        self.obs = np.zeros(obs_shape, np.float32)
        self.noise = np.zeros(noise_shape, np.float32)
        self.action = np.zeros((obs_shape[0], act_dim), np.float32)
        for name, array in (("obs", self.obs), ("noise", self.noise)):
            self.binding.bind_input(name, "cpu", 0, np.float32, list(array.shape), array.ctypes.data)
        self.binding.bind_output("action", "cpu", 0, np.float32, list(self.action.shape), self.action.ctypes.data)
