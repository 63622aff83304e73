"""Bundling a trained model as an inference-only file: what ``predict()``, ``propose()`` and
``--trained-agent`` need, without the weights only training uses."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Any

from habi_zoo.algos import load_model
from habi_zoo.registry import Entry, bundle


def bundle_for_inference(
    name: str,
    source: str | os.PathLike[str],
    results: dict[str, Any] | None = None,
    budget: dict[str, Any] | None = None,
    registry: Path | None = None,
    settings: dict[str, Any] | None = None,
) -> Entry:
    """Re-save ``source`` inference-only, with the inference ``settings`` as its own (e.g.
    ``{"n_candidates": 1}``), and bundle that copy as the registry entry ``name``."""
    with tempfile.TemporaryDirectory() as tmp:
        lean = Path(tmp) / f"{name}.zip"
        load_model(source, **(settings or {})).save(lean, inference_only=True)
        return bundle(name, lean, results, budget, registry)
