"""Writes the golden DQL checkpoint and its expected actions (the files are committed).

    python tests/artifacts/make_dql_golden.py                  # train and save a new checkpoint
    python tests/artifacts/make_dql_golden.py --actions-only   # re-record the committed one's actions

``--actions-only`` is for a deliberate change of what ``predict`` returns; the checkpoint stays.
"""

import json
import sys
from pathlib import Path

import numpy as np
import torch

from habi_zoo import DQL
from tests.algos.dql.helpers import TINY, dict_dataset

HERE = Path(__file__).parent


def train() -> DQL:
    model = DQL("MlpPolicy", dict_dataset(), seed=7, **TINY)
    return model.learn(50, log_interval=0)


def main(actions_only: bool = False) -> None:
    torch.set_num_threads(1)
    if actions_only:
        model = DQL.load(HERE / "dql_golden.zip")
    else:
        model = train()
        model.save(HERE / "dql_golden.zip")
    rng = np.random.default_rng(1)
    observations = {"observation": rng.normal(size=(4, 3)).tolist(), "desired_goal": rng.normal(size=(4, 2)).tolist()}
    actions, _ = model.predict({k: np.asarray(v) for k, v in observations.items()}, deterministic=True)
    (HERE / "dql_golden.json").write_text(
        json.dumps({"observations": observations, "actions": actions.tolist()}, indent=1)
    )


if __name__ == "__main__":
    main(actions_only="--actions-only" in sys.argv[1:])
