"""HI's float32 decision kernel: the decision graph exported to ONNX Runtime.

It decides faster than the lean PyTorch ops of :mod:`habi_zoo.algos.hi.inference` at every
float32 batch size measured (benchmarks/hi_kernel_crossover.py, docs/benchmarks.md), once Mish and
Softplus are exported in forms that use ONNX Runtime's vectorized kernels. The graph is traced
from the training modules themselves, as :func:`~habi_zoo.algos.hi.inference.reference_decide`
uses them, so it computes what the PyTorch model does (a test keeps them equal to 1e-5). It is
exported again only when the weights change.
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
from habi_zoo.nn.activations import mish

Scaling = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]


class _ExportedMish(nn.Module):
    """Mish in :func:`habi_zoo.nn.activations.mish`'s form: ONNX Runtime's Softplus is scalar and
    its Log slow; this form uses only vectorized kernels."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return mish(x)


class _ExportedSoftplus(nn.Module):
    """Softplus as relu(x) + log(1 + e^-|x|): no scalar Softplus kernel, no overflow."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return torch.relu(x) + torch.log(1.0 + torch.exp(-torch.abs(x)))


def export_form(module: nn.Module) -> nn.Module:
    """The ONNX-friendly equivalent of an activation module (nn.Mish, nn.Softplus with its
    defaults), or the module itself."""
    if isinstance(module, nn.Mish):
        return _ExportedMish()
    if isinstance(module, nn.Softplus) and module.beta == 1.0 and module.threshold == 20.0:
        return _ExportedSoftplus()
    return module


def _swap_activations(module: nn.Module) -> None:
    """Replace every activation below ``module`` by its export form, in place."""
    for name, child in module.named_children():
        replacement = export_form(child)
        if replacement is not child:
            setattr(module, name, replacement)
        else:
            _swap_activations(child)


class _DecisionGraph(nn.Module):
    """Raw observations -> decide -> action units, so one ``run()`` is the whole decision.

    :func:`reference_decide` itself, which works on the N samples flattened to (B * N, latent), so
    ONNX Runtime fuses every MatMul + Add into one Gemm. The observation normalization is folded
    into the prior's first layer and the action unscaling is one multiply-add: four graph nodes
    fewer (outputs within 1e-6).
    ``policy`` must be a copy: its first prior layer is rewritten.
    """

    def __init__(self, policy: HIPolicy, use_critic: bool, scaling: Scaling) -> None:
        super().__init__()
        _swap_activations(policy)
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


# Up to this many observations a graph has static shapes, one per (B, N): ONNX Runtime then folds
# every shape computation away, which matters for one observation. Larger batches share one graph
# per N (static shapes no longer measurably help there), so a new batch size costs no export.
# Measurements: benchmarks/hi_kernel_crossover.py, docs/benchmarks.md.
STATIC_MAX_BATCH = 8
# Bound arrays kept for this many batch sizes above STATIC_MAX_BATCH (each holds its batch's inputs:
# about 5 KB per observation at N=5, latent 256).
DYNAMIC_BINDINGS = 8


class OnnxHabit:
    """Raw flat obs (B, obs_dim) float32 and noise (B, N, latent) float32 -> actions in action units (B, act_dim).

    ``scaling`` = (obs mean, obs std, action low, action high), each a 1-d array. Graphs are
    exported on first use of a shape (about 0.1 s each, the first in a process about 1 s): one
    per (B, N) up to STATIC_MAX_BATCH observations, one per N with a dynamic batch axis above.
    Inputs and output are bound to preallocated arrays, reused across calls, so one instance must
    not decide from several threads at once.
    """

    def __init__(self, policy: HIPolicy, use_critic: bool, obs_dim: int, latent_dim: int, scaling: Scaling) -> None:
        self.graph = _DecisionGraph(copy.deepcopy(policy).cpu(), use_critic, scaling).eval()
        self.obs_dim, self.latent_dim = obs_dim, latent_dim
        self.act_dim = int(np.asarray(scaling[2]).shape[0])
        self._bound: dict[tuple[int, int], _BoundGraph] = {}
        self._dynamic: dict[int, ort.InferenceSession] = {}

    def _session(self, batch: int, n: int, dynamic_batch: bool) -> ort.InferenceSession:
        buffer = io.BytesIO()
        example = (torch.zeros(batch, self.obs_dim), torch.zeros(batch, n, self.latent_dim))
        axes = {"obs": {0: "batch"}, "noise": {0: "batch"}, "action": {0: "batch"}} if dynamic_batch else None
        with warnings.catch_warnings(), torch.no_grad():
            warnings.simplefilter("ignore")  # tracer notes about shape-dependent branches
            torch.onnx.export(
                self.graph,
                example,
                buffer,  # type: ignore[arg-type]
                input_names=["obs", "noise"],
                output_names=["action"],
                dynamic_axes=axes,
                opset_version=18,
                dynamo=False,
            )
        options = ort.SessionOptions()
        options.intra_op_num_threads = max(torch.get_num_threads(), 1)
        options.inter_op_num_threads = 1
        options.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        return ort.InferenceSession(buffer.getvalue(), options, providers=["CPUExecutionProvider"])

    def _bind(self, batch: int, n: int) -> _BoundGraph:
        if batch <= STATIC_MAX_BATCH:
            session = self._session(batch, n, dynamic_batch=False)
        else:
            if n not in self._dynamic:
                self._dynamic[n] = self._session(STATIC_MAX_BATCH + 1, n, dynamic_batch=True)
            session = self._dynamic[n]
            dynamic = [shape for shape in self._bound if shape[0] > STATIC_MAX_BATCH]
            if len(dynamic) >= DYNAMIC_BINDINGS:
                del self._bound[dynamic[0]]  # the oldest
        graph = _BoundGraph(session, (batch, self.obs_dim), (batch, n, self.latent_dim), self.act_dim)
        self._bound[(batch, n)] = graph
        return graph

    def __call__(self, obs: np.ndarray, noise: np.ndarray) -> np.ndarray:
        # Inputs and output bound once per shape to preallocated arrays: copying into them is
        # cheaper per decision than binding fresh arrays or calling session.run.
        batch, n = obs.shape[0], noise.shape[1]
        graph = self._bound.get((batch, n)) or self._bind(batch, n)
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
