"""Training throughput: gradient steps/s of DQL, DV and HI and teacher labeling states/s, fp32
against bf16 and this tree's training step against a baseline revision's, in one run.

    OMP_NUM_THREADS=1 python -m benchmarks.train_speed                  # markdown table
    OMP_NUM_THREADS=1 python -m benchmarks.train_speed --baseline 689b4f9 --repeats 5

The baseline's ``habi_zoo`` package is exported with ``git archive`` into a temporary folder;
every measurement runs in a fresh child process (this tree's or the baseline's package first on
its path), alternating between the two trees, and the table reports the median of the repeats.
Untrained weights on random data of each task's shape: speed does not depend on either.

- DQL: halfcheetah's shape (17 -> 6), 3x256 actor and critics, batch 256.
- DV: its CPU profile on maze2d's shape (6 -> 2): d_model 128, batch 64.
- HI: its CPU profile on halfcheetah's shape: latent 256, hidden 256, batch 256, 10 stored candidates.
- Labeling: ``propose`` on 256 states with DQL (3x256, 50 candidates), on 32 with DV (CPU profile,
  sampler of 10 plans x 10 DDIM steps as the bundled teachers, 20 candidates as the HI recipe asks), with
  each tree's default inference settings (DV: ``bf16_inference=True``), in the fp32 column.

bf16 needs native bfloat16 matmuls (AMX or AVX512-BF16); where they are emulated the bf16 rows
run only a few steps, marked "(emulated)".
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

REPO = Path(__file__).resolve().parents[1]
# The last release before the fast training step (fast Mish, fused optimizers, precision setting).
DEFAULT_BASELINE = "689b4f9"

# (case, algorithm, what is measured)
CASES = [
    ("dql", "DQL 3x256, batch 256", "steps/s"),
    ("dv", "DV CPU profile (d_model 128, batch 64)", "steps/s"),
    ("hi", "HI CPU profile (256 latent, batch 256)", "steps/s"),
    ("label_dql", "labeling, DQL teacher (50 candidates)", "states/s"),
    ("label_dv", "labeling, DV teacher (10 x 10 sampler, 20 candidates)", "states/s"),
]


# ---- inside a child process ----------------------------------------------------------------


def _random_dataset(obs_dim: int, act_dim: int, n: int = 4000) -> Any:
    from gymnasium import spaces

    from habi_zoo.data.dataset import OfflineDataset

    rng = np.random.default_rng(0)
    lengths = [40] * (n // 40)
    return OfflineDataset.from_episode_arrays(
        [rng.normal(size=(k + 1, obs_dim)).astype(np.float32) for k in lengths],
        [rng.uniform(-1, 1, size=(k, act_dim)).astype(np.float32) for k in lengths],
        [rng.normal(size=k) for k in lengths],
        [np.zeros(k, bool) for k in lengths],
        [np.eye(1, k, k - 1, dtype=bool)[0] for k in lengths],
        observation_space=spaces.Box(-np.inf, np.inf, (obs_dim,)),
        action_space=spaces.Box(-1, 1, (act_dim,)),
        obs_keys=None,
        dataset_id="bench/random-v0",
    )


def _precision_kwargs(config_class: Any, precision: str) -> dict[str, Any] | None:
    """The constructor keyword of ``precision`` in this tree's API (None: it has no bf16 switch)."""
    names = config_class.field_names()
    if "precision" in names:
        return {"precision": precision}
    legacy = next((key for key in ("bf16", "bf16_training") if key in names), None)
    if legacy is None:
        return {} if precision == "fp32" else None
    return {legacy: precision == "bf16"}


def _steps_per_second(model: Any, steps: int) -> float:
    model.learn(3, log_interval=0)  # warm-up: allocator, caches, lazy tensors
    start = time.perf_counter()
    model.learn(steps, log_interval=0, reset_num_timesteps=False)
    return steps / (time.perf_counter() - start)


class _RandomTeacher:
    """Uniform candidate actions with random values: HI's training cost does not depend on them."""

    def __init__(self, act_dim: int) -> None:
        self.act_dim, self.rng = act_dim, np.random.default_rng(0)

    def propose(self, obs_batch: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
        shape = (obs_batch.shape[0], n)
        return self.rng.uniform(-1, 1, (*shape, self.act_dim)).astype(np.float32), self.rng.normal(size=shape)


def measure(case: str, precision: str, steps: int, threads: int = 1) -> float | None:
    """One figure of the table in the current process (None: not measurable in this tree)."""
    import torch

    from habi_zoo import DQL, DV, HI

    torch.set_num_threads(threads)
    if case in ("dql", "label_dql"):
        kwargs = _precision_kwargs(DQL.config_class, precision)
        if kwargs is None:
            return None
        dql = DQL("MlpPolicy", _random_dataset(17, 6), seed=0, **kwargs)
        if case == "dql":
            return _steps_per_second(dql, steps)
        return None if precision == "bf16" else _states_per_second(dql, 17, 50, steps)
    if case in ("dv", "label_dv"):
        kwargs = _precision_kwargs(DV.config_class, precision)
        if kwargs is None:
            return None
        profile = {"d_model": 128, "batch_size": 64, "ema_decay": 0.999, "ema_start": 500}
        if case == "dv":
            dv = DV("MlpPolicy", _random_dataset(6, 2), seed=0, **profile, **kwargs)
            return _steps_per_second(dv, steps)
        if precision == "bf16":  # the sampler's precision is bf16_inference's, left at its default
            return None
        dv = DV("MlpPolicy", _random_dataset(6, 2), seed=0, **profile, n_candidates=10, sampling_steps=10)
        return _states_per_second(dv, 6, 20, steps, batch=32)  # an emulated-bf16 batch of 256 takes minutes
    if case == "hi":
        kwargs = _precision_kwargs(HI.config_class, precision)
        if kwargs is None:
            return None
        habit = HI(
            "MlpPolicy",
            _random_dataset(17, 6),
            teacher=_RandomTeacher(6),
            label_cache=None,
            seed=0,
            label_stored=10,
            **kwargs,
        )
        habit.label(progress=False)
        return _steps_per_second(habit, steps)
    raise ValueError(f"unknown case {case!r}")


def _states_per_second(teacher: Any, obs_dim: int, n: int, batches: int, batch: int = 256) -> float:
    states = np.random.default_rng(0).normal(size=(batch, obs_dim)).astype(np.float32)
    teacher.propose(states, n)  # warm-up
    start = time.perf_counter()
    for _ in range(batches):
        teacher.propose(states, n)
    return batches * states.shape[0] / (time.perf_counter() - start)


# ---- the parent --------------------------------------------------------------------------


def _export(revision: str, folder: Path) -> None:
    archive = subprocess.run(
        ["git", "-C", str(REPO), "archive", revision, "habi_zoo", "hyperparams"], check=True, capture_output=True
    ).stdout
    with tempfile.TemporaryFile() as buffer:
        buffer.write(archive)
        buffer.seek(0)
        with tarfile.open(fileobj=buffer) as tar:
            tar.extractall(folder, filter="data")


def _start_child(tree: Path, case: str, precision: str, steps: int, threads: int = 1) -> subprocess.Popen[str]:
    """A fresh process measuring one figure with ``tree``'s habi_zoo first on its path."""
    env = {**os.environ, "PYTHONPATH": f"{tree}{os.pathsep}{REPO}", "OMP_NUM_THREADS": str(threads)}
    code = (
        "import json, habi_zoo, benchmarks.train_speed as b; "
        f"print(json.dumps([b.measure({case!r}, {precision!r}, {steps}, {threads}), habi_zoo.__file__]))"
    )
    return subprocess.Popen(
        [sys.executable, "-c", code], env=env, cwd=tree, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )


def _result(child: subprocess.Popen[str], tree: Path) -> float | None:
    out, err = child.communicate()
    if child.returncode:
        raise RuntimeError(f"a measurement failed:\n{err}")
    value, source = json.loads(out.strip().splitlines()[-1])
    if not source.startswith(str(tree)):
        raise RuntimeError(f"a child meant to measure {tree} imported {source}")
    return None if value is None else float(value)


def _parallelism(steps: int, repeats: int) -> None:
    """DQL steps/s of the machine: one job with 2 threads against two concurrent 1-thread jobs."""
    one, two = [], []
    for _ in range(repeats):
        one.append(_result(_start_child(REPO, "dql", "fp32", steps, threads=2), REPO) or 0.0)
        pair = [_start_child(REPO, "dql", "fp32", steps) for _ in range(2)]
        two.append(sum(_result(child, REPO) or 0.0 for child in pair))
    print("\n| DQL 3x256, batch 256, fp32 | steps/s of the machine |")
    print("|---|---|")
    print(f"| one job, 2 threads | {statistics.median(one):.1f} |")
    print(f"| two jobs, 1 thread each (sum) | {statistics.median(two):.1f} |")


def _row(label: str, unit: str, median: dict[tuple[str, str], float], native: bool) -> str:
    """A markdown row: both trees in fp32 and bf16, and this tree's speed-ups over the baseline's fp32."""

    def cell(tree: str, precision: str) -> str:
        if (tree, precision) not in median:
            return "-"
        emulated = " (emulated)" if precision == "bf16" and not native else ""
        return f"{median[tree, precision]:,.1f}{emulated}"

    base = median["baseline", "fp32"]
    best = max(v for (tree, _), v in median.items() if tree == "this tree")
    cells = [cell(tree, precision) for tree in ("baseline", "this tree") for precision in ("fp32", "bf16")]
    return (
        f"| {label} | {unit} | {' | '.join(cells)} | {median['this tree', 'fp32'] / base:.2f}x | {best / base:.2f}x |"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--baseline", default=DEFAULT_BASELINE, help="git revision to compare against")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--steps", type=int, default=40, help="gradient steps per figure")
    parser.add_argument("--label-batches", type=int, default=3, help="propose() calls of 256 states per figure")
    parser.add_argument("--emulated-steps", type=int, default=2, help="steps of a bf16 figure without native bf16")
    parser.add_argument("--cases", nargs="*", default=[c for c, _, _ in CASES], choices=[c for c, _, _ in CASES])
    parser.add_argument("--parallelism", action="store_true", help="also: one 2-thread job against two 1-thread jobs")
    args = parser.parse_args()

    import torch

    from habi_zoo.common.precision import native_bf16

    native = native_bf16(torch.device("cpu"))
    with tempfile.TemporaryDirectory() as tmp:
        baseline_tree = Path(tmp)
        _export(args.baseline, baseline_tree)
        trees = {"baseline": baseline_tree, "this tree": REPO}
        print(f"torch {torch.__version__}, 1 thread, native bf16: {native}; baseline {args.baseline}\n")
        print("| case | unit | baseline fp32 | baseline bf16 | fp32 | bf16 | fp32 speed-up | best speed-up |")
        print("|---|---|---|---|---|---|---|---|")
        for case, label, unit in CASES:
            if case not in args.cases:
                continue
            figures: dict[tuple[str, str], list[float]] = {}
            for _ in range(args.repeats):
                for precision in ("fp32", "bf16"):
                    steps = args.label_batches if case.startswith("label") else args.steps
                    steps = steps if precision == "fp32" or native else args.emulated_steps
                    for name, tree in trees.items():
                        value = _result(_start_child(tree, case, precision, steps), tree)
                        if value is not None:
                            figures.setdefault((name, precision), []).append(value)
            print(_row(label, unit, {k: statistics.median(v) for k, v in figures.items()}, native), flush=True)
    if args.parallelism:
        _parallelism(args.steps, args.repeats)


if __name__ == "__main__":
    main()
