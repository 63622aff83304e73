"""DQL's decision rules compared on the same episodes: which actor samples, and how one is kept.

    python -m benchmarks.dql_decision_rules --episodes 20 --out docs/dql-decision-rules.json dql-hopper-medium ...

Every rule plays the same episodes (seeds seed..seed+N-1, each with its own noise stream), so the
differences are the rules'. The rules are the 2 x 2 of ``inference_actor`` (ema | online) and
``selection`` (argmax | softmax over the target critic's min-Q, temperature 1), with the model's
candidates, and one EMA sample with no choice at all (``ema-single``, the kitchen campaign's best);
the published Diffusion-QL rule is online + softmax.

``--apply`` makes each bundled checkpoint's best measured rule its default: the zip in zoo/ is
saved again with those inference settings (weights unchanged) and re-registered, budget and
results kept (re-record the results afterwards: ``python -m benchmarks.rerecord_evals --only dql-``).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

import torch

from habi_zoo.cli.evaluate import evaluate_models

RULES = {
    "ema-argmax": {"inference_actor": "ema", "selection": "argmax"},
    "ema-softmax": {"inference_actor": "ema", "selection": "softmax"},
    "online-argmax": {"inference_actor": "online", "selection": "argmax"},
    "online-softmax": {"inference_actor": "online", "selection": "softmax"},
    "ema-single": {"inference_actor": "ema", "n_candidates": 1},
}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="+", help="DQL checkpoints (paths or registry names)")
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--n-envs", type=int, default=10)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--rules", nargs="+", choices=list(RULES), default=list(RULES))
    parser.add_argument("--apply", action="store_true", help="make each bundled model's best rule its default")
    parser.add_argument("--out", type=Path, required=True, help="JSON of every (model, rule) row")
    args = parser.parse_args()
    torch.set_num_threads(1)
    rows = json.loads(args.out.read_text()) if args.out.is_file() else []
    done = {(r["name"], r["rule"]) for r in rows}
    for name in args.names:
        for rule in args.rules:
            settings = RULES[rule]
            if (name, rule) in done:
                continue
            [row] = evaluate_models(
                [name], args.episodes, args.n_envs, args.seed, True, sampler=settings, progress=False
            )
            row["rule"] = rule
            rows.append(row)
            args.out.write_text(json.dumps(rows, indent=1))
            score = row.get("normalized_score", float("nan"))
            print(f"{name} {rule}: {score:.1f} +- {row.get('normalized_score_se', float('nan')):.1f}", flush=True)
    print(format_rules(rows))
    if args.apply:
        for name in args.names:
            apply_best_rule(name, [r for r in rows if r["name"] == name])


def apply_best_rule(name: str, rows: list[dict[str, Any]]) -> None:
    """Save the bundled checkpoint ``name`` again with the inference settings of its best-scoring rule."""
    import tempfile

    from habi_zoo import DQL
    from habi_zoo.registry import bundle, load_registry

    best = max(rows, key=lambda r: r["normalized_score"])
    model = DQL.load(name, **RULES[best["rule"]])
    entry = load_registry()[name]
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / f"{name}.zip"
        model.save(path)
        bundle(name, path, entry.results, entry.budget)
    print(f"{name}: default rule {best['rule']} ({best['normalized_score']:.1f})", flush=True)


def format_rules(rows: list[dict[str, Any]]) -> str:
    """One line per model: the normalized score +- SE of each rule."""
    names = list(dict.fromkeys(r["name"] for r in rows))
    lines = ["| model | episodes | " + " | ".join(RULES) + " |", "|---|---|" + "---|" * len(RULES)]
    for name in names:
        by_rule = {r["rule"]: r for r in rows if r["name"] == name}
        cells = [
            f"{by_rule[k]['normalized_score']:.1f} +- {by_rule[k]['normalized_score_se']:.1f}" if k in by_rule else "-"
            for k in RULES
        ]
        episodes = next(iter(by_rule.values()))["episodes"]
        lines.append(f"| {name} | {episodes} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


if __name__ == "__main__":
    main()
