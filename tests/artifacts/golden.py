"""The shared part of the make_*_golden.py scripts: save (or keep) a checkpoint, record its actions."""

from __future__ import annotations

import json
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import torch

HERE = Path(__file__).parent


def write_golden(algo: str, model_class: Any, train: Callable[[], Any], rng_seed: int, rows: int) -> None:
    """``--actions-only`` re-records the committed checkpoint's deterministic actions (after a
    deliberate change of what ``predict`` returns); without it a new checkpoint is trained first."""
    torch.set_num_threads(1)
    path = HERE / f"{algo}_golden.zip"
    if "--actions-only" in sys.argv[1:]:
        model = model_class.load(path)
    else:
        model = train()
        model.save(path)
    rng = np.random.default_rng(rng_seed)
    observations = {
        "observation": rng.normal(size=(rows, 3)).tolist(),
        "desired_goal": rng.normal(size=(rows, 2)).tolist(),
    }
    actions, _ = model.predict({k: np.asarray(v) for k, v in observations.items()}, deterministic=True)
    (HERE / f"{algo}_golden.json").write_text(
        json.dumps({"observations": observations, "actions": actions.tolist()}, indent=1)
    )
