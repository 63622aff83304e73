"""``habi-zoo campaign {run,status,plot,bundle,habit} SPEC``: long resumable runs from a YAML campaign file."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path

from habi_zoo.cli.train import USER_ERRORS
from habi_zoo.distributed.campaign import run_campaign_on_ray
from habi_zoo.runs.campaign import (
    CampaignFailed,
    bundle_latest,
    habitize,
    load_campaign,
    plot_curves,
    run_campaign,
    run_status,
)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="habi-zoo campaign", description=__doc__.splitlines()[0])
    parser.add_argument("action", choices=["run", "status", "plot", "bundle", "habit"])
    parser.add_argument("spec", type=Path, help="the campaign's YAML file, e.g. campaigns/locomotion.yml")
    parser.add_argument("-f", "--log-folder", type=Path, help="run folders (default: the spec's log_folder)")
    parser.add_argument("--jobs", type=int, default=2, help="run: runs trained at once, one process each")
    parser.add_argument("--address", help="run: on the Ray cluster at this address ('auto', host:port)")
    parser.add_argument(
        "--only", nargs="*", default=[], metavar="NAME", help="run, bundle, habit: only these (dql-TASK)"
    )
    parser.add_argument("--out", type=Path, default=Path("docs/figures"), help="plot: where the PNGs go")
    parser.add_argument("--json", action="store_true", help="status: print the rows as JSON")
    parser.add_argument(
        "--habit", action="store_true", help="bundle: retrain the habit too when the teacher is bundled"
    )
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        campaign = load_campaign(args.spec, log_folder=args.log_folder)
        if args.action == "run" and args.address:
            run_campaign_on_ray(campaign, args.address, only=args.only)
        elif args.action == "run":
            run_campaign(campaign, jobs=args.jobs, only=args.only)
        elif args.action == "bundle":
            for run in campaign.select(args.only):
                bundle_latest(campaign, run, with_habit=args.habit)
        elif args.action == "habit":
            for run in campaign.select(args.only):
                habitize(campaign, run)
        elif args.action == "status":
            rows = [run_status(campaign, run) for run in campaign.runs]
            print(json.dumps(rows, indent=2) if args.json else format_status(rows))
        else:
            for path in plot_curves(campaign, args.out):
                print(f"wrote {path}")
    except (*USER_ERRORS, CampaignFailed) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


def format_status(rows: Sequence[dict[str, object]]) -> str:
    """Markdown: per run its steps (of the cap), last and best scores (best rule), target, the paper's
    score, the campaign's training hours and its state."""

    def number(value: object) -> str:
        return f"{value:g}" if isinstance(value, int | float) else "-"

    lines = [
        "| run | steps | last score | best score | target | paper | campaign training hours | state |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        score = f"{r['last_score']:.1f} ({r['last_rule']})" if r["last_score"] is not None else "-"
        best = f"{r['best_score']:.1f}" if r["best_score"] is not None else "-"
        hours = f"{r['train_hours']:.1f}"
        lines.append(
            f"| {r['run']} | {r['steps']:,} / {r['step_cap']:,} | {score} | {best} | {number(r['target'])} | "
            f"{number(r['paper'])} | {hours} | {r['state']} |"
        )
    return "\n".join(lines)
