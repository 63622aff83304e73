"""The notebooks run top to bottom in a real Jupyter kernel and each shows and saves a plot."""

from __future__ import annotations

import sys
from pathlib import Path

import nbformat
import pytest

NOTEBOOKS = Path(__file__).parents[1] / "notebooks"
sys.path.insert(0, str(NOTEBOOKS))
from run import execute  # noqa: E402  (notebooks/run.py, the runner `make notebooks` uses)

BOOKS = sorted(NOTEBOOKS.glob("[0-9][0-9]_*.ipynb"))


def test_every_planned_notebook_is_there() -> None:
    assert [b.stem for b in BOOKS] == [
        "01_quickstart",
        "02_action_distributions",
        "03_speed_vs_score",
        "04_habitize_your_own",
    ]


@pytest.mark.parametrize("book", BOOKS, ids=[b.stem for b in BOOKS])
def test_notebook_executes_and_saves_a_plot(book: Path, tmp_path: Path) -> None:
    executed = nbformat.read(execute(book, tmp_path), as_version=4)
    outputs = [o for cell in executed.cells if cell.cell_type == "code" for o in cell.get("outputs", [])]
    assert not [o for o in outputs if o.get("output_type") == "error"]
    assert any("image/png" in o.get("data", {}) for o in outputs), "no plot shown"
    assert list((tmp_path / "figures").glob(f"{book.stem}*.png")), "no plot saved"
