"""``habi-zoo <command>``: one console script dispatching to the zoo's commands."""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence

from habi_zoo.version import __version__


def _commands() -> dict[str, Callable[[Sequence[str] | None], int]]:
    # imported on dispatch: the commands load torch and the envs, and `habi-zoo --help` need not
    from habi_zoo.cli import bench, campaign, datasets, enjoy, evaluate, sweep, train, zoo

    return {
        "datasets": datasets.main,
        "train": train.main,
        "eval": evaluate.main,
        "enjoy": enjoy.main,
        "bench": bench.main,
        "sweep": sweep.main,
        "campaign": campaign.main,
        "list": zoo.list_main,
        "download": zoo.download_main,
        "upload": zoo.upload_main,
        "bundle": zoo.bundle_main,
    }


USAGE = """usage: habi-zoo <command> [options]

commands:
  datasets   list, inspect and regenerate the task datasets (habi-zoo datasets --help)
  train      train DQL, DV or HI on a task (habi-zoo train --algo hi --env maze2d-umaze)
  eval       evaluate checkpoints side by side on fixed seeds
  enjoy      watch a model, or record it to mp4/gif headless
  bench      decision speed side by side, a table and a score/frequency plot
  sweep      multi-seed train -> evaluate jobs on Ray, a mean +- SE table (habi-zoo[ray])
  campaign   long resumable runs with learning curves and conservative bundling (campaigns/*.yml)
  list       every checkpoint of the registry and where its file is
  download   fetch and verify a registered checkpoint (habi-zoo download NAME)
  upload     publish a checkpoint with a model card (habi-zoo upload NAME --repo-id ORG/NAME)
  bundle     copy a trained checkpoint into zoo/ with its budget and results (habi-zoo bundle NAME FILE)

habi-zoo {version}"""


def main(argv: Sequence[str] | None = None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    if not args or args[0] in ("-h", "--help"):
        print(USAGE.format(version=__version__))
        return 0 if args else 2
    if args[0] == "--version":
        print(__version__)
        return 0
    commands = _commands()
    if args[0] not in commands:
        print(f"habi-zoo: unknown command {args[0]!r}; choose from: {', '.join(commands)}", file=sys.stderr)
        return 2
    return commands[args[0]](args[1:])


if __name__ == "__main__":
    sys.exit(main())
