"""Lockstep parity: this tree's fp32 training step against a baseline revision's, same seeds and batches.

    OMP_NUM_THREADS=1 python -m benchmarks.step_parity [--baseline 689b4f9 --steps 200]

Each algorithm trains from the same initial weights on the same random data in both trees (one
child process per tree, as in benchmarks/train_speed.py); the random streams are consumed in
the same order, so the two runs see the same minibatches and noise. Printed: the largest
relative difference of each logged loss over the steps, and the largest absolute difference of
any weight at the end. Differences come only from float rounding (the Mish form, the fused
optimizers), so they should stay near float32's precision and not grow into a different run.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks.train_speed import DEFAULT_BASELINE, REPO, _export, _random_dataset, _RandomTeacher


def run(algo: str, steps: int, out: str) -> None:
    """Inside a child: train ``steps`` steps, write every step's metrics and the final weights."""
    import torch
    from safetensors.torch import save_file

    from habi_zoo import DQL, DV, HI

    torch.set_num_threads(1)
    if algo == "dql":
        model: Any = DQL("MlpPolicy", _random_dataset(17, 6), seed=0)
    elif algo == "dv":
        model = DV("MlpPolicy", _random_dataset(6, 2), seed=0, d_model=128, batch_size=64, ema_start=50)
    else:
        model = HI("MlpPolicy", _random_dataset(17, 6), teacher=_RandomTeacher(6), label_cache=None, seed=0)
        model.label(progress=False)
    history = []
    for _ in range(steps):
        history.append(model.train_step())
        model.num_timesteps += 1
    Path(out).write_text(json.dumps(history))
    save_file({k: v.contiguous() for k, v in model.policy.state_dict().items()}, out + ".safetensors")


def _child(tree: Path, algo: str, steps: int, out: Path) -> None:
    env = {**os.environ, "PYTHONPATH": f"{tree}{os.pathsep}{REPO}", "OMP_NUM_THREADS": "1"}
    code = f"import benchmarks.step_parity as p; p.run({algo!r}, {steps}, {str(out)!r})"
    subprocess.run([sys.executable, "-c", code], env=env, cwd=tree, check=True)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--baseline", default=DEFAULT_BASELINE)
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--algos", nargs="*", default=["dql", "dv", "hi"])
    args = parser.parse_args()
    from safetensors.numpy import load_file

    with tempfile.TemporaryDirectory() as tmp:
        baseline = Path(tmp) / "baseline"
        _export(args.baseline, baseline)
        print(f"{args.steps} fp32 steps, this tree against {args.baseline}\n")
        print("| algorithm | loss | largest relative difference | at the last step | largest weight difference |")
        print("|---|---|---|---|---|")
        for algo in args.algos:
            outs = {name: Path(tmp) / f"{algo}-{name}.json" for name in ("baseline", "tree")}
            _child(baseline, algo, args.steps, outs["baseline"])
            _child(REPO, algo, args.steps, outs["tree"])
            old, new = (json.loads(outs[name].read_text()) for name in ("baseline", "tree"))
            w_old, w_new = (load_file(str(outs[name]) + ".safetensors") for name in ("baseline", "tree"))
            weights, worst = max((float(np.abs(w_old[k] - w_new[k]).max()), k) for k in w_old)
            for key in old[0]:
                a = np.array([row[key] for row in old])
                b = np.array([row[key] for row in new])
                rel = np.abs(a - b) / np.maximum(np.abs(a), 1e-8)
                print(f"| {algo} | {key} | {rel.max():.1e} | {rel[-1]:.1e} | {weights:.1e} ({worst}) |", flush=True)


if __name__ == "__main__":
    main()
