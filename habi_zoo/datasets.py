"""``python -m habi_zoo.datasets``: same as ``habi-zoo datasets``."""

import sys

from habi_zoo.cli.datasets import main

if __name__ == "__main__":
    sys.exit(main())
