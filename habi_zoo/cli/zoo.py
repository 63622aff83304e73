"""``habi-zoo list``, ``download NAME``, ``upload NAME --repo-id ORG/NAME``, ``bundle NAME FILE``."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from habi_zoo.algos import ALGORITHM_NAMES
from habi_zoo.algos.hyperparams import parse_overrides
from habi_zoo.evaluation import registry_results
from habi_zoo.hub import download, registry_rows, upload
from habi_zoo.registry import RegistryError, record_results, write_eval_record
from habi_zoo.runs.bundling import bundle_for_inference

LIST_COLUMNS = ("name", "status", "task", "dataset", "score", "decisions/s", "file")


def format_registry_table(rows: Sequence[dict[str, Any]]) -> str:
    """An aligned text table of :func:`habi_zoo.hub.registry_rows`; why an entry has no file follows it."""

    def score(row: dict[str, Any]) -> str:
        if row["normalized_score"] is None:
            return "-"
        se = row["normalized_score_se"]
        return f"{row['normalized_score']:.1f}" + (f" +- {se:.1f}" if se is not None else "")

    def where(row: dict[str, Any]) -> str:
        return "not trained (see below)" if row["status"] == "not_trained" else str(row["availability"])

    cells = [
        (
            r["name"],
            r["status"],
            r["task"],
            r["dataset_id"] or "-",
            score(r),
            f"{r['decisions_per_second']:,.0f}" if r["decisions_per_second"] is not None else "-",
            where(r),
        )
        for r in rows
    ]
    widths = [max(len(str(c)) for c in column) for column in zip(LIST_COLUMNS, *cells, strict=False)]
    lines = [
        "  ".join(str(c).ljust(w) for c, w in zip(line, widths, strict=True)).rstrip()
        for line in [LIST_COLUMNS, *cells]
    ]
    lines.insert(1, "  ".join("-" * w for w in widths))
    missing = [r for r in rows if r["status"] == "not_trained"]
    if missing:
        lines += ["", "not trained:"] + [
            f"  {r['name']}: {r['availability'].removeprefix('not trained: ')}" for r in missing
        ]
    return "\n".join(lines)


def list_main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="habi-zoo list", description="Every registry entry and where its file is.")
    parser.add_argument("--algo", choices=ALGORITHM_NAMES, help="only this algorithm")
    parser.add_argument("--json", action="store_true", help="print the rows as JSON")
    args = parser.parse_args(argv)
    try:
        rows = [r for r in registry_rows() if args.algo in (None, r["algo"])]
    except RegistryError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(json.dumps(rows, indent=2) if args.json else format_registry_table(rows))
    return 0


def download_main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="habi-zoo download", description="Fetch and verify a registered checkpoint.")
    parser.add_argument("name")
    args = parser.parse_args(argv)

    try:
        path = download(args.name)
    except RegistryError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(path)
    return 0


def upload_main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="habi-zoo upload",
        description="Upload a checkpoint and its model card; pin the commit in checkpoints.yaml.",
    )
    parser.add_argument("name", help="registry name, e.g. hi-maze2d-umaze")
    parser.add_argument("--repo-id", required=True, help="ORG/NAME on the Hub")
    parser.add_argument("--file", help="checkpoint to upload (default: the registered one)")
    parser.add_argument("--private", action="store_true")
    args = parser.parse_args(argv)

    try:
        entry = upload(args.name, args.repo_id, file=args.file, private=args.private)
    except (RegistryError, OSError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"uploaded {args.name} to {entry.repo_id}@{entry.revision} (sha256 {entry.sha256})")
    return 0


def eval_row(path: Path, name: str | None = None) -> dict[str, Any]:
    """A ``habi-zoo eval --json`` file's row for ``name`` (or its only row)."""
    rows = json.loads(path.read_text())
    if name is not None:
        rows = [r for r in rows if Path(str(r["name"])).stem == Path(name).stem] or rows
    if len(rows) != 1:
        raise ValueError(f"{path} has {len(rows)} rows; name the model to take with --eval-name")
    return dict(rows[0])


def eval_results(path: Path, name: str | None = None) -> dict[str, Any]:
    """The registry's ``results`` from a ``habi-zoo eval --json`` file: its row for ``name`` (or its only row)."""
    return registry_results(eval_row(path, name))


def bundle_main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="habi-zoo bundle",
        description="Copy a trained checkpoint into zoo/, inference-only, and record its sha256, budget and results.",
    )
    parser.add_argument("name", help="registry name, e.g. hi-maze2d-umaze")
    parser.add_argument(
        "file",
        type=Path,
        nargs="?",
        help="the trained checkpoint (.zip); without it, re-record the bundled file's results",
    )
    parser.add_argument("--eval", type=Path, help="`habi-zoo eval --json` output with this checkpoint's row")
    parser.add_argument("--eval-name", help="which row of --eval (default: the one named like FILE, or the only one)")
    parser.add_argument(
        "--extra-eval", nargs="*", default=[], metavar="LABEL=JSON", help="more results, e.g. n1=x.json"
    )
    parser.add_argument("--budget", nargs="*", default=[], metavar="KEY=VALUE", help="training budget facts")
    parser.add_argument(
        "--sampler",
        nargs="*",
        default=[],
        metavar="KEY=VALUE",
        help="inference settings the bundled file keeps as its own (its decision rule), e.g. n_candidates=1",
    )
    parser.add_argument("--note", help="a sentence stored with the results")
    args = parser.parse_args(argv)

    try:
        main = (
            eval_row(args.eval, args.eval_name or (str(args.file) if args.file else args.name)) if args.eval else None
        )
        extra: dict[str, dict[str, Any]] = {}
        for item in args.extra_eval:
            label, _, path = item.partition("=")
            if not path:
                raise ValueError(f"--extra-eval expects LABEL=JSON, got {item!r}")
            extra[label] = eval_row(Path(path))
        results = registry_results(main) if main is not None else None
        if extra:
            results = (results or {}) | {label: registry_results(row) for label, row in extra.items()}
        # zoo/evals/<name>.json for --eval, <name>-<label>.json for each --extra-eval
        records = ({"": main} if main is not None else {}) | {f"-{label}": row for label, row in extra.items()}
        if args.note:
            results = (results or {}) | {"note": args.note}
        if args.file is None:
            if results is None or args.budget or args.sampler:
                parser.error("without FILE, give --eval (the bundled file's new results) and no --budget or --sampler")
            record_results(args.name, results)
            print(f"recorded new results of {args.name}")
        else:
            settings = parse_overrides(args.sampler)
            entry = bundle_for_inference(
                args.name, args.file, results, parse_overrides(args.budget) or None, settings=settings
            )
            print(f"bundled {args.name}: {entry.bundled_path} (sha256 {entry.sha256})")
        for variant, row in records.items():
            print(f"recorded {write_eval_record(args.name, row, variant)}")
    except (RegistryError, ValueError, OSError, KeyError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0
