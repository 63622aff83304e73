"""``python -m habi_zoo <command>``: the same as ``habi-zoo <command>``."""

import sys

from habi_zoo.cli.main import main

if __name__ == "__main__":
    sys.exit(main())
