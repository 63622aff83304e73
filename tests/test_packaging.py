"""The wheel: its resources are inside, the bundled checkpoints are not, and it says where they are."""

from __future__ import annotations

import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


@pytest.mark.slow
def test_the_wheel_carries_hyperparams_and_registry_but_no_checkpoints(tmp_path: Path) -> None:
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(tmp_path), str(REPO)],
        check=True,
        capture_output=True,
        timeout=600,
    )
    [wheel] = tmp_path.glob("habi_zoo-*.whl")
    with zipfile.ZipFile(wheel) as zf:
        names = zf.namelist()
        zf.extractall(tmp_path / "site")
    assert "habi_zoo/checkpoints.yaml" in names and "habi_zoo/hyperparams/dql.yml" in names
    assert not [n for n in names if n.endswith(".zip") or "/zoo/" in n]
    assert wheel.stat().st_size < 5_000_000
    # installed from the wheel, a bundled name explains itself instead of failing obscurely
    code = "from habi_zoo import HI\ntry:\n    HI.load('hi-maze2d-umaze')\nexcept LookupError as e:\n    print(e)"
    result = subprocess.run(
        [sys.executable, "-c", code],
        env={**os.environ, "PYTHONPATH": str(tmp_path / "site"), "HF_HUB_OFFLINE": "1"},
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert "an installed wheel does not carry zoo/" in result.stdout, result.stderr
