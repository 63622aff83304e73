"""Files that live at the top of the repository and ship inside the wheel.

In a wheel they sit inside the package (``habi_zoo/hyperparams``, ``habi_zoo/checkpoints.yaml``);
in a source checkout or editable install they sit next to the package, at the repository top.
"""

from __future__ import annotations

from pathlib import Path

_PACKAGE_DIR = Path(__file__).resolve().parent


def resource_path(name: str) -> Path:
    """Path of the top-level resource ``name`` (``hyperparams`` or ``checkpoints.yaml``)."""
    for candidate in (_PACKAGE_DIR / name, _PACKAGE_DIR.parent / name):
        if candidate.exists():
            return candidate
    raise FileNotFoundError(f"habi-zoo resource {name!r} not found next to or inside {_PACKAGE_DIR}")


def hyperparams_dir() -> Path:
    return resource_path("hyperparams")


def checkpoints_file() -> Path:
    return resource_path("checkpoints.yaml")
