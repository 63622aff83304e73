"""``habi-zoo bench NAME...``: decision latency and throughput side by side, a table and a plot.

Writes ``bench.md`` and ``bench.png`` (score against decisions per second, log scale, like the
Habi paper's Figure 1) into ``--out``. Scores come from ``--scores`` (the JSON of ``habi-zoo
eval --json``) or the registry's recorded results; a model without a score is left off the plot.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np
import torch

from habi_zoo.algos import load_model
from habi_zoo.common.checkpoint import CheckpointError
from habi_zoo.envs import make_env
from habi_zoo.registry import RegistryError, load_registry


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="habi-zoo bench", description="Decision speed of models, side by side.")
    parser.add_argument("names", nargs="+")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--batch", type=int, default=100, help="batch size of the throughput measurement")
    parser.add_argument("--seconds", type=float, default=2.0, help="time budget per measurement")
    parser.add_argument("--scores", type=Path, help="JSON from `habi-zoo eval --json` with the models' scores")
    parser.add_argument("--out", type=Path, default=Path("."), help="folder for bench.md and bench.png")
    return parser


def seconds_per_call(fn: Callable[[], object], budget: float) -> float:
    """Median seconds per call of three timed runs, each sized to about budget / 3."""
    fn()  # warm-up (kernel export, caches)
    start = time.perf_counter()
    fn()
    once = max(time.perf_counter() - start, 1e-6)
    calls = max(int(budget / 3 / once), 1)
    runs = []
    for _ in range(3):
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        runs.append((time.perf_counter() - start) / calls)
    return statistics.median(runs)


def _batch(obs: Any, n: int) -> Any:
    if isinstance(obs, dict):
        return {k: _batch(v, n) for k, v in obs.items()}
    return np.repeat(np.asarray(obs)[None], n, axis=0)


def measure(name: str, batch: int, budget: float) -> dict[str, Any]:
    model = load_model(name)
    env = make_env(model.task_name)
    obs, _ = env.reset(seed=0)
    env.close()
    single = seconds_per_call(lambda: model.predict(obs), budget)
    many = _batch(obs, batch)
    batched = seconds_per_call(lambda: model.predict(many), budget)
    return {
        "name": name,
        "algo": model.algorithm_name,
        "task": model.task_name,
        "latency_s": single,
        "decisions_per_second": 1 / single,
        "batch": batch,
        "batch_decisions_per_second": batch / batched,
    }


def _scores(path: Path | None, names: Sequence[str]) -> dict[str, float]:
    scores: dict[str, float] = {}
    if path is not None:
        for row in json.loads(path.read_text()):
            if "normalized_score" in row:
                scores[row["name"]] = float(row["normalized_score"])

    for name, entry in load_registry().items():
        if name in names and name not in scores and entry.results and "normalized_score" in entry.results:
            scores[name] = float(entry.results["normalized_score"])
    return scores


def write_outputs(rows: list[dict[str, Any]], scores: dict[str, float], out: Path, threads: int) -> tuple[Path, Path]:
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # after choosing the headless backend

    out.mkdir(parents=True, exist_ok=True)
    lines = [
        f"{threads} thread(s), torch {torch.__version__}",
        "",
        "| model | algo | task | 1 obs: latency | decisions/s | batch: decisions/s | score |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        score = f"{scores[r['name']]:.1f}" if r["name"] in scores else "-"
        lines.append(
            f"| {r['name']} | {r['algo']} | {r['task']} | {r['latency_s'] * 1e3:.3f} ms "
            f"| {r['decisions_per_second']:,.1f} | {r['batch_decisions_per_second']:,.1f} (B={r['batch']}) | {score} |"
        )
    table = out / "bench.md"
    table.write_text("\n".join(lines) + "\n")
    fig, ax = plt.subplots(figsize=(6, 4))
    for r in rows:
        if r["name"] in scores:
            ax.scatter(r["decisions_per_second"], scores[r["name"]], s=60)
            ax.annotate(
                r["name"],
                (r["decisions_per_second"], scores[r["name"]]),
                textcoords="offset points",
                xytext=(5, 5),
                fontsize=8,
            )
    ax.set_xscale("log")
    ax.set_xlabel("decisions per second (one observation, log scale)")
    ax.set_ylabel("normalized score")
    ax.set_title("score against decision frequency")
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    plot = out / "bench.png"
    fig.savefig(plot, dpi=120)
    plt.close(fig)
    return table, plot


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    torch.set_num_threads(args.threads)
    try:
        rows = [measure(name, args.batch, args.seconds) for name in args.names]
        scores = _scores(args.scores, args.names)
    except (RegistryError, CheckpointError, ValueError, OSError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    table, plot = write_outputs(rows, scores, args.out, args.threads)
    print(table.read_text())
    print(f"wrote {table} and {plot}")
    return 0
