"""Execute the notebooks top to bottom with a real Jupyter kernel, saving their outputs.

    python notebooks/run.py                 # every notebook, in place (outputs and figures/ kept)
    python notebooks/run.py --out DIR NB..  # copies executed into DIR (what the tests do)

Each notebook runs with its own folder as the working directory, so figures land in
``<folder>/figures/``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient

HERE = Path(__file__).resolve().parent


def execute(path: Path, out_dir: Path | None = None, timeout: int = 600) -> Path:
    """Run one notebook; write it (with outputs) to ``out_dir`` or back in place. Returns the written path."""
    book = nbformat.read(path, as_version=4)
    workdir = out_dir or path.parent
    workdir.mkdir(parents=True, exist_ok=True)
    NotebookClient(
        book, timeout=timeout, kernel_name="python3", resources={"metadata": {"path": str(workdir)}}
    ).execute()
    target = workdir / path.name
    nbformat.write(book, target)
    return target


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("notebooks", nargs="*", type=Path)
    parser.add_argument("--out", type=Path, help="write executed copies here instead of in place")
    args = parser.parse_args()
    books = args.notebooks or sorted(HERE.glob("[0-9][0-9]_*.ipynb"))
    for book in books:
        start = time.perf_counter()
        written = execute(book, args.out)
        print(f"{written}: {time.perf_counter() - start:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
