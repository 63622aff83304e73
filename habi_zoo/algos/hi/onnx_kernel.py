"""HI's single-observation decision kernel: the decision graph exported to ONNX Runtime.

Measured on this CPU for one observation (kitchen shape, latent 256, N=5, one thread):
ONNX Runtime 108 us, NumPy 163 us, lean PyTorch ops 170 us; for a batch of 100 the lean PyTorch
kernel wins (3.2 ms against 4.7 ms). The graph is exported from :func:`reference_decide`, so it
computes exactly what the PyTorch model does (a test keeps them equal to 1e-5). Exporting takes
about a second and is redone only when the weights change.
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
    """Raw observations -> normalize -> decide -> action units, so one ``run()`` is the whole decision."""

    def __init__(self, policy: HIPolicy, use_critic: bool, scaling: Scaling) -> None:
        super().__init__()
        self.policy, self.use_critic = policy, use_critic
        self.obs_mean, self.obs_std, self.act_low, self.act_high = (
            torch.as_tensor(np.asarray(value, np.float32)) for value in scaling
        )  # plain tensors: traced as constants of the graph

    def forward(self, obs: torch.Tensor, noise: torch.Tensor) -> torch.Tensor:
        scaled = reference_decide(self.policy, (obs - self.obs_mean) / self.obs_std, noise, self.use_critic)
        actions = self.act_low + 0.5 * (scaled + 1.0) * (self.act_high - self.act_low)
        return torch.minimum(torch.maximum(actions, self.act_low), self.act_high)


class OnnxHabit:
    """Raw flat obs (B, obs_dim) float32 and noise (B, N, latent) float32 -> actions in action units (B, act_dim).

    ``scaling`` = (obs mean, obs std, action low, action high), each a 1-d array.
    """

    def __init__(self, policy: HIPolicy, use_critic: bool, obs_dim: int, latent_dim: int, scaling: Scaling) -> None:
        graph = _DecisionGraph(copy.deepcopy(policy).cpu(), use_critic, scaling).eval()
        example = (torch.zeros(1, obs_dim), torch.zeros(1, 2, latent_dim))
        buffer = io.BytesIO()
        with warnings.catch_warnings(), torch.no_grad():
            warnings.simplefilter("ignore")  # tracer notes about shape-dependent branches
            torch.onnx.export(
                graph.cpu(),
                example,
                buffer,  # type: ignore[arg-type]
                input_names=["obs", "noise"],
                output_names=["action"],
                opset_version=18,
                dynamo=False,
                dynamic_axes={"obs": {0: "batch"}, "noise": {0: "batch", 1: "n"}, "action": {0: "batch"}},
            )
        options = ort.SessionOptions()
        options.intra_op_num_threads = max(torch.get_num_threads(), 1)
        options.inter_op_num_threads = 1
        options.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        self.session = ort.InferenceSession(buffer.getvalue(), options, providers=["CPUExecutionProvider"])
        self.act_dim = int(np.asarray(scaling[2]).shape[0])
        self._bound: dict[int, tuple[ort.IOBinding, np.ndarray]] = {}

    def __call__(self, obs: np.ndarray, noise: np.ndarray) -> np.ndarray:
        # An IO binding per batch size, its output written into a preallocated array: about 8 us
        # less per call than session.run, which allocates and converts the output every time.
        batch = obs.shape[0]
        if batch not in self._bound:
            binding, out = self.session.io_binding(), np.empty((batch, self.act_dim), np.float32)
            binding.bind_output("action", "cpu", 0, np.float32, list(out.shape), out.ctypes.data)
            self._bound[batch] = (binding, out)
        binding, out = self._bound[batch]
        binding.bind_cpu_input("obs", np.ascontiguousarray(obs, np.float32))
        binding.bind_cpu_input("noise", np.ascontiguousarray(noise, np.float32))
        self.session.run_with_iobinding(binding)
        return out.copy()
