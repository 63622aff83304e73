"""``python -m habi_zoo.bench``: same as ``habi-zoo bench``."""

import sys

from habi_zoo.cli.main import main

if __name__ == "__main__":
    sys.exit(main(["bench", *sys.argv[1:]]))
