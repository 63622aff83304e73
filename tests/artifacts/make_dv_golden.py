"""Writes the golden DV checkpoint and its expected actions (the files are committed).

    python tests/artifacts/make_dv_golden.py                  # train and save a new checkpoint
    python tests/artifacts/make_dv_golden.py --actions-only   # re-record the committed one's actions

``--actions-only`` is for a deliberate change of what ``predict`` returns; the checkpoint stays.

float32 inference: bfloat16 GEMMs may round differently on CPUs without AMX.
"""

import json
import sys
from pathlib import Path

import numpy as np
import torch

from habi_zoo import DV
from tests.algos.dql.helpers import dict_dataset
from tests.algos.dv.test_dv import TINY_DV

HERE = Path(__file__).parent


def train() -> DV:
    model = DV("MlpPolicy", dict_dataset(), seed=7, **TINY_DV)
    return model.learn(30, log_interval=0)


def main(actions_only: bool = False) -> None:
    torch.set_num_threads(1)
    if actions_only:
        model = DV.load(HERE / "dv_golden.zip")
    else:
        model = train()
        model.save(HERE / "dv_golden.zip")
    rng = np.random.default_rng(2)
    observations = {"observation": rng.normal(size=(3, 3)).tolist(), "desired_goal": rng.normal(size=(3, 2)).tolist()}
    actions, _ = model.predict({k: np.asarray(v) for k, v in observations.items()}, deterministic=True)
    (HERE / "dv_golden.json").write_text(
        json.dumps({"observations": observations, "actions": actions.tolist()}, indent=1)
    )


if __name__ == "__main__":
    main(actions_only="--actions-only" in sys.argv[1:])
