"""``python -m habi_zoo.train``: same as ``habi-zoo train``."""

import sys

from habi_zoo.cli.main import main

if __name__ == "__main__":
    sys.exit(main(["train", *sys.argv[1:]]))
