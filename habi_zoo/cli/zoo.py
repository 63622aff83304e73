"""``habi-zoo list``, ``habi-zoo download NAME``, ``habi-zoo upload NAME --repo-id ORG/NAME``."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from habi_zoo.registry import RegistryError


def list_main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="habi-zoo list", description="Every registry entry and where its file is.")
    parser.add_argument("--algo", choices=["dql", "dv", "hi"], help="only this algorithm")
    args = parser.parse_args(argv)
    from habi_zoo.hub import registry_rows

    try:
        rows = [r for r in registry_rows() if args.algo in (None, r["algo"])]
    except RegistryError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    width = max(len(r["name"]) for r in rows)
    for row in rows:
        print(f"{row['name'].ljust(width)}  {row['availability']}")
    return 0


def download_main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="habi-zoo download", description="Fetch and verify a registered checkpoint.")
    parser.add_argument("name")
    args = parser.parse_args(argv)
    from habi_zoo.hub import download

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
    from habi_zoo.hub import upload

    try:
        entry = upload(args.name, args.repo_id, file=args.file, private=args.private)
    except (RegistryError, OSError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"uploaded {args.name} to {entry.repo_id}@{entry.revision} (sha256 {entry.sha256})")
    return 0
