"""``python -m habi_zoo.eval``: same as ``habi-zoo eval``."""

import sys

from habi_zoo.cli.main import main

if __name__ == "__main__":
    sys.exit(main(["eval", *sys.argv[1:]]))
