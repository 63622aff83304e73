"""``python -m habi_zoo.enjoy``: same as ``habi-zoo enjoy``."""

import sys

from habi_zoo.cli.main import main

if __name__ == "__main__":
    sys.exit(main(["enjoy", *sys.argv[1:]]))
