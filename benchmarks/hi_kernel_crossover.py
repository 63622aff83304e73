"""HI's decision kernels per batch size: ONNX Runtime (float32) against the lean PyTorch kernel
in float32 and in bfloat16.

    OMP_NUM_THREADS=1 python -m benchmarks.hi_kernel_crossover [checkpoint] [--batches 1,2,4,8,10]

Times each kernel alone (the same observations and noise, no ``predict()`` around it), best of 5
runs of 100 calls after 20 warm-up calls, and prints a markdown table. ``HI.predict`` decides in
float32 through ONNX Runtime and, with ``batch_precision="bfloat16"``, batches from
``BFLOAT16_MIN_BATCH`` on through the bfloat16 kernel; this is the measurement behind both.
Default checkpoint: the bundled ``hi-kitchen-partial-scripted`` (59-d state, 9-d action).
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable

import numpy as np
import torch

from habi_zoo import HI
from habi_zoo.algos.hi.inference import HabitKernel


def best_call(fn: Callable[[], object], calls: int = 100, repeats: int = 5) -> float:
    """Fastest mean seconds per call over ``repeats`` runs of ``calls`` calls, after 20 warm-up calls."""
    for _ in range(20):
        fn()
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        best = min(best, (time.perf_counter() - start) / calls)
    return best


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("checkpoint", nargs="?", default="hi-kitchen-partial-scripted")
    parser.add_argument("--batches", default="1,2,3,4,6,8,10,16,32,100")
    args = parser.parse_args()
    torch.set_num_threads(1)
    model = HI.load(args.checkpoint)
    onnx, kernel = model.onnx_habit(), model.kernel()
    bf16 = HabitKernel(model.policy, torch.bfloat16)
    rng = np.random.default_rng(0)
    shape = f"obs {model.obs_dim}, N={model.n_candidates}, latent {model.config.latent_dim}"
    print(f"{args.checkpoint}: {shape}, 1 thread\n")
    print(
        "| batch | ONNX Runtime: ms per call | decisions/s | PyTorch float32: ms | decisions/s "
        "| PyTorch bfloat16: ms | decisions/s |"
    )
    print("|---|---|---|---|---|---|---|")
    for batch in (int(b) for b in args.batches.split(",")):
        # observations in the data's range: ONNX takes them raw, the PyTorch kernels normalized
        normalized = rng.standard_normal((batch, model.obs_dim)).astype(np.float32)
        obs = (model.obs_normalizer.mean + model.obs_normalizer.std * normalized).astype(np.float32)
        noise = rng.standard_normal((batch, model.n_candidates, model.config.latent_dim)).astype(np.float32)
        obs_t, noise_t = torch.from_numpy(normalized), torch.from_numpy(noise)

        def run(chosen: HabitKernel) -> Callable[[], object]:
            def decide() -> None:
                with torch.inference_mode():
                    chosen.decide_torch(obs_t, noise_t, model.config.use_critic)  # noqa: B023

            return decide

        t_onnx = best_call(lambda: onnx(obs, noise))  # noqa: B023
        t_torch, t_bf16 = best_call(run(kernel)), best_call(run(bf16))
        print(
            f"| {batch} | {t_onnx * 1e3:.3f} | {batch / t_onnx:,.0f} | {t_torch * 1e3:.3f} | {batch / t_torch:,.0f} "
            f"| {t_bf16 * 1e3:.3f} | {batch / t_bf16:,.0f} |",
            flush=True,
        )


if __name__ == "__main__":
    main()
